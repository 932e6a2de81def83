"""Hoodie: a loose sweatshirt with its hood down, dropped shoulders, long sleeves, a kangaroo pocket.

The hood lying down is doubled cloth on the upper back: a facing sewn along the back
neckline and folded down over the shoulder blades (bodice.back_collar_panel, deep and
flared), the way a lowered hood bunches behind the neck. Only its outer layer's shape is
modelled (not the hood's bag); the kangaroo pocket is stitched on the front (details.py).
"""

from __future__ import annotations

from dataclasses import replace

from cloth_render.garments.flat import GarmentFlat, Seam
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import back_collar_panel, build_top, hem_height, shape_for

GARMENT_TYPE = "hoodie"
FABRICS = ('fleece', 'fleece', 'cotton_jersey')  # the manifest draws from these (repeats weight)
ROLE = "top"
PARAM_RANGES = {
    "length": (0.6, 1.1),
    "chest_ease_cm": (14.0, 24.0),
    "armhole_drop_cm": (6.0, 9.0),
    "shoulder_drop_cm": (1.0, 4.0),
    "neck_ease_cm": (2.5, 4.5),
    "neck_depth_cm": (5.0, 9.0),
    "sleeve_length": (0.85, 0.95),
    "sleeve_ease_cm": (12.0, 18.0),
    "cuff_ease_cm": (4.0, 8.0),      # ribbed cuffs gather at the wrist
    "hood_cm": (16.0, 24.0),         # how far the lowered hood reaches down the back
    "hood_flare_cm": (3.0, 7.0),     # how far it spreads past the neck points
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    top = build_top(name, GARMENT_TYPE, p, m)
    s = shape_for(m, hem_height(m, p["length"]), p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"],
                  p["neck_depth_cm"], shoulder_ext=p["shoulder_drop_cm"])
    hood = replace(back_collar_panel(s, p["hood_cm"], p["hood_flare_cm"]), name="hood")
    seam = Seam("hood_back", ("back", "neck"), ("hood", "base"), reverse=False)
    return replace(top, panels=top.panels + (hood,), seams=top.seams + (seam,))
