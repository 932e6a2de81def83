"""Normals from a shading image: a silhouette prior refined by shading (shape from shading).

The paper relights by "iteratively optimising spherical-harmonic lighting and the normal map"
after Wu et al. (2011, shading-based refinement). Here, with the camera frame of train/editing/sh.py:

1. prior: the mask is inflated into a smooth blob (height = a circular profile of the distance
   to the mask's edge, blurred), whose normals lean outwards at the silhouette — the one thing a
   single image says about shape without shading;
2. alternate: fit a grey SH light to the shading with the current normals, then move the
   surface so the SH model reproduces the shading. The unknown is a height field h over the mask
   (normals n(h) from its derivatives, so they always belong to a surface), minimised by
   Gauss-Newton:

       Σ_p (s(n_p(h)) − Ŝ_p)²  +  λ_smooth Σ_p (Δh)_p²  +  λ_prior Σ_p |∇h_p − ∇h⁰_p|²

   (Δ the 5-point Laplacian inside the mask; each linearised step is one sparse direct solve).
   Ŝ is divided by its mean first, so the weights do not depend on the exposure of the photo or
   the scale of a predictor's shading.

The smoothness term is what makes the problem well posed (one shading value per pixel, and
many surfaces that shade alike); the prior keeps the global shape from drifting into a concave/convex
flip the shading alone cannot tell apart.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.ndimage as ndi
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from train.editing import sh

PIN = 1e-6   # weight on |h − h⁰|²: fixes the height's free constant, nothing else


@dataclass(frozen=True)
class RefineParams:
    """Weights in pixel units at the working size (relighting.WORK_SIZE); chosen on the rendered
    folded garment of tests/helpers/garment_scene.py for the lowest re-shading error under a new
    light, and on an analytic sphere for not leaving a right prior (a prior on heights instead of
    slopes did: 4.7° -> 9.4°). More rounds let light and normals drift together (measured: worse)."""
    smooth: float = 0.01         # λ_smooth on the height's Laplacian (curvature)
    prior: float = 0.03          # λ_prior on the slopes' distance to the silhouette prior's
    rounds: int = 2              # light / normals alternations
    gauss_newton_steps: int = 6  # linearised height updates per round


DEFAULT = RefineParams()


def camera_normals(world: np.ndarray, camera_rotation) -> np.ndarray:
    """World normals (H, W, 3) -> the camera frame, given the camera-to-world rotation (3x3).

    Blender's camera looks down its −Z with +Y up, so its own frame is already x right, y up,
    z towards the viewer: n_cam = Rᵀ n_world.
    """
    r = np.asarray(camera_rotation, np.float64)
    n = np.asarray(world, np.float64) @ r
    return (n / np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-12)).astype(np.float32)


def silhouette_height(mask: np.ndarray) -> np.ndarray:
    """(H, W) height in pixels of the mask inflated into a blob (0 outside)."""
    mask = np.asarray(mask, bool)
    if not mask.any():
        return np.zeros(mask.shape)
    d = ndi.distance_transform_edt(mask)
    radius = float(d.max())
    # A circular cross-section of radius R: height sqrt(R² − (R − d)²), steep at the edge, flat inside.
    h = np.sqrt(np.clip(2 * radius * d - d * d, 0.0, None))
    return np.where(mask, ndi.gaussian_filter(h, max(radius / 6.0, 1.0)), 0.0)


def silhouette_prior(mask: np.ndarray) -> np.ndarray:
    """(H, W, 3) unit normals of silhouette_height; (0, 0, 1) outside the mask."""
    mask = np.asarray(mask, bool)
    out = np.zeros(mask.shape + (3,), np.float32)
    out[..., 2] = 1.0
    if mask.any():
        dx, dy, _ = difference_matrices(mask)
        h = silhouette_height(mask)[mask]
        out[mask] = normals_of_height(dx @ h, dy @ h)
    return out


def difference_matrices(mask: np.ndarray) -> tuple[sp.csr_matrix, sp.csr_matrix, sp.csr_matrix]:
    """Sparse d/dcol, d/drow (central inside, one-sided at the mask's edge) and the 5-point
    Laplacian over the mask's pixels (k x k each; neighbours outside the mask are left out)."""
    h, w = mask.shape
    index = -np.ones((h, w), np.int64)
    index[mask] = np.arange(int(mask.sum()))
    rows_, cols_ = np.nonzero(mask)
    me = index[rows_, cols_]

    def neighbour(dr, dc):
        r, c = rows_ + dr, cols_ + dc
        ok = (r >= 0) & (r < h) & (c >= 0) & (c < w)
        out = -np.ones(len(me), np.int64)
        out[ok] = index[r[ok], c[ok]]
        return out

    k = len(me)
    mats = []
    for (dr, dc) in ((0, 1), (1, 0)):
        fwd, bwd = neighbour(dr, dc), neighbour(-dr, -dc)
        both, only_f, only_b = (fwd >= 0) & (bwd >= 0), (fwd >= 0) & (bwd < 0), (fwd < 0) & (bwd >= 0)
        r = np.r_[me[both], me[both], me[only_f], me[only_f], me[only_b], me[only_b]]
        c = np.r_[fwd[both], bwd[both], fwd[only_f], me[only_f], me[only_b], bwd[only_b]]
        v = np.r_[np.full(both.sum(), 0.5), np.full(both.sum(), -0.5), np.ones(only_f.sum()),
                  -np.ones(only_f.sum()), np.ones(only_b.sum()), -np.ones(only_b.sum())]
        mats.append(sp.csr_matrix((v, (r, c)), shape=(k, k)))
    lr, lc, lv = [], [], []
    for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0)):
        nb = neighbour(dr, dc)
        ok = nb >= 0
        lr += [me[ok], me[ok]]
        lc += [nb[ok], me[ok]]
        lv += [np.ones(ok.sum()), -np.ones(ok.sum())]
    lap = sp.csr_matrix((np.concatenate(lv), (np.concatenate(lr), np.concatenate(lc))), shape=(k, k))
    return mats[0], mats[1], lap


def normals_of_height(hx: np.ndarray, hy: np.ndarray) -> np.ndarray:
    """Unit normals (k, 3) of a height field's column/row derivatives (camera y runs up)."""
    v = np.stack([-hx, hy, np.ones_like(hx)], axis=-1)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _gauss_newton_step(h: np.ndarray, target: np.ndarray, light: np.ndarray, h0: np.ndarray,
                       ops: tuple, p: RefineParams) -> np.ndarray:
    """One linearised update of the height (k,) towards s(n(h)) = target under the grey light (9,)."""
    dx, dy, lap = ops
    hx, hy = dx @ h, dy @ h
    n = normals_of_height(hx, hy)
    rho = np.sqrt(1 + hx * hx + hy * hy)
    g = np.einsum("kjc,j->kc", sh.basis_gradient(n), light)            # ds/dn, (k, 3)
    # dn/dhx = (−1, 0, 0)/ρ − n hx/ρ², dn/dhy = (0, 1, 0)/ρ − n hy/ρ²
    gn = np.einsum("kc,kc->k", g, n)
    jac = sp.diags((-g[:, 0] - gn * hx / rho) / rho) @ dx + sp.diags((g[:, 1] - gn * hy / rho) / rho) @ dy
    r = sh.basis(n) @ light - target
    smooth = p.smooth * (lap.T @ lap)
    # The prior acts on slopes (= normals), plus a whisker on h itself to pin the free constant.
    prior = p.prior * (dx.T @ dx + dy.T @ dy) + PIN * sp.identity(len(h))
    lhs = (jac.T @ jac + smooth + prior).tocsc()
    rhs = -(jac.T @ r + smooth @ h + prior @ (h - h0))
    return h + spla.spsolve(lhs, rhs)


def refine(shading: np.ndarray, mask: np.ndarray, prior: np.ndarray | None = None,
           params: RefineParams = DEFAULT) -> tuple[np.ndarray, np.ndarray]:
    """(normals (H, W, 3), grey SH light (9,) of the normalised shading) from a shading (H, W[, 3]).

    `prior` is a height map (H, W) in pixels, default silhouette_height(mask). Pixels outside the
    mask get (0, 0, 1).
    """
    mask = np.asarray(mask, bool)
    if not mask.any():
        raise ValueError("refine: the mask is empty")
    s = np.asarray(shading, np.float64)
    grey = s.mean(axis=-1) if s.ndim == 3 else s
    target = grey[mask] / max(float(grey[mask].mean()), 1e-12)
    h0 = (silhouette_height(mask) if prior is None else np.asarray(prior, np.float64))[mask]
    ops = difference_matrices(mask)
    h = h0.copy()
    light = sh.fit_values(target, normals_of_height(ops[0] @ h, ops[1] @ h))
    for _ in range(params.rounds):
        for _ in range(params.gauss_newton_steps):
            h = _gauss_newton_step(h, target, light, h0, ops, params)
        light = sh.fit_values(target, normals_of_height(ops[0] @ h, ops[1] @ h))
    out = np.zeros(mask.shape + (3,), np.float32)
    out[..., 2] = 1.0
    out[mask] = normals_of_height(ops[0] @ h, ops[1] @ h)
    return out, light
