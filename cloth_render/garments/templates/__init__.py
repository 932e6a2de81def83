"""Garment templates: one module per garment type, each with

    GARMENT_TYPE: str
    ROLE: 'top' | 'bottom' | 'dress' | 'outer' | 'scarf'  (what an outfit may combine it with;
          a scarf is added by the drape's accessories, catalogue.with_scarf)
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
    hoodie,
    jacket,
    jeans,
    leggings,
    long_dress,
    maxi_skirt,
    scarf,
    shirt,
    shorts,
    skirt,
    sweater,
    tank,
    trousers,
    tshirt,
)

# Types in the order they were added: `garments manifest` draws models type by type from one
# seeded stream, so a new type goes at the end and every earlier model keeps its parameters.
TEMPLATES: dict[str, ModuleType] = {m.GARMENT_TYPE: m for m in (
    tshirt, shirt, sweater, jacket, dress, skirt, trousers, shorts,
    tank, blazer, coat, cardigan, long_dress, maxi_skirt, jeans, leggings, hoodie, scarf)}


def get_template(garment_type: str) -> ModuleType:
    try:
        return TEMPLATES[garment_type]
    except KeyError:
        raise KeyError(f"unknown garment type {garment_type!r}; known: {sorted(TEMPLATES)}") from None
