"""The edits measured against the renderer's ground truth (train/editing/reference_scene.py).

Recolour: the photo (check garment, light A) recoloured to reference_scene.TARGET with the ground
truth decomposition — and, if given, a predictor's, its Ŝ scaled to the true shading's median
(a decomposition's scale is arbitrary) — against a re-render whose garment albedo is TARGET;
the naive hue shift is the baseline. The true shading differs between the two renders by the
light the garment bounces onto itself (its colour changed) and by Monte Carlo noise:
`shading_change_*` give the relative change, raw and after a 2-px blur inside the garment (which
removes most noise and keeps the smooth interreflection), beside the same numbers for the photo
rendered again with another seed (noise alone).

Relight: SH fitted to the true shading with the true normals (how much an order-2 SH light can
explain), normals estimated from the shading (angular error against the true ones, beside the
silhouette prior and a flat map), and the re-shading under light B on each set of normals
against the render under B. B's SH is fitted to B's true shading with the true normals: the best
order-2 description of the new light, so the comparison isolates the normals.
"""

from __future__ import annotations

import numpy as np
import scipy.ndimage as ndi

from cloth_render.dataset.passes import Pass
from train.editing import measures as ms
from train.editing import normals as nm
from train.editing import recolouring as rc
from train.editing import relighting as rl
from train.editing import sh
from train.editing.reference_scene import SEG_GARMENT, TARGET, ReferenceRenders


def garment_masks(r: ReferenceRenders) -> tuple[np.ndarray, np.ndarray]:
    """(every garment pixel, the garment minus its 1-px rim where pixels mix with what is next to it)."""
    g = r.photo[Pass.SEGMENTATION] == SEG_GARMENT
    return g, ndi.binary_erosion(g)


def masked_blur(x: np.ndarray, mask: np.ndarray, sigma: float = 2.0) -> np.ndarray:
    """Gaussian blur of an RGB image using only the pixels inside the mask (normalised convolution)."""
    m = np.asarray(mask, np.float64)
    w = ndi.gaussian_filter(m, sigma)
    out = np.stack([ndi.gaussian_filter(np.asarray(x, np.float64)[..., c] * m, sigma) for c in range(3)], -1)
    return out / np.maximum(w, 1e-9)[..., None]


def recolour_results(r: ReferenceRenders, methods: dict | None = None) -> tuple[dict, dict]:
    """(numbers, images) of recolouring the photo to TARGET; `methods`: name -> Decomposition-like (R, S)."""
    g, inner = garment_masks(r)
    photo, truth = r.photo[Pass.IMAGE], r.recoloured[Pass.IMAGE]
    images = {"ground truth": rc.recolour(photo, r.photo[Pass.ALBEDO], r.photo[Pass.SHADING], g, TARGET),
              "hue shift": rc.hue_shift(photo, g, TARGET)}
    s_true = r.photo[Pass.SHADING]
    for name, (R, S) in (methods or {}).items():
        # A predictor's Ŝ has its own scale: give it the true shading's median on the garment.
        k = float(np.median(s_true[g]) / max(float(np.median(np.asarray(S)[g])), 1e-9))
        images[name] = rc.recolour(photo, R, np.asarray(S) * k, g, TARGET)
    numbers = {name: {"psnr_garment_db": round(ms.psnr_srgb(im, truth, g), 2),
                      "psnr_inner_db": round(ms.psnr_srgb(im, truth, inner), 2)} for name, im in images.items()}
    # How much the true shading changes when the garment's colour does (interreflection, plus
    # noise), beside the change between two renders of the same scene with different seeds.
    for name, other in (("recoloured", r.recoloured), ("reseeded", r.reseeded)):
        a, b = r.photo[Pass.SHADING], other[Pass.SHADING]
        numbers[f"shading_change_{name}"] = round(ms.relative_error(b, a, g), 4)
        numbers[f"shading_change_{name}_blurred"] = round(
            ms.relative_error(masked_blur(b, g), masked_blur(a, g), inner), 4)
    numbers["psnr_reseeded_photo_db"] = round(ms.psnr_srgb(r.reseeded[Pass.IMAGE], photo, g), 2)
    return numbers, images


def relight_results(r: ReferenceRenders, params: nm.RefineParams = nm.DEFAULT) -> tuple[dict, dict]:
    """(numbers, images) of the SH fits, the normals from shading and the re-shading under B."""
    g, _ = garment_masks(r)
    s_a, s_b = r.photo[Pass.SHADING], r.relit[Pass.SHADING]
    n_true = nm.camera_normals(r.photo[Pass.NORMAL], r.rotation)
    light_a, light_b = sh.fit_sh(s_a, n_true, g), sh.fit_sh(s_b, n_true, g)
    est = rl.estimate(s_a, g, shape_mask=r.photo[Pass.ALPHA] > 0, params=params)
    candidates = {"true": n_true, "estimated": est.normals, "silhouette prior": nm.silhouette_prior(g),
                  "flat": np.broadcast_to(np.float32([0, 0, 1]), n_true.shape)}
    numbers = {"sh_fit_relative_error": {"A": round(ms.relative_error(sh.shade(n_true, light_a), s_a, g), 4),
                                         "B": round(ms.relative_error(sh.shade(n_true, light_b), s_b, g), 4)},
               "normals": {}, "unchanged_shading_vs_B": round(ms.relative_error(
                   s_a * float(s_b[g].mean() / s_a[g].mean()), s_b, g), 4)}
    images = {}
    for name, n in candidates.items():
        reshaded = np.maximum(sh.shade(n, light_b), 0.0)
        ang = ms.angular_error_deg(n, n_true, g)
        numbers["normals"][name] = {"mean_angle_deg": round(float(ang.mean()), 2),
                                    "median_angle_deg": round(float(np.median(ang)), 2),
                                    "reshading_relative_error_vs_B": round(ms.relative_error(reshaded, s_b, g), 4)}
        images[name] = (n, rc.blend(r.photo[Pass.IMAGE], r.photo[Pass.ALBEDO] * reshaded, g))
    return numbers, images
