"""Shared pattern pieces for tops and dresses: bodice front/back, set-in sleeves, their seams.

Conventions (see flat.py): every outline is counter-clockwise seen from outside; x = 0 is
the centre front (centre back on the back panel, where +x is the wearer's right); y = 0 is
the hem.  The wearer's left (+X) is the front's +x side and the back's -x side, so every
seam below pairs an edge with its counterpart with reverse=True.

Sleeves are one piece with an underarm seam.  The left sleeve's cap top (x = 0) faces the
top of the arm; its -x half sews to the front armhole.  The cap height is solved so each
half of the cap is as long as its armhole (plus `cap_ease`), which the seam check demands.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cloth_render.garments.flat import (
    Edge,
    GarmentFlat,
    Panel,
    Placement,
    Seam,
    curve,
    mirror_panel,
    polyline_length,
)
from cloth_render.garments.measure import BodyMeasurements

NECK_BASE_CM = 1.5


@dataclass(frozen=True)
class BodiceShape:
    """Half-widths (cm) at heights (cm above the hem) from the hem to the underarm."""

    profile: tuple[tuple[float, float], ...]  # (y, half width), hem first, underarm last
    shoulder_y: float
    shoulder_x: float
    neck_y: float
    neck_x: float
    front_neck_depth: float
    back_neck_depth: float
    hem_z: float                              # metres, where y = 0 hangs at the start


def shape_for(m: BodyMeasurements, hem_z: float, chest_ease: float, armhole_drop: float,
              neck_ease: float, front_neck_depth: float, shoulder_ext: float = 0.0,
              waist_ease: float | None = None, hip_ease: float | None = None, hem_flare: float = 0.0,
              extra_length: float = 2.0) -> BodiceShape:
    """A bodice graded to the body, from `hem_z` (m) to the shoulders.

    waist_ease / hip_ease shape the side seam at the body's waist and hip (dresses, fitted
    tops); None keeps the side straight at the larger of chest and hip girth (boxy tops).
    """
    cm = 100.0
    underarm_y = (m.armpit_z - hem_z) * cm - armhole_drop + extra_length
    shoulder_y = (m.shoulder_z - hem_z) * cm + extra_length
    chest_hw = (m.chest_cm + chest_ease) / 4.0
    prof = []
    hip_hw = (m.hip_cm + (hip_ease if hip_ease is not None else chest_ease)) / 4.0
    if waist_ease is None:
        hw = max(chest_hw, hip_hw if hem_z < m.waist_z else chest_hw)
        prof = [(0.0, hw + hem_flare), (underarm_y, chest_hw)]
    else:
        waist_hw = min((m.waist_cm + waist_ease) / 4.0, chest_hw)
        for z, hwz in ((hem_z, None), (m.hip_z, hip_hw), (m.waist_z, waist_hw)):
            y = (z - hem_z) * cm
            if hwz is None:
                continue
            if 0.0 < y < underarm_y - 5.0:
                prof.append((y, hwz))
        hem_hw = (hip_hw if hem_z <= m.hip_z else (waist_hw if hem_z >= m.waist_z else 0.5 * (hip_hw + waist_hw)))
        prof = [(0.0, hem_hw + hem_flare)] + prof + [(underarm_y, chest_hw)]
    # The neck point sits at the base of the neck, NECK_BASE_CM out from the mid-neck width
    # (neck_half_width is measured where the neck is narrowest; a neckline that small rides
    # up the neck and hangs the garment from the throat).
    return BodiceShape(tuple(prof), shoulder_y, m.shoulder_half_width * cm + 1.0 + shoulder_ext,
                       shoulder_y + max(1.5, (m.neck_z - m.shoulder_z) * cm + 0.5),
                       m.neck_half_width * cm + NECK_BASE_CM + neck_ease, front_neck_depth, 2.0, hem_z)


def _right_half(s: BodiceShape, neck_depth: float) -> list[Edge]:
    """Edges of the +x half from the hem centre round to the neck centre (counter-clockwise)."""
    hem_hw = s.profile[0][1]
    side = tuple((hw, y) for y, hw in s.profile)
    if len(side) > 2:
        side = curve(list(side), 4 * len(side))
    ux, uy = s.profile[-1][1], s.profile[-1][0]
    # the armhole scoops in below the shoulder point (across-chest narrower than the shoulders)
    dy = s.shoulder_y - uy
    armhole = curve([(ux, uy), (s.shoulder_x - 1.5, uy + 0.12 * dy), (s.shoulder_x - 1.5, uy + 0.6 * dy),
                     (s.shoulder_x, s.shoulder_y)], 10)
    neck = curve([(s.neck_x, s.neck_y), (0.8 * s.neck_x, s.neck_y - 0.8 * neck_depth),
                  (0.0, s.neck_y - neck_depth)], 8)
    return [Edge("hem_r", ((0.0, 0.0), (hem_hw, 0.0))), Edge("side_r", side), Edge("armhole_r", armhole),
            Edge("shoulder_r", ((s.shoulder_x, s.shoulder_y), (s.neck_x, s.neck_y))), Edge("neck_r", neck)]


def _mirror_edges(edges: list[Edge], suffix_from: str = "_r", suffix_to: str = "_l") -> list[Edge]:
    out = []
    for e in reversed(edges):
        out.append(Edge(e.name.replace(suffix_from, suffix_to), tuple((-x, y) for x, y in reversed(e.points))))
    return out


def _join(a: Edge, b: Edge, name: str) -> Edge:
    """One edge from two consecutive edges (hem halves, neck halves)."""
    return Edge(name, a.points + b.points[1:])


def torso_place(s: BodiceShape, phi: float) -> Placement:
    """Half the torso from angle phi (0 front, 180 back), shoulder rows at the shoulders; rows
    above 3 cm under the shoulder point fold over it, so shoulder seams start nearly closed."""
    return Placement("torso", phi, 0.0, s.shoulder_y, "shoulder_z", 180.0, s.shoulder_y - 3.0)


def bodice_panels(s: BodiceShape, open_front: bool = False) -> list[Panel]:
    """front (or front_left + front_right when open) and back, placed round the torso."""
    panels = []
    for name, depth, phi in (("front", s.front_neck_depth, 0.0), ("back", s.back_neck_depth, 180.0)):
        right = _right_half(s, depth)
        left = _mirror_edges(right)
        if name == "front" and open_front:
            # two halves with free centre-front edges (an open jacket); +x is the wearer's left
            top = right[-1].points[-1]
            panels.append(Panel("front_left", tuple(right + [Edge("centre_r", (top, (0.0, 0.0)))]),
                                torso_place(s, 0.0)))
            panels.append(Panel("front_right", tuple([Edge("centre_l", ((0.0, 0.0), top))] + left),
                                torso_place(s, 0.0)))
            continue
        edges = [_join(left[-1], right[0], "hem")] + right[1:-1] + [_join(right[-1], left[0], "neck")] + left[1:-1]
        panels.append(Panel(name, tuple(edges), torso_place(s, phi)))
    return panels


def sleeve_panels(m: BodyMeasurements, s: BodiceShape, length_frac: float, ease_cm: float,
                  cuff_ease_cm: float, cap_ease: float = 0.02) -> list[Panel]:
    """Left and right set-in sleeves for the bodice's armholes."""
    armhole = polyline_length(np.array(_right_half(s, s.front_neck_depth)[2].points))
    target = armhole * (1.0 + cap_ease)
    # at least round the deltoid just below the cap: a sleeve drafted on the biceps alone
    # pinches the top of the arm (and a wider sleeve has the lower cap an A-pose arm wants)
    width = min(max(m.upper_arm_cm + ease_cm, m.arm_root_cm + 0.5 * ease_cm), 2.0 * 0.93 * target)
    arm_cm = m.arm_l.length() * 100.0
    length = max(8.0, length_frac * arm_cm)
    # the cuff: between the biceps and the wrist girth, by how far down the arm it ends
    t = min(1.0, length / arm_cm)
    cuff = min(width, (1 - t) * (m.upper_arm_cm + ease_cm) + t * (m.wrist_cm + cuff_ease_cm))

    def cap(h: float) -> tuple:
        return curve([(-width / 2, 0.0), (-0.3 * width, 0.45 * h), (-0.12 * width, 0.92 * h), (0.0, h)], 10)

    lo, hi = 0.0, 60.0
    for _ in range(60):  # the cap height whose half-length matches the armhole
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if polyline_length(np.array(cap(mid))) < target else (lo, mid)
    h = 0.5 * (lo + hi)
    body = max(length - h, 4.0)  # a cap with at least a band of sleeve below it
    half = [(x, y + body) for x, y in cap(h)]                   # underarm (-x) up to the top
    edges = (Edge("cuff", ((-cuff / 2, 0.0), (cuff / 2, 0.0))),
             Edge("under_b", ((cuff / 2, 0.0), (width / 2, body))),
             Edge("cap_back", tuple((-x, y) for x, y in half)),   # +x half, up to the top
             Edge("cap_front", tuple(reversed(half))),            # top down to the -x underarm
             Edge("under_a", ((-width / 2, body), (-cuff / 2, 0.0))))
    left = Panel("sleeve_l", edges, Placement("arm_l", 90.0, 0.0, length, "arm_l", 360.0))
    right = mirror_panel(left, "sleeve_r", Placement("arm_r", -90.0, 0.0, length, "arm_r", 360.0))
    return [left, right]


def lapel_panels(s: BodiceShape, width_cm: float) -> list[Panel]:
    """Lapels of an open front: facings on the front halves along the V of the neckline.

    A lapel is the front's neck edge (neck point down to the break point at the V's foot)
    with the cloth turned back over the chest: widest a quarter of the way down, narrowing
    to the neck point (where the collar meets it) and to a point at the break.
    """
    base = np.array(_right_half(s, s.front_neck_depth)[-1].points)   # neck point -> V foot
    seg = np.diff(base, axis=0)
    t = np.concatenate([[0.0], np.cumsum(np.linalg.norm(seg, axis=1))])
    t /= t[-1]
    d = np.gradient(base, axis=0)
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    inward = np.stack([-d[:, 1], d[:, 0]], axis=1)                    # left of travel: the front's side
    w = width_cm * np.where(t < 0.25, 0.2 + 3.2 * t, (1.0 - t) / 0.75)
    outer = base + w[:, None] * inward
    # outline: down the neck edge, back up the lapel's outer edge (from the break point, where
    # it is 0 wide), across the gorge to the neck point
    edges = (Edge("base", tuple(map(tuple, base))),
             Edge("edge", (tuple(base[-1]),) + tuple(map(tuple, outer[::-1][1:]))),
             Edge("gorge", (tuple(outer[0]), tuple(base[0]))))
    left = Panel("lapel_l", edges, torso_place(s, 0.0), facing=True)
    return [left, mirror_panel(left, "lapel_r", torso_place(s, 0.0))]


def back_collar_panel(s: BodiceShape, height_cm: float, flare_cm: float = 1.5) -> Panel:
    """The collar's back: a band on the back neckline, folded down over the back (a facing)."""
    base = np.array(_join(_right_half(s, s.back_neck_depth)[-1],
                          _mirror_edges(_right_half(s, s.back_neck_depth))[0], "neck").points)
    (xr, yr), (xl, yl) = base[0], base[-1]
    bottom = curve([(xl - flare_cm, yl - height_cm), (0.0, s.neck_y - s.back_neck_depth - height_cm),
                    (xr + flare_cm, yr - height_cm)], 8)
    edges = (Edge("base", tuple(map(tuple, base))), Edge("end_l", ((xl, yl), bottom[0])),
             Edge("edge", bottom), Edge("end_r", (bottom[-1], (xr, yr))))
    return Panel("collar", edges, torso_place(s, 180.0), facing=True)


def facing_seams() -> list[Seam]:
    """Lapels and collar sewn along the open front's neckline, running the same way (folded over)."""
    return [Seam("lapel_left", ("front_left", "neck_r"), ("lapel_l", "base"), reverse=False),
            Seam("lapel_right", ("front_right", "neck_l"), ("lapel_r", "base"), reverse=False),
            Seam("collar_back", ("back", "neck"), ("collar", "base"), reverse=False)]


def top_seams(open_front: bool = False, sleeves: bool = True) -> list[Seam]:
    fl, fr = ("front_left", "front_right") if open_front else ("front", "front")
    seams = [Seam("side_left", (fl, "side_r"), ("back", "side_l")),
             Seam("side_right", ("back", "side_r"), (fr, "side_l")),
             Seam("shoulder_left", (fl, "shoulder_r"), ("back", "shoulder_l")),
             Seam("shoulder_right", ("back", "shoulder_r"), (fr, "shoulder_l"))]
    if sleeves:
        seams += [Seam("armhole_left_front", (fl, "armhole_r"), ("sleeve_l", "cap_front")),
                  Seam("armhole_left_back", ("back", "armhole_l"), ("sleeve_l", "cap_back")),
                  Seam("armhole_right_front", (fr, "armhole_l"), ("sleeve_r", "cap_front")),
                  Seam("armhole_right_back", ("back", "armhole_r"), ("sleeve_r", "cap_back")),
                  Seam("underarm_left", ("sleeve_l", "under_b"), ("sleeve_l", "under_a")),
                  Seam("underarm_right", ("sleeve_r", "under_b"), ("sleeve_r", "under_a"))]
    return seams


def hem_height(m: BodyMeasurements, length: float) -> float:
    """A top's hem: `length` 0 just below the waist .. 1 at the crotch (and beyond)."""
    return m.waist_z - length * (m.waist_z - m.crotch_z)


def build_top(name: str, garment_type: str, p: dict, m: BodyMeasurements, open_front: bool = False) -> GarmentFlat:
    """Bodice + set-in sleeves from a top's parameters (tshirt, shirt, sweater, jacket).

    Optional parameters: shoulder_drop_cm / shoulder_ext_cm (shoulder seam moved out),
    cuff_ease_cm (else the sleeve ease), hem_flare_cm.
    """
    shoulder = p.get("shoulder_drop_cm", p.get("shoulder_ext_cm", 0.0))
    s = shape_for(m, hem_height(m, p["length"]), p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"],
                  p["neck_depth_cm"], shoulder_ext=shoulder, hem_flare=p.get("hem_flare_cm", 0.0))
    panels = bodice_panels(s, open_front=open_front) + sleeve_panels(
        m, s, p["sleeve_length"], p["sleeve_ease_cm"], p.get("cuff_ease_cm", p["sleeve_ease_cm"]))
    return GarmentFlat(name, garment_type, tuple(panels), tuple(top_seams(open_front=open_front)))
