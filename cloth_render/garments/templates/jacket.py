"""Jacket / blazer: open front (two front halves), long sleeves, worn over a top or dress."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import build_top

GARMENT_TYPE = "jacket"
FABRICS = ('wool_suiting', 'denim', 'leather', 'linen')  # the manifest draws from these (repeats weight)
ROLE = "outer"
PARAM_RANGES = {
    "length": (0.7, 1.4),
    "chest_ease_cm": (16.0, 26.0),
    "armhole_drop_cm": (6.0, 9.0),
    "shoulder_ext_cm": (0.5, 2.5),   # padded shoulders sit past the body's shoulder point
    "neck_ease_cm": (2.5, 5.0),
    "neck_depth_cm": (14.0, 24.0),   # the front opening starts low (lapels)
    "sleeve_length": (0.82, 0.95),
    "sleeve_ease_cm": (12.0, 18.0),
    "cuff_ease_cm": (10.0, 16.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return build_top(name, GARMENT_TYPE, p, m, open_front=True)
