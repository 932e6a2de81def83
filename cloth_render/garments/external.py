"""External garments (CLO3D / Marvelous Designer exports as OBJ, glTF/GLB or PLY), validated.

The file must hold a triangle mesh (quads are split on load) with UVs, in metres, Z-up,
dressed on an A-pose body in the project's world frame (feet on z = 0, facing -Y).  Its
rest shape is the mesh as exported (no flats): the simulation keeps its edge lengths.
UVs may be in any unit: one global factor brings them to metres (median 3D/UV edge
ratio), so texture repeats are physical; UVs that are not a flattening of the surface
(ratios spread over more than `MAX_UV_SPREAD`) are rejected.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cloth_render.garments.triangulate import GarmentMesh

SUFFIXES = (".obj", ".gltf", ".glb", ".ply")
MIN_EXTENT_M, MAX_EXTENT_M = 0.15, 2.5
MAX_UV_SPREAD = 4.0
MAX_VERTICES = 100_000


class ExternalGarmentError(ValueError):
    pass


@dataclass
class ExternalGarment:
    name: str
    path: str
    vertices: np.ndarray     # (N, 3) welded by position
    mesh: GarmentMesh        # faces over welded vertices, corner_uv in metres
    panel_group: np.ndarray  # (M,) int32
    uv_scale: float          # factor applied to the file's UVs


def load_external(path: str | Path, name: str = "") -> ExternalGarment:
    import trimesh

    path = Path(path)
    who = f"external garment {name or path.stem!r} ({path})"

    def fail(why: str):
        raise ExternalGarmentError(f"{who}: {why}")

    if path.suffix.lower() not in SUFFIXES:
        fail(f"unsupported file type {path.suffix!r} (use {', '.join(SUFFIXES)})")
    if not path.is_file():
        fail("file not found")
    try:
        loaded = trimesh.load(str(path), process=False, force="mesh")
    except Exception as exc:  # trimesh raises many types on malformed files
        fail(f"cannot read: {exc}")
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        fail("no triangle faces (a point cloud or an empty file)")
    v = np.asarray(loaded.vertices, np.float64)
    f = np.asarray(loaded.faces, np.int64)
    if len(v) > MAX_VERTICES:
        fail(f"{len(v)} vertices (max {MAX_VERTICES}); decimate it first")
    if not np.isfinite(v).all():
        fail("non-finite vertex positions")
    uv = getattr(loaded.visual, "uv", None)
    if uv is None or len(uv) != len(v):
        fail("no UV coordinates (export with UVs: they carry the fabric's print)")
    uv = np.asarray(uv, np.float64)
    if not np.isfinite(uv).all():
        fail("non-finite UV coordinates")
    extent = float(np.ptp(v, axis=0).max())
    if not MIN_EXTENT_M <= extent <= MAX_EXTENT_M:
        fail(f"largest extent {extent:.3g} (expected {MIN_EXTENT_M}-{MAX_EXTENT_M} m: is it in metres?)")
    if v[:, 2].min() < -0.05:
        fail(f"reaches z = {v[:, 2].min():.2f} m, below the floor (Z-up, feet on z = 0 expected)")
    area = np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1) / 2
    if (area < 1e-10).mean() > 0.01:
        fail(f"{int((area < 1e-10).sum())} degenerate (zero-area) triangles")
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    l3 = np.linalg.norm(v[e[:, 0]] - v[e[:, 1]], axis=1)
    luv = np.linalg.norm(uv[e[:, 0]] - uv[e[:, 1]], axis=1)
    ok = (l3 > 1e-6) & (luv > 1e-9)
    if ok.sum() < 3:
        fail("UVs are all collapsed to a point")
    ratio = l3[ok] / luv[ok]
    lo, hi = np.percentile(ratio, [10, 90])
    if hi / lo > MAX_UV_SPREAD:
        fail(f"UVs are not a flattening of the surface (3D/UV edge ratio spans {lo:.3g}-{hi:.3g})")
    uv_scale = float(np.median(ratio))

    # weld vertices split at UV seams: the cloth must be one connected sheet
    key = np.round(v / 1e-6).astype(np.int64)
    _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
    inv = inv.ravel()
    welded = v[first]
    faces = inv[f].astype(np.int32)
    corner_uv = (uv[f] * uv_scale).astype(np.float32)
    flat_cm = np.zeros((len(welded), 2))
    flat_cm[inv] = uv * uv_scale * 100.0
    mesh = GarmentMesh(name or path.stem, flat_cm, faces, np.zeros(len(welded), np.int32),
                       np.zeros(len(faces), np.int32), np.zeros((0, 2), np.int32), np.zeros(0, np.int32),
                       (), ("mesh",), corner_uv=corner_uv)
    return ExternalGarment(name or path.stem, str(path), welded, mesh, np.zeros(len(faces), np.int32), uv_scale)
