"""Zhao et al. 2012 (train/evaluation/zhao.py) on synthetic images with a known answer."""

import numpy as np
import pytest

from train.evaluation import baselines as bl
from train.evaluation import zhao as zm
from train.evaluation.evaluate import EvaluateError, make_method


def checkerboard(h=64, w=64, square=16):
    """Two textures on a checkerboard of squares, each texture 1-px vertical stripes of two colours
    (A: red / green, B: blue / yellow), under a smooth shading that falls 3.3x from left to right.

    Every horizontal neighbour pair crosses a stripe edge, so no local cue sees the horizontal
    shading: Retinex calls each of those gradients reflectance, and Zhao's local term has no
    same-chromaticity pair to read it from. Only the non-local term, which ties each stripe colour's
    pixels across the image into one texture group, can put the fall-off into the shading."""
    yy, xx = np.mgrid[0:h, 0:w]
    a = np.array([(0.8, 0.25, 0.2), (0.2, 0.55, 0.25)])
    b = np.array([(0.2, 0.3, 0.8), (0.75, 0.7, 0.15)])
    stripe = xx % 2
    texture = ((yy // square + xx // square) % 2).astype(bool)
    refl = np.where(texture[..., None], b[stripe], a[stripe])
    shading = np.exp(-1.2 * xx / w + 0.4 * np.sin(np.pi * yy / h))
    return (refl * shading[..., None]).astype(np.float32), refl, shading, texture, stripe


def reflectance_spread(r, texture, stripe):
    """Largest std of log grey R̂ over the pixels of one true reflectance (0 for a perfect answer)."""
    log_r = np.log(np.maximum(np.asarray(r, np.float64).mean(axis=-1), 1e-12))
    return max(log_r[(texture == t) & (stripe == s)].std() for t in (0, 1) for s in (0, 1))


SPREAD_BAR = 0.1    # in log units; the true shading's log std is 0.37


def test_zhao_recovers_the_checkerboard_reflectance():
    image, refl, shading, texture, stripe = checkerboard()
    r, s = zm.Zhao()(image)
    assert r.shape == s.shape == image.shape and r.dtype == np.float32
    assert np.allclose(r * s, image, rtol=1e-4)
    assert reflectance_spread(r, texture, stripe) < SPREAD_BAR
    # and the shading is the true one up to scale
    log_ratio = np.log(s[..., 0]) - np.log(shading)
    assert log_ratio.std() < SPREAD_BAR


@pytest.mark.parametrize("method", [bl.GreyRetinex(), bl.ColourRetinex(), zm.Zhao(lambda_texture=0.0)],
                         ids=["retinex", "retinex-color", "zhao-without-nonlocal"])
def test_local_methods_leave_the_shading_in_the_checkerboard_reflectance(method):
    """The same bar fails without the non-local term: the scene is not one that local cues solve."""
    image, _, shading, texture, stripe = checkerboard()
    r, _ = method(image)
    spread = reflectance_spread(r, texture, stripe)
    assert spread > 3 * SPREAD_BAR, spread
    assert spread > 0.5 * np.log(shading).std()


@pytest.mark.parametrize("k", [0.25, 4.0])
def test_scale_invariance(k):
    """Scaling the image scales S and leaves R: the brightest pixels are white either way."""
    image, _, _, _, _ = checkerboard(48, 48, 12)
    image = 0.05 + 0.9 * image / image.max()          # every pixel above the floor at both scales
    z = zm.Zhao(solver="direct")
    r1, s1 = z(image)
    r2, s2 = z((k * image).astype(np.float32))
    assert np.allclose(r2, r1, rtol=1e-4, atol=1e-6)
    assert np.allclose(s2, k * s1, rtol=1e-4, atol=1e-6)


def test_black_and_saturated_pixels_stay_finite():
    rng = np.random.default_rng(1)
    image = rng.uniform(0.1, 0.9, (40, 40, 3)).astype(np.float32)
    image[:10] = 0.0                                   # black
    image[10:20, :20] = 1.0                            # saturated white
    image[10:20, 20:, 0] = 1.0                         # one channel clipped
    image[20:22, :5] = np.nan                          # a broken pixel reads as black
    for solver in ("amg", "direct"):
        r, s = zm.Zhao(solver=solver)(image)
        assert np.isfinite(r).all() and np.isfinite(s).all()
        assert (r >= 0).all() and (s > 0).all()
        ok = np.isfinite(image).all(-1) & (image.mean(-1) > bl.REFERENCE_FLOOR)
        assert np.allclose((r * s)[ok], image[ok], rtol=1e-4)


def test_mask_components_and_outside():
    image, _, _, _, _ = checkerboard(32, 40, 8)
    mask = np.zeros(image.shape[:2], bool)
    mask[2:30, 3:18] = True
    mask[2:30, 22:38] = True                           # two components, each with its own white pixels
    r, s = zm.Zhao()(image, mask)
    assert (r[~mask] == 0).all() and (s[~mask] == 0).all()
    assert (s[mask] > 0).all() and np.isfinite(r).all()


def test_multigrid_matches_the_direct_solve():
    image, _, _, _, _ = checkerboard()
    r_amg, s_amg = zm.Zhao(solver="amg", tol=1e-10)(image)
    r_dir, s_dir = zm.Zhao(solver="direct")(image)
    assert np.abs(np.log(r_amg) - np.log(r_dir)).max() < 1e-6


def test_texture_groups_separate_two_textures_and_drop_outliers():
    rng = np.random.default_rng(0)
    one = np.tile(np.linspace(0, 1, 6, dtype=np.float32), (300, 1))
    two = one[:, ::-1].copy()
    odd = rng.uniform(0, 1, (3, 6)).astype(np.float32)
    labels = zm.texture_groups(np.vstack([one, two, odd]), n_groups=2, max_rms=0.05, sample=1000, seed=0)
    assert len(set(labels[:300])) == 1 and len(set(labels[300:600])) == 1
    assert labels[0] != labels[300] and labels[0] >= 0 and labels[300] >= 0
    assert (labels[600:] == -1).all()


def test_descriptors_are_the_window_of_chromaticity():
    chroma = np.arange(4 * 5 * 3, dtype=np.float32).reshape(4, 5, 3)
    mask = np.zeros((4, 5), bool)
    mask[1, 2] = mask[3, 4] = True
    desc = zm.texture_descriptors(chroma, mask, 3)
    assert desc.shape == (2, 27)
    assert np.array_equal(desc[0].reshape(3, 3, 3), chroma[0:3, 1:4])
    corner = np.pad(chroma, ((1, 1), (1, 1), (0, 0)), mode="edge")[3:6, 4:7]   # edge-replicated
    assert np.array_equal(desc[1].reshape(3, 3, 3), corner)


@pytest.mark.parametrize("field,value", [("chroma_threshold", -1.0), ("lambda_absolute", 0.0),
                                         ("bright_fraction", 1.0), ("solver", "magic"), ("omega", float("nan"))])
def test_bad_parameters_name_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        zm.Zhao(**{field: value})


def test_window_must_be_odd():
    with pytest.raises(ValueError, match="window"):
        zm.Zhao(window=2)


def test_evaluate_method_spec():
    assert isinstance(make_method("zhao").predictor, zm.Zhao)
    assert make_method("zhao:0.02").predictor.chroma_threshold == 0.02
    with pytest.raises(EvaluateError, match="zhao:-1"):
        make_method("zhao:-1")
    with pytest.raises(EvaluateError, match="zhao:a"):
        make_method("zhao:a")
