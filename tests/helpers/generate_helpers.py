"""Running the generator CLI from tests, and reading what it wrote."""

from __future__ import annotations

import os
import subprocess
import sys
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


def same_pixels(a: Path, b: Path) -> None:
    da, db = dataset(a), dataset(b)
    assert sorted(da) == sorted(db)
    for key in da:
        for m in da[key]:
            if not m.endswith(".json"):
                assert da[key][m] == db[key][m], m
