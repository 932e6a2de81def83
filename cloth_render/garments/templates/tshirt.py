"""T-shirt: boxy bodice front/back, short set-in sleeves, crew to scoop neck."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import build_top

GARMENT_TYPE = "tshirt"
FABRICS = ('cotton_jersey', 'cotton_jersey', 'linen', 'wool_knit')  # the manifest draws from these (repeats weight)
ROLE = "top"
PARAM_RANGES = {
    "length": (0.4, 1.1),          # hem from below the waist (0) to below the crotch (1)
    "chest_ease_cm": (6.0, 16.0),
    "armhole_drop_cm": (4.0, 7.0),
    "neck_ease_cm": (1.5, 4.0),
    "neck_depth_cm": (5.0, 13.0),  # front neckline depth: crew .. scoop
    "sleeve_length": (0.18, 0.4),  # share of the arm
    "sleeve_ease_cm": (8.0, 14.0),
    "hem_flare_cm": (0.0, 3.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return build_top(name, GARMENT_TYPE, p, m)
