"""Small photos (and annotations of them) for the annotation tool's tests, written into a tmp dir.

Each photo is 120 x 90: a grey background, a red block (x 10..49, y 15..74) and a blue block
(x 50..99, y 15..74) touching it, under a gentle left-to-right shading ramp and a shadow over
rows 45.. (a shading edge at y = 44.5), so Canny finds the blocks' outlines, the red/blue boundary
(a reflectance edge) at x = 49.5 and the shadow's edge across both blocks.
"""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np

from train.evaluation import annotations as ann

H, W = 90, 120
RED = (slice(15, 75), slice(10, 50))
BLUE = (slice(15, 75), slice(50, 100))
BOUNDARY_X = 49.5
SHADOW_FROM = 45


def photo(seed: int = 0) -> np.ndarray:
    """8-bit sRGB RGB image."""
    img = np.full((H, W, 3), 150.0)
    img[RED] = (200, 40, 30)
    img[BLUE] = (30, 60, 190)
    img *= np.linspace(0.8, 1.0, W)[None, :, None]
    img[SHADOW_FROM:] *= 0.6
    img += np.random.default_rng(seed).normal(0, 1.0, img.shape)
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


def write_photos(folder: Path, n: int = 3, ext: str = ".png") -> list[str]:
    """Photos p0, p1, ... into `folder`; their ids."""
    folder.mkdir(parents=True, exist_ok=True)
    ids = []
    for i in range(n):
        pid = f"p{i}"
        cv2.imwrite(str(folder / f"{pid}{ext}"), cv2.cvtColor(photo(i), cv2.COLOR_RGB2BGR))
        ids.append(pid)
    return ids


def weak_annotation(image: str | None = None) -> dict:
    """An auto-parsing style annotation: the two blocks as RLE regions, a band on their boundary."""
    red = np.zeros((H, W), bool)
    red[RED] = True
    blue = np.zeros((H, W), bool)
    blue[BLUE] = True
    band = np.zeros((H, W), bool)
    band[RED[0], 47:52] = True
    a = ann.Annotation(H, W, "auto-parsing",
                       (ann.Region(1, mask_rle=ann.rle_encode(red)), ann.Region(2, mask_rle=ann.rle_encode(blue))),
                       canny=ann.CannySettings(), image=image, reflectance_edge_mask_rle=ann.rle_encode(band))
    return ann.to_dict(a)


def write_json(path: Path, d: dict) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(d))
    return path
