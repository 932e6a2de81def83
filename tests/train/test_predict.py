import numpy as np
import pytest
import torch
from PIL import Image

from cloth_render.dataset import exr
from train import config, fit, predict
from train.model import checkpoint, runtime


@pytest.fixture(scope="module")
def ckpt(tmp_path_factory):
    """A freshly initialised smoke model saved the way train.fit saves it."""
    cfg = config.load("smoke")
    nets = fit.build_nets(cfg, runtime.setup("cpu", cfg.run))
    path = tmp_path_factory.mktemp("ckpt") / "ckpt-last.pt"
    checkpoint.save(path, nets, cfg, step=0, epoch=0, step_in_epoch=0)
    return path, nets.g


def test_predictor_matches_the_network_and_fits_the_image(ckpt):
    path, g = ckpt
    pred = predict.Predictor.from_checkpoint(path, device="cpu")
    rng = np.random.default_rng(0)
    image = rng.uniform(0.05, 1.5, (21, 30, 3)).astype(np.float32)
    r, s = pred(image)
    assert r.shape == s.shape == (21, 30, 3) and r.dtype == s.dtype == np.float32
    with torch.no_grad():
        r_net, s_net = g.eval()(torch.from_numpy(image.transpose(2, 0, 1))[None])
    np.testing.assert_allclose(r, r_net[0].permute(1, 2, 0).numpy(), rtol=1e-5, atol=1e-6)
    # S is the network's shading times the least-squares k of I ~ R * k S: the residual is orthogonal to R*S
    k = s / s_net[0].permute(1, 2, 0).numpy()
    np.testing.assert_allclose(k, k.flat[0], rtol=1e-4)
    assert abs(float(((image - r * s) * (r * s)).sum())) < 1e-3 * float((image * image).sum())


def test_mask_blanks_the_background_and_bounds_the_scale_fit(ckpt):
    pred = predict.Predictor.from_checkpoint(ckpt[0], device="cpu")
    rng = np.random.default_rng(3)
    image = rng.uniform(0.05, 1.0, (16, 16, 3)).astype(np.float32)
    mask = np.zeros((16, 16), bool)
    mask[4:12, 3:13] = True
    r_m, s_m = pred(image, mask=mask)
    r_z, s_z = pred(image * mask[..., None])        # same network input ...
    np.testing.assert_allclose(r_m, r_z, rtol=1e-6)
    rs = (r_m * s_m)[mask]                           # ... but S fitted inside the mask only
    assert abs(float(((image[mask] - rs) * rs).sum())) < 1e-3 * float((image[mask] ** 2).sum())


def test_predictor_rejects_wrong_shapes_and_downsizes_on_request(ckpt):
    pred = predict.Predictor.from_checkpoint(ckpt[0], device="cpu", max_side=16)
    with pytest.raises(ValueError, match="H x W x 3"):
        pred(np.zeros((8, 8), np.float32))
    r, s = pred(np.full((40, 24, 3), 0.5, np.float32))
    assert r.shape == (40, 24, 3)


def test_cli_writes_exr_and_previews(ckpt, tmp_path):
    png = tmp_path / "photo.png"
    Image.fromarray(np.full((12, 10, 3), 128, np.uint8)).save(png)
    lin = np.random.default_rng(1).uniform(0.1, 1.0, (9, 11, 3)).astype(np.float32)
    src_exr = tmp_path / "render.exr"
    src_exr.write_bytes(exr.encode(lin, ("R", "G", "B"), "float"))
    out = tmp_path / "out"
    assert predict.main([str(ckpt[0]), str(png), str(src_exr), "--out", str(out), "--device", "cpu"]) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == [f"{stem}.{kind}.{ext}" for stem in ("photo", "render")
                     for kind in ("reflectance", "shading") for ext in ("exr", "png")]
    r_file = exr.decode(out / "render.reflectance.exr", ("R", "G", "B"))
    r_mem, _ = predict.Predictor.from_checkpoint(ckpt[0], device="cpu")(lin)
    np.testing.assert_allclose(r_file, r_mem, rtol=1e-3, atol=1e-3)   # stored as half
    assert np.asarray(Image.open(out / "photo.shading.png")).shape == (12, 10, 3)


def test_cli_errors_name_the_file(ckpt, tmp_path, capsys):
    assert predict.main([str(tmp_path / "none.pt"), str(tmp_path / "x.png"), "--out", str(tmp_path)]) == 2
    assert "none.pt" in capsys.readouterr().err
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"nope")
    assert predict.main([str(ckpt[0]), str(bad), "--out", str(tmp_path / "o"), "--device", "cpu"]) == 2
    assert "bad.png" in capsys.readouterr().err


def _spy_sizes(monkeypatch):
    """Input sizes the network is called at (the release's input size must reach it)."""
    seen = []
    real = predict.Predictor.__call__

    def spy(self, image, mask=None):
        seen.append(self.max_side)
        return real(self, image, mask)
    monkeypatch.setattr(predict.Predictor, "__call__", spy)
    return seen


def test_a_release_file_carries_its_input_size_to_predict_and_evaluate(ckpt, tmp_path, monkeypatch, capsys):
    from train import evaluate
    from train.model import release

    rel = release.export(ckpt[0], tmp_path / "smoke-t1.pt", {"model": "smoke", "input_size": 16})
    full = release.export(ckpt[0], tmp_path / "smoke-t2.pt", {"model": "smoke"})
    assert predict.Predictor.from_checkpoint(rel, "cpu").max_side == 16        # no flag: the file's size
    assert predict.Predictor.from_checkpoint(rel, "cpu", max_side=0).max_side is None   # 0: full size
    assert predict.Predictor.from_checkpoint(rel, "cpu", max_side=32).max_side == 32    # a flag wins
    assert predict.Predictor.from_checkpoint(full, "cpu").max_side is None
    assert predict.Predictor.from_checkpoint(ckpt[0], "cpu").max_side is None            # a train.fit checkpoint
    net_input, interpolate = [], predict.F.interpolate
    monkeypatch.setattr(predict.F, "interpolate", lambda x, **kw: net_input.append(kw) or interpolate(x, **kw))
    seen = _spy_sizes(monkeypatch)
    png = tmp_path / "photo.png"
    Image.fromarray(np.full((40, 30, 3), 128, np.uint8)).save(png)
    assert predict.main([str(rel), str(png), "--out", str(tmp_path / "pred")]) == 0
    assert seen == [16] and net_input[0]["scale_factor"] == pytest.approx(16 / 40)
    method = evaluate.make_method(f"clothinnet:{rel}", evaluate.predictor_loader(None))
    assert method.predictor.max_side == 16


def test_a_bad_input_size_in_a_release_is_one_error_naming_the_field(ckpt, tmp_path):
    from train.model import release

    rel = release.export(ckpt[0], tmp_path / "smoke-t3.pt", {"model": "smoke", "input_size": "256px"})
    with pytest.raises(checkpoint.CheckpointError, match="meta.input_size"):
        predict.Predictor.from_checkpoint(rel, "cpu")
