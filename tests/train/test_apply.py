import json

import numpy as np
import pytest
from PIL import Image

from cloth_render.dataset import exr
from tests.helpers import editing_fixture as ef
from tests.helpers import realdata_fixture as rf
from tests.helpers import textures_fixture as tf
from train import apply
from train.editing import sh

RGB = ("R", "G", "B")


def run(capsys, *argv):
    rc = apply.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.fixture
def photo(tmp_path):
    _, ball, _ = ef.sphere()
    return ef.write_photo(tmp_path / "ball.png"), ef.write_mask(tmp_path / "ball.mask.png", ball), ball


def test_recolour_photo_with_mask_writes_result_and_figure(tmp_path, capsys, photo):
    image, mask, ball = photo
    out = tmp_path / "out"
    rc, stdout, err = run(capsys, "recolour", image, "--mask", mask, "--colour", "#c03040",
                          "--method", "retinex-color", "--out", out)
    assert rc == 0, err
    assert sorted(p.name for p in out.iterdir()) == ["ball.recolour-figure.png", "ball.recolour.exr",
                                                    "ball.recolour.png"]
    result = exr.decode(out / "ball.recolour.exr", RGB)
    from train.data.imageio import read_linear_rgb
    src = read_linear_rgb(image)
    np.testing.assert_allclose(result[~ball], src[~ball], atol=2e-3)            # outside: untouched
    chroma = result[ball] / result[ball].sum(-1, keepdims=True)
    target = apply.inputs.parse_colour("#c03040")
    np.testing.assert_allclose(np.median(chroma, 0), target / target.sum(), atol=0.01)
    assert json.loads(stdout)["method"] == "retinex-color"


def test_recolour_rendered_sample_with_ground_truth_is_exact(tmp_path, capsys):
    run_dir = ef.write_run(tmp_path / "run")
    rc, _, err = run(capsys, "recolour", run_dir, "--seg", "2", "--colour", "64,128,32",
                     "--method", "ground-truth", "--out", tmp_path / "o")
    assert rc == 0, err
    result = exr.decode(tmp_path / "o" / f"{ef.KEY}.recolour.exr", RGB)
    p = ef.passes()
    ball = p[ef.Pass.SEGMENTATION] == 2
    target = apply.inputs.parse_colour("64,128,32")
    np.testing.assert_allclose(result[ball], (target * p[ef.Pass.SHADING])[ball], rtol=2e-3, atol=1e-4)


def test_recolour_by_parsing_label_with_a_texture_palette(tmp_path, capsys):
    root = rf.write_ccp(tmp_path / "ccp")
    manifest = tf.write(tmp_path / "tex", [tf.procedural(
        "stripes-x", family="stripes", seed=3, size=64,
        params={"colours": ["#1f6f78", "#f1ead8"], "widths": [1, 1], "repeats": 4, "direction": "horizontal"})])
    rc, _, err = run(capsys, "recolour", root / "photos" / "0001.png", "--parsing", f"ccp:{root}",
                     "--label", "t-shirt", "--texture", "stripes-x", "--textures", manifest,
                     "--method", "retinex", "--out", tmp_path / "o")
    assert rc == 0, err
    res = np.asarray(Image.open(tmp_path / "o" / "0001.recolour.png")).astype(int)
    src = rf.photos()["0001"][0].astype(int)
    assert np.abs(res[rf.SKIRT] - src[rf.SKIRT]).max() <= 1                # only the t-shirt changed
    # its blue and yellow stripes take the texture's teal and cream, dark to dark
    top = res[rf.TOP]
    stripes = (np.arange(30) // 3) % 2
    dark, light = top[:, stripes == 0].reshape(-1, 3).mean(0), top[:, stripes == 1].reshape(-1, 3).mean(0)
    assert dark[1] > dark[0] + 40 and light.min() > 170 and light[0] > light[2]


def test_relight_writes_every_preset_normals_light_and_figure(tmp_path, capsys, photo):
    image, mask, _ = photo
    rc, stdout, err = run(capsys, "relight", image, "--mask", mask, "--method", "retinex", "--out", tmp_path / "o")
    assert rc == 0, err
    names = sorted(p.name for p in (tmp_path / "o").iterdir())
    assert names == sorted([f"ball.relight-{k}.{e}" for k in sh.PRESETS for e in ("exr", "png")]
                           + ["ball.normals.png", "ball.relight-figure.png", "ball.sh.json"])
    assert sh.load_json(tmp_path / "o" / "ball.sh.json").shape == (3, 9)
    assert set(json.loads(stdout)) >= {"estimate_s", "sh_fit_relative_error", "written"}


def test_relight_rendered_sample_on_true_normals_fits_its_sh_light_and_takes_json(tmp_path, capsys):
    run_dir = ef.write_run(tmp_path / "run")
    rc, stdout, err = run(capsys, "relight", run_dir, "--seg", "2", "--method", "ground-truth",
                          "--normals", "ground-truth", "--light", "top", "--out", tmp_path / "o")
    assert rc == 0, err
    assert json.loads(stdout)["sh_fit_relative_error"] < 2e-3         # the fixture's shading is pure SH
    n, ball, _ = ef.sphere()
    fitted = sh.load_json(tmp_path / "o" / f"{ef.KEY}.sh.json")
    np.testing.assert_allclose(sh.shade(n, fitted)[ball], sh.shade(n, ef.LIGHT)[ball], atol=3e-3)
    # relit under its own fitted light, the sample is unchanged
    rc, _, err = run(capsys, "relight", run_dir, "--seg", "2", "--method", "ground-truth", "--normals",
                     "ground-truth", "--light", tmp_path / "o" / f"{ef.KEY}.sh.json", "--out", tmp_path / "p")
    assert rc == 0, err
    same = exr.decode(tmp_path / "p" / f"{ef.KEY}.relight-{ef.KEY}.sh.exr", RGB)
    np.testing.assert_allclose(same, ef.passes()[ef.Pass.IMAGE], atol=3e-3)


def test_relight_rendered_sample_takes_the_light_it_is_given(tmp_path, capsys):
    """Relit under a light other than its own, the sample must show that light: against the analytic
    sphere (its albedo times the new light's SH shading on the true normals), not its own image."""
    run_dir = ef.write_run(tmp_path / "run")
    n, ball, _ = ef.sphere()
    under = np.outer((0.9, 1.0, 1.1), sh.directional((0.6, -0.4, 0.7), 0.2))   # lower right, cooler
    sh.save_json(tmp_path / "under.sh.json", under)
    rc, _, err = run(capsys, "relight", run_dir, "--seg", "2", "--method", "ground-truth", "--normals",
                     "ground-truth", "--light", tmp_path / "under.sh.json", "--light", "top", "--light", "left",
                     "--out", tmp_path / "o")
    assert rc == 0, err
    p = ef.passes()
    albedo, image = p[ef.Pass.ALBEDO], p[ef.Pass.IMAGE]
    relit = exr.decode(tmp_path / "o" / f"{ef.KEY}.relight-under.sh.exr", RGB)
    expect = albedo * np.maximum(sh.shade(n, under), 0.0)
    np.testing.assert_allclose(relit[ball], expect[ball], atol=2e-3)
    np.testing.assert_allclose(relit[~ball], image[~ball], atol=1e-3)               # outside the mask: the photo
    assert np.abs(relit[ball] - image[ball]).max() > 0.3                              # ...inside, a new light
    # A preset keeps the sample's colour and mean shading and takes its own direction: the relit
    # shading is the preset's grey SH shading times one constant per channel.
    mean_shading = p[ef.Pass.SHADING][ball].mean()
    for name in ("top", "left"):
        s = exr.decode(tmp_path / "o" / f"{ef.KEY}.relight-{name}.exr", RGB)[ball] / albedo[ball]
        grey = np.maximum(sh.shade(n, sh.preset(name)), 0.0)[ball]
        lit = grey > 0.05 * grey.max()
        assert lit.sum() > 0.8 * ball.sum()
        ratio = s[lit] / grey[lit][:, None]
        assert (ratio.std(0) / ratio.mean(0)).max() < 0.01, (name, ratio.std(0) / ratio.mean(0))
        assert abs(s.mean() / mean_shading - 1) < 0.01, name


@pytest.mark.parametrize("case, expect", [
    ("small-mask", r"--mask .*small\.png: mask is 24x48 but .*ball\.png is 48x48"),
    ("empty-mask", r"--mask .*empty\.png: the mask selects no pixel"),
    ("unknown-label", r"--label 'jeans': unknown label"),
    ("bad-colour", r"--colour 'reddish': expected '#rrggbb'"),
    ("colour-and-texture", "exactly one of --colour and --texture"),
    ("oracle-on-photo", "--method ground-truth: .*ball.png is a photo"),
    ("unknown-method", "--method 'sirfs': unknown"),
    ("unknown-light", "--light sideways: unknown light preset"),
    ("bad-light-json", r"--light .*bad\.json: .*field 'sh' must be 3 lists"),
    ("missing-checkpoint", r"cannot load checkpoint .*none\.pt"),
])
def test_bad_inputs_give_one_error_and_write_nothing(tmp_path, capsys, photo, case, expect):
    image, mask, ball = photo
    root = rf.write_ccp(tmp_path / "ccp")
    (tmp_path / "bad.json").write_text(json.dumps({"sh": [1, 2, 3]}))
    base = ["recolour", image, "--mask", mask, "--colour", "#c03040"]
    argv = {
        "small-mask": ["recolour", image, "--mask", ef.write_mask(tmp_path / "small.png", ball[:24]), "--colour", "#fff000"],
        "empty-mask": ["recolour", image, "--mask", ef.write_mask(tmp_path / "empty.png", 0 * ball), "--colour", "#fff000"],
        "unknown-label": ["recolour", root / "photos" / "0001.png", "--parsing", f"ccp:{root}", "--label", "jeans",
                          "--colour", "#fff000"],
        "bad-colour": ["recolour", image, "--mask", mask, "--colour", "reddish"],
        "colour-and-texture": base + ["--texture", "solid-000"],
        "oracle-on-photo": base + ["--method", "ground-truth"],
        "unknown-method": base + ["--method", "sirfs"],
        "unknown-light": ["relight", image, "--mask", mask, "--light", "sideways"],
        "bad-light-json": ["relight", image, "--mask", mask, "--light", tmp_path / "bad.json"],
        "missing-checkpoint": base + ["--method", tmp_path / "none.pt"],
    }[case]
    out = tmp_path / "out"
    rc, stdout, err = run(capsys, *argv, "--out", out)
    assert rc == 2 and not stdout
    assert len(err.strip().splitlines()) == 1 and err.startswith("error: ")
    import re
    assert re.search(expect, err), err
    assert not out.exists()


def test_clothinnet_checkpoints_by_spec_and_by_path(tmp_path, capsys, photo):
    pytest.importorskip("torch")
    from train import config, fit
    from train.model import checkpoint, runtime

    cfg = config.load("smoke")
    ckpt = tmp_path / "models" / "tiny.pt"
    ckpt.parent.mkdir()
    checkpoint.save(ckpt, fit.build_nets(cfg, runtime.setup("cpu", cfg.run)), cfg, step=0, epoch=0, step_in_epoch=0)
    image, mask, _ = photo
    for method in (f"clothinnet:{ckpt}", str(ckpt)):
        out = tmp_path / method.replace(":", "_").replace("/", "_")
        rc, stdout, err = run(capsys, "relight", image, "--mask", mask, "--method", method, "--light", "left",
                              "--out", out)
        assert rc == 0, err
        assert json.loads(stdout)["method"] == f"clothinnet:{ckpt}"
        assert (out / "ball.relight-left.exr").is_file()
