"""Item meshes: triangles with per-corner UVs in metres and a part label per face (numpy only).

Like the garments (docs/CONTRACTS.md), an item's UVs are distances on its surface in metres,
so a texture's repeat_cm means the same on a shoe as on a shirt; they are per face corner so a
closed tube can carry its seam (u runs 0..circumference) without splitting vertices.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from cloth_render.garments.body import BodySurface


@dataclass(frozen=True, eq=False)
class ItemMesh:
    kind: str                  # hair, shoe, bag, hat
    name: str                  # style or type, e.g. "long_wavy", "sneakers"
    vertices: np.ndarray       # (N, 3) float64, world frame (docs/CONTRACTS.md)
    faces: np.ndarray          # (F, 3) int32, counter-clockwise seen from outside
    uv: np.ndarray             # (F, 3, 2) float32, metres on the surface
    part: np.ndarray           # (F,) int16 index into parts
    parts: tuple[str, ...]     # part names (texture groups), e.g. ("upper", "sole")

    def part_faces(self, name: str) -> np.ndarray:
        return np.flatnonzero(self.part == self.parts.index(name))

    def moved(self, vertices: np.ndarray) -> "ItemMesh":
        return ItemMesh(self.kind, self.name, np.asarray(vertices, np.float64), self.faces, self.uv,
                        self.part, self.parts)


def grid(points: np.ndarray, wrap: bool = False, pole: bool = False, pole_end: bool = False
         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Triangulate a (nu, nv, 3) grid of points -> (vertices, faces, per-corner uv in metres).

    u runs around (wrap=True joins column nu-1 to column 0), v along; pole=True merges row
    v=0 into one vertex (a crown or a toe tip) so no zero-area triangles are made, pole_end the
    last row. UVs are arc
    lengths: u along each row, v along each column, measured on the points themselves.
    """
    p = np.asarray(points, np.float64)
    nu, nv = p.shape[:2]
    idx = np.arange(nu * nv).reshape(nu, nv)
    verts = p.reshape(-1, 3)
    # merged rows: every point of row 0 (and/or the last row) becomes one vertex at their mean
    merged = np.zeros((nu, nv), bool)
    merged[:, 0], merged[:, -1] = pole, pole_end
    keep = ~merged.ravel()
    new_id = np.full(nu * nv, -1)
    extra = [p[:, 0].mean(axis=0)] if pole else []
    new_id[keep] = len(extra) + np.arange(keep.sum())
    if pole:
        new_id[idx[:, 0]] = 0
    if pole_end:
        new_id[idx[:, -1]] = len(extra) + keep.sum()
    verts = np.concatenate([np.asarray(extra).reshape(-1, 3), verts[keep]]
                           + ([p[:, -1].mean(axis=0, keepdims=True)] if pole_end else []))
    idx = new_id[idx]
    closed = np.concatenate([p, p[:1]], axis=0) if wrap else p
    du = np.linalg.norm(np.diff(closed, axis=0), axis=2)          # (nu', nv)
    dv = np.linalg.norm(np.diff(p, axis=1), axis=2)               # (nu, nv-1)
    u = np.concatenate([np.zeros((1, nv)), np.cumsum(du, axis=0)], axis=0)   # (nu or nu + 1, nv)
    v = np.concatenate([np.zeros((nu, 1)), np.cumsum(dv, axis=1)], axis=1)
    v = np.concatenate([v, v[:1]], axis=0) if wrap else v
    cols = nu if wrap else nu - 1
    faces, uv = [], []
    for i in range(cols):
        i1 = (i + 1) % nu
        for j in range(nv - 1):
            a, b, c, d = idx[i, j], idx[i1, j], idx[i1, j + 1], idx[i, j + 1]
            ua, ub = (i, j), (i + 1, j)
            uc, ud = (i + 1, j + 1), (i, j + 1)
            for tri, corners in (((a, b, c), (ua, ub, uc)), ((a, c, d), (ua, uc, ud))):
                if len(set(tri)) < 3:
                    continue
                faces.append(tri)
                uv.append([(u[ci, cj], v[ci, cj]) for ci, cj in corners])
    return verts, np.asarray(faces, np.int32), np.asarray(uv, np.float32)


def assemble(kind: str, name: str, pieces: list[tuple[str, tuple[np.ndarray, np.ndarray, np.ndarray]]]) -> ItemMesh:
    """Join (part name, grid output) pieces into one ItemMesh; parts in first-seen order."""
    parts: list[str] = []
    vs, fs, uvs, labels = [], [], [], []
    n = 0
    for part, (v, f, uv) in pieces:
        used = np.unique(f)                    # a piece may share a vertex array with others
        remap = np.full(len(v), -1)
        remap[used] = np.arange(len(used))
        v, f = np.asarray(v)[used], remap[f]
        if part not in parts:
            parts.append(part)
        vs.append(v)
        fs.append(f + n)
        uvs.append(uv)
        labels.append(np.full(len(f), parts.index(part), np.int16))
        n += len(v)
    return ItemMesh(kind, name, np.concatenate(vs), np.concatenate(fs).astype(np.int32),
                    np.concatenate(uvs), np.concatenate(labels), tuple(parts))


def flip(piece: tuple[np.ndarray, np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The same piece with its faces wound the other way (outside <-> inside)."""
    v, f, uv = piece
    return v, f[:, ::-1].copy(), uv[:, ::-1].copy()


def outward(piece: tuple[np.ndarray, np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The piece wound so its normals point away from its centroid (closed, roughly convex pieces)."""
    v, f, _ = piece
    t = v[f]
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    return piece if float(np.einsum("fc,fc->", n, t.mean(axis=1) - v.mean(axis=0))) >= 0 else flip(piece)


def prism(top: np.ndarray, bottom: np.ndarray, levels: int = 2) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed solid between two rings of K points (top and bottom faces capped), outward."""
    t = np.linspace(0, 1, levels)[None, :, None]
    rows = np.asarray(top)[:, None] * (1 - t) + np.asarray(bottom)[:, None] * t       # (K, levels, 3)
    rows = np.concatenate([np.broadcast_to(np.mean(top, axis=0), (len(top), 1, 3)), rows,
                           np.broadcast_to(np.mean(bottom, axis=0), (len(top), 1, 3))], axis=1)
    return outward(grid(rows, wrap=True, pole=True, pole_end=True))


def sample_points(item: ItemMesh) -> np.ndarray:
    """Vertices, face centres and edge midpoints: what the clearance check tests."""
    t = item.vertices[item.faces]
    mids = 0.5 * (t + np.roll(t, 1, axis=1))
    return np.concatenate([item.vertices, t.mean(axis=1), mids.reshape(-1, 3)])


class TriangleSurface:
    """Signed distance to a triangle mesh, exact to its triangles (not to its vertices).

    BodySurface (the cloth gates) measures along the nearest vertex's normal, which is exact a
    few millimetres off a dense mesh; Anny's feet and hands have triangles centimetres across,
    where an item 4 mm off the middle of a face is 3 cm from every vertex. Here the candidates
    are the k triangles with the nearest centroids; the distance is to the closest of them
    (trimesh's point-triangle projection), signed by the normal of the tied closest face the
    point is most squarely in front of (an edge or corner is closest to several)."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, k: int = 16):
        self.tri = np.asarray(vertices, np.float64)[np.asarray(faces)]
        n = np.cross(self.tri[:, 1] - self.tri[:, 0], self.tri[:, 2] - self.tri[:, 0])
        self.normal = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-15)
        self.tree = cKDTree(self.tri.mean(axis=1))
        self.k = min(k, len(self.tri))

    def signed_distance(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        sd, normal, _, _ = self._nearest(np.asarray(points, np.float64))
        return sd, normal

    def _nearest(self, p: np.ndarray):
        """-> signed distance, the deciding face's normal, that face, the closest point on it."""
        from trimesh.triangles import closest_point

        _, cand = self.tree.query(p, k=self.k)
        cand = cand.reshape(len(p), -1)
        q = closest_point(self.tri[cand.ravel()], np.repeat(p, cand.shape[1], axis=0)).reshape(len(p), -1, 3)
        d = np.linalg.norm(q - p[:, None], axis=2)
        # a point nearest to an edge or corner is as near to every face there; of those, the
        # face the point lies most squarely in front of or behind decides the sign
        dots = np.einsum("pkc,pkc->pk", p[:, None] - q, self.normal[cand])
        tied = d <= d.min(axis=1, keepdims=True) + 1e-7
        best = np.where(tied, np.abs(dots), -1.0).argmax(axis=1)
        rows = np.arange(len(p))
        face = cand[rows, best]
        side = dots[rows, best]
        dist = d[rows, best]
        return np.where(side < 0, -dist, dist), self.normal[face], face, q[rows, best]


class ClothSurface(TriangleSurface):
    """TriangleSurface of an open sheet (a draped garment): inside only squarely behind the cloth.

    A closed surface has an inside everywhere; a garment has one only behind its faces. Hair
    above a neckline, or a hand below a cuff, is closest to the cloth's open edge, and the
    normal there says nothing about which side it is on: such points count as outside. A point
    whose closest point on the sheet is on a boundary edge (an edge of one face) is outside.

    body: the surface the cloth lies on. A simulated sheet can fold over on itself (a collar,
    a hem turned up), and behind such a turned face is the outside. With a body, a point counts
    as inside only if it is also nearer the body than the cloth point closest to it: between
    the cloth and the body."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray, k: int = 16, body=None):
        super().__init__(vertices, faces, k)
        self.body = body
        f = np.asarray(faces)
        self.faces = f
        edges = np.sort(np.concatenate([f[:, [1, 2]], f[:, [2, 0]], f[:, [0, 1]]]), axis=1)
        uniq, count = np.unique(edges, axis=0, return_counts=True)
        self.n_vertices = int(f.max()) + 1 if len(f) else 0
        border = uniq[count == 1]
        self.border_edge = np.sort(border[:, 0].astype(np.int64) * self.n_vertices + border[:, 1])
        self.border_vertex = np.zeros(self.n_vertices, bool)
        self.border_vertex[border.ravel()] = True

    def signed_distance(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        p = np.asarray(points, np.float64)
        sd, normal, face, q = self._nearest(p)
        inside = np.flatnonzero(sd < 0)
        if len(inside):
            out = self._on_border(face[inside], q[inside])
            if self.body is not None:
                out |= self.body.signed_distance(p[inside])[0] >= self.body.signed_distance(q[inside])[0]
            sd[inside] = np.where(out, -sd[inside], sd[inside])
        return sd, normal

    def _on_border(self, face: np.ndarray, q: np.ndarray, eps: float = 1e-6) -> np.ndarray:
        """Whether q (on the face) lies on one of the sheet's boundary edges or border corners."""
        from trimesh.triangles import points_to_barycentric

        bary = points_to_barycentric(self.tri[face], q)
        corner = self.faces[face]
        out = np.zeros(len(face), bool)
        for i in range(3):          # barycentric i ~ 0: q is on the edge opposite corner i
            on = bary[:, i] < eps
            j, k = corner[:, (i + 1) % 3], corner[:, (i + 2) % 3]
            edge = np.minimum(j, k).astype(np.int64) * self.n_vertices + np.maximum(j, k)
            out |= on & np.isin(edge, self.border_edge)
        # q at a corner (two barycentrics ~ 0) that is on the border
        at = (bary > 1 - eps)
        out |= (at & self.border_vertex[corner]).any(axis=1)
        return out


def clearance(item: ItemMesh, surface: "BodySurface | TriangleSurface") -> float:
    """Smallest signed distance from the item to the surface, m (negative: inside the body).

    The same signed distance the cloth gates use (garments/gates.py), on vertices, face centres
    and edge midpoints, so a triangle spanning a thin body part is caught by its midpoints."""
    sd, _ = surface.signed_distance(sample_points(item))
    return float(sd.min())


def push_out(item: ItemMesh, surface: BodySurface, clearance_m: float, reach_m: float = np.inf,
             iterations: int = 8, along: "BodySurface | TriangleSurface | None" = None) -> ItemMesh:
    """Move the item's vertices that are closer than clearance_m to a surface out along its normal.

    reach_m: only points whose nearest surface vertex is within this distance move, so a
    surface that covers part of the body (a draped garment) pushes the hair lying on it and
    not the hair on the far side of the head. This is how long hair is laid over a draped
    garment: hair built on the body, then push_out(hair, ClothSurface(garment), gap, 0.05, along=body).

    along: push along this surface's normal instead of the surface's own. A garment's normal
    at a fold, a sleeve or a collar can point anywhere; the body's points away from the body,
    which is the way out of every layer that lies on it, so an item is never pushed into the
    skin on its way out of the cloth. Each step then moves by at least 1 mm (the two normals
    can be far apart) and several steps may be needed."""
    def direction(q, n):
        return n if along is None else along.signed_distance(q)[1]
    floor = 0.0 if along is None else 0.001
    p = np.array(item.vertices, np.float64)
    # only moved points can become bad, so each step re-measures just the points it moved
    active = np.flatnonzero(surface.tree.query(p)[0] <= reach_m)
    for _ in range(iterations):
        if not len(active):
            break
        sd, n = surface.signed_distance(p[active])
        bad = sd < clearance_m
        if not bad.any():
            break
        moved = active[bad]
        p[moved] += direction(p[moved], n[bad]) * np.maximum(clearance_m - sd[bad], floor)[:, None]
        active = moved[surface.tree.query(p[moved])[0] <= reach_m]
    # a face bridging a thin part (a forearm under a strap) can dip in between its corners:
    # its corners move out by the deficit at its centre or edge midpoints
    f = item.faces
    faces = np.arange(len(f))       # then only the faces with a corner that moved
    for _ in range(iterations if len(f) else 0):
        if not len(faces):
            break
        t = p[f[faces]]
        samples = np.concatenate([t.mean(axis=1), 0.5 * (t + np.roll(t, 1, axis=1)).reshape(-1, 3)])
        owner = np.concatenate([faces, np.repeat(faces, 3)])
        sd, n = surface.signed_distance(samples)
        bad = (sd < 0.5 * clearance_m) & (surface.tree.query(samples)[0] <= reach_m)
        if not bad.any():
            break
        push, count = np.zeros_like(p), np.zeros(len(p))
        corners = f[owner[bad]].ravel()
        step = direction(samples[bad], n[bad]) * np.maximum(clearance_m - sd[bad], floor)[:, None]
        np.add.at(push, corners, np.repeat(step, 3, axis=0))
        np.add.at(count, corners, 1.0)
        p += push / np.maximum(count, 1.0)[:, None]
        faces = np.flatnonzero((count > 0)[f].any(axis=1))
    return item.moved(p)


def rigid_frame(rest: np.ndarray, posed: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares rotation R and translation t with posed ~ rest @ R.T + t (Kabsch).

    A head or a foot is carried by one bone, so its vertices move almost rigidly: an item
    built on the rest body is carried onto the posed one by this transform."""
    a, b = np.asarray(rest, np.float64), np.asarray(posed, np.float64)
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    u, _, vt = np.linalg.svd((a - ca).T @ (b - cb))
    d = np.sign(np.linalg.det(vt.T @ u.T))
    r = vt.T @ np.diag([1.0, 1.0, d]) @ u.T
    return r, cb - ca @ r.T
