"""Body surface queries shared by placement and the quality gates (numpy + scipy, no bpy)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from cloth_render.scene.normals import vertex_normals


class BodySurface:
    """Approximate signed distance to a body: distance along the nearest vertex's normal.

    Exact enough a few millimetres off the skin for a dense body mesh (the gates and the
    start placement care about centimetres); negative inside.  Of the k nearest vertices the
    one with the most negative signed distance wins, so a point just inside a thin part
    (a finger, an ear) is not declared outside by a vertex on the far side.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, k: int = 4):
        self.v = np.asarray(vertices, np.float64)
        self.n = vertex_normals(self.v, faces)
        self.tree = cKDTree(self.v)
        self.k = k

    def signed_distance(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """-> (signed distance (P,), normal (P, 3) of the vertex that decided it)."""
        p = np.asarray(points, np.float64)
        dist, idx = self.tree.query(p, k=self.k)
        dots = np.einsum("pkc,pkc->pk", p[:, None, :] - self.v[idx], self.n[idx])
        # the nearest vertex decides unless a close neighbour says "inside"
        near = dist <= dist[:, :1] * 1.5 + 1e-4
        choice = np.where(near, dots, np.inf).argmin(axis=1)
        rows = np.arange(len(p))
        sd = dots[rows, choice]
        return sd, self.n[idx[rows, choice]]

    def push_out(self, points: np.ndarray, clearance: float, iterations: int = 8) -> np.ndarray:
        """Move points closer than `clearance` (or inside) out along the body normal."""
        p = np.array(points, np.float64)
        for _ in range(iterations):
            sd, n = self.signed_distance(p)
            bad = sd < clearance
            if not bad.any():
                break
            p[bad] += n[bad] * (clearance - sd[bad])[:, None]
        return p
