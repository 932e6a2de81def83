"""Garment templates: one module per garment type, each with

    GARMENT_TYPE: str
    ROLE: 'top' | 'bottom' | 'dress' | 'outer'  (what an outfit may combine it with)
    PARAM_RANGES: {name: (lo, hi)}               (parameters are drawn uniformly inside)
    build(name, params, measurements) -> GarmentFlat   (made to measure for one body)
"""

from __future__ import annotations

from types import ModuleType

from cloth_render.garments.templates import (
    dress,
    jacket,
    shirt,
    shorts,
    skirt,
    sweater,
    trousers,
    tshirt,
)

TEMPLATES: dict[str, ModuleType] = {
    m.GARMENT_TYPE: m for m in (tshirt, shirt, sweater, jacket, dress, skirt, trousers, shorts)}


def get_template(garment_type: str) -> ModuleType:
    try:
        return TEMPLATES[garment_type]
    except KeyError:
        raise KeyError(f"unknown garment type {garment_type!r}; known: {sorted(TEMPLATES)}") from None
