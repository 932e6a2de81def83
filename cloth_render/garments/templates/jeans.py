"""Jeans / fitted trousers: the trouser draft with little ease at hip and hem, in denim."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.trousers import legs_flat

GARMENT_TYPE = "jeans"
FABRICS = ('denim', 'denim', 'denim', 'wool_suiting')  # the manifest draws from these (repeats weight)
ROLE = "bottom"
PARAM_RANGES = {
    "inseam": (0.88, 1.0),
    "waist_ease_cm": (1.5, 4.0),
    "hip_ease_cm": (3.0, 7.0),      # fitted over the seat
    "drop_cm": (2.0, 8.0),          # mid to low rise
    "hem_ease_cm": (5.0, 14.0),     # skinny .. straight leg
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return legs_flat(name, GARMENT_TYPE, p, m)
