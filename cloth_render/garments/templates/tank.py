"""Tank top / camisole: sleeveless bodice on shoulder straps, scoop or V neck."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import (
    NECK_BASE_CM,
    bodice_panels,
    hem_height,
    shape_for,
    top_seams,
)

GARMENT_TYPE = "tank"
FABRICS = ('cotton_jersey', 'cotton_jersey', 'silk', 'linen')  # the manifest draws from these (repeats weight)
ROLE = "top"
PARAM_RANGES = {
    "length": (0.3, 1.0),           # hem from below the waist (0) to the crotch (1)
    "chest_ease_cm": (2.0, 10.0),
    "armhole_drop_cm": (1.5, 4.0),  # a sleeveless armhole sits close under the arm
    "neck_ease_cm": (3.0, 7.0),     # wide neckline: the straps start out on the shoulder
    "neck_depth_cm": (8.0, 18.0),
    "strap_in_cm": (3.0, 8.0),      # armhole cut in from the shoulder point (narrow straps)
    "hem_flare_cm": (0.0, 4.0),
}
# Narrower straps than this are under two cloth edges at the paper's 2 cm resolution and tear
# through the shoulder in the drape.
MIN_STRAP_CM = 3.0


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    shoulder_x = m.shoulder_half_width * 100.0 + 1.0    # shape_for's shoulder point with no extension
    neck_x = m.neck_half_width * 100.0 + NECK_BASE_CM + p["neck_ease_cm"]
    ext = max(-p["strap_in_cm"], neck_x + MIN_STRAP_CM - shoulder_x)
    s = shape_for(m, hem_height(m, p["length"]), p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"],
                  p["neck_depth_cm"], shoulder_ext=ext, hem_flare=p["hem_flare_cm"])
    return GarmentFlat(name, GARMENT_TYPE, tuple(bodice_panels(s)), tuple(top_seams(sleeves=False)))
