"""Start positions of the cloth: each panel wrapped around a tube of the body.

A panel row y sits at a height (torso) or an arc length down a limb axis (arms, legs); its
column x runs around the tube's elliptical cross-section by arc length from the panel's
angle.  The ellipse is the body's cut plus a clearance, widened when the panel is wider
than its share of the body (a flared skirt starts as a cone, not crumpled).  Rows above
`fold_above` fold over towards the tube's centre plane, so shoulder seams start nearly
closed.  Whatever still ends up closer than the clearance is pushed out along the body's
normal.  Rest lengths come from the flat, so this distortion only sets the start.
"""

from __future__ import annotations

import numpy as np

from cloth_render.garments.body import BodySurface
from cloth_render.garments.flat import GarmentFlat, Placement
from cloth_render.garments.measure import BodyMeasurements, Slicer, Tube, girth_cm, limb_section
from cloth_render.garments.triangulate import GarmentMesh

ARMS = ("arm_l", "arm_r")
LEGS = ("leg_l", "leg_r")


def _panel_width_m(flat_cm: np.ndarray, y: np.ndarray, bin_cm: float = 2.0) -> np.ndarray:
    """Width (m) of the panel around each row y, from its own vertices."""
    b = np.floor(flat_cm[:, 1] / bin_cm).astype(int)
    keys = np.unique(b)
    w = np.array([np.ptp(flat_cm[b == k, 0]) for k in keys])
    return np.interp(y, (keys + 0.5) * bin_cm, w) / 100.0


def _ellipse_phi(ax: float, ay: float, phi_c: float, s: np.ndarray) -> np.ndarray:
    """Angles reached by walking arc length s (m) from phi_c on the ellipse (ax, ay)."""
    off = np.linspace(-np.pi, np.pi, 721)
    phi = phi_c + off
    speed = np.hypot(ax * np.cos(phi), ay * np.sin(phi))
    arc = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(off))])
    arc -= np.interp(0.0, off, arc)
    return phi_c + np.interp(s, arc, off)


SMOOTH_M = 0.04  # cross-sections vary smoothly over this length of the tube


def _smooth(levels: np.ndarray, values: np.ndarray, window: float = SMOOTH_M) -> np.ndarray:
    """Mean of values within +-window along the tube (rows may be unevenly spaced)."""
    near = np.abs(levels[:, None] - levels[None, :]) <= window
    v = values.reshape(len(levels), -1)
    return ((near @ v) / near.sum(1, keepdims=True)).reshape(values.shape)


def _smooth_envelope(levels: np.ndarray, values: np.ndarray, window: float = SMOOTH_M) -> np.ndarray:
    """Running max then running mean: never tighter than the body nearby, no jumps row to row."""
    near = np.abs(levels[:, None] - levels[None, :]) <= window
    peak = np.where(near, values[None, :], -np.inf).max(axis=1)
    return _smooth(levels, peak, window)


def _perimeter(ax: float, ay: float) -> float:
    h = ((ax - ay) / (ax + ay)) ** 2
    return float(np.pi * (ax + ay) * (1 + 3 * h / (10 + np.sqrt(4 - 3 * h))))  # Ramanujan


class TubeSections:
    """Cached elliptical cross-sections (centre, axes, half-axes) of the body's tubes."""

    def __init__(self, body: BodyMeasurements, slicer: Slicer):
        self.body, self.sl = body, slicer
        self.cache: dict[tuple, tuple] = {}
        self.core = 0.07 * body.height  # parts reaching this close to x = 0 are torso or legs

    def torso(self, z: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
        key = ("torso", round(z, 2))
        if key not in self.cache:
            zq = min(max(key[1], 0.1), self.body.neck_z + 0.03)
            parts = [p for p in self.sl.parts(zq) if np.abs(p[:, 0]).min() < self.core]
            if zq < self.body.crotch_z:
                # below the crotch the tube is the hull of both legs: parted legs (A-pose) keep
                # their calves farther than `core` from the centre, and a tube that lost them
                # shrank to a point, so a maxi skirt's lower rows started 20x stretched
                parts += [self.sl.part_at(zq, self.leg_axis_x(n, zq)) for n in LEGS]
            pts = np.concatenate(parts) if parts else np.zeros((1, 3))
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            c = np.array([0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), z])
            self.cache[key] = (c, np.array([1.0, 0, 0]), np.array([0, -1.0, 0]),
                               0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]))
        c, es, ef, a1, a2 = self.cache[key]
        return np.array([c[0], c[1], z]), es, ef, a1, a2

    def leg_axis_x(self, name: str, z: float) -> float:
        """x of a leg's axis at height z (the leg tube's line, extended)."""
        tube = getattr(self.body, name)
        top, bot = np.array(tube.top), np.array(tube.bottom)
        return float(bot[0] + (z - bot[2]) / (top[2] - bot[2]) * (top[0] - bot[0]))

    def leg(self, name: str, z: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
        """A trouser leg's tube at height z: the leg below the crotch, that half of the hips above."""
        key = (name, round(z, 2))
        if key not in self.cache:
            b, tube = self.body, getattr(self.body, name)
            sign = 1.0 if name.endswith("l") else -1.0
            zq = min(max(key[1], 0.1), b.waist_z + 0.15)
            if zq < b.crotch_z + 0.01:
                pts = self.sl.part_at(zq, self.leg_axis_x(name, zq))
            else:
                pts = self.sl.part_at(zq, 0.0)
                pts = np.vstack([pts[sign * pts[:, 0] >= 0], [[0.0, p[1], zq] for p in pts[:1]]])
            if len(pts) < 3:
                pts = np.array([[sign * 0.1, 0.0, zq], [sign * 0.02, 0.0, zq], [sign * 0.06, 0.05, zq],
                                [sign * 0.06, -0.05, zq]])
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            c = np.array([0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), z])
            self.cache[key] = (c, np.array([1.0, 0, 0]), np.array([0, -1.0, 0]),
                               0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1]), girth_cm(pts) / 100.0)
        return self.cache[key]

    def limb(self, name: str, s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float]:
        tube: Tube = getattr(self.body, name)
        key = (name, round(s, 2))
        if key not in self.cache:
            c, d = tube.at(key[1])
            u = -d
            ef = np.array([0.0, -1.0, 0.0]) - u * (-u[1])
            ef /= np.linalg.norm(ef)
            es = np.cross(u, ef)
            pts, _ = limb_section(self.sl, c, u, 0.09 if name.startswith("arm") else 0.14)
            if len(pts) >= 6:
                rel = np.stack([(pts - c) @ es, (pts - c) @ ef], axis=1)
                a1, a2 = (float(a) for a in np.abs(rel).max(axis=0))
                girth = girth_cm(rel) / 100.0
            else:
                girth = (self.body.upper_arm_cm if name.startswith("arm") else self.body.thigh_cm) / 100.0
                a1 = a2 = girth / (2 * np.pi)
            self.cache[key] = (c, es, ef, a1, a2, girth)
        return self.cache[key]


def _place_panel(xy: np.ndarray, pl: Placement, body: BodyMeasurements, sec: TubeSections,
                 clearance: float, close_limbs: bool = False) -> np.ndarray:
    y_fold = np.minimum(xy[:, 1], pl.fold_above) if pl.fold_above is not None else xy[:, 1]
    width = _panel_width_m(xy, y_fold)
    share = pl.span_deg / 360.0
    out = np.zeros((len(xy), 3))
    if pl.anchor == "torso" or pl.anchor in LEGS:
        level = float(getattr(body, pl.level))
        rows = level + (y_fold - pl.y_ref) / 100.0
        get = sec.torso if pl.anchor == "torso" else (lambda z: sec.leg(pl.anchor, z))
    elif pl.anchor in ARMS:
        rows = (pl.y_ref - y_fold) / 100.0  # arc length down the arm from its top
        get = lambda s: sec.limb(pl.anchor, s)  # noqa: E731
    else:
        raise ValueError(f"unknown placement anchor {pl.anchor!r} (torso, {', '.join(ARMS + LEGS)})")
    phi_c = np.radians(pl.phi_deg)
    rows_q = np.round(rows, 3)
    levels = np.unique(rows_q)
    sections = [get(float(r)) for r in levels]
    a1 = _smooth_envelope(levels, np.array([sc[3] for sc in sections]) + clearance)
    a2 = _smooth_envelope(levels, np.array([sc[4] for sc in sections]) + clearance)
    w = np.array([width[rows_q == r].max() for r in levels]) / share
    perimeter = np.array([_perimeter(x, y) for x, y in zip(a1, a2)])
    if pl.anchor in ARMS + LEGS and close_limbs:
        # A sleeve or trouser leg narrower than the tube round its limb (a cuff or hem round the
        # wrist or ankle: the tube is the bounding ellipse of the sections nearby plus the
        # clearance) starts on a smaller tube so that it closes round the limb, down to the
        # limb's girth plus half the clearance: wrapped on the full tube its hem corners start
        # 6-13 cm apart, the sewing springs close the seam from the top down and can leave its
        # hem end last, 1-3 cm open. Not the first start: on every draw it moved which outfits
        # fail more than how many; it is the drape's last retry (docs/garments.md "Sleeves
        # started open at the cuff").
        inner = _smooth_envelope(levels, np.array([sc[5] for sc in sections])) + np.pi * clearance
        ratio = np.maximum(w, inner) / perimeter
        k = np.maximum(ratio, _smooth(levels, ratio))   # smooth, and no row wrapped over itself
    else:
        k = _smooth_envelope(levels, np.maximum(1.0, w / perimeter))
    centres = _smooth(levels, np.array([sc[0] for sc in sections]))
    for i, r in enumerate(levels):
        m = rows_q == r
        _, es, ef = sections[i][:3]
        phi = _ellipse_phi(a1[i] * k[i], a2[i] * k[i], phi_c, (xy[m, 0] - pl.x_centre) / 100.0)
        base = centres[i] if pl.anchor in ARMS else np.array([centres[i][0], centres[i][1], r])
        out[m] = base + np.outer(a1[i] * k[i] * np.sin(phi), es) + np.outer(a2[i] * k[i] * np.cos(phi), ef)
    if pl.fold_above is not None:
        extra = np.maximum(xy[:, 1] - pl.fold_above, 0.0) / 100.0
        up = np.array([0, 0, 1.0])
        facing = np.array([np.sin(phi_c), -np.cos(phi_c), 0.0])
        centre = sec.torso(float(getattr(body, pl.level)))[0]
        room = np.maximum((out - centre) @ facing - 0.01, 0.0)
        inward = np.minimum(extra, room)
        out += -np.outer(inward, facing) + np.outer(extra - inward, up)
    return out


def place(mesh: GarmentMesh, flat: GarmentFlat, body: BodyMeasurements, slicer: Slicer,
          surface: BodySurface, clearance: float = 0.02, layer_gap: float = 0.012,
          sections: TubeSections | None = None, close_limbs: bool = False) -> np.ndarray:
    """(N, 3) start positions in metres for every vertex of `mesh` (close_limbs: sleeves and
    trouser legs wrapped closed round their limb, _place_panel)."""
    sec = sections or TubeSections(body, slicer)
    out = np.zeros((len(mesh.flat_cm), 3))
    for pi, panel in enumerate(flat.panels):
        m = mesh.vertex_panel == pi
        clear = clearance + layer_gap * (panel.placement.layer + panel.facing)
        out[m] = _place_panel(mesh.flat_cm[m], panel.placement, body, sec, clear, close_limbs)
    layer = np.array([flat.panels[i].placement.layer + flat.panels[i].facing for i in mesh.vertex_panel])
    for lv in np.unique(layer):
        m = layer == lv
        out[m] = surface.push_out(out[m], 0.5 * clearance + layer_gap * lv)
    return out
