"""Edits through an intrinsic decomposition (paper §6.4): recolour a garment, relight a photo.

The notebook API (docs/apply.md); linear float32 images, H x W x 3, masks H x W in [0, 1]:

    recolour(image, R, S, mask, colour)            I' = colour ⊙ Ŝ in the mask, the photo elsewhere
    recolour_with(image, R_new, S, mask)           any new reflectance, e.g. palette_reflectance(R, mask, palette)
    hue_shift(image, mask, colour)                 the naive baseline
    fit_sh(S, normals, mask) -> (3, 9)             order-2 SH light of a shading, camera-frame normals
    shade(normals, coeffs) -> S                    its shading
    estimate(S, mask) -> Estimate                  normals from shading (+ the SH light fitted with them)
    relight(image, R, S, mask, light) -> Relit     light: a preset name (left, right, top, front) or (3, 9) SH

The CLI is train/apply.py. Nothing here imports torch.
"""

from train.editing.inputs import EditError
from train.editing.recolouring import (
           hue_shift,
           palette_reflectance,
           recolour,
           recolour_with,
           texture_palette,
)
from train.editing.relighting import Estimate, Relit, estimate, relight
from train.editing.sh import PRESETS, fit_sh, load_json, save_json, shade

__all__ = [
           "PRESETS",
           "EditError",
           "Estimate",
           "Relit",
           "estimate",
           "fit_sh",
           "hue_shift",
           "load_json",
           "palette_reflectance",
           "recolour",
           "recolour_with",
           "relight",
           "save_json",
           "shade",
           "texture_palette",
]
