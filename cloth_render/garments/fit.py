"""Fit as measured ease: how much wider than the body a garment's pattern is, and its class.

Ease is measured on the flats graded to one body, not read from the parameters: the girth
of the pattern at the chest (tops, dresses, outer layers) or the hip (bottoms) minus the
body's girth there. Panels wrapped round the torso or the legs count; sleeves and facings
(doubled cloth) do not. Each sample records it (the `fit` list of its JSON).
"""

from __future__ import annotations

import numpy as np

from cloth_render.garments.flat import GarmentFlat, Panel
from cloth_render.garments.measure import BodyMeasurements

# Class bounds (cm of ease), after the usual drafting tables: close-fitting and fitted below
# the first, loose from the second on. Hip girths include the trouser draft's seat allowance (5 cm).
CLASS_BOUNDS_CM = {"chest": (8.0, 16.0), "hip": (8.0, 14.0)}
FIT_CLASSES = ("fitted", "regular", "loose")


def width_at_row(outline: np.ndarray, y: float) -> float:
    """Total length (cm) of the horizontal line at row y inside a closed outline."""
    a, b = outline, np.roll(outline, -1, axis=0)
    ya, yb = a[:, 1], b[:, 1]
    cross = (ya <= y) != (yb <= y)                 # half-open: a vertex on the line counts once
    if not cross.any():
        return 0.0
    t = (y - ya[cross]) / (yb[cross] - ya[cross])
    xs = np.sort(a[cross, 0] + t * (b[cross, 0] - a[cross, 0]))
    return float(np.sum(xs[1::2] - xs[0::2]))


def _row_of(p: Panel, m: BodyMeasurements, z: float) -> float | None:
    pl = p.placement
    if p.facing or pl.anchor not in ("torso", "leg_l", "leg_r"):
        return None
    return pl.y_ref + (z - float(getattr(m, pl.level))) * 100.0


def girth_at(flat: GarmentFlat, m: BodyMeasurements, z: float) -> float:
    """The pattern's girth (cm) at height z (m), over the panels that go round the body there."""
    total = 0.0
    for p in flat.panels:
        y = _row_of(p, m, z)
        if y is not None:
            total += width_at_row(p.outline(), y)
    return total


# A top's armhole is cut below the armpit (armhole drop), so at the body's chest line a pattern
# has the armholes' gap; its bust line is the widest row in this band below.
CHEST_BAND_M = 0.12


def measured_fit(flat: GarmentFlat, role: str, m: BodyMeasurements) -> dict:
    """{'at': 'chest'|'hip', 'ease_cm': ..., 'class': 'fitted'|'regular'|'loose'} for one body;
    {} for a scarf (it goes round the neck, not the chest or hips)."""
    if role == "scarf":
        return {}
    at = "hip" if role == "bottom" else "chest"
    if at == "hip":
        ease = girth_at(flat, m, m.hip_z) - m.hip_cm
    else:
        band = np.arange(m.chest_z - CHEST_BAND_M, m.chest_z + 1e-9, 0.01)
        ease = max(girth_at(flat, m, z) for z in band) - m.chest_cm
    lo, hi = CLASS_BOUNDS_CM[at]
    cls = FIT_CLASSES[int(ease >= lo) + int(ease >= hi)]
    return {"at": at, "ease_cm": round(float(ease), 2), "class": cls}
