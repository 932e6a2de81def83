"""Dress: one bodice-and-skirt front and back shaped at waist and hips, flared hem,
sleeveless or with short sleeves."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import (
    bodice_panels,
    shape_for,
    sleeve_panels,
    top_seams,
)

GARMENT_TYPE = "dress"
FABRICS = ('cotton_jersey', 'silk', 'linen', 'cotton_poplin')  # the manifest draws from these (repeats weight)
ROLE = "dress"
PARAM_RANGES = {
    "length": (0.1, 0.7),           # hem from just below the crotch (0) to the ankle (1)
    "chest_ease_cm": (6.0, 14.0),
    "waist_ease_cm": (6.0, 16.0),
    "hip_ease_cm": (6.0, 14.0),
    "flare_cm": (2.0, 30.0),        # added to each side of each panel at the hem
    "armhole_drop_cm": (4.0, 7.0),
    "neck_ease_cm": (2.0, 5.0),
    "neck_depth_cm": (6.0, 16.0),
    "sleeves": (0.0, 1.0),          # < 0.5: sleeveless
    "sleeve_length": (0.15, 0.35),
    "sleeve_ease_cm": (6.0, 12.0),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    hem_z = m.crotch_z - p["length"] * (m.crotch_z - m.ankle_z)
    s = shape_for(m, hem_z, p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"], p["neck_depth_cm"],
                  waist_ease=p["waist_ease_cm"], hip_ease=p["hip_ease_cm"], hem_flare=p["flare_cm"])
    sleeves = p["sleeves"] >= 0.5
    panels = bodice_panels(s)
    if sleeves:
        panels += sleeve_panels(m, s, p["sleeve_length"], p["sleeve_ease_cm"], p["sleeve_ease_cm"])
    return GarmentFlat(name, GARMENT_TYPE, tuple(panels), tuple(top_seams(sleeves=sleeves)))
