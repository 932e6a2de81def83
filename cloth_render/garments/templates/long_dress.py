"""Long dress with long sleeves: the dress draft to mid-calf or the ankle, set-in long sleeves."""

from __future__ import annotations

from dataclasses import replace

from cloth_render.garments.flat import GarmentFlat, Panel
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates.bodice import bodice_panels, shape_for, sleeve_panels, top_seams

GARMENT_TYPE = "long_dress"
FABRICS = ('cotton_jersey', 'linen', 'cotton_poplin', 'wool_knit')  # no silk: long sleeves slide off (fabrics.yaml)
ROLE = "dress"
PARAM_RANGES = {
    "length": (0.55, 0.92),         # hem from just below the crotch (0) to the ankle (1)
    "chest_ease_cm": (6.0, 14.0),
    "waist_ease_cm": (6.0, 16.0),
    "hip_ease_cm": (6.0, 14.0),
    "flare_cm": (10.0, 34.0),       # per side seam at the hem: a stride needs room at the ankle
    "armhole_drop_cm": (4.0, 7.0),
    "neck_ease_cm": (2.0, 5.0),
    "neck_depth_cm": (5.0, 14.0),
    "sleeve_length": (0.75, 0.95),
    "sleeve_ease_cm": (10.0, 16.0),   # roomier than 8-14: see shirt.py (sleeve caps held open)
    "cuff_ease_cm": (5.0, 12.0),
}

# The front and back start higher on a deep torso. Wrapped round the torso with their top 3 cm
# folded over the shoulders, their shoulder edges start apart by about 11 cm + 0.18 x (chest
# girth - 78 cm) (31 draws, r = 0.96), up to 19 cm on the largest bodies; from ~16 cm the first
# sewing frame pulls them straight through the shoulders, and the 100-200 vertices left inside
# the sewing form hold the shoulder and armhole seams 2-4 cm open on every retry (the heavy
# skirt keeps them there). Each cm higher starts them ~1.2 cm closer. A small body is not
# lifted: its dress would sew higher up the arms, and the cuffs, pulled up the forearm, pinch
# open (docs/garments.md "Long dresses sewn through the shoulders").
LIFT_FROM_CHEST_CM, LIFT_PER_CHEST_CM, MAX_LIFT_CM = 85.0, 0.15, 6.0


def start_lift_cm(m: BodyMeasurements) -> float:
    """How much higher than the shoulders the front and back start: 0 up to an 85 cm chest."""
    return min(MAX_LIFT_CM, max(0.0, LIFT_PER_CHEST_CM * (m.chest_cm - LIFT_FROM_CHEST_CM)))


def lifted(panel: Panel, cm: float) -> Panel:
    """The panel placed `cm` higher on its torso tube (rows above its fold still fold over)."""
    return replace(panel, placement=replace(panel.placement, y_ref=panel.placement.y_ref - cm))


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    hem_z = m.crotch_z - p["length"] * (m.crotch_z - m.ankle_z)
    s = shape_for(m, hem_z, p["chest_ease_cm"], p["armhole_drop_cm"], p["neck_ease_cm"], p["neck_depth_cm"],
                  waist_ease=p["waist_ease_cm"], hip_ease=p["hip_ease_cm"], hem_flare=p["flare_cm"])
    lift = start_lift_cm(m)
    panels = [lifted(panel, lift) for panel in bodice_panels(s)]
    panels += sleeve_panels(m, s, p["sleeve_length"], p["sleeve_ease_cm"], p["cuff_ease_cm"])
    return GarmentFlat(name, GARMENT_TYPE, tuple(panels), tuple(top_seams()))
