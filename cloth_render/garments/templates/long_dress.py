"""Long dress with long sleeves: the dress draft to mid-calf or the ankle, set-in long sleeves."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import bodice_panels, shape_for, sleeve_panels, top_seams

GARMENT_TYPE = "long_dress"
FABRICS = ('cotton_jersey', 'linen', 'cotton_poplin', 'wool_knit')  # no silk: long sleeves slide off (fabrics.yaml)
ROLE = "dress"
PARAM_RANGES = {
    "length": (0.55, 0.92),         # hem from just below the crotch (0) to the ankle (1)
    "chest_ease_cm": (6.0, 14.0),
    "waist_ease_cm": (6.0, 16.0),
    "hip_ease_cm": (6.0, 14.0),
    "flare_cm": (10.0, 34.0),       # per side seam at the hem: a stride needs room at the ankle
    "armhole_drop_cm": (4.0, 7.0),
    "neck_ease_cm": (2.0, 5.0),
    "neck_depth_cm": (5.0, 14.0),
    "sleeve_length": (0.75, 0.95),
    "sleeve_ease_cm": (10.0, 16.0),   # roomier than 8-14: see shirt.py (sleeve caps held open)
    "cuff_ease_cm": (5.0, 12.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    hem_z = m.crotch_z - p["length"] * (m.crotch_z - m.ankle_z)
    s = shape_for(m, hem_z, p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"], p["neck_depth_cm"],
                  waist_ease=p["waist_ease_cm"], hip_ease=p["hip_ease_cm"], hem_flare=p["flare_cm"])
    panels = bodice_panels(s)   # started higher on a deep torso (bodice.py start_lift_cm)
    panels += sleeve_panels(m, s, p["sleeve_length"], p["sleeve_ease_cm"], p["cuff_ease_cm"])
    return GarmentFlat(name, GARMENT_TYPE, tuple(panels), tuple(top_seams()))
