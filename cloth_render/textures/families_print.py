"""Scattered-motif prints: polka dots, florals, paisley.

Motif positions, sizes, rotations and colours are drawn from the seed in tile
units; shapes are rasterised wrapped around the tile edges, so any motif that
crosses an edge continues on the opposite side.
"""

from __future__ import annotations

import numpy as np

from cloth_render.textures import params as P
from cloth_render.textures.raster import (
    composite,
    ellipse,
    fill,
    lin,
    nearest_sites,
    poly_mask,
    rotate_points,
    scatter,
    sdf_coverage,
)
from cloth_render.textures.registry import family

# ----------------------------------------------------------------- polka dots
_DOTS = {
    "ground": P.Colour(),
    "colours": P.Colours(1, 4),
    "lattice": P.Choice(("square", "hex", "random")),
    "count": P.Num(2, 40, integer=True),
    "radius": P.Num(0.03, 0.45),
    "jitter": P.Num(0.0, 0.3, default=0.0),
    "size_var": P.Num(0.0, 0.6, default=0.0),
    "ring": P.Num(0.0, 0.9, default=0.0),
}


def _check_dots(p):
    if p["lattice"] == "hex" and p["count"] % 2:
        raise P.ParamError("count", f"a hex lattice needs an even row count to tile, got {p['count']}")


def dot_sites(p, rng) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Centres (K, 2), radii (K,) and colour indices (K,) in tile units."""
    c = p["count"]
    i, j = np.meshgrid(np.arange(c), np.arange(c), indexing="xy")
    if p["lattice"] == "square":
        pts = np.stack([(i + 0.5) / c, (j + 0.5) / c], axis=-1).reshape(-1, 2)
    elif p["lattice"] == "hex":
        pts = np.stack([(i + 0.5 + 0.5 * (j % 2)) / c, (j + 0.5) / c], axis=-1).reshape(-1, 2)
    else:
        pts = scatter(rng, c * c, min_dist=(2.0 * p["radius"] * (1 + p["size_var"]) + 0.02) / c)
    pts = pts + rng.uniform(-p["jitter"], p["jitter"], pts.shape) / c
    radii = p["radius"] / c * (1.0 + p["size_var"] * rng.uniform(-1.0, 1.0, len(pts)))
    return np.mod(pts, 1.0), radii, rng.integers(0, len(p["colours"]), len(pts))


@family("dots", _DOTS, "polka dots and scattered spots, solid or ringed", check=_check_dots)
def dots(p, rng, n):
    pts, radii, cidx = dot_sites(p, rng)
    off, idx = nearest_sites(n, pts, k=min(3, len(pts)))
    d = np.hypot(off[..., 0], off[..., 1])
    cov = sdf_coverage((d - radii[idx]) * n)
    if p["ring"] > 0:
        cov = cov - sdf_coverage((d - p["ring"] * radii[idx]) * n)
    best = cov.argmax(axis=0)
    cover = np.take_along_axis(cov, best[None], axis=0)[0]
    colour = lin(p["colours"])[cidx[np.take_along_axis(idx, best[None], axis=0)[0]]]
    return composite(fill(n, p["ground"]), [(cover, colour)])


# ----------------------------------------------------------------- florals
_FLORAL = {
    "ground": P.Colour(),
    "petals": P.Colours(1, 4),
    "centre": P.Colour(),
    "leaf": P.Colour(default="#4f6b3a"),
    "leaves": P.Flag(default=True),
    "count": P.Num(2, 120, integer=True),
    "size": P.Num(0.015, 0.2),
    "petal_count": P.Num(3, 10, integer=True, default=5),
    "roundness": P.Num(0.2, 3.0, default=1.0),
}


def flower_outline(r: float, k: int, roundness: float, angle: float, m: int = 120) -> np.ndarray:
    """Polar rose r(t) = r (0.3 + 0.7 |cos(k t / 2)|^roundness), rotated, centred at 0."""
    t = np.linspace(0.0, 2 * np.pi, m, endpoint=False)
    rad = r * (0.3 + 0.7 * np.abs(np.cos(k * t / 2.0)) ** roundness)
    return rotate_points(np.stack([rad * np.cos(t), rad * np.sin(t)], axis=1), angle)


def leaf_outline(length: float, width: float, angle: float, m: int = 24) -> np.ndarray:
    x = np.linspace(-length, length, m)
    y = width * (1.0 - (x / length) ** 2)
    pts = np.concatenate([np.stack([x, y], 1), np.stack([x[::-1], -y[::-1]], 1)])
    return rotate_points(pts, angle)


@family("floral", _FLORAL, "scattered flowers with leaves, from ditsy to large blooms")
def floral(p, rng, n):
    pts = scatter(rng, p["count"], min_dist=1.7 * p["size"])
    leaves, petals, centres = [], [[] for _ in p["petals"]], []
    for c in pts:
        r = p["size"] * rng.uniform(0.75, 1.2)
        rot = rng.uniform(0.0, 2 * np.pi)
        k = int(np.clip(p["petal_count"] + rng.integers(-1, 2), 3, 10))
        col = int(rng.integers(0, len(p["petals"])))
        for a in rot + np.array([0.6, 3.2]) + rng.uniform(-0.4, 0.4, 2):
            stem = c + 1.15 * r * np.array([np.cos(a), np.sin(a)])
            leaves.append(leaf_outline(0.55 * r, 0.22 * r, a) + stem)
        petals[col].append(flower_outline(r, k, p["roundness"], rot) + c)
        centres.append(ellipse(c[0], c[1], 0.22 * r, 0.22 * r))
    layers = []
    if p["leaves"]:
        layers.append((poly_mask(n, leaves), lin([p["leaf"]])[0]))
    for col, polys in zip(lin(p["petals"]), petals):
        if polys:
            layers.append((poly_mask(n, polys), col))
    layers.append((poly_mask(n, centres), lin([p["centre"]])[0]))
    return composite(fill(n, p["ground"]), layers)


# ----------------------------------------------------------------- paisley
_PAISLEY = {
    "ground": P.Colour(),
    "colours": P.Colours(2, 5),
    "count": P.Num(1, 40, integer=True),
    "size": P.Num(0.03, 0.18),
    "dots": P.Flag(default=True),
    "filler": P.Num(0, 200, integer=True, default=0),
}


def _bezier(p0, p1, p2, p3, m: int = 20) -> np.ndarray:
    t = np.linspace(0.0, 1.0, m)[:, None]
    return (1 - t) ** 3 * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 + t ** 3 * p3


def boteh_outline() -> np.ndarray:
    """The paisley teardrop in local units: a round body (radius 1) and a tail curling left."""
    a = np.radians(np.linspace(160.0, 380.0, 40))
    body = np.stack([np.cos(a), np.sin(a)], axis=1)
    p1, p0, tip = body[-1], body[0], np.array([-0.8, 2.6])
    right = _bezier(p1, np.array([1.0, 1.4]), np.array([0.3, 2.5]), tip)
    left = _bezier(tip, np.array([-0.4, 2.0]), np.array([-0.5, 0.9]), p0)
    return np.concatenate([body, right[1:], left[1:-1]])


_BOTEH = boteh_outline()
_BOTEH_CORE = np.array([0.0, 0.35])  # scale the inner bands about a point inside the body


@family("paisley", _PAISLEY, "boteh teardrops with concentric bands and dot halos")
def paisley(p, rng, n):
    pts = scatter(rng, p["count"], min_dist=3.2 * p["size"])
    ncol = len(p["colours"])
    levels = (1.0, 0.72, 0.46, 0.22)
    # bands[level][colour]: painting level by level keeps outer bands under inner ones.
    bands = [[[] for _ in range(ncol)] for _ in levels]
    halo = []
    for c in pts:
        s = p["size"] * rng.uniform(0.8, 1.2)
        rot = rng.uniform(0.0, 2 * np.pi)
        mirror = 1.0 if rng.random() < 0.5 else -1.0
        shift = int(rng.integers(0, ncol))
        for level, scale in enumerate(levels):
            local = (_BOTEH - _BOTEH_CORE) * scale + _BOTEH_CORE
            bands[level][(level + shift) % ncol].append(rotate_points(local * (mirror, 1.0) * s, rot) + c)
        if p["dots"]:
            ring = (_BOTEH[::4] - _BOTEH_CORE) * 1.22 + _BOTEH_CORE
            for q in rotate_points(ring * (mirror, 1.0) * s, rot) + c:
                halo.append(ellipse(q[0], q[1], 0.09 * s, 0.09 * s, k=12))
    for q in rng.random((p["filler"], 2)):
        halo.append(ellipse(q[0], q[1], 0.12 * p["size"], 0.12 * p["size"], k=12))
    cols = lin(p["colours"])
    layers = [(poly_mask(n, halo), cols[-1])] if halo else []
    for level in bands:
        layers += [(poly_mask(n, polys), cols[i]) for i, polys in enumerate(level) if polys]
    return composite(fill(n, p["ground"]), layers)
