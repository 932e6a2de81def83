"""Running the generator CLI from tests, and reading what it wrote."""

from __future__ import annotations

import os
import subprocess
import sys
import tarfile
from pathlib import Path

from cloth_render import config
from cloth_render.dataset import shards

ROOT = config.PROJECT_ROOT
# Tiny frames (64 px, 2 spp), 2 drapes x 2 renders in 2 shards: seconds of Cycles, the rest is cloth.
# Bottoms only: their drapes are the quickest and pass the (unrelaxed) gates reliably at the smoke
# resolution, so the pipeline's machinery is what these tests exercise.
TINY = ["--config", str(ROOT / "pipelines/smoke.yaml"), "--resolution", "64", "--samples", "2",
        "--set", "run.shard_size=2", "--set", "run.renders_per_drape=2", "--no-progress",
        "--set", "garments.types=[trousers,shorts,skirt]"]


def generate(out: Path, n: int, *extra: str, cache: Path, env_extra: dict | None = None,
             wait: bool = True):
    cmd = [sys.executable, "-m", "cloth_render.generate", "--out", str(out), "--n", str(n), *TINY,
           "--set", f"drape.cache_dir={cache}", *extra]
    env = dict(os.environ, **(env_extra or {}))
    if wait:
        return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=1200)
    return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)


def dataset(out: Path) -> dict[str, dict[str, bytes]]:
    got = {}
    for path in shards.shard_paths(out):
        for key, members in shards.iter_shard(path):
            assert key not in got, f"duplicate key {key}"
            got[key] = members
    return got


def exactly_once(out: Path) -> int:
    """Every sample once: no tar member twice in any shard, no key in two shards, index agrees.
    Returns the number of samples."""
    seen: dict[str, str] = {}
    for path in shards.shard_paths(out):
        with tarfile.open(path) as tar:
            names = tar.getnames()
        assert len(names) == len(set(names)), f"{path.name}: a member twice"
        for key in {n.split(".", 1)[0] for n in names}:
            assert key not in seen, f"{key} in {seen.get(key)} and {path.name}"
            seen[key] = path.name
    index = shards.load_index(out)
    assert index["n_samples"] == len(seen) and index.get("n_rejected", 0) == 0
    return len(seen)


def same_pixels(a: Path, b: Path, n: int) -> None:
    """Both runs hold the same n samples (none rejected) with byte-equal passes."""
    da, db = dataset(a), dataset(b)
    assert len(da) == n, f"{a}: {len(da)} samples, expected {n}"
    assert sorted(da) == sorted(db)
    for key in da:
        for m in da[key]:
            if not m.endswith(".json"):
                assert da[key][m] == db[key][m], m
