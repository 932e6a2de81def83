"""Cloth thickness for the render: a draped sheet -> a closed shell of the fabric's thickness.

The simulation's cloth is a zero-thickness sheet, so hems, cuffs and open fronts render
paper-thin. `thicken` offsets the sheet by +-t/2 along its vertex normals (outer and inner
side) and closes every open edge with a rim of quads. The rim gets its own vertices, so its
smooth normals do not bend the shading of the sides next to it. UVs and panel groups are
copied (the rim takes the UVs of its edge), so a texture continues round an edge, and the
renderer's materials stay diffuse: image = albedo x shading still holds exactly.
Pure numpy (no Blender); compose.build_scene applies it per garment.
"""

from __future__ import annotations

import numpy as np

from cloth_render.scene.normals import vertex_normals


def boundary_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Directed edges used by one face only, as (K, 2) vertex pairs in their face's order,
    and (K, 2) (face, corner) of each edge's start."""
    f = np.asarray(faces, np.int64)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    corner = np.concatenate([np.stack([np.arange(len(f)), np.full(len(f), k)], 1) for k in range(3)])
    key = np.sort(e, axis=1)
    _, inv, count = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    once = count[inv.ravel()] == 1
    return e[once], corner[once]


def thicken(vertices: np.ndarray, faces: np.ndarray, uv: np.ndarray, material_index: np.ndarray,
            thickness_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(vertices, faces, per-corner uv, material index) of the shell; unchanged if thickness is 0.
    uv may carry more per-corner channels than two (M, 3, C): each is copied like the UVs."""
    v = np.asarray(vertices, np.float64)
    f = np.asarray(faces, np.int64)
    uv = np.asarray(uv, np.float32)
    mi = np.asarray(material_index, np.int32)
    if thickness_m <= 0 or not len(f):
        return v.astype(np.float32), f.astype(np.int32), uv, mi
    n = len(v)
    off = 0.5 * thickness_m * vertex_normals(v, f)
    outer, inner = v + off, v - off
    edges, corner = boundary_edges(f)
    # rim vertices: an outer and an inner copy of every vertex on an open edge
    rim_ids, rim_of = np.unique(edges.ravel(), return_inverse=True)
    rim_of = rim_of.reshape(-1, 2)
    base = 2 * n
    ro, ri = base + rim_of, base + len(rim_ids) + rim_of          # (K, 2): copies of a, b
    verts = np.vstack([outer, inner, outer[rim_ids], inner[rim_ids]])
    # the rim faces away from its sheet: (a_o, a_i, b_o), (b_o, a_i, b_i) for a face left of a->b
    rim = np.concatenate([np.stack([ro[:, 0], ri[:, 0], ro[:, 1]], 1), np.stack([ro[:, 1], ri[:, 0], ri[:, 1]], 1)])
    fi, ci = corner[:, 0], corner[:, 1]
    uv_a, uv_b = uv[fi, ci], uv[fi, (ci + 1) % 3]
    rim_uv = np.concatenate([np.stack([uv_a, uv_a, uv_b], 1), np.stack([uv_b, uv_a, uv_b], 1)])
    all_f = np.vstack([f, f[:, ::-1] + n, rim])
    all_uv = np.concatenate([uv, uv[:, ::-1], rim_uv]).astype(np.float32)
    all_mi = np.concatenate([mi, mi, mi[fi], mi[fi]]).astype(np.int32)
    return verts.astype(np.float32), all_f.astype(np.int32), all_uv, all_mi
