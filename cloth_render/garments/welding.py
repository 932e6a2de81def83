"""Sewn panels -> one closed cloth (pure numpy/scipy).

Blender's sewing springs are only as stiff as the cloth, so a seam under load stays open by
about one edge's stretch.  The drape therefore sews once (gravity off, rest pose), then
merges every sewn vertex pair into one vertex and simulates the pose on the welded mesh:
a welded seam cannot open.  The welded mesh needs a rest shape for Blender; the flat pattern
is no longer one (the panels are joined), so `relax_rest` finds 3D positions whose edge
lengths are the flat lengths, starting from the sewn shape.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from cloth_render.garments.triangulate import unique_edges


@dataclass(frozen=True)
class WeldMap:
    new_id: np.ndarray   # (N,) welded vertex of every unwelded vertex
    faces: np.ndarray    # (M, 3) int32 faces on welded vertices
    n_welded: int

    def merge(self, x: np.ndarray) -> np.ndarray:
        """(N, 3) unwelded positions -> (W, 3) welded positions (mean of merged vertices)."""
        sums = np.zeros((self.n_welded, x.shape[1]))
        np.add.at(sums, self.new_id, x)
        return sums / np.bincount(self.new_id, minlength=self.n_welded)[:, None]

    def split(self, xw: np.ndarray) -> np.ndarray:
        """(W, 3) welded positions -> (N, 3), every merged vertex at its welded position."""
        return xw[self.new_id]


def weld_map(n_vertices: int, faces: np.ndarray, pairs: np.ndarray) -> WeldMap:
    """Vertices joined by sew pairs (transitively) become one; ids keep first-seen order."""
    n = int(n_vertices)
    if len(pairs):
        g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
        k, label = connected_components(g, directed=False)
    else:
        k, label = n, np.arange(n)
    _, first = np.unique(label, return_index=True)
    remap = np.empty(k, np.int64)
    remap[np.argsort(first)] = np.arange(k)
    new_id = remap[label]
    return WeldMap(new_id, new_id[np.asarray(faces)].astype(np.int32), int(k))


def flat_edge_lengths(wm: WeldMap, faces: np.ndarray, rest: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique welded edges (E, 2) and their flat lengths.

    An edge along a seam exists once on each side; the two flat lengths differ by the seam
    tolerance at most, and the welded edge gets their mean.
    """
    e = unique_edges(np.asarray(faces))
    length = np.linalg.norm(rest[e[:, 0]] - rest[e[:, 1]], axis=1)
    we = np.sort(wm.new_id[e], axis=1)
    keep = we[:, 0] != we[:, 1]
    we, length = we[keep], length[keep]
    uniq, inv = np.unique(we, axis=0, return_inverse=True)
    inv = inv.ravel()
    mean = np.bincount(inv, weights=length, minlength=len(uniq)) / np.bincount(inv, minlength=len(uniq))
    return uniq, mean


def relax_rest(x: np.ndarray, edges: np.ndarray, lengths: np.ndarray, iterations: int = 60,
               omega: float = 1.5, stretch_only: bool = False) -> np.ndarray:
    """Move vertices so edge lengths approach `lengths` (Jacobi edge projections, no forces).

    Starting from the sewn shape, which already has flat lengths away from the seams, this
    only irons out the stretch the sewing springs left next to the seams.  stretch_only:
    shorten over-long edges but leave short ones (folds and wrinkles stay).
    """
    x = np.array(x, np.float64)
    if stretch_only:
        omega = min(omega, 1.0)  # over-relaxing would overshoot into compression, never undone
    a, b = edges[:, 0], edges[:, 1]
    count = np.bincount(edges.ravel(), minlength=len(x)).astype(np.float64)[:, None]
    count = np.maximum(count, 1.0)
    for _ in range(iterations):
        d = x[b] - x[a]
        ln = np.maximum(np.linalg.norm(d, axis=1), 1e-12)
        excess = ln - lengths
        if stretch_only:
            excess = np.maximum(excess, 0.0)
        corr = (0.5 * excess / ln)[:, None] * d
        acc = np.zeros_like(x)
        np.add.at(acc, a, corr)
        np.add.at(acc, b, -corr)
        x += omega * acc / count
    return x
