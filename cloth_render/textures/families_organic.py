"""Organic prints: camouflage and animal skins.

Shapes come from thresholded periodic noise and toroidal Voronoi cells, both
seamless by construction; thresholds are antialiased through the noise
gradient (threshold_aa), so edges are smooth at any resolution.
"""

from __future__ import annotations

import numpy as np

from cloth_render.textures import params as P
from cloth_render.textures.raster import (
    composite,
    fill,
    grid,
    lin,
    nearest_sites,
    scatter,
    spectral_noise,
    threshold_aa,
    voronoi,
)
from cloth_render.textures.registry import family

CAMO_STYLES = ("woodland", "desert", "digital", "tiger", "blotch")
_CAMO = {
    "style": P.Choice(CAMO_STYLES),
    "colours": P.Colours(3, 5),
    "scale": P.Num(2, 16, integer=True, default=5),
    "coverage": P.Num(0.2, 0.6, default=0.4),
}


def _quantile_threshold(z: np.ndarray, coverage: float) -> float:
    return float(np.quantile(z, 1.0 - coverage))


@family("camo", _CAMO, "camouflage: woodland, desert, digital (pixelated), tiger stripe, blotch")
def camo(p, rng, n):
    cols = lin(p["colours"])
    f = p["scale"]
    layers = []
    for k, col in enumerate(cols[1:]):
        cover = p["coverage"] * (0.85 ** k)
        if p["style"] == "digital":
            # Pixelated: the noise lives on a coarse grid of whole cells, upsampled by nearest.
            cells = 8 * f
            z = spectral_noise(rng, cells, fmax=max(2, f), beta=2.5)
            up = (np.arange(n) * cells) // n
            z = z[np.ix_(up, up)]
            layers.append(((z > _quantile_threshold(z, cover)).astype(np.float64), col))
            continue
        if p["style"] == "tiger":
            z = spectral_noise(rng, n, fmax=4 * f, beta=2.5, aniso=(4.0, 0.7))
        elif p["style"] == "desert":
            z = spectral_noise(rng, n, fmax=2 * f, beta=3.5)
        elif p["style"] == "blotch":
            z = spectral_noise(rng, n, fmax=f, beta=4.0)
        else:  # woodland: broad shapes with ragged edges
            z = spectral_noise(rng, n, fmax=4 * f, beta=3.0, fmin=0.5)
        layers.append((threshold_aa(z, _quantile_threshold(z, cover)), col))
    return composite(np.broadcast_to(cols[0], (n, n, 3)), layers)


ANIMAL_STYLES = ("leopard", "cheetah", "zebra", "giraffe", "cow", "snake", "tiger")
_ANIMAL = {
    "style": P.Choice(ANIMAL_STYLES),
    "ground": P.Colour(),
    "colours": P.Colours(1, 3),
    "count": P.Num(2, 80, integer=True, default=20),
    "size": P.Num(0.02, 0.25, default=0.06),
}


def _warp(rng, n, amount: float, fmax: int = 12) -> tuple[np.ndarray, np.ndarray]:
    return (amount * spectral_noise(rng, n, fmax=fmax, beta=3.0),
            amount * spectral_noise(rng, n, fmax=fmax, beta=3.0))


def _spots(p, rng, n, rosette: bool) -> list:
    pts = scatter(rng, p["count"], min_dist=1.6 * p["size"])
    radii = p["size"] * rng.uniform(0.6, 1.1, len(pts))
    off, idx = nearest_sites(n, pts, k=1)
    dx, dy = off[0, ..., 0], off[0, ..., 1]
    wobble = 0.25 * spectral_noise(rng, n, fmax=24, beta=2.0)
    # Spot shape: a distance to the centre, squashed and wobbled by noise, in units of its radius.
    phase = rng.uniform(0, 2 * np.pi, len(pts))[idx[0]]
    ang = np.arctan2(dy, dx)
    d = np.hypot(dx, dy) / radii[idx[0]] * (1.0 + 0.18 * np.cos(2 * ang + phase)) + wobble
    cols = lin(p["colours"])
    if not rosette:
        return [(threshold_aa(-d, -0.75), cols[0])]
    # Rosette: a broken ring around a centre a shade darker than the ground.
    breaks = np.cos(3 * ang + 2.0 * phase) + 0.6 * spectral_noise(rng, n, fmax=20, beta=2.0)
    ring = threshold_aa(-np.abs(d - 0.8), -0.22) * threshold_aa(breaks, -0.55)
    inner = threshold_aa(-d, -0.65)
    return [(inner, cols[min(1, len(cols) - 1)]), (ring, cols[0])]


@family("animal", _ANIMAL, "animal skins: leopard, cheetah, zebra, giraffe, cow, snake, tiger")
def animal(p, rng, n):
    style, cols = p["style"], lin(p["colours"])
    ground = fill(n, p["ground"])
    u, v = grid(n)
    if style in ("leopard", "cheetah"):
        return composite(ground, _spots(p, rng, n, rosette=style == "leopard"))
    if style in ("zebra", "tiger"):
        wu, wv = _warp(rng, n, 0.06 if style == "zebra" else 0.04)
        k = max(2, int(round(0.5 / p["size"])))
        phase = v * k + 3.0 * wu + (0.0 if style == "zebra" else 0.3 * np.sin(2 * np.pi * u))
        z = np.sin(2 * np.pi * phase) + (0.0 if style == "zebra" else 0.9 * spectral_noise(rng, n, 6, 3.0))
        return composite(ground, [(threshold_aa(z, 0.15 if style == "zebra" else 0.55), cols[0])])
    if style == "giraffe":
        pts = scatter(rng, p["count"], min_dist=0.7 / np.sqrt(p["count"]))
        wu, wv = _warp(rng, n, 0.012, fmax=20)
        d1, d2, _ = voronoi(n, np.mod(pts, 1.0))
        gap = (d2 - d1) + wu
        return composite(ground, [(threshold_aa(gap, 0.25 * p["size"]), cols[0])])
    if style == "cow":
        z = spectral_noise(rng, n, fmax=max(3, int(0.4 / p["size"])), beta=4.0)
        return composite(ground, [(threshold_aa(z, 0.6), cols[0])])
    # snake: scales on a staggered lattice, tinted in broad bands, darker towards each scale's rim.
    r = max(4, 2 * int(round(0.25 / p["size"])))
    i, j = np.meshgrid(np.arange(r), np.arange(r), indexing="xy")
    centres = np.stack([(i + 0.5 + 0.5 * (j % 2)) / r, (j + 0.5) / r], axis=-1).reshape(-1, 2)
    d1, d2, idx = voronoi(n, centres)
    band = spectral_noise(rng, r, fmax=max(2, r // 4), beta=3.0).ravel()
    tint = np.clip(0.5 + 0.6 * band, 0.0, 1.0)[idx][..., None]
    scale_col = ground * (1 - tint) + cols[0] * tint
    rim = np.clip((d1 / (d1 + d2)) * 2.0, 0.0, 1.0) ** 2
    last = cols[-1] if len(cols) > 1 else cols[0] * 0.5
    return composite(scale_col, [(0.6 * rim, last)])
