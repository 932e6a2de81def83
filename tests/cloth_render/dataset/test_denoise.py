"""render.denoise: shading on synthetic passes (no Blender): the identity, the noise, the edges."""

import numpy as np
import pytest

pytest.importorskip("pyoidn")

from cloth_render.dataset import denoise, intrinsics  # noqa: E402
from cloth_render.dataset.passes import Pass  # noqa: E402

H = W = 64
EDGE = 32   # albedo edge: dark left half, bright right half


def noisy_plane(seed=0):
    """A flat plane lit by a smooth vertical ramp, with a sharp albedo edge and path-tracing-like noise."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    truth = np.repeat((0.3 + 0.7 * yy / H)[..., None], 3, -1)
    albedo = np.where((xx < EDGE)[..., None], [0.05, 0.05, 0.05], [0.8, 0.7, 0.6]).astype(np.float32)
    shading = truth * rng.gamma(4.0, 0.25, truth.shape).astype(np.float32)   # mean 1, ~50 % noise
    normal = np.zeros_like(truth)
    normal[..., 2] = 1.0
    alpha = np.ones((H, W), np.float32)
    passes = {Pass.IMAGE: albedo * shading, Pass.ALBEDO: albedo, Pass.SHADING: shading,
              Pass.NORMAL: normal, Pass.ALPHA: alpha}
    return passes, truth


def log_rms(a, b):
    return float(np.sqrt(np.mean((np.log(np.maximum(a, 1e-4)) - np.log(b)) ** 2)))


def test_stored_triple_is_the_true_shading_and_noisy_passes_are_cycles_own():
    """The stored triple against the plane's analytic light (not against image / albedo, which
    holds for any shading the code picks): labels within a few % of the truth, noise cut >10x."""
    passes, truth = noisy_plane()
    out = denoise.apply(passes).passes
    assert np.isfinite(out[Pass.SHADING]).all() and (out[Pass.SHADING] > 0).all()
    np.testing.assert_array_equal(out[Pass.SHADING_NOISY], passes[Pass.SHADING])
    np.testing.assert_array_equal(out[Pass.IMAGE_NOISY], passes[Pass.IMAGE])
    np.testing.assert_array_equal(out[Pass.ALBEDO], passes[Pass.ALBEDO])
    img, alb, shd = (a.astype(np.float32) for a in
                     intrinsics.for_storage(out[Pass.IMAGE], out[Pass.ALBEDO], out[Pass.SHADING], "half"))
    inner = (slice(4, -4), slice(4, -4))
    for label, reference in ((shd, truth), (img, passes[Pass.ALBEDO] * truth)):
        ratio = label[inner] / reference[inner]
        assert ratio.size == (H - 8) * (W - 8) * 3
        assert abs(float(np.median(ratio)) - 1.0) < 0.02 and np.percentile(np.abs(ratio - 1.0), 99) < 0.12
        assert log_rms(label[inner], reference[inner]) < log_rms(passes[Pass.SHADING][inner], truth[inner]) / 10
    rep = intrinsics.check(img, alb, shd, passes[Pass.ALPHA])
    assert rep.ok and rep.n_foreground == H * W, rep.reason()


@pytest.mark.parametrize("source", denoise.SOURCES)
def test_denoising_cuts_the_label_noise_by_far(source):
    passes, truth = noisy_plane()
    shd = denoise.denoised_shading(passes[Pass.IMAGE], passes[Pass.ALBEDO], passes[Pass.SHADING],
                                   passes[Pass.NORMAL], passes[Pass.ALPHA], source)
    inner = (slice(4, -4), slice(4, -4))
    assert log_rms(shd[inner], truth[inner]) < log_rms(passes[Pass.SHADING][inner], truth[inner]) / 4


def step_at_edge(shd, truth):
    """Mean ratio across the albedo edge (3 px each side), relative to the true shading's."""
    rows = slice(8, -8)
    return float((shd[rows, EDGE + 1] / shd[rows, EDGE - 2]).mean() / (truth[rows, EDGE + 1] / truth[rows, EDGE - 2]).mean())


def test_denoising_the_shading_leaves_no_step_at_an_albedo_edge():
    passes, truth = noisy_plane()
    shd = denoise.apply(passes, denoise.SOURCE_SHADING).passes[Pass.SHADING]
    assert abs(step_at_edge(shd, truth) - 1.0) < 0.015


def test_background_pixels_keep_cycles_values():
    passes, _ = noisy_plane()
    passes[Pass.ALPHA][:, :4] = 0.0
    passes[Pass.SHADING][:, :4] = 0.0
    shd = denoise.apply(passes).passes[Pass.SHADING]
    assert (shd[:, :4] == 0).all() and (shd[:, 8:] > 0).all()


def test_missing_guide_pass_and_unknown_source_are_clear_errors():
    passes, _ = noisy_plane()
    del passes[Pass.NORMAL]
    with pytest.raises(ValueError, match=r"needs the passes \['normal'\]"):
        denoise.apply(passes)
    passes, _ = noisy_plane()
    with pytest.raises(ValueError, match="denoise source must be one of"):
        denoise.apply(passes, "albedo")
