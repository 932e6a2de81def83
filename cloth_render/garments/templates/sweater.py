"""Sweater: loose knit top, long sleeves, dropped shoulders, crew neck."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import build_top

GARMENT_TYPE = "sweater"
FABRICS = ('wool_knit', 'fleece', 'cotton_jersey')  # the manifest draws from these (repeats weight)
ROLE = "top"
PARAM_RANGES = {
    "length": (0.5, 1.1),
    "chest_ease_cm": (12.0, 24.0),
    "armhole_drop_cm": (6.0, 9.0),
    "shoulder_drop_cm": (0.0, 4.0),  # shoulder seam moved out onto the arm
    "neck_ease_cm": (2.0, 4.0),
    "neck_depth_cm": (4.0, 9.0),
    "sleeve_length": (0.8, 0.92),
    "sleeve_ease_cm": (10.0, 18.0),
    "cuff_ease_cm": (6.0, 10.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return build_top(name, GARMENT_TYPE, p, m)
