"""Coat: long (thigh to mid-calf), open or buttoned front, long sleeves, flared to let legs walk."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import bodice_panels, shape_for, sleeve_panels, top_seams

GARMENT_TYPE = "coat"
FABRICS = ('wool_suiting', 'wool_suiting', 'fleece', 'leather', 'denim')  # the manifest draws from these
ROLE = "outer"
PARAM_RANGES = {
    "length": (0.15, 0.7),          # hem from just below the crotch (0) to the ankle (1)
    "chest_ease_cm": (16.0, 26.0),
    "armhole_drop_cm": (6.0, 9.0),
    "shoulder_ext_cm": (0.5, 2.5),
    "neck_ease_cm": (2.5, 5.0),
    "neck_depth_cm": (8.0, 22.0),
    "sleeve_length": (0.85, 0.97),
    "sleeve_ease_cm": (12.0, 18.0),
    "cuff_ease_cm": (10.0, 16.0),
    # per side seam at the hem; at least a stride's worth: a straight long coat holds the legs
    "hem_flare_cm": (6.0, 20.0),
    "closed": (0.0, 1.0),           # >= 0.5: one front panel (buttoned); else two open halves
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    hem_z = m.crotch_z - p["length"] * (m.crotch_z - m.ankle_z)
    s = shape_for(m, hem_z, p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"], p["neck_depth_cm"],
                  shoulder_ext=p["shoulder_ext_cm"], hem_flare=p["hem_flare_cm"])
    open_front = p["closed"] < 0.5
    panels = bodice_panels(s, open_front=open_front) + sleeve_panels(
        m, s, p["sleeve_length"], p["sleeve_ease_cm"], p["cuff_ease_cm"])
    return GarmentFlat(name, GARMENT_TYPE, tuple(panels), tuple(top_seams(open_front=open_front)))
