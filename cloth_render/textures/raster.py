"""Periodic raster primitives: every function here is seamless on the unit torus.

All positions are in tile units (u, v in [0, 1), u to the right, v down the
image rows), so a pattern drawn at 128 px is the low-pass of the same pattern
at 512 px; random draws never depend on the resolution either.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw
from scipy.spatial import cKDTree

from cloth_render.textures.colour import hex_to_linear


def grid(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Pixel-centre coordinates (u, v), each (n, n); v indexes rows."""
    t = (np.arange(n) + 0.5) / n
    return np.meshgrid(t, t, indexing="xy")


def box_down(a: np.ndarray, f: int) -> np.ndarray:
    """Mean over f x f blocks (exact area filter for supersampled coverage)."""
    if f == 1:
        return a
    n = a.shape[0] // f
    return a.reshape(n, f, n, f, *a.shape[2:]).mean(axis=(1, 3))


def profile(n: int, fn, ss: int = 8) -> np.ndarray:
    """Area-averaged 1-D profile: fn(t) -> (len(t), C) evaluated at ss samples/px."""
    t = (np.arange(n * ss) + 0.5) / (n * ss)
    vals = np.asarray(fn(t), dtype=np.float64)
    return vals.reshape(n, ss, *vals.shape[1:]).mean(axis=1)


def spectral_noise(rng: np.random.Generator, n: int, fmax: int = 64, beta: float = 2.0,
                   fmin: float = 1.0, aniso: tuple[float, float] = (1.0, 1.0)) -> np.ndarray:
    """Periodic Gaussian noise, unit variance, power ~ 1/f**beta for fmin <= f <= fmax.

    Coefficients are drawn on a fixed (2 fmax)^2 frequency grid whatever n is;
    synthesis keeps those that n can represent. `aniso` stretches the noise
    (frequencies are measured as |(kx/ax, ky/ay)|): (1, 6) gives fibres along v.
    """
    k = np.arange(-fmax, fmax)
    kx, ky = np.meshgrid(k, k, indexing="xy")
    f = np.hypot(kx / aniso[0], ky / aniso[1])
    amp = np.where((f >= fmin) & (f <= fmax), np.maximum(f, 1e-9) ** (-beta / 2.0), 0.0)
    coef = amp * (rng.standard_normal(amp.shape) + 1j * rng.standard_normal(amp.shape))
    keep = (np.abs(kx) < n / 2) & (np.abs(ky) < n / 2)
    spec = np.zeros((n, n), dtype=np.complex128)
    spec[ky[keep] % n, kx[keep] % n] = coef[keep]
    field = np.fft.ifft2(spec).real * (n * n)
    std = np.sqrt((amp[keep] ** 2).sum())
    return field / std if std > 0 else field


def periodic_smooth(rng: np.random.Generator, n: int, fmax: int = 8) -> np.ndarray:
    """Low-frequency periodic noise in [0, 1] (for slow tone drifts)."""
    z = spectral_noise(rng, n, fmax=fmax, beta=3.0)
    return 0.5 + 0.5 * np.tanh(z)


def sdf_coverage(sdf_px: np.ndarray) -> np.ndarray:
    """Antialiased coverage from a signed distance in pixels (negative inside)."""
    return np.clip(0.5 - sdf_px, 0.0, 1.0)


def wrapped_delta(a: np.ndarray, b) -> np.ndarray:
    """Shortest signed difference a - b on the unit circle."""
    d = np.asarray(a) - b
    return d - np.round(d)


def voronoi(n: int, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Toroidal Voronoi of `points` (K, 2) in [0,1)^2: (d1, d2, nearest index) per pixel."""
    u, v = grid(n)
    tree = cKDTree(np.mod(points, 1.0), boxsize=1.0)
    d, idx = tree.query(np.stack([u.ravel(), v.ravel()], axis=1), k=2)
    return d[:, 0].reshape(n, n), d[:, 1].reshape(n, n), idx[:, 0].reshape(n, n)


def poly_mask(n: int, polygons, ss: int = 4) -> np.ndarray:
    """Coverage (n, n) of polygons given in tile units, wrapped across the edges.

    Pillow rasterises at ss x n; each polygon is also drawn shifted by one tile
    wherever its bounding box crosses an edge, then the mask is box-filtered.
    """
    m = n * ss
    img = Image.new("L", (m, m), 0)
    draw = ImageDraw.Draw(img)
    for poly in polygons:
        p = np.asarray(poly, dtype=np.float64)
        lo, hi = p.min(axis=0), p.max(axis=0)
        for dx in (-1, 0, 1):
            if lo[0] + dx > 1 or hi[0] + dx < 0:
                continue
            for dy in (-1, 0, 1):
                if lo[1] + dy > 1 or hi[1] + dy < 0:
                    continue
                q = (p + (dx, dy)) * m
                draw.polygon([tuple(xy) for xy in q], fill=255)
    return box_down(np.asarray(img, dtype=np.float32) / 255.0, ss)


def stamp_max(canvas: np.ndarray, patch: np.ndarray, x0: int, y0: int) -> None:
    """canvas = max(canvas, patch) with the patch's top-left at (x0, y0), wrapping."""
    n = canvas.shape[0]
    h, w = patch.shape
    if h > n or w > n:
        raise ValueError(f"patch {patch.shape} larger than canvas {canvas.shape}")
    rows = (np.arange(h) + y0) % n
    cols = (np.arange(w) + x0) % n
    region = canvas[np.ix_(rows, cols)]
    canvas[np.ix_(rows, cols)] = np.maximum(region, patch)


def ellipse(cx: float, cy: float, rx: float, ry: float, angle: float = 0.0, k: int = 48) -> np.ndarray:
    t = np.linspace(0.0, 2 * np.pi, k, endpoint=False)
    return rotate_points(np.stack([rx * np.cos(t), ry * np.sin(t)], axis=1), angle) + (cx, cy)


def rotate_points(p: np.ndarray, angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return p @ np.array([[c, s], [-s, c]])


def composite(ground: np.ndarray, layers) -> np.ndarray:
    """Paint (coverage (n, n), linear colour (3,) or (n, n, 3)) layers over ground, in order."""
    out = np.array(ground, dtype=np.float64, copy=True)
    for cov, colour in layers:
        a = cov[..., None]
        out = out * (1.0 - a) + np.asarray(colour, dtype=np.float64) * a
    return out


def fill(n: int, colour: str) -> np.ndarray:
    return np.broadcast_to(hex_to_linear(colour), (n, n, 3)).astype(np.float64)


def lin(colours) -> np.ndarray:
    """List of '#rrggbb' -> (K, 3) linear."""
    return np.stack([hex_to_linear(c) for c in colours])


def scatter(rng: np.random.Generator, count: int, min_dist: float, tries: int = 30) -> np.ndarray:
    """Dart-throwing points on the torus at least min_dist apart (up to count)."""
    pts: list[np.ndarray] = []
    for _ in range(count * tries):
        if len(pts) >= count:
            break
        p = rng.random(2)
        if all(np.hypot(*wrapped_delta(p, q)) >= min_dist for q in pts):
            pts.append(p)
    return np.array(pts).reshape(-1, 2)


def threshold_aa(z: np.ndarray, t) -> np.ndarray:
    """Antialiased coverage of {z > t}: the level set's signed distance is (z - t) / |grad z|."""
    gx = 0.5 * (np.roll(z, -1, axis=1) - np.roll(z, 1, axis=1))
    gy = 0.5 * (np.roll(z, -1, axis=0) - np.roll(z, 1, axis=0))
    return np.clip(0.5 + (z - t) / (np.hypot(gx, gy) + 1e-9), 0.0, 1.0)


def nearest_sites(n: int, points: np.ndarray, k: int = 1):
    """For each pixel: wrapped offsets (k, n, n, 2) to its k nearest points and their indices (k, n, n)."""
    u, v = grid(n)
    pix = np.stack([u.ravel(), v.ravel()], axis=1)
    tree = cKDTree(np.mod(points, 1.0), boxsize=1.0)
    _, idx = tree.query(pix, k=k)
    idx = idx.reshape(-1, k).T
    off = wrapped_delta(pix[None, :, :], np.mod(points, 1.0)[idx])
    return off.reshape(k, n, n, 2), idx.reshape(k, n, n)
