"""User-supplied texture images: what is accepted, and reading them as RGB.

Accepted: PNG or JPEG in mode RGB, L (grey, used as R = G = B) or RGBA with
every pixel opaque; EXR with R, G, B channels of finite values (linear). The
tile must be square (repeat_cm is its edge) and at least MIN_EDGE pixels.
Anything else (palette, CMYK, 16-bit, transparent, truncated, not an image)
is rejected with the file named, before Blender ever sees it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from cloth_render.dataset import exr

MIN_EDGE = 64
MAX_EDGE = 8192
MODES = ("RGB", "L", "RGBA")


class UserImageError(ValueError):
    pass


def _check_shape(path: Path, w: int, h: int) -> None:
    if w < MIN_EDGE or h < MIN_EDGE:
        raise UserImageError(f"{path}: {w}x{h} px is too small for a texture tile (at least {MIN_EDGE}x{MIN_EDGE})")
    if w > MAX_EDGE or h > MAX_EDGE:
        raise UserImageError(f"{path}: {w}x{h} px is larger than {MAX_EDGE} px; downscale the tile")
    if w != h:
        raise UserImageError(f"{path}: {w}x{h} px is not square; repeat_cm is the edge of a square tile, "
                             f"crop it to one repeat")


def probe(path: Path) -> tuple[int, int]:
    """Cheap header check (size, mode, channels) without decoding pixels."""
    if path.suffix.lower() == ".exr":
        try:
            hdr = exr.header(path)
        except exr.ExrError as exc:
            raise UserImageError(f"{path}: {exc}") from None
        box = hdr.get("dataWindow")
        (x0, y0), (x1, y1) = box
        w, h = int(x1 - x0 + 1), int(y1 - y0 + 1)
    else:
        try:
            with Image.open(path) as im:
                w, h, mode, fmt = im.width, im.height, im.mode, im.format
        except (UnidentifiedImageError, OSError) as exc:
            raise UserImageError(f"{path}: not a readable image ({exc})") from None
        if fmt not in ("PNG", "JPEG"):
            raise UserImageError(f"{path}: is a {fmt} file; use PNG, JPEG or EXR")
        if mode not in MODES:
            raise UserImageError(f"{path}: image mode {mode!r} is not accepted; save as 8-bit RGB "
                                 f"(or grey / opaque RGBA), or as a linear EXR")
    _check_shape(path, w, h)
    return w, h


def read(path: Path) -> np.ndarray:
    """Fully decode and check: uint8 (H, W, 3) for PNG/JPEG, float32 (H, W, 3) for EXR."""
    probe(path)
    if path.suffix.lower() == ".exr":
        try:
            rgb = exr.decode(path, ("R", "G", "B"))
        except exr.ExrError as exc:
            raise UserImageError(f"{path}: {exc}") from None
        if not np.isfinite(rgb).all() or rgb.min() < 0:
            raise UserImageError(f"{path}: EXR holds negative or non-finite values; albedo must be in [0, 1]")
        return rgb
    try:
        with Image.open(path) as im:
            im.load()
            mode = im.mode
            arr = np.asarray(im)
    except (OSError, SyntaxError, ValueError) as exc:
        raise UserImageError(f"{path}: cannot decode image ({exc})") from None
    if mode == "L":
        arr = np.repeat(arr[..., None], 3, axis=2)
    elif mode == "RGBA":
        if arr[..., 3].min() < 255:
            raise UserImageError(f"{path}: has transparent pixels; a fabric albedo tile must be opaque")
        arr = arr[..., :3]
    return np.ascontiguousarray(arr, dtype=np.uint8)
