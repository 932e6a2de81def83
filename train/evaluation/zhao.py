"""Zhao et al. 2012, "A Closed-Form Solution to Retinex with Nonlocal Texture Constraints"
(TPAMI 34(7)), with the Predictor call signature of train.evaluation.baselines.

Unknown: the grey log shading s (one value per pixel in the mask); i = log of the grey image
(mean of the channels, clipped below at `floor`, as Retinex), log reflectance r = i − s.
The energy is quadratic in s, so its minimiser solves one sparse SPD system:

- Retinex term, over 4-neighbour pairs (p, q) inside the mask:
  λ_l [ (s_p − s_q)² + ω_pq (r_p − r_q)² ],  ω_pq = omega if ‖ĉ_p − ĉ_q‖ <= t else 0,
  ĉ = I / ‖I‖ the unit RGB chromaticity: a neighbour pair of the same chromaticity has the same
  reflectance (its intensity change is shading), any pair gets a weak smooth-shading term.
- Non-local texture term: pixels whose texture descriptor matches one texture group G share one
  reflectance ρ_G: λ_t Σ_G Σ_{p∈G} (r_p − ρ_G)². ρ_G is an extra unknown per group (a star: O(n)
  entries); eliminating it gives the paper's pairwise form, every pair p < q of the group tied by
  λ_t (r_p − r_q)² / |G| (the paper ties every pair; the 1/|G| keeps a large group from outweighing
  the local term).
- Absolute scale: the brightest pixels (the top `bright_fraction` of each 4-connected component of
  the mask, at least one) are white: λ_a Σ_{p∈B} r_p². It also makes the system positive definite.

Texture descriptor (the authors': the chromaticity of a small window round the pixel): ĉ over the
`window` x `window` neighbourhood (edge-replicated), 27 numbers at 3 x 3, without the paper's
rotated matches. Groups: k-means (scipy's kmeans2, k-means++ start, fixed seed) with `n_groups`
centres fitted on `sample` random descriptors of the mask; every pixel then joins its nearest centre
if the RMS difference to it is <= `group_rms`, else no group; groups of one pixel are dropped.

Defaults: λ_l = 1, λ_t = 1, λ_a = 1000, ω = 100 and t = 0.01 are the paper's values as the public
re-implementations carry them; the brightest 0.1 % and the k-means grouping (32 centres, RMS 0.02)
are this implementation's stand-ins (docs/metric.md, "Zhao et al. 2012"). Solved as Retinex is:
classical (Ruge-Stuben) AMG from pyamg, here with the group nodes forced to be coarse points, as
the preconditioner of CG (solve_with_groups), or SuperLU (solver="direct").
Output as Retinex's: R = exp(r) times the pixel's chromaticity I / mean(I), S = grey / exp(r) in
three channels, zero outside the mask.
"""

from __future__ import annotations

import logging
import time
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.ndimage as ndi
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from pyamg.classical.interpolate import classical_interpolation
from pyamg.classical.split import RS as rs_splitting
from pyamg.multilevel import MultilevelSolver
from pyamg.relaxation.smoothing import change_smoothers
from pyamg.strength import classical_strength_of_connection
from scipy.cluster.vq import kmeans2

from train.evaluation.baselines import REFERENCE_FLOOR, SOLVERS, compose, grid_pairs, mask_or_all, solve_spd

log = logging.getLogger(__name__)
MAX_COARSE = 500    # multigrid levels stop at this many pixel unknowns (as Retinex's)
MAX_LEVELS = 12


def unit_chromaticity(image: np.ndarray, floor: float) -> np.ndarray:
    """I / ‖I‖ per pixel; (1, 1, 1) / √3 where ‖I‖ <= floor (black: no colour to read)."""
    norm = np.linalg.norm(image, axis=-1, keepdims=True)
    ok = norm > floor
    return np.where(ok, image / np.where(ok, norm, 1.0), 1.0 / np.sqrt(3.0))


def texture_descriptors(chroma: np.ndarray, mask: np.ndarray, window: int) -> np.ndarray:
    """(pixels in mask, window² · 3) float32: ĉ over the window around each pixel, edges replicated."""
    if window < 1 or window % 2 == 0:
        raise ValueError(f"Zhao: field 'window' must be a positive odd number of pixels, got {window}")
    r = window // 2
    rows, cols = np.nonzero(mask.any(axis=1))[0], np.nonzero(mask.any(axis=0))[0]
    if rows.size == 0:
        return np.zeros((0, window * window * chroma.shape[-1]), np.float32)
    # the mask's bounding box and r pixels round it: the same windows as on the whole frame
    y0, y1 = max(rows[0] - r, 0), min(rows[-1] + r + 1, mask.shape[0])
    x0, x1 = max(cols[0] - r, 0), min(cols[-1] + r + 1, mask.shape[1])
    box = chroma[y0:y1, x0:x1].astype(np.float32)
    h, w = box.shape[:2]
    padded = np.pad(box, ((r, r), (r, r), (0, 0)), mode="edge")
    parts = [padded[dy:dy + h, dx:dx + w] for dy in range(window) for dx in range(window)]
    desc = np.concatenate(parts, axis=-1)
    inside = mask[y0:y1, x0:x1]
    return desc.reshape(-1, desc.shape[-1]) if inside.all() else desc[inside]


def texture_groups(desc: np.ndarray, n_groups: int, max_rms: float, sample: int, seed: int) -> np.ndarray:
    """Group label per descriptor (-1: none): nearest of `n_groups` k-means centres fitted on a random
    sample, kept where the RMS difference to the centre is <= max_rms; singletons get -1."""
    n, dim = desc.shape
    labels = -np.ones(n, np.int64)
    if n < 2 or n_groups < 1:
        return labels
    rng = np.random.default_rng(seed)
    fit = desc if n <= sample else desc[rng.choice(n, sample, replace=False)]
    k = min(n_groups, len(fit))
    with warnings.catch_warnings():   # an empty cluster is harmless: no pixel is nearest to it
        warnings.filterwarnings("ignore", "One of the clusters is empty", UserWarning)
        centres, _ = kmeans2(fit.astype(np.float64), k, minit="++", seed=rng)
    centres = centres.astype(np.float32)
    # ‖x − c‖² = ‖x‖² − 2 x·c + ‖c‖²: the nearest centre minimises the last two terms
    part = (centres * centres).sum(1)[None, :] - 2.0 * (desc @ centres.T)
    nearest = part.argmin(1)
    d2 = np.einsum("ij,ij->i", desc, desc) + part[np.arange(n), nearest]
    keep = np.sqrt(np.maximum(d2, 0.0) / dim) <= max_rms
    labels[keep] = nearest[keep]
    counts = np.bincount(labels[keep], minlength=k)
    labels[keep & (counts[np.maximum(labels, 0)] < 2)] = -1
    return labels


def bright_pixels(grey: np.ndarray, mask: np.ndarray, fraction: float) -> np.ndarray:
    """Bool over the mask's pixels (row-major): the top `fraction` of grey in each 4-connected
    component of the mask, at least its brightest pixel."""
    comp, ncomp = ndi.label(mask)
    labels = comp[mask]
    values = grey[mask]
    out = np.zeros(values.size, bool)
    for c in range(1, ncomp + 1):
        idx = np.nonzero(labels == c)[0]
        v = values[idx]
        thr = np.quantile(v, 1.0 - fraction) if fraction > 0 else v.max()
        out[idx[v >= min(thr, v.max())]] = True
    return out


def solve_with_groups(a: sp.csr_matrix, b: np.ndarray, k: int, solver: str = "amg", tol: float = 1e-7) -> np.ndarray:
    """x with a x = b, `a` SPD whose last k unknowns are the texture groups' nodes (dense rows).

    amg: classical (Ruge-Stuben) AMG from pyamg's parts, as Retinex's solver, with the k group nodes
    made coarse points on every level: classical strength (θ 0.25), RS splitting of the pixels
    (second pass), group nodes added as C, classical interpolation of the whole matrix, so a pixel
    interpolates from its group node too. As the preconditioner of CG to a relative residual `tol`:
    ~8 iterations on a photo. (pyamg's ruge_stuben_solver on the whole matrix coarsens badly round
    the dense rows, CG took 15-35 s; the pixel block's hierarchy with the group nodes carried by an
    identity block needed ~24 iterations, twice the time.) direct: SuperLU of the pixel block and
    the k x k Schur complement of the group nodes."""
    if solver not in SOLVERS:
        raise ValueError(f"solver must be one of {SOLVERS}, got {solver!r}")
    n = a.shape[0] - k
    if solver == "direct" or n < 64:
        if k == 0:
            return solve_spd(a, b, "direct")
        # SuperLU of the pixel block, the k group nodes by their Schur complement (k x k, dense):
        # factorising the whole matrix fills in along the dense rows.
        lu = spla.splu(sp.csc_matrix(a[:n, :n]))
        c = a[:n, n:].toarray()
        y = lu.solve(np.column_stack([b[:n], c]))
        schur = a[n:, n:].toarray() - c.T @ y[:, 1:]
        hubs = np.linalg.solve(schur, b[n:] - c.T @ y[:, 0])
        return np.concatenate([y[:, 0] - y[:, 1:] @ hubs, hubs])
    levels, op = [], sp.csr_matrix(a)
    while op.shape[0] - k > MAX_COARSE and len(levels) < MAX_LEVELS:
        strength = classical_strength_of_connection(op, theta=0.25)
        m = op.shape[0] - k
        pixels = rs_splitting(sp.csr_matrix(strength[:m, :m]), second_pass=True)
        if pixels.all() or not pixels.any():
            break
        level = MultilevelSolver.Level()
        level.A = op
        level.P = classical_interpolation(op, strength, np.concatenate([pixels, np.ones(k, pixels.dtype)]))
        level.R = level.P.T.tocsr()
        levels.append(level)
        op = sp.csr_matrix(level.R @ op @ level.P)   # C points keep their order: the group nodes stay last
    level = MultilevelSolver.Level()
    level.A = op
    ml = MultilevelSolver(levels + [level], coarse_solver="splu")
    change_smoothers(ml, ("gauss_seidel", {"sweep": "forward"}), ("gauss_seidel", {"sweep": "backward"}))
    x, info = ml.solve(b, tol=tol, accel="cg", maxiter=500, return_info=True)
    if info != 0:
        log.warning("zhao: CG stopped before a relative residual of %g (info %s)", tol, info)
    return x


@dataclass(frozen=True)
class Zhao:
    chroma_threshold: float = 0.01    # t on ‖ĉ_p − ĉ_q‖ (unit-RGB chromaticity)
    omega: float = 100.0              # ω: same-chromaticity neighbours share reflectance this strongly
    lambda_retinex: float = 1.0       # λ_l
    lambda_texture: float = 1.0       # λ_t, the non-local texture term
    lambda_absolute: float = 1000.0   # λ_a
    bright_fraction: float = 0.001    # brightest share of each mask component taken as white
    window: int = 3                   # texture descriptor: ĉ over window x window pixels
    n_groups: int = 32                # k-means centres
    group_rms: float = 0.02           # join a group when the descriptor's RMS distance is <= this
    sample: int = 5000                # descriptors the k-means is fitted on
    seed: int = 0
    floor: float = REFERENCE_FLOOR
    solver: str = "amg"
    tol: float = 1e-7                 # CG's relative residual (amg): max |Δ log R| ~1e-4 of the direct solve
    accepts_mask = True

    def __post_init__(self):
        for name in ("chroma_threshold", "omega", "lambda_retinex", "lambda_texture", "lambda_absolute",
                     "group_rms", "floor"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"Zhao: field {name!r} must be a finite number >= 0, got {v!r}")
        if self.lambda_absolute <= 0:
            raise ValueError("Zhao: field 'lambda_absolute' must be > 0 (it fixes the scale of the solve)")
        if not 0 <= self.bright_fraction < 1:
            raise ValueError(f"Zhao: field 'bright_fraction' must be in [0, 1), got {self.bright_fraction!r}")
        if self.solver not in SOLVERS:
            raise ValueError(f"Zhao: field 'solver' must be one of {SOLVERS}, got {self.solver!r}")
        if not (isinstance(self.window, int) and self.window >= 1 and self.window % 2 == 1):
            raise ValueError(f"Zhao: field 'window' must be a positive odd number of pixels, got {self.window!r}")
        for name in ("n_groups", "sample"):
            if not (isinstance(getattr(self, name), int) and getattr(self, name) >= 1):
                raise ValueError(f"Zhao: field {name!r} must be a positive integer, got {getattr(self, name)!r}")
        if not (np.isfinite(self.tol) and 0 < self.tol < 1):
            raise ValueError(f"Zhao: field 'tol' must be in (0, 1), got {self.tol!r}")

    def system(self, image: np.ndarray, mask: np.ndarray):
        """(i, a, b, k): log grey image over the mask's pixels (row-major) and the SPD system
        a x = b whose first i.size unknowns are the log shading and last k the texture groups'."""
        grey = np.maximum(image.mean(axis=-1), self.floor)
        i = np.log(grey[mask])
        n = i.size
        chroma = unit_chromaticity(image, self.floor)
        p, q = grid_pairs(mask)
        c = chroma[mask]
        omega = np.where(np.linalg.norm(c[q] - c[p], axis=1) <= self.chroma_threshold, self.omega, 0.0)
        # Retinex term per pair, (1 + ω)(s_q − s_p)² − 2ω g (s_q − s_p) + const with g = i_q − i_p:
        # the weighted grid Laplacian and its right-hand side, assembled as COO (duplicates summed).
        w = self.lambda_retinex * (1.0 + omega)
        wg = self.lambda_retinex * omega * (i[q] - i[p])
        bright = bright_pixels(grey, mask, self.bright_fraction)
        rows, cols, vals = [p, q, p, q], [p, q, q, p], [w, w, -w, -w]
        rows.append(np.nonzero(bright)[0])
        cols.append(rows[-1])
        vals.append(np.full(rows[-1].size, self.lambda_absolute))
        b = np.bincount(q, wg, n) - np.bincount(p, wg, n) + self.lambda_absolute * bright * i
        k = 0
        if self.lambda_texture > 0:
            labels = texture_groups(texture_descriptors(chroma, mask, self.window), self.n_groups,
                                    self.group_rms, self.sample, self.seed)
            members = np.nonzero(labels >= 0)[0]
            used, hub = np.unique(labels[members], return_inverse=True)
            k, m = used.size, members.size
            if k:
                # residual r_p − ρ_G = i_p − (s_p − σ_G) with σ_G = −ρ_G: a weighted graph Laplacian
                # between pixel p and its group's node n + G (an M-matrix, as AMG likes).
                lt = np.full(m, self.lambda_texture)
                rows += [members, n + hub, members, n + hub]
                cols += [members, n + hub, n + hub, members]
                vals += [lt, lt, -lt, -lt]
                b[members] += self.lambda_texture * i[members]
                b = np.concatenate([b, -np.bincount(hub, self.lambda_texture * i[members], k)])
            log.debug("zhao: %d px, %d in %d texture groups, %.0f%% of pairs same chromaticity",
                      n, m, k, 100.0 * float((omega > 0).mean()) if omega.size else 0.0)
        a = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n + k, n + k))
        return i, a, b, k

    def log_shading(self, image: np.ndarray, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(log grey image i, log shading s) over the mask's pixels, row-major."""
        t0 = time.perf_counter()
        i, a, b, k = self.system(image, mask)
        t1 = time.perf_counter()
        x = solve_with_groups(a, b, k, self.solver, self.tol)
        log.debug("zhao: system %.2f s, solve %.2f s", t1 - t0, time.perf_counter() - t1)
        return i, x[:i.size]

    def __call__(self, image: np.ndarray, mask=None):
        image = np.asarray(image, np.float64)
        if image.ndim != 3 or image.shape[-1] != 3:
            raise ValueError(f"Zhao: image must be HxWx3, got shape {image.shape}")
        mask = mask_or_all(image, mask)
        image = np.where(np.isfinite(image), np.maximum(image, 0.0), 0.0)
        grey_img = np.maximum(image.mean(axis=-1), self.floor)
        log_refl = np.zeros(mask.shape)
        if mask.any():
            i, s = self.log_shading(image, mask)
            log_refl[mask] = i - s
        return compose(image, grey_img, log_refl, mask)
