"""Garment flats (panels, seams, placements), templates per garment type, fabrics, outfits.

Contract in docs/CONTRACTS.md ("Garments"); how it works in docs/garments.md.  Nothing here
imports bpy: the simulation lives in cloth_render/blender/cloth.py, driven by
cloth_render/garments/drape.py.
"""

from cloth_render.configio import ManifestError
from cloth_render.garments.catalogue import Catalogue, draw_outfit, load_catalogue
from cloth_render.garments.fabrics import Fabric, load_fabrics
from cloth_render.garments.flat import (
    Edge,
    GarmentError,
    GarmentFlat,
    Panel,
    Placement,
    Seam,
    validate,
)
from cloth_render.garments.spec import GarmentSpec, OutfitSpec

__all__ = [
    "Catalogue", "draw_outfit", "load_catalogue", "Edge", "Fabric", "GarmentError", "GarmentFlat", "GarmentSpec", "ManifestError", "OutfitSpec",
    "Panel", "Placement", "Seam", "load_fabrics", "validate",
]
