import numpy as np
import pytest
import scipy.ndimage as ndi

from tests.helpers.editing_fixture import LIGHT, sphere
from train.editing import measures as ms
from train.editing import normals as nm
from train.editing import relighting as rl
from train.editing import sh


def test_camera_normals_undo_the_camera_rotation():
    a = np.radians(30)
    rot = np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])
    cam = np.array([[[0.0, 0.0, 1.0], [0.6, 0.0, 0.8]]])
    np.testing.assert_allclose(nm.camera_normals(cam @ rot.T, rot), cam, atol=1e-6)


def test_silhouette_prior_of_a_disc_is_close_to_a_sphere_and_leans_out_at_the_rim():
    n, ball, _ = sphere(64, 64, 26.0)
    prior = nm.silhouette_prior(ball)
    inner = ndi.binary_erosion(ball, iterations=4)
    assert ms.angular_error_deg(prior, n, inner).mean() < 4.0
    rim = ball & ~ndi.binary_erosion(ball)
    assert prior[rim][:, 2].mean() < 0.65 and prior[32, 32, 2] > 0.99     # steep at the silhouette, flat inside
    assert (prior[~ball] == (0, 0, 1)).all()


def test_refinement_fits_the_shading_without_leaving_a_good_prior():
    n, ball, _ = sphere(64, 64, 26.0)
    shading = np.maximum(sh.shade(n, LIGHT), 0)
    prior = nm.silhouette_prior(ball)
    refined, _ = nm.refine(shading, ball)
    grey_fit = [ms.relative_error(sh.shade(x, sh.fit_sh(shading, x, ball)), shading, ball) for x in (prior, refined)]
    assert grey_fit[1] < 0.6 * grey_fit[0]
    assert ms.angular_error_deg(refined, n, ball).mean() < ms.angular_error_deg(prior, n, ball).mean() + 0.5


def test_refinement_recovers_a_bump_the_silhouette_cannot_show():
    n, ball, _ = sphere(64, 64, 26.0)
    yy, xx = np.mgrid[0:64, 0:64]
    bump = 6.0 * np.exp(-((yy - 28) ** 2 + (xx - 36) ** 2) / (2 * 4.0 ** 2))
    h = nm.silhouette_height(ball) + bump
    dx, dy, _ = nm.difference_matrices(ball)
    truth = np.zeros_like(n)
    truth[..., 2] = 1
    truth[ball] = nm.normals_of_height(dx @ h[ball], dy @ h[ball])
    shading = np.maximum(sh.shade(truth, LIGHT), 0)
    refined, _ = nm.refine(shading, ball)
    near = ball & (np.hypot(yy - 28, xx - 36) < 8)
    prior = nm.silhouette_prior(ball)
    assert ms.angular_error_deg(refined, truth, near).mean() < 0.7 * ms.angular_error_deg(prior, truth, near).mean()


def test_estimate_works_on_a_downscaled_copy_and_rejects_an_empty_mask():
    n, ball, _ = sphere(96, 96, 40.0)
    shading = np.maximum(sh.shade(n, LIGHT), 0)
    est = rl.estimate(shading, ball)
    small = rl.estimate_normals(shading, ball, work_size=40)
    assert est.normals.shape == small.shape == (96, 96, 3)
    np.testing.assert_allclose(np.linalg.norm(small[ball], axis=1), 1.0, atol=1e-5)
    assert ms.angular_error_deg(small, n, ball).mean() < 12.0
    assert est.fit_error < 0.05
    with pytest.raises(ValueError, match="no pixel"):
        rl.estimate(shading, np.zeros_like(ball))


def test_measures():
    a = np.full((4, 4, 3), 0.5, np.float32)
    m = np.ones((4, 4), bool)
    assert ms.psnr_srgb(a, a, m) == float("inf")
    # sRGB codes of linear 0.5 and 0.45: 0.735357 and 0.701411
    assert ms.psnr_srgb(a, a * 0.9, m) == pytest.approx(-20 * np.log10(0.735357 - 0.701411), abs=1e-3)
    assert ms.relative_error(a * 1.1, a, m) == pytest.approx(0.1, rel=1e-5)
    n = np.zeros((1, 2, 3))
    n[..., 2] = 1
    tilted = n.copy()
    tilted[0, 1] = (np.sin(0.5), 0, np.cos(0.5))
    np.testing.assert_allclose(ms.angular_error_deg(tilted, n, np.ones((1, 2), bool)), [0, np.degrees(0.5)],
                               atol=1e-6)
