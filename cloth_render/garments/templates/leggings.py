"""Leggings: the trouser draft close to the skin in a stretch knit."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.trousers import legs_flat

GARMENT_TYPE = "leggings"
FABRICS = ('cotton_jersey', 'cotton_jersey', 'wool_knit')  # the manifest draws from these (repeats weight)
ROLE = "bottom"
PARAM_RANGES = {
    "inseam": (0.75, 1.0),          # cropped .. full length
    "waist_ease_cm": (1.0, 3.0),
    # a knit is worn with (close to) no ease; zero or negative ease would stretch the cloth
    # past the stretch gate (1.3) with Blender's linear springs, so a little is kept
    "hip_ease_cm": (1.5, 4.0),
    "drop_cm": (0.0, 4.0),
    "hem_ease_cm": (2.0, 6.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return legs_flat(name, GARMENT_TYPE, p, m)
