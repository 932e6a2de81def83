import numpy as np
import pytest

from tests.helpers.intrinsic_scene import write_mit_object
from train.evaluation import mit


def _reference_local_error(correct, estimate, mask, window, shift):
    """The reference double loop (Grosse et al. 2009, intrinsic.py), for comparison."""
    m, n = correct.shape
    ssq = total = 0.0
    for i in range(0, m - window + 1, shift):
        for j in range(0, n - window + 1, shift):
            c = correct[i:i + window, j:j + window]
            e = estimate[i:i + window, j:j + window]
            k = mask[i:i + window, j:j + window]
            alpha = np.sum(c * e * k) / np.sum(e ** 2 * k) if np.sum(e ** 2 * k) > 1e-5 else 0.0
            ssq += np.sum(k * (c - alpha * e) ** 2)
            total += np.sum(k * c ** 2)
    return ssq / total


def test_local_error_equals_the_reference_loop():
    rng = np.random.default_rng(3)
    correct = rng.random((47, 53)) * 200
    estimate = correct * (1 + 0.3 * rng.standard_normal(correct.shape))
    mask = rng.random(correct.shape) > 0.2
    mask[:, :12] = False       # windows with no mask pixels take alpha = 0
    got = mit.local_error(correct, estimate, mask, 20, 10)
    assert got == pytest.approx(_reference_local_error(correct, estimate, mask, 20, 10), rel=1e-10)
    got = mit.local_error(correct, estimate, mask, 7, 3)
    assert got == pytest.approx(_reference_local_error(correct, estimate, mask, 7, 3), rel=1e-10)


def test_local_error_hand_case():
    # One 2x2 window: truth 1,1,1,1; estimate 1,1,1,3 -> alpha = 6/12, residuals .5,.5,.5,-.5.
    c = np.ones((2, 2))
    e = np.array([[1.0, 1.0], [1.0, 3.0]])
    assert mit.local_error(c, e, np.ones((2, 2), bool), 2, 1) == pytest.approx(1.0 / 4.0)


def _object(h=40, w=50):
    yy, xx = np.mgrid[0:h, 0:w]
    refl = np.where(((xx // 10) % 2)[..., None] == 0, (0.8, 0.4, 0.2), (0.2, 0.3, 0.6))
    shading = 0.3 + 0.6 * yy / h
    mask = (yy > 3) & (xx > 5)
    return refl, shading, mask


def test_lmse_of_perfect_prediction_is_zero_and_of_zero_is_one():
    refl, shading, mask = _object()
    perfect = mit.lmse(refl, shading, 3.0 * refl, 0.2 * shading, mask)
    assert perfect["LMSE_R"] == pytest.approx(0.0, abs=1e-12)
    assert perfect["LMSE_S"] == pytest.approx(0.0, abs=1e-12)
    zero = mit.lmse(refl, shading, np.zeros_like(refl), np.zeros_like(shading), mask)
    assert zero["LMSE_R"] == zero["LMSE_S"] == zero["LMSE"] == 1.0


def test_lmse_is_invariant_to_the_scale_of_the_estimate():
    refl, shading, mask = _object()
    rng = np.random.default_rng(0)
    est = refl * (1 + 0.2 * rng.random(refl.shape))
    a = mit.lmse(refl, shading, est, shading ** 2, mask)
    b = mit.lmse(refl, shading, 1e-4 * est, 1e3 * shading ** 2, mask)
    assert a == pytest.approx(b, rel=1e-9)
    assert a["LMSE"] == pytest.approx(0.5 * (a["LMSE_R"] + a["LMSE_S"]))


def test_lmse_uses_grey_reflectance():
    refl, shading, mask = _object()
    grey = np.repeat(refl.mean(axis=-1, keepdims=True), 3, axis=-1)
    assert mit.lmse(refl, shading, grey, shading, mask)["LMSE_R"] == pytest.approx(0.0, abs=1e-12)


def test_si_mse_hand_case():
    # alpha = (1*1 + 2*3) / (1 + 4) = 1.4; residuals 0.4, -0.2 -> mean of squares 0.1.
    assert mit.si_mse(np.array([1.0, 2.0])[None], np.array([1.0, 3.0])[None]) == pytest.approx(0.1)
    rgb = np.ones((2, 2, 3))
    assert mit.si_mse(5 * rgb, rgb) == 0.0
    assert mit.si_mse(np.zeros((2, 2)), np.ones((2, 2))) == 1.0


def test_loader_reads_16_bit_rgb_in_order_and_prefers_diffuse(tmp_path):
    refl, shading, mask = _object()
    obj = tmp_path / "toy"
    image = write_mit_object(obj, refl, shading, mask)
    o = mit.load_object(obj)
    assert o.input_kind == "diffuse" and o.image.shape == (40, 50, 3)
    assert np.allclose(o.reflectance[0, 0], (0.8, 0.4, 0.2), atol=1e-4)   # R first, not BGR
    assert np.allclose(o.image, image, atol=1e-4) and (o.mask == mask).all()
    assert mit.load_object(obj, "original").input_kind == "original"
    assert mit.find_objects(tmp_path) == [obj]
    (obj / "mask.png").unlink()
    with pytest.raises(mit.MitError, match="missing mask.png"):
        mit.load_object(obj)
