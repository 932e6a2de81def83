"""Bags: tote, shoulder bag, backpack and clutch, placed against the body of a posed mesh.

A bag is a box; it is put at its place (the hip for a shoulder bag or a tote, the back for a
backpack, the hand for a clutch) and slid away from the body until no skin is inside it or
closer than CLEARANCE_M (which also clears an arm hanging beside the hip). Straps are
ribbons along a path from the bag over the shoulder's top and back, pushed out of the
body surface with the same clearance. The hand is not posed to hold a clutch in this slice.
Sizes are chosen, typical of each kind.
"""

from __future__ import annotations

import numpy as np

from cloth_render.accessories.anatomy import Anatomy, surface_points
from cloth_render.accessories.mesh import ItemMesh, TriangleSurface, assemble, grid, prism, push_out
from cloth_render.garments.body import BodySurface

CLEARANCE_M = 0.006
STRAP_WIDTH_M = {"tote": 0.025, "shoulder_bag": 0.02, "backpack": 0.04}
# kind -> box (width along the body's side or back, height, depth off the body), metres
SIZES = {"tote": (0.36, 0.32, 0.12), "shoulder_bag": (0.26, 0.18, 0.08), "backpack": (0.30, 0.40, 0.14),
         "clutch": (0.24, 0.14, 0.03)}


def _box(centre, axes, half) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed box: axes (3, 3) rows = its width, height, depth directions."""
    c = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float)
    ring = lambda h: centre + (c[:, 0, None] * half[0]) * axes[0] + h * half[1] * axes[1] \
        + (c[:, 1, None] * half[2]) * axes[2]                             # noqa: E731
    return prism(ring(1.0), ring(-1.0), 3)


def _slide(centre, axes, half, aways, body: np.ndarray, steps: int = 80) -> np.ndarray:
    """The nearest of the box centres, moved along one of `aways` in 5 mm steps, where no body
    point is inside the box grown by the clearance (an arm beside the hip pushes a bag on)."""
    best = None
    centre = np.asarray(centre, np.float64)
    body = body[np.linalg.norm(body - centre, axis=1) < 0.8]
    lim = np.asarray(half) + CLEARANCE_M
    k = np.arange(steps)
    for away in aways:
        away = np.asarray(away, np.float64) / np.linalg.norm(away)
        # a point's box coordinates are linear in the step: local(k) = l0 - k d; it is inside
        # for the k where every |l0 - k d| < lim, an interval per point
        l0, d = (body - centre) @ axes.T, 0.005 * (axes @ away)
        with np.errstate(divide="ignore", invalid="ignore"):
            a, b = (l0 - lim) / d, (l0 + lim) / d
        lo = np.where(d != 0, np.minimum(a, b), np.where(np.abs(l0) < lim, -np.inf, np.inf)).max(axis=1)
        hi = np.where(d != 0, np.maximum(a, b), np.where(np.abs(l0) < lim, np.inf, -np.inf)).min(axis=1)
        covered = ((k[None, :] > lo[:, None]) & (k[None, :] < hi[:, None])).any(axis=0)
        free = np.flatnonzero(~covered)
        if len(free) and (best is None or free[0] < best[0]):
            best = (int(free[0]), centre + 0.005 * free[0] * away)
    if best is None:
        raise RuntimeError("no place for the bag within 40 cm of its start")
    return best[1]


def _ribbon(path: np.ndarray, width: float, surface: BodySurface) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    p = surface.push_out(path, CLEARANCE_M + 0.002, iterations=10)
    _, n = surface.signed_distance(p)
    t = np.gradient(p, axis=0)
    across = np.cross(t, n)
    across /= np.maximum(np.linalg.norm(across, axis=1, keepdims=True), 1e-12)
    # three rows across: a strap bent over the shoulder's curve keeps its middle off the skin too
    rows = np.stack([p + f * width * across for f in (-0.5, 0.0, 0.5)])
    return grid(surface.push_out(rows.reshape(-1, 3), CLEARANCE_M, iterations=6).reshape(rows.shape))


def _path(*points, n: int = 24) -> np.ndarray:
    """Points along the polyline through `points`, n per segment."""
    p = np.asarray(points, np.float64)
    t = np.linspace(0, 1, n, endpoint=False)[:, None]
    segs = [a + (b - a) * t for a, b in zip(p[:-1], p[1:])]
    return np.concatenate(segs + [p[-1:]])


def build_bag(kind: str, posed: np.ndarray, anatomy: Anatomy, side: str = "L",
              cloth: list[tuple[np.ndarray, np.ndarray]] = ()) -> ItemMesh:
    """cloth: the draped garments (vertices, faces), which the bag body slides clear of as it
    does of the skin (the straps are pushed out of the cloth by the caller, accessories/place.py)."""
    if kind not in SIZES:
        raise ValueError(f"bag {kind!r} is not one of {sorted(SIZES)}")
    v = np.asarray(posed, np.float64)
    sign = 1.0 if side == "L" else -1.0
    surface = BodySurface(v, anatomy.faces)
    skin = surface_points(v, anatomy.faces, np.arange(len(v)), level=3)   # on the faces, not just corners
    if len(cloth):
        skin = np.concatenate([skin] + [surface_points(cv, cf, np.arange(len(cv)), level=2) for cv, cf in cloth])
    half = 0.5 * np.array(SIZES[kind])
    sh_ids = np.flatnonzero([b in (f"clavicle.{side}", f"shoulder01.{side}", f"upperarm01.{side}") for b in anatomy.bone])
    shoulder = v[sh_ids[np.argmax(v[sh_ids, 2])]]
    hip_z = float(v[anatomy.of(f"thigh.{side}"), 2].max())
    pieces = []
    if kind in ("tote", "shoulder_bag"):
        axes = np.array([[0, 1.0, 0], [0, 0, 1.0], [sign, 0, 0]])       # flat against the side
        z = hip_z + (0.20 if kind == "tote" else 0.05)
        c = _slide([sign * 0.10, 0.0, z], axes, half,
                   [(sign, 0, 0), (sign, -0.6, 0), (sign, 0.6, 0), (sign, 0, -0.6)], skin)
        pieces.append(("body", _box(c, axes, half)))
        top = c + half[1] * axes[1]
        front, back = top - 0.7 * half[0] * axes[0], top + 0.7 * half[0] * axes[0]
        over = shoulder + np.array([-sign * 0.03, 0, 0.01])
        chest = np.array([sign * 0.10, -0.12, 0.5 * (over[2] + top[2])])
        blade = np.array([sign * 0.10, 0.12, 0.5 * (over[2] + top[2])])
        path = _path(front, chest, over + np.array([0, -0.05, 0]), over, over + np.array([0, 0.05, 0]), blade, back)
        pieces.append(("strap", _ribbon(path, STRAP_WIDTH_M[kind], surface)))
    elif kind == "backpack":
        axes = np.array([[1.0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]])         # on the back
        z = shoulder[2] - 0.05 - half[1]
        c = _slide([0.0, 0.0, z], axes, half, [(0, 1.0, 0)], skin)
        pieces.append(("body", _box(c, axes, half)))
        for s in (1.0, -1.0):
            sid = np.flatnonzero([b in (f"clavicle.{'L' if s > 0 else 'R'}", f"shoulder01.{'L' if s > 0 else 'R'}")
                                  for b in anatomy.bone])
            top_pt = v[sid[np.argmax(v[sid, 2])]] + np.array([-s * 0.03, 0, 0.01])
            path = _path(c + np.array([s * 0.08, -half[2], half[1]]), top_pt + np.array([0, 0.04, 0]), top_pt,
                         top_pt + np.array([0, -0.06, -0.05]), top_pt + np.array([s * 0.04, -0.06, -0.22]),
                         c + np.array([s * half[0], -half[2], -half[1]]))
            pieces.append(("strap", _ribbon(path, STRAP_WIDTH_M[kind], surface)))
    else:                                                                 # clutch, at the hand
        hand = v[anatomy.of(f"hand.{side}")]
        arm = v[anatomy.of(f"forearm.{side}")].mean(axis=0)
        along = hand.mean(axis=0) - arm
        along /= np.linalg.norm(along)
        fwd = np.array([0, -1.0, 0]) - along * along[1] * -1
        fwd /= np.linalg.norm(fwd)
        axes = np.array([np.cross(along, fwd), along, fwd])
        axes[0] /= np.linalg.norm(axes[0])
        c = _slide(hand.mean(axis=0), axes, half, [fwd, -fwd, axes[0], -axes[0]], skin)
        pieces.append(("body", _box(c, axes, half)))
    # exact to the triangles: the straps cross the shoulders' big faces
    return push_out(assemble("bag", kind, pieces), TriangleSurface(v, anatomy.faces), CLEARANCE_M, iterations=4)
