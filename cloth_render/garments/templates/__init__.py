"""Garment templates: one module per garment type, each with

    GARMENT_TYPE: str
    ROLE: 'top' | 'bottom' | 'dress' | 'outer'  (what an outfit may combine it with)
    PARAM_RANGES: {name: (lo, hi)}               (parameters are drawn uniformly inside)
    build(name, params, measurements) -> GarmentFlat   (made to measure for one body)
"""

from __future__ import annotations

from types import ModuleType

from cloth_render.garments.templates import (
    blazer,
    cardigan,
    coat,
    dress,
    jacket,
    jeans,
    leggings,
    long_dress,
    maxi_skirt,
    shirt,
    shorts,
    skirt,
    sweater,
    tank,
    trousers,
    tshirt,
)

# The first eight in their original order: `garments manifest` draws models type by type from
# one seeded stream, so appending keeps every earlier model's parameters.
TEMPLATES: dict[str, ModuleType] = {m.GARMENT_TYPE: m for m in (
    tshirt, shirt, sweater, jacket, dress, skirt, trousers, shorts,
    tank, blazer, coat, cardigan, long_dress, maxi_skirt, jeans, leggings)}


def get_template(garment_type: str) -> ModuleType:
    try:
        return TEMPLATES[garment_type]
    except KeyError:
        raise KeyError(f"unknown garment type {garment_type!r}; known: {sorted(TEMPLATES)}") from None
