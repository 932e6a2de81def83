"""Baseline decompositions with the Predictor call signature (docs/CONTRACTS.md).

`predictor(image HxWx3 float32 linear, mask=None) -> (R HxWx3, S HxWx3)`; every
class here sets `accepts_mask = True`, and train.evaluation.evaluate passes the object mask
(MIT) or the rendered foreground when it knows one.

Retinex as in Grosse et al. 2009 (reference intrinsic.py / poisson.py):
- grayscale: log of the grey image (clipped below at `floor`), forward-difference
  gradients, those with |g| <= threshold set to 0 (shading), the rest integrated
  by least squares (Poisson) into log reflectance over the mask; S = grey / R.
- colour: a gradient is reflectance where the chromaticity part of the per-channel
  log gradients (its deviation from the channel mean) has norm > threshold_colour
  or the grey part exceeds threshold_grey; the grey log gradients at those pixels
  are integrated.
Only gradients whose two pixels are both in the mask enter the least-squares
system; it is solved with scipy's sparse direct solver, one pixel per connected
component pinned, then each component shifted to mean 0 in log space (the
reference leaves that constant to its solver; every score here is scale-invariant).
The system is solved by algebraic multigrid (pyamg's Ruge-Stuben hierarchy as a
preconditioner for conjugate gradients, relative residual 1e-10): ~10x faster than
the sparse direct solve on a 550x825 photo and equal to it within 1e-9 in log R
(`solver="direct"` keeps scipy's SuperLU; benchmarks/retinex_solver.py compares both).
`floor` = 3/255 matches the reference's clip at 3 on its [0, 255] scale.
The reference returns grey R and S; to keep R·S = I in colour, R here is the grey
reflectance times the pixel's chromaticity I / mean(I), so grey(R) is the
reference's reflectance and S is grey in all three channels.
Thresholds: the reference picks them by leave-one-out over its grid
(grey: logspace(-3, 1, 15); colour: logspace(-1.5, 0, 5)²); the defaults below are
points of those grids, see docs/metric.md for the MIT numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyamg
import scipy.ndimage as ndi
import scipy.sparse as sp
import scipy.sparse.linalg as spla

REFERENCE_FLOOR = 3.0 / 255.0


def mask_or_all(image: np.ndarray, mask) -> np.ndarray:
    h, w = image.shape[:2]
    return np.ones((h, w), bool) if mask is None else np.asarray(mask, bool).reshape(h, w)


def forward_gradients(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(g_y, g_x) with g_y[i] = x[i] − x[i−1] (first row 0), likewise g_x over columns."""
    gy = np.zeros_like(x, dtype=np.float64)
    gx = np.zeros_like(x, dtype=np.float64)
    gy[1:] = x[1:] - x[:-1]
    gx[:, 1:] = x[:, 1:] - x[:, :-1]
    return gy, gx


SOLVERS = ("amg", "direct")
AMG_TOL = 1e-10   # relative residual; the answer then equals the direct solve to ~1e-9


def solve_spd(a: sp.csr_matrix, b: np.ndarray, solver: str = "amg") -> np.ndarray:
    """x with a x = b for a symmetric positive definite (pinned Laplacian) `a`."""
    if solver == "direct":
        return spla.spsolve(a.tocsc(), b)
    if solver != "amg":
        raise ValueError(f"solver must be one of {SOLVERS}, got {solver!r}")
    if a.shape[0] < 64:   # too small for a hierarchy; SuperLU is instant here
        return spla.spsolve(a.tocsc(), b)
    ml = pyamg.ruge_stuben_solver(a, max_coarse=500)
    return ml.solve(b, tol=AMG_TOL, accel="cg", maxiter=500)


def grid_pairs(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(first, second): the unknowns' numbers (row-major over the mask) of every 4-neighbour pair
    inside the mask, the vertical pairs (i-1, j) -> (i, j) first, then the horizontal ones, each in
    row-major order (the order of forward_gradients()[k][1:] / [:, 1:] under the pair mask)."""
    mask = np.asarray(mask, bool)
    num = -np.ones(mask.shape, np.int64)
    num[mask] = np.arange(int(mask.sum()))
    pv = mask[1:] & mask[:-1]
    ph = mask[:, 1:] & mask[:, :-1]
    return (np.concatenate([num[:-1][pv], num[:, :-1][ph]]),
            np.concatenate([num[1:][pv], num[:, 1:][ph]]))


def grid_differences(mask: np.ndarray) -> sp.csr_matrix:
    """(pairs x pixels-in-mask) matrix D with (D u) = u[second] - u[first], pairs as grid_pairs."""
    first, second = grid_pairs(mask)
    e = first.size
    rows = np.concatenate([np.arange(e), np.arange(e)])
    return sp.csr_matrix((np.concatenate([-np.ones(e), np.ones(e)]), (rows, np.concatenate([first, second]))),
                         shape=(e, int(np.count_nonzero(mask))))


def poisson_solve(t_y: np.ndarray, t_x: np.ndarray, mask: np.ndarray, solver: str = "amg") -> np.ndarray:
    """argmin_u Σ (u[i,j] − u[i−1,j] − t_y[i,j])² + (u[i,j] − u[i,j−1] − t_x[i,j])² over
    pairs inside the mask; mean 0 per 4-connected component of the mask, 0 outside."""
    mask = np.asarray(mask, bool)
    h, w = mask.shape
    k = int(mask.sum())
    out = np.zeros((h, w))
    if k == 0:
        return out
    pv = mask[1:] & mask[:-1]
    ph = mask[:, 1:] & mask[:, :-1]
    d = grid_differences(mask)
    target = np.concatenate([t_y[1:][pv], t_x[:, 1:][ph]])
    a = (d.T @ d).tocsr()
    b = d.T @ target
    comp, ncomp = ndi.label(mask)
    pinned = np.zeros(k, bool)
    # comp[mask] runs in the same row-major order as the unknowns' numbers.
    pinned[np.unique(comp[mask], return_index=True)[1]] = True
    free = ~pinned
    u = np.zeros(k)
    if free.any():
        u[free] = solve_spd(a[free][:, free].tocsr(), b[free], solver)
    out[mask] = u
    means = ndi.mean(out, comp, index=np.arange(1, ncomp + 1))
    out[mask] -= np.asarray(means)[comp[mask] - 1]
    return out


def compose(image: np.ndarray, grey_img: np.ndarray, log_refl: np.ndarray, mask: np.ndarray):
    refl = np.where(mask, np.exp(log_refl), 0.0)
    shading = np.where(mask, grey_img / np.where(mask, refl, 1.0), 0.0)
    mean = image.mean(axis=-1)
    chroma = np.where(mean[..., None] > 0, image / np.where(mean > 0, mean, 1.0)[..., None], 1.0)
    r = (refl[..., None] * chroma).astype(np.float32)
    s = np.repeat(shading[..., None], 3, axis=-1).astype(np.float32)
    return r, s


@dataclass(frozen=True)
class GreyRetinex:
    threshold: float = 0.1   # logspace(-3, 1, 15)[7], the middle of the reference grid
    floor: float = REFERENCE_FLOOR
    solver: str = "amg"
    accepts_mask = True

    def __call__(self, image: np.ndarray, mask=None):
        image = np.asarray(image, np.float64)
        mask = mask_or_all(image, mask)
        grey_img = np.maximum(image.mean(axis=-1), self.floor)
        log_img = np.where(mask, np.log(grey_img), 0.0)
        gy, gx = forward_gradients(log_img)
        ry = np.where(np.abs(gy) > self.threshold, gy, 0.0)
        rx = np.where(np.abs(gx) > self.threshold, gx, 0.0)
        return compose(image, grey_img, poisson_solve(ry, rx, mask, self.solver), mask)


@dataclass(frozen=True)
class ColourRetinex:
    threshold_grey: float = 0.178     # logspace(-1.5, 0, 5)[2], the middle of the reference grid
    threshold_colour: float = 0.178
    floor: float = REFERENCE_FLOOR
    solver: str = "amg"
    accepts_mask = True

    def __call__(self, image: np.ndarray, mask=None):
        image = np.asarray(image, np.float64)
        mask = mask_or_all(image, mask)
        clipped = np.maximum(image, self.floor)
        gy_c, gx_c = forward_gradients(np.log(clipped))
        grey_img = np.maximum(clipped.mean(axis=-1), self.floor)
        gy, gx = forward_gradients(np.log(grey_img))

        def is_reflectance(g):
            grey_part = g.mean(axis=-1)
            chroma = np.sqrt(((g - grey_part[..., None]) ** 2).sum(axis=-1))
            return (chroma > self.threshold_colour) | (np.abs(grey_part) > self.threshold_grey)

        ry = np.where(is_reflectance(gy_c), gy, 0.0)
        rx = np.where(is_reflectance(gx_c), gx, 0.0)
        return compose(image, grey_img, poisson_solve(ry, rx, mask, self.solver), mask)


@dataclass(frozen=True)
class ImageAsReflectance:
    """R = image, S = 1 (the reference 'refl' baseline)."""
    accepts_mask = True

    def __call__(self, image: np.ndarray, mask=None):
        image = np.asarray(image, np.float32)
        m = mask_or_all(image, mask)[..., None].astype(np.float32)
        return image.copy(), np.repeat(m, 3, axis=-1)


@dataclass(frozen=True)
class GreyAsShading:
    """S = grey image, R = 1 (the reference 'shading' baseline)."""
    accepts_mask = True

    def __call__(self, image: np.ndarray, mask=None):
        image = np.asarray(image, np.float32)
        m = mask_or_all(image, mask)[..., None].astype(np.float32)
        return np.repeat(m, 3, axis=-1), np.repeat(image.mean(axis=-1, keepdims=True), 3, axis=-1)
