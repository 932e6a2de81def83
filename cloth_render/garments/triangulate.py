"""Panels -> triangle meshes with matching vertices along seams, UVs at physical scale.

Boundary edges are resampled by arc length; both edges of a seam get the same number of
segments, so seam vertex i on one side sews to vertex i (or n - i) on the other.  The
interior is a hexagonal lattice of spacing h (near-equilateral triangles, the shape cloth
solvers like), Delaunay-triangulated with the boundary: lattice points that would steal a
boundary segment (inside its diametral circle) are dropped first, so every outline segment
is a mesh edge (checked, not assumed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.path import Path
from scipy.spatial import Delaunay

from cloth_render.garments.flat import (
    GarmentError,
    GarmentFlat,
    Panel,
    resample_polyline,
)


@dataclass
class GarmentMesh:
    """All panels of one garment in one vertex array (panels are not welded)."""

    name: str
    flat_cm: np.ndarray          # (N, 2) flat coordinates, cm, each panel in its own pattern frame
    faces: np.ndarray            # (M, 3) int32, counter-clockwise in the flat
    vertex_panel: np.ndarray     # (N,) int32 panel index
    face_panel: np.ndarray       # (M,) int32 panel index
    seam_pairs: np.ndarray       # (K, 2) int32 vertex pairs sewn together
    seam_id: np.ndarray          # (K,) int32 index into seam_names
    seam_names: tuple[str, ...]
    panel_names: tuple[str, ...]
    corner_uv: np.ndarray | None = None  # (M, 3, 2) m; set when UVs are not per vertex (external)
    band: np.ndarray | None = None       # (N,) 1 on the panels' stiffened bands (Panel.bands), else 0

    @property
    def uv(self) -> np.ndarray:
        """(M, 3, 2) float32 per-corner UVs = flat coordinates in metres."""
        if self.corner_uv is not None:
            return self.corner_uv.astype(np.float32)
        return (self.flat_cm[self.faces] / 100.0).astype(np.float32)

    def edge_lengths_flat_m(self) -> tuple[np.ndarray, np.ndarray]:
        """Unique mesh edges (E, 2) and their flat (rest) lengths in metres."""
        e = unique_edges(self.faces)
        return e, np.linalg.norm(self.flat_cm[e[:, 0]] - self.flat_cm[e[:, 1]], axis=1) / 100.0


def unique_edges(faces: np.ndarray) -> np.ndarray:
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    return np.unique(np.sort(e, axis=1), axis=0)


def _segments_per_edge(flat: GarmentFlat, h: float) -> dict[tuple[str, str], int]:
    n: dict[tuple[str, str], int] = {}
    for p in flat.panels:
        for e in p.edges:
            n[(p.name, e.name)] = max(1, int(round(e.length() / h)))
    for s in flat.seams:
        la, lb = flat.edge(s.a, s.name).length(), flat.edge(s.b, s.name).length()
        n[s.a] = n[s.b] = max(1, int(round(0.5 * (la + lb) / h)))
    return n


def _point_segment_distance(pts: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(P,) distance of each point to the nearest of segments a[i]-b[i]."""
    ab = b - a
    t = np.einsum("psk,sk->ps", pts[:, None, :] - a[None], ab) / np.maximum((ab * ab).sum(1), 1e-12)
    t = np.clip(t, 0.0, 1.0)
    proj = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(pts[:, None, :] - proj, axis=2).min(axis=1)


def _hex_lattice(lo: np.ndarray, hi: np.ndarray, h: float) -> np.ndarray:
    dy = h * np.sqrt(3.0) / 2.0
    rows = []
    for i, y in enumerate(np.arange(lo[1], hi[1] + dy, dy)):
        xs = np.arange(lo[0] + (0.5 * h if i % 2 else 0.0), hi[0] + h, h)
        rows.append(np.stack([xs, np.full(len(xs), y)], axis=1))
    return np.concatenate(rows) if rows else np.zeros((0, 2))


def mesh_panel(panel: Panel, n_seg: dict[str, int], h: float, where: str
               ) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
    """-> (points (N, 2) cm, faces (M, 3), {edge name: boundary vertex ids start..end})."""
    boundary, edge_ids = [], {}
    start = 0
    for e in panel.edges:
        pts = resample_polyline(e.array(), n_seg[e.name])
        boundary.append(pts[:-1])
        edge_ids[e.name] = np.arange(start, start + len(pts))
        start += len(pts) - 1
    ring = np.concatenate(boundary)
    nb = len(ring)
    for k in edge_ids:  # the last edge ends on vertex 0
        edge_ids[k] = edge_ids[k] % nb
    a, b = ring, np.roll(ring, -1, axis=0)

    lat = _hex_lattice(ring.min(0), ring.max(0), h)
    inside = Path(np.vstack([ring, ring[:1]]), closed=True).contains_points(lat)
    lat = lat[inside]
    if len(lat):
        lat = lat[_point_segment_distance(lat, a, b) > 0.55 * h]
    if len(lat):  # keep boundary segments Delaunay: drop points inside their diametral circles
        mid, rad = 0.5 * (a + b), 0.5 * np.linalg.norm(b - a, axis=1)
        d = np.linalg.norm(lat[:, None, :] - mid[None], axis=2)
        lat = lat[(d > rad[None] * 1.02).all(axis=1)]
    pts = np.vstack([ring, lat])
    tri = Delaunay(pts).simplices
    cen = pts[tri].mean(axis=1)
    tri = tri[Path(np.vstack([ring, ring[:1]]), closed=True).contains_points(cen)]
    # orient counter-clockwise
    v0, v1, v2 = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    cross = (v1 - v0)[:, 0] * (v2 - v0)[:, 1] - (v1 - v0)[:, 1] * (v2 - v0)[:, 0]
    tri = np.where((cross < 0)[:, None], tri[:, [0, 2, 1]], tri)
    tri = tri[np.abs(cross) > 1e-9 * h * h]

    edges = set(map(tuple, unique_edges(tri)))
    missing = [i for i in range(nb) if tuple(sorted((i, (i + 1) % nb))) not in edges]
    if missing:
        raise GarmentError(f"{where}: triangulation lost {len(missing)} outline segment(s) near "
                           f"{tuple(ring[missing[0]].round(1))} cm; the outline is too sharp for h={h} cm")
    n_e = len(edges)
    if len(pts) - n_e + len(tri) != 1:
        raise GarmentError(f"{where}: triangulation is not a single disk (V-E+F = {len(pts) - n_e + len(tri)})")
    return pts, tri.astype(np.int32), edge_ids


def band_weights(panel: Panel, pts: np.ndarray, where: str) -> np.ndarray:
    """(N,) 1 for the panel's mesh points within a band's width of its edge (Panel.bands)."""
    w = np.zeros(len(pts))
    for name, width in panel.bands:
        try:
            e = panel.edge(name).array()
        except KeyError:
            raise GarmentError(f"{where}: band names missing edge {name!r}") from None
        w[_point_segment_distance(pts, e[:-1], e[1:]) <= width + 1e-6] = 1.0
    return w


def triangulate(flat: GarmentFlat, h_cm: float = 2.0) -> GarmentMesh:
    """Mesh every panel with target edge length h_cm and collect the seam vertex pairs."""
    n_seg = _segments_per_edge(flat, h_cm)
    all_pts, all_faces, vpanel, fpanel, band = [], [], [], [], []
    edge_vid: dict[tuple[str, str], np.ndarray] = {}
    offset = 0
    for pi, p in enumerate(flat.panels):
        where = f"garment {flat.name!r} panel {p.name!r}"
        pts, tri, eids = mesh_panel(p, {e.name: n_seg[(p.name, e.name)] for e in p.edges}, h_cm, where)
        band.append(band_weights(p, pts, where))
        all_pts.append(pts)
        all_faces.append(tri + offset)
        vpanel.append(np.full(len(pts), pi, np.int32))
        fpanel.append(np.full(len(tri), pi, np.int32))
        for k, ids in eids.items():
            edge_vid[(p.name, k)] = ids + offset
        offset += len(pts)
    pairs, sid = [], []
    for si, s in enumerate(flat.seams):
        ia, ib = edge_vid[s.a], edge_vid[s.b]
        if s.reverse:
            ib = ib[::-1]
        pairs.append(np.stack([ia, ib], axis=1))
        sid.append(np.full(len(ia), si, np.int32))
    if pairs:
        pairs_arr = np.concatenate(pairs).astype(np.int32)
        sid_arr = np.concatenate(sid)
        key = np.sort(pairs_arr, axis=1)
        _, first = np.unique(key, axis=0, return_index=True)
        keep = np.sort(first)
        keep = keep[pairs_arr[keep, 0] != pairs_arr[keep, 1]]
        pairs_arr, sid_arr = pairs_arr[keep], sid_arr[keep]
    else:
        pairs_arr, sid_arr = np.zeros((0, 2), np.int32), np.zeros(0, np.int32)
    return GarmentMesh(flat.name, np.vstack(all_pts), np.vstack(all_faces).astype(np.int32),
                       np.concatenate(vpanel), np.concatenate(fpanel), pairs_arr, sid_arr,
                       tuple(s.name for s in flat.seams), tuple(p.name for p in flat.panels),
                       band=np.concatenate(band))
