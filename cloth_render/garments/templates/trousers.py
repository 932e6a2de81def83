"""Trousers: four panels (front and back of each leg), outseams, inseams, centre seams.

One half-panel shape serves all four: the leg hangs to +x, the crotch extension reaches
to -x past the centre line x = 0.  The front-left panel is it as drawn (+x is the wearer's
left seen from the front); the back-left is its mirror (seen from behind the wearer's left
is -x); the right leg mirrors the left.  Inseams are equal by construction (the leg below
the crotch is laid out from the crotch point with the same offsets front and back); the
back is wider by the difference of the crotch extensions plus room for the seat, with its
outseam segments parallel to the front's, so outseams match too.  The centre back rises
over the seat (without it the seat stretched past the gate in the first drapes).
"""

from __future__ import annotations

from dataclasses import replace

from cloth_render.garments.flat import (
    Edge,
    GarmentFlat,
    Panel,
    Placement,
    Seam,
    curve,
    mirror_panel,
)
from cloth_render.garments.measure import BodyMeasurements

GARMENT_TYPE = "trousers"
FABRICS = ('denim', 'wool_suiting', 'cotton_poplin', 'linen')  # the manifest draws from these (repeats weight)
ROLE = "bottom"
WAISTBAND_CM = 3.5   # a stiffened band under the waist edge (Panel.bands), as on jeans and suit trousers
PARAM_RANGES = {
    "inseam": (0.85, 1.0),         # share of crotch-to-ankle
    "waist_ease_cm": (2.0, 5.0),
    "hip_ease_cm": (6.0, 14.0),
    "drop_cm": (0.0, 8.0),         # waistband below the natural waist (low rise)
    "hem_ease_cm": (10.0, 30.0),   # hem girth over the ankle girth (slim .. wide / bootcut)
}


def legs_flat(name: str, garment_type: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    cm = 100.0
    drop = p["drop_cm"]
    waist_z = m.waist_z - drop / cm
    hem_z = m.crotch_z - p["inseam"] * (m.crotch_z - m.ankle_z)
    y_cr = (m.crotch_z - hem_z) * cm
    y_hip = y_cr + max(3.0, (m.hip_z - m.crotch_z) * cm)
    y_waist = max(y_hip + 6.0, (waist_z - hem_z) * cm + 1.5)  # +1.5: the seat's curve is longer than its height
    t = min(1.0, drop / max((m.waist_z - m.hip_z) * cm, 1.0))
    girth_at_band = (1 - t) * m.waist_cm + t * m.hip_cm
    waist_w = (girth_at_band + p["waist_ease_cm"]) / 4.0
    hip_w = max(waist_w, (m.hip_cm + p["hip_ease_cm"]) / 4.0)
    ext_f, ext_b = 0.05 * m.hip_cm, 0.12 * m.hip_cm
    # the leg girth at the hem: ankle + ease at full length, towards the thigh for shorts
    frac = min(1.0, max(0.0, (m.crotch_z - hem_z) / (m.crotch_z - m.ankle_z)))
    leg_girth = (1 - frac) * (m.thigh_cm + 8.0) + frac * (m.ankle_cm + p["hem_ease_cm"])
    hem_f = max(leg_girth / 2.0 - 0.5 * (ext_b - ext_f), 8.0)
    d_in = 0.5 * ((hip_w + ext_f) - hem_f)

    seat = 2.5  # the back is this much wider over the seat (and the front's waist as much narrower)

    def half(ext: float, hem: float, back: bool) -> tuple[Edge, ...]:
        """Outseam segments of front and back stay parallel, so their lengths match."""
        extra = seat if back else 0.0
        rise = 0.05 * m.hip_cm if back else 0.0  # the centre back seam rises over the seat
        x_in = -ext + d_in
        x_out = x_in + hem + extra
        hw = hip_w + extra
        ww = waist_w + (0.5 * seat if back else -0.5 * seat)
        return (Edge("hem", ((x_in, 0.0), (x_out, 0.0))),
                Edge("outseam", curve([(x_out, 0.0), (hw, y_cr), (hw, y_hip), (ww, y_waist)], 16)),
                Edge("waist", ((ww, y_waist), (0.0, y_waist + rise))),
                Edge("centre", curve([(0.0, y_waist + rise), (0.0, y_cr + 0.45 * (y_hip - y_cr)),
                                      (-0.2 * ext, y_cr + 1.0), (-ext, y_cr)], 10)),
                Edge("inseam", ((-ext, y_cr), (x_in, 0.0))))

    def place(leg: str, phi: float, x: float) -> Placement:
        return Placement(leg, phi, x, y_waist + drop, "waist_z", 180.0)

    crease_f = -ext_f + d_in + hem_f / 2
    crease_b = -ext_b + d_in + (hem_f + ext_b - ext_f + seat) / 2
    band = (("waist", WAISTBAND_CM),)
    front_l = Panel("front_left", half(ext_f, hem_f, back=False), place("leg_l", 0.0, crease_f), bands=band)
    back_shape = Panel("back", half(ext_b, hem_f + ext_b - ext_f, back=True), place("leg_r", 180.0, crease_b),
                       bands=band)
    back_r = replace(back_shape, name="back_right")
    back_l = mirror_panel(back_shape, "back_left", place("leg_l", 180.0, -crease_b))
    front_r = mirror_panel(front_l, "front_right", place("leg_r", 0.0, -crease_f))
    panels = (front_l, front_r, back_l, back_r)
    seams = (Seam("outseam_left", ("front_left", "outseam"), ("back_left", "outseam")),
             Seam("inseam_left", ("front_left", "inseam"), ("back_left", "inseam")),
             Seam("outseam_right", ("back_right", "outseam"), ("front_right", "outseam")),
             Seam("inseam_right", ("back_right", "inseam"), ("front_right", "inseam")),
             Seam("centre_front", ("front_left", "centre"), ("front_right", "centre")),
             Seam("centre_back", ("back_right", "centre"), ("back_left", "centre")))
    return GarmentFlat(name, garment_type, panels, seams)


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return legs_flat(name, GARMENT_TYPE, p, m)
