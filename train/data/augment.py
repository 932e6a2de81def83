"""Random square crops, resize and flips, shared by the synthetic and the real sets.

A crop is a square window of side `scale * max(H, W)`; where it leaves the
image it is padded with background (zero colour, zero mask), so tall real
crops keep their whole garment and square renders are never padded at scale 1.

Resizing averages albedo and image independently, which would break
image = albedo x shading at texture edges; after a resize the shading is
re-derived as image / albedo, the rule of cloth_render.dataset.intrinsics.for_storage
(the renderer's, when it stores half floats).
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np


@dataclass(frozen=True)
class Crop:
    top: int
    left: int
    side: int
    hflip: bool
    vflip: bool


def draw_crop(rng: np.random.Generator, h: int, w: int, scale: tuple[float, float],
              hflip: bool, vflip: bool) -> Crop:
    side = max(1, int(round(rng.uniform(scale[0], scale[1]) * max(h, w))))
    # The window's offset ranges over every placement that covers as much of the image as it can.
    top = int(rng.integers(min(0, h - side), max(0, h - side) + 1))
    left = int(rng.integers(min(0, w - side), max(0, w - side) + 1))
    return Crop(top, left, side, bool(hflip and rng.random() < 0.5), bool(vflip and rng.random() < 0.5))


def identity_crop(h: int, w: int) -> Crop:
    """The whole image, centred in a square window (padding the short side)."""
    side = max(h, w)
    return Crop((h - side) // 2, (w - side) // 2, side, False, False)


def _window(arr: np.ndarray, c: Crop) -> np.ndarray:
    h, w = arr.shape[:2]
    t0, l0 = max(c.top, 0), max(c.left, 0)
    t1, l1 = min(c.top + c.side, h), min(c.left + c.side, w)
    out = arr[t0:t1, l0:l1]
    pads = (t0 - c.top, c.top + c.side - t1, l0 - c.left, c.left + c.side - l1)
    if any(pads):
        width = [(pads[0], pads[1]), (pads[2], pads[3])] + [(0, 0)] * (arr.ndim - 2)
        out = np.pad(out, width)
    return out


def _flip(arr: np.ndarray, c: Crop) -> np.ndarray:
    if c.hflip:
        arr = arr[:, ::-1]
    if c.vflip:
        arr = arr[::-1]
    return arr


def _cv_resize(arr: np.ndarray, wh: tuple[int, int], interp: int) -> np.ndarray:
    arr = np.ascontiguousarray(arr)
    if arr.ndim == 2 or arr.shape[2] <= 4:
        out = cv2.resize(arr, wh, interpolation=interp)
    else:  # cv2's area filter takes at most 4 channels at non-integer scales
        out = np.concatenate([cv2.resize(np.ascontiguousarray(arr[..., i:i + 4]), wh, interpolation=interp)
                              .reshape(wh[1], wh[0], -1) for i in range(0, arr.shape[2], 4)], axis=-1)
    return out.reshape(wh[1], wh[0], *arr.shape[2:])


def resize(arr: np.ndarray, size: int, nearest: bool = False) -> np.ndarray:
    """Square resize; area averaging when shrinking (no aliasing), bilinear when growing."""
    h, w = arr.shape[:2]
    if (h, w) == (size, size):
        return arr
    interp = cv2.INTER_NEAREST if nearest else (cv2.INTER_AREA if size < max(h, w) else cv2.INTER_LINEAR)
    return _cv_resize(arr, (size, size), interp)


def resize_short_side(arr: np.ndarray, short: int, nearest: bool = False) -> np.ndarray:
    """Resize so min(H, W) == short, keeping the aspect ratio (the training cache)."""
    h, w = arr.shape[:2]
    if min(h, w) == short:
        return arr
    s = short / min(h, w)
    size = (max(1, int(round(w * s))), max(1, int(round(h * s))))
    interp = cv2.INTER_NEAREST if nearest else (cv2.INTER_AREA if s < 1 else cv2.INTER_LINEAR)
    return _cv_resize(arr, size, interp)


def _prepared(arr: np.ndarray, c: Crop) -> np.ndarray:
    """Window and flip, then one contiguous float32 copy: cv2 and the batch stack then copy
    contiguous memory (a flipped view costs them twice the time)."""
    return np.ascontiguousarray(_flip(_window(arr, c), c), np.float32)


def apply(layers: np.ndarray, crop: Crop, size: int) -> np.ndarray:
    """Crop, flip and resize an (H, W[, C]) array; contiguous float32 out."""
    return resize(_prepared(layers, crop), size)


def apply_labels(labels: np.ndarray, crop: Crop, size: int) -> np.ndarray:
    return resize(np.ascontiguousarray(_flip(_window(labels, crop), crop)), size, nearest=True)


def crop_intrinsics(image: np.ndarray, albedo: np.ndarray, shading: np.ndarray, alpha: np.ndarray,
                    crop: Crop, size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Crop/flip/resize the intrinsic triple + alpha (float32 out), keeping image = albedo x shading.

    Each pass is windowed first and converted to float32 after, so a float16
    cache sample is never widened whole.
    """
    img, alb, a = (apply(x, crop, size) for x in (image, albedo, alpha))
    if crop.side == size:
        return img, alb, _prepared(shading, crop), a
    # the renderer's rule (intrinsics.for_storage): shading = image / albedo where albedo > 0
    shd = np.zeros_like(img)
    np.divide(img, alb, out=shd, where=alb > 0)
    return img, alb, shd, a
