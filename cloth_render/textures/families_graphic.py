"""Geometric prints and printed graphics (words, icons).

Geometric styles are closed-form periodic functions of (u, v) with whole
repeat counts, evaluated on a supersampled grid; graphics are glyphs and
icon polygons stamped on a (staggered) grid with wrap-around.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from cloth_render.textures import params as P
from cloth_render.textures.raster import (
    box_down,
    composite,
    fill,
    lin,
    poly_mask,
    rotate_points,
    stamp_max,
    voronoi,
)
from cloth_render.textures.registry import family

GEOMETRIC_STYLES = ("checkerboard", "chevron", "argyle", "hexagons", "triangles", "rings", "waves", "diamonds")
_GEOMETRIC = {
    "style": P.Choice(GEOMETRIC_STYLES),
    "colours": P.Colours(2, 5),
    "repeats": P.Num(1, 48, integer=True),
    "line": P.Num(0.0, 0.3, default=0.06),
    "amplitude": P.Num(0.0, 1.0, default=0.5),
}


def _check_geometric(p):
    if p["style"] == "hexagons" and p["repeats"] % 2:
        raise P.ParamError("repeats", f"hexagons need an even row count to tile, got {p['repeats']}")


def _geometric_index(style: str, u, v, r: int, p, rng) -> np.ndarray:
    """Colour index (float, so supersampling blends) per supersampled point."""
    nc, line, amp = len(p["colours"]), p["line"], p["amplitude"]
    fx, fy = np.mod(u * r, 1.0), np.mod(v * r, 1.0)
    cx, cy = np.floor(u * r).astype(int), np.floor(v * r).astype(int)
    if style == "checkerboard":
        return ((cx + cy) % 2).astype(float)
    if style == "chevron":
        s = v * r + amp * np.abs(2.0 * np.mod(u * r, 1.0) - 1.0)
        return np.floor(np.mod(s, 1.0) * nc).astype(float)
    if style == "waves":
        s = v * r + 0.5 * amp * np.sin(2 * np.pi * u * max(1, r // 2))
        return np.floor(np.mod(s, 1.0) * nc).astype(float)
    if style == "argyle":
        inside = np.abs(fx - 0.5) + np.abs(fy - 0.5) < 0.5
        idx = np.where(inside, (cx + cy) % 2, 2 % nc).astype(float)
        diag = np.minimum(np.abs(np.mod(fx + fy, 1.0) - 0.5), np.abs(np.mod(fx - fy, 1.0) - 0.5))
        return np.where(diag < line * 0.25, (nc - 1), idx).astype(float)
    if style == "diamonds":
        d = np.abs(fx - 0.5) + np.abs(fy - 0.5)
        return np.floor(np.clip(d * 2.0, 0, 0.999) * nc).astype(float)
    if style == "rings":
        d = np.hypot(fx - 0.5, fy - 0.5) * 2.0
        rings = max(2, nc)
        return np.where(d < 1.0, np.floor(d * rings) % nc, 0).astype(float)
    if style == "triangles":
        upper = (fx + fy) < 1.0
        tri = (2 * (cy * r + cx) + upper).astype(int)
        table = rng.integers(0, nc, 2 * r * r)
        return table[tri].astype(float)
    raise ValueError(style)


@family("geometric", _GEOMETRIC, "geometric prints: checkerboard, chevron, argyle, hexagons, triangles, "
        "rings, waves, diamonds", check=_check_geometric)
def geometric(p, rng, n):
    cols = lin(p["colours"])
    r = p["repeats"]
    if p["style"] == "hexagons":
        i, j = np.meshgrid(np.arange(r), np.arange(r), indexing="xy")
        centres = np.stack([(i + 0.5 + 0.5 * (j % 2)) / r, (j + 0.5) / r], axis=-1).reshape(-1, 2)
        d1, d2, idx = voronoi(n, centres)
        cell = cols[rng.integers(0, len(cols) - 1, len(centres))][idx]
        edge = np.clip(0.5 - ((d2 - d1) * n - p["line"] * n / r) / 1.0, 0.0, 1.0)
        return composite(cell, [(edge, cols[-1])])
    ss = 3
    m = n * ss
    t = (np.arange(m) + 0.5) / m
    u, v = np.meshgrid(t, t, indexing="xy")
    idx = _geometric_index(p["style"], u, v, r, p, rng).astype(np.int64) % len(cols)
    return box_down(cols[idx].astype(np.float32), ss).astype(np.float64)


# ----------------------------------------------------------------- printed graphics
ICONS = ("star", "heart", "arrow", "bolt", "cross", "diamond", "moon", "triangle")
_GRAPHIC = {
    "ground": P.Colour(),
    "inks": P.Colours(1, 3),
    "words": P.Words(0, 12, max_chars=12, default=[]),
    "icons": P.Words(0, 8, max_chars=10, default=[]),
    "rows": P.Num(2, 24, integer=True),
    "cols": P.Num(1, 16, integer=True),
    "size": P.Num(0.02, 0.25),
    "angle": P.Num(-90.0, 90.0, default=0.0),
    "jitter": P.Num(0.0, 45.0, default=0.0),
    "stagger": P.Flag(default=True),
}


def _check_graphic(p):
    if not p["words"] and not p["icons"]:
        raise P.ParamError("words", "give at least one word or one icon")
    bad = [i for i in p["icons"] if i not in ICONS]
    if bad:
        raise P.ParamError("icons", f"unknown icon {bad[0]!r}; known: {list(ICONS)}")
    longest = max((len(w) for w in p["words"]), default=0)
    if longest * 0.6 * p["size"] > 0.95:
        raise P.ParamError("size", f"a {longest}-letter word at size {p['size']} is wider than the tile")


def icon_outline(name: str) -> np.ndarray:
    """Icon polygon, centred, about unit radius, y down."""
    t = np.linspace(0.0, 2 * np.pi, 60, endpoint=False)
    if name == "star":
        a = np.linspace(0, 2 * np.pi, 10, endpoint=False) - np.pi / 2
        r = np.where(np.arange(10) % 2 == 0, 1.0, 0.42)
        return np.stack([r * np.cos(a), r * np.sin(a)], 1)
    if name == "heart":
        x = 16 * np.sin(t) ** 3
        y = 13 * np.cos(t) - 5 * np.cos(2 * t) - 2 * np.cos(3 * t) - np.cos(4 * t)
        return np.stack([x, -y - 2.5], 1) / 17.0
    if name == "moon":
        outer = np.stack([np.cos(t), np.sin(t)], 1)[15:46]       # left half of a circle
        inner = np.stack([0.45 + 0.8 * np.cos(t), 0.8 * np.sin(t)], 1)[46:14:-1]
        return np.concatenate([outer, inner])
    shapes = {
        "arrow": [(-1, -0.3), (0.2, -0.3), (0.2, -0.8), (1, 0), (0.2, 0.8), (0.2, 0.3), (-1, 0.3)],
        "bolt": [(0.2, -1), (-0.6, 0.15), (-0.05, 0.15), (-0.3, 1), (0.6, -0.2), (0.05, -0.2), (0.35, -1)],
        "cross": [(-0.3, -1), (0.3, -1), (0.3, -0.3), (1, -0.3), (1, 0.3), (0.3, 0.3), (0.3, 1),
                  (-0.3, 1), (-0.3, 0.3), (-1, 0.3), (-1, -0.3), (-0.3, -0.3)],
        "diamond": [(0, -1), (0.7, 0), (0, 1), (-0.7, 0)],
        "triangle": [(0, -1), (0.95, 0.7), (-0.95, 0.7)],
    }
    return np.array(shapes[name], dtype=np.float64)


def _glyph_patch(word: str, px: int, angle: float) -> np.ndarray:
    font = ImageFont.load_default(size=max(6, px))
    left, top, right, bottom = font.getbbox(word)
    img = Image.new("L", (right - left + 4, bottom - top + 4), 0)
    ImageDraw.Draw(img).text((2 - left, 2 - top), word, fill=255, font=font)
    img = img.rotate(angle, resample=Image.BICUBIC, expand=True)
    return np.asarray(img, dtype=np.float32) / 255.0


@family("graphic", _GRAPHIC, "printed words and icons on a staggered grid", check=_check_graphic)
def graphic(p, rng, n):
    ss = 2
    m = n * ss
    inks = lin(p["inks"])
    items = [("w", w) for w in p["words"]] + [("i", i) for i in p["icons"]]
    text_canvas = [np.zeros((m, m), np.float32) for _ in inks]
    icon_polys: list[list[np.ndarray]] = [[] for _ in inks]
    rows, ncols = p["rows"], p["cols"]
    for r in range(rows):
        for c in range(ncols):
            kind, what = items[int(rng.integers(0, len(items)))]
            ink = int(rng.integers(0, len(inks)))
            angle = p["angle"] + rng.uniform(-p["jitter"], p["jitter"])
            x = (c + 0.5 + (0.5 * (r % 2) if p["stagger"] else 0.0)) / ncols
            y = (r + 0.5) / rows
            if kind == "w":
                patch = _glyph_patch(what, int(round(p["size"] * m)), angle)
                stamp_max(text_canvas[ink], patch, int(round(x * m - patch.shape[1] / 2)),
                          int(round(y * m - patch.shape[0] / 2)))
            else:
                poly = rotate_points(icon_outline(what) * 0.5 * p["size"], np.radians(angle))
                icon_polys[ink].append(poly + (x, y))
    layers = []
    for k, col in enumerate(inks):
        cov = box_down(text_canvas[k], ss).astype(np.float64)
        if icon_polys[k]:
            cov = np.maximum(cov, poly_mask(n, icon_polys[k]))
        layers.append((cov, col))
    return composite(fill(n, p["ground"]), layers)
