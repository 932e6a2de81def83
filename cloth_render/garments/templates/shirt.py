"""Long-sleeve shirt / blouse: closed front, long set-in sleeves, shallow neckline."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import build_top

GARMENT_TYPE = "shirt"
FABRICS = ('cotton_poplin', 'cotton_poplin', 'linen')  # the manifest draws from these (repeats weight)
ROLE = "top"
PARAM_RANGES = {
    "length": (0.5, 1.2),
    "chest_ease_cm": (8.0, 18.0),
    "armhole_drop_cm": (5.0, 8.0),
    "neck_ease_cm": (1.0, 3.0),
    "neck_depth_cm": (4.0, 10.0),
    "sleeve_length": (0.78, 0.92),
    # roomy, as shirt sleeves are cut: at 6-12 cm over the biceps the sleeve caps of thick-armed
    # bodies stayed 2-3 cm open at the shoulder (3 of 24 paper-config draws failed); 15 closed them
    "sleeve_ease_cm": (10.0, 16.0),
    "cuff_ease_cm": (8.0, 14.0),
    "hem_flare_cm": (0.0, 3.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    return build_top(name, GARMENT_TYPE, p, m)
