"""Relighting a garment from its decomposition: normals and SH light from Ŝ, then I' = R̂ ⊙ Ŝ'.

    est = estimate(S, mask)                   # normals (camera frame) + the SH light fitted to Ŝ
    out = relight(image, R, S, mask, "left")  # or a (3, 9) SH array; est= reuses an estimate

A preset (sh.PRESETS) gives the light's direction only: it takes the fitted light's colour and
the garment's mean shading (sh.matched_to). A (3, 9) array is used as it is (e.g. coefficients
fitted to another image with sh.fit_sh and saved with sh.save_json).
The normals come from shape from shading (train/editing/normals.py), solved on the mask's
bounding box at most `work_size` pixels on its long side (the weights are tuned at that size,
and it keeps a 550 x 800 photo to seconds), then upsampled.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from train.editing import normals as nm
from train.editing import sh
from train.editing.measures import relative_error
from train.editing.recolouring import blend

WORK_SIZE = 160


@dataclass
class Estimate:
    normals: np.ndarray      # H x W x 3, camera frame; (0, 0, 1) outside the mask
    light: np.ndarray        # (3, 9) SH of Ŝ with these normals
    fit_error: float         # ‖shade(normals, light) − Ŝ‖ / ‖Ŝ‖ over the mask


@dataclass
class Relit:
    image: np.ndarray        # I' blended into the photo
    shading: np.ndarray      # Ŝ' inside the mask, Ŝ outside
    light: np.ndarray        # the (3, 9) SH used


def _crop_box(mask: np.ndarray, margin: int = 2) -> tuple[slice, slice]:
    rows, cols = np.nonzero(mask)
    h, w = mask.shape
    return (slice(max(rows.min() - margin, 0), min(rows.max() + margin + 1, h)),
            slice(max(cols.min() - margin, 0), min(cols.max() + margin + 1, w)))


def estimate_normals(S: np.ndarray, mask: np.ndarray, shape_mask: np.ndarray | None = None,
                     params: nm.RefineParams = nm.DEFAULT, work_size: int = WORK_SIZE) -> np.ndarray:
    """Camera-frame normals (H, W, 3) of the masked region from its shading.

    `shape_mask` (default: the mask) is the region inflated for the silhouette prior: pass the
    whole figure when it is known, its outline is where surfaces really turn away.
    """
    mask = np.asarray(mask) > 0.5
    shape = mask if shape_mask is None else (np.asarray(shape_mask) > 0.5) | mask
    box = _crop_box(shape)
    crop_mask, crop_shape = mask[box], shape[box]
    s = np.asarray(S, np.float32)[box]
    k = min(1.0, work_size / max(crop_mask.shape))
    size = (max(round(crop_mask.shape[1] * k), 1), max(round(crop_mask.shape[0] * k), 1))
    if k < 1.0:
        s = cv2.resize(s, size, interpolation=cv2.INTER_AREA)
        small_mask = cv2.resize(crop_mask.astype(np.float32), size, interpolation=cv2.INTER_AREA) > 0.5
        small_shape = cv2.resize(crop_shape.astype(np.float32), size, interpolation=cv2.INTER_AREA) > 0.5
    else:
        small_mask, small_shape = crop_mask, crop_shape
    if not small_mask.any():
        raise ValueError("estimate_normals: the mask vanishes at the working size")
    n_small, _ = nm.refine(s, small_mask, nm.silhouette_height(small_shape), params)
    if k < 1.0:
        n_small = cv2.resize(n_small, crop_mask.shape[::-1], interpolation=cv2.INTER_LINEAR)
        n_small /= np.maximum(np.linalg.norm(n_small, axis=-1, keepdims=True), 1e-9)
    out = np.zeros(mask.shape + (3,), np.float32)
    out[..., 2] = 1.0
    out[box][crop_mask] = n_small[crop_mask]
    return out


def estimate(S: np.ndarray, mask: np.ndarray, normals: np.ndarray | None = None,
             shape_mask: np.ndarray | None = None, params: nm.RefineParams = nm.DEFAULT) -> Estimate:
    """Normals (estimated unless given, e.g. a render's ground truth) and the SH light of Ŝ."""
    m = np.asarray(mask) > 0.5
    if not m.any():
        raise ValueError("the mask selects no pixel")
    n = estimate_normals(S, m, shape_mask, params) if normals is None else np.asarray(normals, np.float32)
    light = sh.fit_sh(S, n, m)
    return Estimate(n, light, relative_error(sh.shade(n, light), S, m))


def resolve_light(light, est: Estimate, mask: np.ndarray) -> np.ndarray:
    """A preset name -> (3, 9) matched to the fitted light; an array -> itself, checked."""
    if isinstance(light, str):
        return sh.matched_to(sh.preset(light), est.light, est.normals, np.asarray(mask) > 0.5)
    arr = np.asarray(light, np.float64)
    if arr.shape != (3, sh.N_COEFFS):
        raise sh.LightingError(f"a light must be a preset name or (3, {sh.N_COEFFS}) SH coefficients, "
                               f"got shape {arr.shape}")
    return arr


def relight(image: np.ndarray, R: np.ndarray, S: np.ndarray, mask: np.ndarray, light,
            est: Estimate | None = None) -> Relit:
    """I' = R̂ ⊙ Ŝ' inside the mask, Ŝ' = the SH shading of the new light on the estimated normals."""
    image = np.asarray(image, np.float32)
    m = np.asarray(mask, np.float32)
    if m.shape != image.shape[:2] or np.shape(R) != image.shape or np.shape(S) != image.shape:
        raise ValueError(f"image {image.shape}, R {np.shape(R)}, S {np.shape(S)} and mask {m.shape} "
                         "must have the same height and width")
    est = estimate(S, m) if est is None else est
    coeffs = resolve_light(light, est, m)
    # Shading is light arriving, never negative: the order-2 fit can dip below 0 on faces the
    # light does not reach.
    new_s = np.maximum(sh.shade(est.normals, coeffs), 0.0)
    shading = np.where(m[..., None] > 0, new_s, np.asarray(S, np.float32))
    return Relit(blend(image, np.asarray(R, np.float32) * new_s, m), shading.astype(np.float32), coeffs)
