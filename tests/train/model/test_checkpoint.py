"""Checkpoints are plain data: they round-trip through the weights-only loader, and a crafted
pickle is refused with one line before its payload can run (train/model/checkpoint.py)."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from PIL import Image

from tests.helpers.dataset_fixture import make_dataset
from train import config, evaluate, fit, predict
from train.model import checkpoint, runtime

ROOT = Path(__file__).resolve().parents[3]


class Payload:
    """Unpickling this runs `touch <marker>`: what a malicious shared checkpoint would do."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


@pytest.fixture(scope="module")
def evil(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("evil")
    marker = tmp / "payload-ran"
    path = tmp / "evil.pt"
    torch.save({"version": checkpoint.VERSION, "config": {}, "g": Payload(marker)}, path)
    # The file is a live exploit: the unsafe loader runs its payload (in a throw-away process).
    unsafe = f"import torch; torch.load({str(path)!r}, weights_only=False)"
    subprocess.run([sys.executable, "-c", unsafe], capture_output=True, timeout=120)
    assert marker.exists(), "the crafted checkpoint should run its payload under weights_only=False"
    marker.unlink()
    return path, marker


def nets_and_cfg():
    cfg = config.load("smoke")
    return fit.build_nets(cfg, runtime.setup("cpu", cfg.run)), cfg


def test_checkpoint_round_trips_through_the_weights_only_loader(tmp_path):
    nets, cfg = nets_and_cfg()
    torch.manual_seed(5)
    path = checkpoint.save(tmp_path / "c.pt", nets, cfg, step=3, epoch=1, step_in_epoch=2)
    state = torch.load(path, weights_only=True)          # what read() does, asserted directly
    assert (state["step"], state["epoch"], state["step_in_epoch"]) == (3, 1, 2)
    assert checkpoint.config_of(checkpoint.read(path)) == cfg
    want = torch.rand(3)
    torch.manual_seed(0)
    other, _ = nets_and_cfg()
    checkpoint.restore(checkpoint.read(path), other)      # the RNG state comes back as a tensor
    assert torch.equal(torch.rand(3), want)
    for k, v in nets.g.state_dict().items():
        assert torch.equal(other.g.state_dict()[k], v)


def test_save_refuses_what_the_safe_loader_could_not_read(tmp_path):
    nets, cfg = nets_and_cfg()
    with pytest.raises(TypeError, match=r"state\['config'\]\['data'\]\['real_images'\]: PosixPath"):
        checkpoint.check_plain({"config": {"data": {"real_images": Path("x")}}})
    with pytest.raises(TypeError, match="ndarray is not plain data"):
        checkpoint.check_plain({"rng": [np.zeros(2)]})
    checkpoint.check_plain({"config": config.to_plain(cfg), "g": nets.g.state_dict(), "t": (1, 2.0, None)})


def test_crafted_pickle_is_refused_and_its_payload_never_runs(evil):
    path, marker = evil
    with pytest.raises(checkpoint.CheckpointError) as err:
        checkpoint.read(path)
    msg = str(err.value)
    assert msg.startswith(f"{path}: refused: not a plain-data checkpoint") and "system" in msg
    assert "\n" not in msg and not marker.exists()


def test_predict_cli_refuses_it_in_one_line(evil, tmp_path, capsys):
    path, marker = evil
    photo = tmp_path / "photo.png"
    Image.fromarray(np.full((8, 8, 3), 128, np.uint8)).save(photo)
    r = subprocess.run([sys.executable, "-m", "train.predict", str(path), str(photo), "--out", str(tmp_path / "pred")],
                       cwd=ROOT, capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "refused" in r.stderr and not marker.exists() and not (tmp_path / "pred").exists()
    assert predict.main([str(photo), "--model", str(path), "--out", str(tmp_path / "pred")]) == 2   # a "release"
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "refused" in err[0] and not marker.exists(), err


def test_evaluate_and_fit_refuse_it_in_one_line(evil, tmp_path, capsys):
    path, marker = evil
    (tmp_path / "data").mkdir()
    rc = evaluate.main(["--method", f"clothinnet:{path}", "--kind", "annotated", "--data", str(tmp_path / "data"),
                        "--out", str(tmp_path / "scores.json")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len(err) == 1 and "refused" in err[0], err
    make_dataset(tmp_path / "run", n_shards=1, per_shard=4)
    rc = fit.main(["--config", "smoke", "--data", str(tmp_path / "run"), "--out", str(tmp_path / "fit"),
                   "--resume", str(path), "--device", "cpu"])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and err[-1].startswith(f"error: {path}: refused"), err
    assert not marker.exists() and not (tmp_path / "scores.json").exists()
