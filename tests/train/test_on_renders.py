"""Downstream tools on a real rendered run: smoke training, prediction, evaluation, validation."""

import json
import subprocess
import sys

import pytest

from cloth_render.dataset import validate
from tests.helpers.generate_helpers import ROOT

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
    rows = json.loads((tmp_path / "scores.json").read_text())
    text = json.dumps(rows)
    assert "image-as-R" in text and "ground-truth" in text and "clothinnet" in text
    assert "F_R" in r.stdout and "RegionError_S" in r.stdout
