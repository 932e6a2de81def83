"""Tape measurements and tube axes of a body in the rest (A-) pose, from its mesh only.

Garments are graded to the body they are draped on (made to measure), so templates need
girths and landmark heights.  Everything is read off horizontal cuts of the mesh: a cut's
contour splits into connected parts (torso, arms, legs); a girth is the perimeter of the
convex hull of a part, which is what a tape around that part measures.  Works for any
human-like mesh standing on z = 0, facing -Y, arms away from the torso (A-pose).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import ConvexHull


@dataclass(frozen=True)
class Tube:
    """A limb axis in metres: `top` (shoulder / hip side) -> `mid` (elbow / knee) -> `bottom`."""

    top: tuple[float, float, float]
    bottom: tuple[float, float, float]
    mid: tuple[float, float, float]

    def points(self) -> np.ndarray:
        return np.array([self.top, self.mid, self.bottom], dtype=np.float64)

    def length(self) -> float:
        return float(np.linalg.norm(np.diff(self.points(), axis=0), axis=1).sum())

    def at(self, s: float, blend: float = 0.08) -> tuple[np.ndarray, np.ndarray]:
        """Point and unit downward direction at arc length s (m) from the top; extrapolates.

        Within `blend` of the elbow / knee the axis follows a quadratic Bezier between the
        two segments, so tubes wrapped round it do not kink or twist there.
        """
        p = self.points()
        l1 = float(np.linalg.norm(p[1] - p[0]))
        d1 = (p[1] - p[0]) / l1
        d2 = (p[2] - p[1]) / np.linalg.norm(p[2] - p[1])
        b = min(blend, 0.5 * l1, 0.5 * float(np.linalg.norm(p[2] - p[1])))
        if s <= l1 - b:
            return p[0] + d1 * s, d1
        if s >= l1 + b:
            return p[1] + d2 * (s - l1), d2
        q0, q1, q2 = p[1] - d1 * b, p[1], p[1] + d2 * b
        t = (s - (l1 - b)) / (2 * b)
        point = (1 - t) ** 2 * q0 + 2 * t * (1 - t) * q1 + t ** 2 * q2
        tangent = (1 - t) * (q1 - q0) + t * (q2 - q1)
        return point, tangent / np.linalg.norm(tangent)


@dataclass(frozen=True)
class BodyMeasurements:
    """Heights in metres above the floor, girths in centimetres."""

    height: float
    crotch_z: float
    hip_z: float
    waist_z: float
    chest_z: float
    armpit_z: float
    shoulder_z: float
    neck_z: float
    knee_z: float
    ankle_z: float
    hip_cm: float
    waist_cm: float
    chest_cm: float
    neck_cm: float
    thigh_cm: float
    knee_cm: float
    ankle_cm: float
    upper_arm_cm: float
    arm_root_cm: float           # round the arm just below the shoulder (deltoid), 10 % down the arm
    wrist_cm: float
    shoulder_half_width: float   # metres, centre to shoulder point
    neck_half_width: float       # metres
    arm_l: Tube
    arm_r: Tube
    leg_l: Tube
    leg_r: Tube

    def to_dict(self) -> dict:
        return asdict(self)

    def inflated(self, d: float) -> "BodyMeasurements":
        """The body grown by `d` metres along its normals, to first order: every girth + 2 pi d,
        shoulders, neck and shoulder/neck widths out by d, the crotch d lower.

        Simulated cloth rests a collision distance off the skin; patterns drafted for the
        body inflated by that distance keep their ease over the skin.
        """
        girths = {f.name: getattr(self, f.name) + 2.0 * np.pi * d * 100.0 for f in fields(self)
                  if f.name.endswith("_cm")}
        return replace(self, **girths, shoulder_z=self.shoulder_z + d, neck_z=self.neck_z + d,
                       crotch_z=self.crotch_z - d, shoulder_half_width=self.shoulder_half_width + d,
                       neck_half_width=self.neck_half_width + d)




def girth_cm(pts: np.ndarray) -> float:
    """Tape length around 2D (or xy of 3D) points: the convex hull perimeter, in cm."""
    if len(pts) < 3:
        return 0.0
    try:
        hull = ConvexHull(pts[:, :2])
    except Exception:  # collinear points: no area, no tape
        return 0.0
    return float(hull.area) * 100.0  # in 2D ConvexHull.area is the perimeter


class Slicer:
    """Exact horizontal cuts of a triangle mesh, split into connected contours."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        self.v = np.asarray(vertices, dtype=np.float64)
        f = np.asarray(faces, dtype=np.int64)
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        self.edges, inv = np.unique(e, axis=0, return_inverse=True)
        self.face_edges = inv.reshape(3, -1).T  # (F, 3) edge ids of each face

    def parts(self, z: float) -> list[np.ndarray]:
        """Contour points of the cut at height z, one (P, 3) array per connected part."""
        return self.parts_of(self.v[:, 2], z)

    def parts_plane(self, origin: np.ndarray, normal: np.ndarray) -> list[np.ndarray]:
        """Parts of the cut by the plane through `origin` with unit `normal` (limb sections)."""
        return self.parts_of((self.v - origin) @ normal, 0.0)

    def parts_of(self, field: np.ndarray, level: float) -> list[np.ndarray]:
        """Connected parts of the level set {field = level} of a per-vertex scalar field."""
        za, zb = field[self.edges[:, 0]], field[self.edges[:, 1]]
        cross = (za - level) * (zb - level) < 0
        if not cross.any():
            return []
        fe = self.face_edges
        hit = cross[fe]
        tri = np.nonzero(hit.sum(1) == 2)[0]
        if len(tri) == 0:
            return []
        pair = np.sort(np.where(hit[tri], fe[tri], -1), axis=1)[:, 1:]  # the two crossing edges
        ids = np.nonzero(cross)[0]
        local = -np.ones(len(self.edges), np.int64)
        local[ids] = np.arange(len(ids))
        a, b = local[pair[:, 0]], local[pair[:, 1]]
        g = coo_matrix((np.ones(len(a)), (a, b)), shape=(len(ids), len(ids)))
        n, lab = connected_components(g, directed=False)
        e = self.edges[ids]
        t = ((level - za[ids]) / (zb[ids] - za[ids]))[:, None]
        p = self.v[e[:, 0]] * (1 - t) + self.v[e[:, 1]] * t
        return [p[lab == k] for k in range(n)]

    def part_at(self, z: float, x: float) -> np.ndarray:
        """The part whose x-range holds x (the torso for x = 0), else an empty array."""
        best = None
        for p in self.parts(z):
            if p[:, 0].min() <= x <= p[:, 0].max():
                if best is None or len(p) > len(best):
                    best = p
        return best if best is not None else np.zeros((0, 3))


def _line_fit(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    c = pts.mean(axis=0)
    d = np.linalg.svd(pts - c)[2][0]
    return c, d / np.linalg.norm(d)


def measure_body(vertices: np.ndarray, faces: np.ndarray) -> BodyMeasurements:
    sl = Slicer(vertices, faces)
    v = sl.v
    height = float(v[:, 2].max())
    zs = np.arange(0.03, height - 0.02, 0.01)
    torso = [sl.part_at(z, 0.0) for z in zs]
    girths = np.array([girth_cm(p) for p in torso])
    width = np.array([np.ptp(p[:, 0]) if len(p) else 0.0 for p in torso])
    n_parts = np.array([len(sl.parts(z)) for z in zs])

    gap = np.nonzero((girths == 0) & (zs < 0.6 * height))[0]
    if len(gap) == 0:
        raise ValueError("measure_body: no gap between the legs below mid-height (not a standing body?)")
    crotch_z = float(zs[gap.max()]) + 0.005
    joined = np.nonzero((zs > crotch_z + 0.15) & (zs < 0.9 * height) & (n_parts == 1))[0]
    if len(joined) == 0:
        raise ValueError("measure_body: the arms never join the torso (not an A-pose body?)")
    armpit_z = float(zs[joined.min()]) - 0.005

    def best(lo: float, hi: float, pick) -> int:
        idx = np.nonzero((zs >= lo) & (zs <= hi))[0]
        return int(idx[pick(girths[idx])])

    i_hip = best(crotch_z + 0.03, crotch_z + 0.22, np.argmax)
    i_waist = best(zs[i_hip] + 0.08, armpit_z - 0.08, np.argmin)
    chest_z = armpit_z - 0.03
    i_chest = int(np.argmin(np.abs(zs - chest_z)))
    band = np.nonzero((zs > armpit_z + 0.06) & (zs < height - 0.1))[0]
    i_neck = int(band[np.argmin(width[band])])
    base = band[(width[band] < 1.8 * width[i_neck]) & (band <= i_neck)]
    neck_z = float(zs[base.min()])

    arms: dict[str, Tube] = {}
    for side, sign in (("l", 1.0), ("r", -1.0)):
        def arm_centres(lo: float, hi: float) -> np.ndarray:
            return np.array([p.mean(axis=0) for z in np.arange(lo, hi, 0.01) for p in sl.parts(z)
                             if (sign * p[:, 0]).min() > 0.02 and len(p) >= 6])
        upper = arm_centres(armpit_z - 0.08 * height, armpit_z - 0.01)
        c, d = _line_fit(upper)
        if d[2] < 0:
            d = -d  # up the arm
        joint = c + d * (armpit_z + 0.05 - c[2]) / d[2]
        near = v[np.linalg.norm(v[:, :2] - joint[:2], axis=1) < 0.04]
        # the shoulder end stays on the fitted axis: a tube round it must enclose the arm
        top_z = min(near[:, 2].max() - 0.045, joint[2] + 0.04)
        top = c + d * (top_z - c[2]) / d[2]
        tip = v[np.argmax(sign * v[:, 0])]
        lower = arm_centres(tip[2] + 0.06 * height, armpit_z - 0.1 * height)
        elbow = top - d * 0.19 * height  # upper arm ~ 0.19 of stature
        cl, dl = _line_fit(np.vstack([lower, elbow[None]]))
        if np.dot(dl, top - elbow) < 0:
            dl = -dl
        wrist = elbow - dl * (float(np.dot(elbow - tip, dl)) - 0.105 * height)
        arms[side] = Tube(tuple(map(float, top)), tuple(map(float, wrist)), tuple(map(float, elbow)))
    shoulder_half_width = abs(arms["l"].top[0])
    shoulder_z = arms["l"].top[2] + 0.045

    legs: dict[str, Tube] = {}
    ankle_z = 0.08
    knee_z = ankle_z + 0.52 * (crotch_z - ankle_z)
    for side, sign in (("l", 1.0), ("r", -1.0)):
        cents = [p.mean(axis=0) for z in np.arange(ankle_z, crotch_z - 0.03, 0.02)
                 for p in sl.parts(z) if (sign * p[:, 0]).min() > 0.0 and abs(p[:, 0].mean()) < 0.3]
        c, d = _line_fit(np.array(cents))
        if d[2] < 0:
            d = -d
        top = c + d * (crotch_z + 0.03 - c[2]) / d[2]
        bot = c + d * (ankle_z - c[2]) / d[2]
        legs[side] = Tube(tuple(map(float, top)), tuple(map(float, bot)), tuple(map(float, 0.5 * (top + bot))))

    def leg_girth(z: float) -> float:
        t = (z - legs["l"].bottom[2]) / (legs["l"].top[2] - legs["l"].bottom[2])
        x = legs["l"].bottom[0] + t * (legs["l"].top[0] - legs["l"].bottom[0])
        return girth_cm(sl.part_at(z, x))

    def arm_girth(t: float, r_max: float = 0.12) -> float:
        c, axis = arms["l"].at(t * arms["l"].length())
        return girth_cm(limb_section(sl, c, axis, r_max)[1])

    neck = torso[i_neck]
    return BodyMeasurements(
        height=height, crotch_z=crotch_z, hip_z=float(zs[i_hip]), waist_z=float(zs[i_waist]),
        chest_z=chest_z, armpit_z=armpit_z, shoulder_z=shoulder_z, neck_z=neck_z, knee_z=knee_z,
        ankle_z=ankle_z, hip_cm=float(girths[i_hip]), waist_cm=float(girths[i_waist]),
        chest_cm=float(girths[i_chest]), neck_cm=girth_cm(neck), thigh_cm=leg_girth(crotch_z - 0.04),
        knee_cm=leg_girth(knee_z), ankle_cm=leg_girth(ankle_z + 0.04), upper_arm_cm=arm_girth(0.25),
        arm_root_cm=arm_girth(0.1, 0.09),
        wrist_cm=arm_girth(0.97), shoulder_half_width=shoulder_half_width,
        neck_half_width=0.5 * float(np.ptp(neck[:, 0])), arm_l=arms["l"], arm_r=arms["r"],
        leg_l=legs["l"], leg_r=legs["r"])


def limb_section(sl: Slicer, centre: np.ndarray, axis: np.ndarray, r_max: float = 0.12
                 ) -> tuple[np.ndarray, np.ndarray]:
    """The cut of a limb perpendicular to its axis at `centre`.

    -> (points (P, 3) of the part nearest the axis, the same in 2D plane coordinates (P, 2)).
    Where the cut also runs through the torso (near the shoulder or hip) the part is
    limited to `r_max` around the axis.
    """
    axis = axis / np.linalg.norm(axis)
    parts = sl.parts_plane(centre, axis)
    if not parts:
        return np.zeros((0, 3)), np.zeros((0, 2))
    best = min(parts, key=lambda p: np.linalg.norm(p - centre, axis=1).min())
    best = best[np.linalg.norm(best - centre, axis=1) < r_max]
    e1 = np.cross(axis, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    rel = best - centre
    return best, np.stack([rel @ e1, rel @ e2], axis=1)
