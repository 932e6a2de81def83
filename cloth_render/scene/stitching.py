"""Where thread shows on a sewn garment: distances on the flats to its seams and open edges.

Real garments show their construction in the albedo: a line of thread a few mm beside every
seam (topstitching) and a hem stitch 1-2 cm in from every open edge. A draped garment
(docs/CONTRACTS.md: welded vertices, per-corner flat UVs in metres) already says where its
seams are: a welded edge whose two faces disagree on the UVs of its ends joins two panels,
and an edge with one face is a hem, cuff, neckline or front opening. `distances` gives each
face corner its distance on its own panel's flat to the nearest seam and to the nearest open
edge. The renderer interpolates them across each triangle (exact for straight seams, since a
distance to a line is linear in position) and draws thread where a distance equals the
stitch offset (cloth_render/blender/materials.py), so a line 1 mm wide sits exactly on a
2 cm cloth mesh. Pure numpy/scipy; compose.build_scene applies it per garment.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

# UVs closer than this (metres) are the same point of a flat: welded panels keep their own UVs
UV_TOL = 1e-6
# corners x segments per distance block: bounds the temporary arrays (~50 MB)
BLOCK = 2_000_000
# the distance given where a panel has no seam (or no open edge): no thread anywhere near
FAR = 10.0


def _edges(faces: np.ndarray):
    """Every face edge as (face, corner k, vertex a, vertex b) with a = f[k], b = f[k+1]."""
    f = np.asarray(faces, np.int64)
    m = len(f)
    face = np.tile(np.arange(m), 3)
    k = np.repeat(np.arange(3), m)
    a = f[face, k]
    b = f[face, (k + 1) % 3]
    return face, k, a, b


def classify(faces: np.ndarray, uv: np.ndarray, face_panel: np.ndarray | None = None
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per face edge (3M, in _edges order): is it open (one face), a seam (two faces of
    different panels, or whose UVs differ), and each face's panel (connected through edges
    that are neither). face_panel, when known, tells panels apart whose flats touch at the
    seam with equal coordinates (mirrored trouser legs at the centre front, a lapel facing
    cut from its front's outline); without it those seams are missed."""
    uv = np.asarray(uv, np.float64)
    face, k, a, b = _edges(faces)
    m = len(faces)
    key = np.sort(np.stack([a, b], 1), axis=1)
    _, inv, count = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    open_edge = count[inv] == 1
    seam = np.zeros(len(face), bool)
    # edges with exactly two faces: compare the UVs both faces give to each end
    two = np.flatnonzero(count[inv] == 2)
    order = two[np.argsort(inv[two], kind="stable")]
    p, q = order[0::2], order[1::2]
    uv_a_p, uv_b_p = uv[face[p], k[p]], uv[face[p], (k[p] + 1) % 3]
    # q's corner holding p's vertex a: its own start if it runs a -> b, else its end
    same_dir = a[q] == a[p]
    uv_a_q = np.where(same_dir[:, None], uv[face[q], k[q]], uv[face[q], (k[q] + 1) % 3])
    uv_b_q = np.where(same_dir[:, None], uv[face[q], (k[q] + 1) % 3], uv[face[q], k[q]])
    differ = (np.abs(uv_a_p - uv_a_q).max(1) > UV_TOL) | (np.abs(uv_b_p - uv_b_q).max(1) > UV_TOL)
    if face_panel is not None:
        fp = np.asarray(face_panel)
        differ |= fp[face[p]] != fp[face[q]]
    seam[p], seam[q] = differ, differ
    # edges shared by 3+ faces (non-manifold) count as seams: thread there is harmless
    seam |= count[inv] > 2
    joined = ~differ
    adj = coo_matrix((np.ones(int(joined.sum())), (face[p][joined], face[q][joined])), shape=(m, m))
    _, panel = connected_components(adj, directed=False)
    return open_edge, seam, panel


def _segment_distance(points: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from each point (n, 2) to the nearest of the segments a[i]-b[i] (s, 2)."""
    out = np.full(len(points), np.inf)
    if not len(a):
        return out
    d = b - a
    dd = np.maximum((d * d).sum(1), 1e-18)
    step = max(1, BLOCK // len(a))
    for s in range(0, len(points), step):
        p = points[s:s + step, None, :]
        t = np.clip(((p - a) * d).sum(-1) / dd, 0.0, 1.0)
        near = a + t[..., None] * d
        out[s:s + step] = np.sqrt(((p - near) ** 2).sum(-1)).min(1)
    return out


def distances(faces: np.ndarray, uv: np.ndarray, face_panel: np.ndarray | None = None,
              details: np.ndarray | None = None) -> np.ndarray:
    """(M, 3, 2) float32: per face corner, the distance (metres, on its panel's flat) to the
    nearest seam [..., 0] and to the nearest open edge [..., 1]; FAR where the panel has none.
    details: (K, 5) [panel, u0, v0, u1, v1] lines stitched like seams (pockets, plackets:
    garments/details.py); their panel numbers are face_panel's, so they need it."""
    uv = np.asarray(uv, np.float64)
    m = len(faces)
    out = np.full((m, 3, 2), np.inf)
    if not m:
        return np.minimum(out, FAR).astype(np.float32)
    open_edge, seam, panel = classify(faces, uv, face_panel)
    face, k, _, _ = _edges(faces)
    start, end = uv[face, k], uv[face, (k + 1) % 3]
    for pid in np.unique(panel):
        in_panel = panel == pid
        corners = uv[in_panel].reshape(-1, 2)
        mine = in_panel[face]
        for j, kind in enumerate((seam, open_edge)):
            sel = mine & kind
            a, b = start[sel], end[sel]
            if j == 0 and details is not None and face_panel is not None and len(details):
                fp = np.asarray(face_panel)[in_panel][0]
                extra = np.asarray(details, np.float64)[np.asarray(details)[:, 0] == fp]
                a, b = np.vstack([a, extra[:, 1:3]]), np.vstack([b, extra[:, 3:5]])
            out[in_panel, :, j] = _segment_distance(corners, a, b).reshape(-1, 3)
    return np.minimum(out, FAR).astype(np.float32)
