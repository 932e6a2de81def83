import json

import numpy as np
import pytest

from tests.helpers.editing_fixture import sphere
from train.editing import sh


def random_normals(n, seed=0):
    v = np.random.default_rng(seed).normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def test_basis_is_orthonormal_over_the_sphere():
    n = random_normals(400_000)
    y = sh.basis(n)
    gram = 4 * np.pi * (y.T @ y) / len(n)                 # Monte Carlo ∫ Y_i Y_j dω
    np.testing.assert_allclose(gram, np.eye(9), atol=0.01)


def test_gradient_matches_finite_differences():
    n = random_normals(50, seed=1)
    eps = 1e-6
    for c in range(3):
        d = np.zeros(3)
        d[c] = eps
        num = (sh.basis(n + d) - sh.basis(n - d)) / (2 * eps)
        np.testing.assert_allclose(sh.basis_gradient(n)[..., c], num, atol=1e-6)


def test_fit_recovers_coefficients_of_pure_sh_shading():
    n, ball, _ = sphere()
    truth = np.random.default_rng(2).uniform(-0.3, 0.3, (3, 9))
    truth[:, 0] += 2.0
    fitted = sh.fit_sh(sh.shade(n, truth), n, ball, ridge=0.0)
    # a hemisphere of normals sees every coefficient but the combinations odd in z, which it
    # still pins down when noise-free; the shading must be reproduced exactly
    np.testing.assert_allclose(sh.shade(n, fitted)[ball], sh.shade(n, truth)[ball], atol=1e-5)
    with pytest.raises(ValueError, match="empty"):
        sh.fit_sh(sh.shade(n, truth), n, np.zeros_like(ball))


def test_directional_light_approximates_the_clamped_cosine():
    d = np.array([0.3, -0.4, 0.866])
    n = random_normals(20_000, seed=3)
    truth = np.maximum(n @ (d / np.linalg.norm(d)), 0)
    err = sh.shade(n, sh.directional(d)) - truth
    # order-2 SH of max(0, cos): ~1 % rms of the irradiance range, worst ~0.1 (Ramamoorthi-Hanrahan)
    assert np.sqrt(np.mean(err ** 2)) < 0.04 and np.abs(err).max() < 0.13
    assert sh.shade(d[None] / np.linalg.norm(d), sh.directional(d, ambient=0.5))[0] == pytest.approx(1.5, abs=0.07)


def test_presets_light_from_their_side_and_keep_colour_and_energy():
    n, ball, _ = sphere()
    fitted = np.outer((1.0, 0.8, 0.6), sh.directional((0, 0, 1), 0.2)) * 3.0
    left = sh.matched_to(sh.preset("left"), fitted, n, ball)
    s = sh.shade(n, left)
    assert s[ball].mean() == pytest.approx(sh.shade(n, fitted)[ball].mean(), rel=1e-5)
    np.testing.assert_allclose(left[:, 0] / left[0, 0], (1.0, 0.8, 0.6), rtol=1e-6)
    lit_left = s[ball & (n[..., 0] < -0.5)].mean()
    lit_right = s[ball & (n[..., 0] > 0.5)].mean()
    assert lit_left > 2 * lit_right
    with pytest.raises(sh.LightingError, match="unknown light preset 'sideways'"):
        sh.preset("sideways")


def test_json_round_trip_and_errors_name_file_and_field(tmp_path):
    coeffs = np.arange(27, dtype=float).reshape(3, 9) / 10
    p = tmp_path / "light.json"
    sh.save_json(p, coeffs)
    np.testing.assert_allclose(sh.load_json(p), coeffs)
    (tmp_path / "bare.json").write_text(json.dumps(coeffs.tolist()))
    np.testing.assert_allclose(sh.load_json(tmp_path / "bare.json"), coeffs)
    (tmp_path / "short.json").write_text(json.dumps({"sh": [[1, 2, 3]] * 3}))
    with pytest.raises(sh.LightingError, match=r"short\.json: field 'sh' must be 3 lists"):
        sh.load_json(tmp_path / "short.json")
    (tmp_path / "broken.json").write_text("{")
    with pytest.raises(sh.LightingError, match=r"broken\.json: cannot read"):
        sh.load_json(tmp_path / "broken.json")
