"""Blazer / suit jacket: fitted open front with lapels and a collar, padded shoulders, long sleeves.

Lapels and the collar are real doubled cloth: facings sewn along the neckline and lying on
the front and the back (bodice.lapel_panels, bodice.back_collar_panel). The side seams
take the waist in (a suit's darts and shaped seams, on the side seam).
"""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import (
    back_collar_panel,
    bodice_panels,
    facing_seams,
    hem_height,
    lapel_panels,
    shape_for,
    sleeve_panels,
    top_seams,
)

GARMENT_TYPE = "blazer"
FABRICS = ('wool_suiting', 'wool_suiting', 'wool_suiting', 'linen', 'cotton_poplin')  # manifest draws
ROLE = "outer"
PARAM_RANGES = {
    "length": (0.9, 1.5),           # hem from below the waist (0) to the crotch (1) and past it
    "chest_ease_cm": (10.0, 18.0),
    "waist_ease_cm": (10.0, 18.0),
    "hip_ease_cm": (10.0, 18.0),
    "armhole_drop_cm": (5.0, 8.0),
    "shoulder_ext_cm": (1.0, 3.0),  # padded shoulders
    "neck_ease_cm": (2.0, 4.0),
    "neck_depth_cm": (18.0, 28.0),  # the V of the lapels down to the top button
    "sleeve_length": (0.86, 0.96),
    "sleeve_ease_cm": (10.0, 15.0),
    "cuff_ease_cm": (8.0, 12.0),
    "lapel_cm": (5.5, 9.5),         # lapel width at its widest
    "collar_cm": (4.0, 7.0),        # collar fall at the centre back
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    s = shape_for(m, hem_height(m, p["length"]), p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"],
                  p["neck_depth_cm"], shoulder_ext=p["shoulder_ext_cm"], waist_ease=p["waist_ease_cm"],
                  hip_ease=p["hip_ease_cm"])
    panels = (bodice_panels(s, open_front=True)
              + sleeve_panels(m, s, p["sleeve_length"], p["sleeve_ease_cm"], p["cuff_ease_cm"])
              + lapel_panels(s, p["lapel_cm"]) + [back_collar_panel(s, p["collar_cm"])])
    seams = top_seams(open_front=True) + facing_seams()
    return GarmentFlat(name, GARMENT_TYPE, tuple(panels), tuple(seams))
