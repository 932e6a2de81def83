"""The part of the body a garment can touch: the collider the cloth simulation is given.

Blender's cloth tests every cloth vertex against a BVH of the whole collision mesh and, the body
being animated, rebuilds that BVH every frame. A skirt never meets the head or the hands, a top
never meets the feet, but their triangles cost the same. The body is cut to the triangles that
come within `margin_m` of where the cloth is expected during the motion; the gates still judge
the result against the whole body.

Where the cloth will be is estimated by letting every cloth vertex ride with its nearest body
vertex (the displacement of that vertex since the rest frame): a sleeve follows the forearm, a
hem the thigh, so a hand that swings onto a hip is kept because the hip's cloth is near it at the
frame where it arrives.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def near_cloth(body_frames: np.ndarray, body_faces: np.ndarray, cloth: np.ndarray,
               margin_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(T, V, 3) body frames, (F, 3) faces, (N, 3) cloth at frame 0 -> the body frames and faces
    restricted to triangles with a vertex within margin_m of the riding cloth at some frame
    (vertices renumbered; unchanged when margin_m <= 0)."""
    frames = np.asarray(body_frames, np.float32)
    faces = np.asarray(body_faces, np.int64)
    if margin_m <= 0:
        return frames, faces
    rest = frames[0].astype(np.float64)
    cloth = np.asarray(cloth, np.float64)
    _, nearest = cKDTree(rest).query(cloth)
    keep = np.zeros(len(rest), bool)
    for t in range(len(frames)):
        body_t = frames[t].astype(np.float64)
        riding = cloth + (body_t[nearest] - rest[nearest])
        d, _ = cKDTree(riding).query(body_t, distance_upper_bound=margin_m)
        keep |= np.isfinite(d)
    kept_faces = faces[keep[faces].any(axis=1)]
    used = np.unique(kept_faces)
    new_id = np.full(len(rest), -1, np.int64)
    new_id[used] = np.arange(len(used))
    return frames[:, used], new_id[kept_faces]
