"""Cardigan: open knit front, long sleeves, set-in or slightly dropped shoulders; worn over a top."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import build_top

GARMENT_TYPE = "cardigan"
FABRICS = ('wool_knit', 'wool_knit', 'cotton_jersey', 'fleece')  # the manifest draws from these
ROLE = "outer"
PARAM_RANGES = {
    "length": (0.6, 1.6),           # below the waist (0) .. past the crotch (1) .. long (1.6)
    "chest_ease_cm": (10.0, 22.0),
    "armhole_drop_cm": (5.0, 9.0),
    "shoulder_drop_cm": (0.0, 3.0),
    "neck_ease_cm": (2.0, 4.5),
    "neck_depth_cm": (12.0, 26.0),  # the front opening: a V down to the first button
    "sleeve_length": (0.82, 0.95),
    "sleeve_ease_cm": (8.0, 16.0),
    "cuff_ease_cm": (5.0, 10.0),
    "hem_flare_cm": (0.0, 4.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return build_top(name, GARMENT_TYPE, p, m, open_front=True)
