import numpy as np
import pytest

from train.evaluation import baselines as bl
from train.evaluation import mit


def test_forward_gradients_hand_case():
    x = np.array([[1.0, 2.0, 4.0], [2.0, 2.0, 2.0]])
    gy, gx = bl.forward_gradients(x)
    assert gx.tolist() == [[0, 1, 2], [0, 0, 0]]
    assert gy.tolist() == [[0, 0, 0], [1, 0, -2]]


def test_poisson_recovers_an_image_from_its_gradients_per_component():
    rng = np.random.default_rng(0)
    u = rng.standard_normal((20, 24))
    mask = np.ones((20, 24), bool)
    mask[:, 11:13] = False                        # two components
    gy, gx = bl.forward_gradients(u)
    out = bl.poisson_solve(gy, gx, mask)
    for comp in (np.s_[:, :11], np.s_[:, 13:]):
        expect = u[comp] - u[comp].mean()
        assert np.allclose(out[comp], expect, atol=1e-9)
    assert (out[~mask] == 0).all()


def test_poisson_least_squares_hand_case():
    # Pixels a, b with target b - a = 1 and nothing else: a = -0.5, b = 0.5.
    t_x = np.array([[0.0, 1.0]])
    out = bl.poisson_solve(np.zeros((1, 2)), t_x, np.ones((1, 2), bool))
    assert out[0].tolist() == pytest.approx([-0.5, 0.5])


def _piecewise_scene(h=48, w=48):
    yy, xx = np.mgrid[0:h, 0:w]
    refl = np.where(((xx // 12) % 2)[..., None] == 0, (0.7, 0.3, 0.2), (0.15, 0.2, 0.4))  # grey .4/.25
    shading = 0.3 + 0.6 * (yy + xx) / (h + w)     # smooth: log gradients well below threshold
    return refl * shading[..., None], refl, shading


@pytest.mark.parametrize("method", [bl.GreyRetinex(), bl.ColourRetinex()])
def test_retinex_separates_sharp_reflectance_from_smooth_shading(method):
    image, refl, shading = _piecewise_scene()
    mask = np.ones(shading.shape, bool)
    r, s = method(image.astype(np.float32), mask)
    assert r.shape == s.shape == image.shape
    assert np.allclose(r * s, image, rtol=1e-4)
    assert (s[..., 0] == s[..., 2]).all()
    scores = mit.lmse(refl, shading, r, s, mask)
    assert scores["LMSE_R"] < 1e-3 and scores["LMSE_S"] < 1e-3
    # The trivial split does much worse on the same scene.
    r0, s0 = bl.ImageAsReflectance()(image)
    assert mit.lmse(refl, shading, r0, s0, mask)["LMSE_R"] > 10 * scores["LMSE_R"]


def test_colour_retinex_keeps_isoluminant_edges_that_grey_retinex_misses():
    h, w = 32, 32
    xx = np.mgrid[0:h, 0:w][1]
    refl = np.where((xx < 16)[..., None], (0.6, 0.2, 0.2), (0.2, 0.2, 0.6))   # same grey
    shading = np.ones((h, w))
    image = (refl * shading[..., None]).astype(np.float32)
    _, s_grey = bl.GreyRetinex()(image)
    _, s_col = bl.ColourRetinex()(image)
    assert np.allclose(s_grey, s_grey[0, 0, 0]) and np.allclose(s_col, s_col[0, 0, 0])
    r_col, _ = bl.ColourRetinex()(image)
    assert r_col[0, 0, 0] > r_col[0, 0, 2] and r_col[0, -1, 2] > r_col[0, -1, 0]


def test_retinex_leaves_outside_of_mask_zero():
    image, _, _ = _piecewise_scene(16, 16)
    mask = np.zeros((16, 16), bool)
    mask[2:10, 3:12] = True
    r, s = bl.GreyRetinex()(image.astype(np.float32), mask)
    assert (r[~mask] == 0).all() and (s[~mask] == 0).all() and (s[mask] > 0).all()


def test_trivial_baselines():
    image = np.random.default_rng(0).random((5, 6, 3)).astype(np.float32)
    r, s = bl.ImageAsReflectance()(image)
    assert (r == image).all() and (s == 1).all()
    r, s = bl.GreyAsShading()(image)
    assert (r == 1).all() and np.allclose(s, image.mean(axis=-1, keepdims=True))
    mask = np.zeros((5, 6), bool)
    mask[1:3] = True
    r, s = bl.GreyAsShading()(image, mask)
    assert (r[~mask] == 0).all() and (r[mask] == 1).all()


def test_multigrid_and_direct_solves_agree_on_a_masked_photo_sized_problem():
    rng = np.random.default_rng(3)
    h, w = 120, 90
    mask = np.ones((h, w), bool)
    mask[40:60, 30:50] = False          # a hole
    mask[:, 70:72] = False              # and a cut: two components
    t_y, t_x = rng.normal(0, 0.3, (h, w)), rng.normal(0, 0.3, (h, w))
    amg = bl.poisson_solve(t_y, t_x, mask, "amg")
    direct = bl.poisson_solve(t_y, t_x, mask, "direct")
    assert np.abs(amg - direct).max() < 1e-7
    assert np.abs(direct).max() > 0.1     # a non-trivial answer
    image = rng.uniform(0.05, 0.9, (h, w, 3)).astype(np.float32)
    for cls in (bl.GreyRetinex, bl.ColourRetinex):
        r1, s1 = cls(solver="amg")(image, mask)
        r2, s2 = cls(solver="direct")(image, mask)
        np.testing.assert_allclose(r1, r2, rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(s1, s2, rtol=1e-5, atol=1e-7)
    with pytest.raises(ValueError, match="solver must be one of"):
        bl.poisson_solve(t_y, t_x, mask, "magic")
