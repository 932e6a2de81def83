"""Side-by-side figures of edits: captioned tiles in a row, rows stacked, written as PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from train.data.imageio import to_srgb8

CAPTION_PX = 18
GAP_PX = 4


def display(lin: np.ndarray, white: float | None = 1.0) -> np.ndarray:
    """Linear RGB -> 8-bit sRGB; white=None scales the 99th percentile to white (R̂, Ŝ of any scale)."""
    return to_srgb8(np.asarray(lin, np.float32), white)


def display_normals(n: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
    """Camera-frame normals as the usual RGB = (n + 1) / 2 picture, black outside the mask."""
    rgb = np.round((np.clip(np.asarray(n, np.float32), -1, 1) * 0.5 + 0.5) * 255).astype(np.uint8)
    if mask is not None:
        rgb[np.asarray(mask) <= 0.5] = 0
    return rgb


def _caption(draw: ImageDraw.ImageDraw, xy: tuple[int, int], text: str, width: int) -> None:
    font = ImageFont.load_default()
    while text and draw.textlength(text, font=font) > width - 4:
        text = text[:-2] + "…"   # shorten to fit the tile
    draw.text((xy[0] + 2, xy[1] + 3), text, fill=(20, 20, 20), font=font)


def strip(tiles: list[tuple[str, np.ndarray]], height: int = 256) -> np.ndarray:
    """One row: every tile scaled to `height`, its caption underneath."""
    scaled = []
    for caption, arr in tiles:
        im = Image.fromarray(np.ascontiguousarray(arr))
        w = max(1, round(im.width * height / im.height))
        scaled.append((caption, im.resize((w, height), Image.Resampling.LANCZOS if w < im.width
                                          else Image.Resampling.NEAREST)))
    total = sum(im.width for _, im in scaled) + GAP_PX * (len(scaled) - 1)
    canvas = Image.new("RGB", (total, height + CAPTION_PX), (255, 255, 255))
    draw = ImageDraw.Draw(canvas)
    x = 0
    for caption, im in scaled:
        canvas.paste(im, (x, 0))
        _caption(draw, (x, height), caption, im.width)
        x += im.width + GAP_PX
    return np.asarray(canvas)


def stack(rows: list[np.ndarray]) -> np.ndarray:
    """Rows one under another, left-aligned on white."""
    width = max(r.shape[1] for r in rows)
    padded = [np.pad(r, ((0, GAP_PX), (0, width - r.shape[1]), (0, 0)), constant_values=255) for r in rows]
    return np.concatenate(padded, axis=0)


def save_png(path: str | Path, arr: np.ndarray) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.ascontiguousarray(arr)).save(path, optimize=True)
    return path
