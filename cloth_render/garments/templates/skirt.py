"""Skirt: front and back panels, side seams; straight, A-line or flared.

Made to measure: the waist and hip widths are the body's girths plus ease, split over
front and back; the hem widens with `flare`; the hem is curved so side seams and centre
lines have the same length (a flared skirt then hangs level).
"""

from __future__ import annotations

import numpy as np

from cloth_render.garments.flat import Edge, GarmentFlat, Panel, Placement, Seam, curve
from cloth_render.garments.measure import BodyMeasurements

GARMENT_TYPE = "skirt"
FABRICS = ('denim', 'cotton_poplin', 'wool_suiting', 'silk', 'linen')  # the manifest draws from these (repeats weight)
ROLE = "bottom"
WAISTBAND_CM = 3.5   # a stiffened band under the waist edge (Panel.bands): what holds a skirt up
PARAM_RANGES = {
    "length": (0.25, 0.75),       # waist-to-hem as a share of waist-to-ankle
    "waist_ease_cm": (2.0, 5.0),
    "hip_ease_cm": (4.0, 12.0),
    "flare": (0.0, 1.0),          # 0 straight, 1 strongly flared (hem ~ 2.6x hip width)
    "drop_cm": (0.0, 6.0),        # waistband below the natural waist
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    waist_z = m.waist_z - p["drop_cm"] / 100.0
    length = p["length"] * (waist_z - m.ankle_z) * 100.0
    hip_depth = min((waist_z - m.hip_z) * 100.0 + 2.0, 0.6 * length)
    ww = 0.5 * (m.waist_cm + p["waist_ease_cm"] + (m.hip_cm - m.waist_cm) * p["drop_cm"] / 20.0)
    wh = 0.5 * (m.hip_cm + p["hip_ease_cm"])
    ww = min(ww, wh)
    below_hip = length - hip_depth
    whem = wh + 2.0 * below_hip * np.tan(np.radians(5.0 + 40.0 * p["flare"]))
    # side seam: waist -> hip curve -> straight to the hem
    side = [(ww / 2, length), (0.5 * (ww + wh) / 2 + 0.15 * (wh - ww), length - 0.5 * hip_depth),
            (wh / 2, below_hip), (whem / 2, 0.0)]
    side_len = float(np.linalg.norm(np.diff(np.array(side), axis=0), axis=1).sum())
    sag = max(side_len - length, 0.0)
    hem_x = np.linspace(-whem / 2, whem / 2, 9)
    hem = tuple((float(x), float(-sag * (1.0 - (2.0 * x / whem) ** 2))) for x in hem_x)
    right = curve(list(reversed(side)), 10)            # hem -> waist on the +x side
    left = tuple((-x, y) for x, y in reversed(right))  # waist -> hem on the -x side
    waist = ((ww / 2, length), (-ww / 2, length))

    def panel(pname: str, phi: float) -> Panel:
        edges = (Edge("hem", hem), Edge("side_right", right), Edge("waist", waist), Edge("side_left", left))
        return Panel(pname, edges, Placement("torso", phi, 0.0, length + p["drop_cm"], "waist_z"),
                     bands=(("waist", WAISTBAND_CM),))

    panels = (panel("front", 0.0), panel("back", 180.0))
    seams = (Seam("side_left_of_wearer", ("front", "side_right"), ("back", "side_left")),
             Seam("side_right_of_wearer", ("back", "side_right"), ("front", "side_left")))
    return GarmentFlat(name, GARMENT_TYPE, panels, seams)
