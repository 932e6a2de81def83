"""Shorts: the trouser pattern cut above the knee, wider at the hem."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.trousers import legs_flat

GARMENT_TYPE = "shorts"
FABRICS = ('denim', 'cotton_poplin', 'linen', 'cotton_jersey')  # the manifest draws from these (repeats weight)
ROLE = "bottom"
PARAM_RANGES = {
    "inseam": (0.08, 0.4),
    "waist_ease_cm": (2.0, 5.0),
    "hip_ease_cm": (8.0, 16.0),
    "drop_cm": (0.0, 6.0),
    "hem_ease_cm": (10.0, 20.0),   # unused below the knee; kept so shorts and trousers share a pattern
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return legs_flat(name, GARMENT_TYPE, p, m)
