"""Downstream tools on a real rendered run: smoke training, prediction, evaluation, validation."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cloth_render.dataset import preview as preview_cli
from cloth_render.dataset import validate
from tests.helpers.generate_helpers import ROOT, generate
from train import fit
from train.data import loader

pytestmark = [pytest.mark.blender, pytest.mark.slow]


def run(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def test_rendered_run_validates(reference_run):
    out, _ = reference_run
    problems, stats = validate.validate(out, progress=False)
    assert problems == [] and stats["samples"] == 4


def test_smoke_training_then_prediction_on_renders(reference_run, tmp_path):
    out, _ = reference_run
    r = run("train.fit", "--config", "smoke", "--data", str(out), "--out", str(tmp_path / "run"),
            "--max-steps", "6", "--threads", "1", "--set", "data.workers=0")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    ckpt = tmp_path / "run" / "ckpt-last.pt"
    assert ckpt.exists()
    r = run("train.evaluate", "--method", f"clothinnet:{ckpt}", "--method", "image-as-R",
            "--method", "ground-truth", "--data", str(out), "--out", str(tmp_path / "scores.json"))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    rows = {m["method"]: m["summary"] for m in json.loads((tmp_path / "scores.json").read_text())["methods"]}
    assert set(rows) == {f"clothinnet:{ckpt}", "image-as-R", "ground-truth"}
    gt = rows["ground-truth"]
    assert gt["n_images"] == 4 and gt["n_images_with_E_R"] > 0 and gt["n_images_with_regions"] > 0
    for c in ("Acc_R^ES", "Acc_R^ER", "Acc_S^ER", "Acc_S^ES", "F_R", "F_S"):   # the oracle is perfect ...
        assert gt[c] == 1.0, (c, gt)
    for c in ("RegionError_R", "RegionError_S", "siMSE_R_gt", "siMSE_S_gt", "LMSE_R_gt", "LMSE_S_gt"):  # no error
        assert gt[c] < 1e-9, (c, gt)
    assert rows["image-as-R"]["siMSE_S_gt"] > 1e-3                             # a method that is not
    assert "F_R" in r.stdout and "RegionError_S" in r.stdout


def test_readers_beside_a_running_generate_see_only_published_shards(reference_run, tmp_path, capsys):
    _, cache = reference_run
    out, marker = tmp_path / "out", tmp_path / "at-publish"
    # The coordinator stops just before it lists shard 1: shard 0 is published, shard 1 is a
    # complete tar on disk that index.json does not list yet, and the run is alive.
    rule = {"at": "publish", "shard": 1, "action": "hang", "once_file": str(marker)}
    p = generate(out, 4, cache=cache, env_extra={"CLOTH_RENDER_FAULTS": json.dumps([rule])}, wait=False)
    try:
        deadline = time.monotonic() + 600
        while not marker.exists():
            assert p.poll() is None and time.monotonic() < deadline, "the run never reached shard 1's publication"
            time.sleep(0.2)
        assert (out / "shards/shard-000001.tar").exists()
        missing = "1 of 2 shards published, 1 still missing"
        assert validate.main([str(out), "--no-progress"]) == 0
        text = capsys.readouterr().out
        assert "2 samples in 1 shards checked: 0 problem(s)" in text and missing in text and f"pid {p.pid}" in text
        assert preview_cli.main([str(out), "--count", "2"]) == 0
        assert missing in capsys.readouterr().out
        assert "samples: **2** in 1 shards" in (out / "README.md").read_text()
        assert [Path(u).name for u in loader.resolve_shards([str(out)])] == ["shard-000000.tar"]
        assert fit.main(["--config", "smoke", "--data", str(out), "--out", str(tmp_path / "fit"), "--max-steps", "1",
                         "--threads", "1", "--device", "cpu", "--set", "data.workers=0",
                         "--set", "data.batch_size=2"]) == 0
        assert missing in capsys.readouterr().err
    finally:
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
    r = generate(out, 4, cache=cache)             # resume: shard 1 is listed from the tar on disk
    assert r.returncode == 0, r.stdout + r.stderr
    problems, stats = validate.validate(out, progress=False)
    assert problems == [] and stats["samples"] == 4 and "note" not in stats
