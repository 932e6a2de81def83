"""Maxi skirt: the skirt draft to the ankle, flared enough for the legs to move."""

from __future__ import annotations

from cloth_render.garments.flat import GarmentFlat
from cloth_render.garments.measure import BodyMeasurements
from cloth_render.garments.templates import skirt

GARMENT_TYPE = "maxi_skirt"
FABRICS = ('silk', 'chiffon', 'cotton_poplin', 'linen', 'cotton_jersey')  # the manifest draws from these
ROLE = "bottom"
PARAM_RANGES = {
    "length": (0.8, 0.95),          # waist-to-hem as a share of waist-to-ankle
    # At the natural waist and snug there, as maxi skirts are worn. This did not stop heavy maxi
    # skirts sliding over the hips (8 of 24 paper-config drapes with it, 5 of 15 without): their
    # waist edge stretches 25-46 % under the skirt's weight, which only a waistband stiffer than
    # the cloth would stop (docs/garments.md "Maxi skirts slid down").
    "waist_ease_cm": (1.0, 3.0),
    "hip_ease_cm": (4.0, 12.0),
    "flare": (0.35, 1.0),           # a straight ankle-length skirt would hobble a stride
    "drop_cm": (0.0, 2.5),
}


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    flat = skirt.build(name, p, m)
    return GarmentFlat(flat.name, GARMENT_TYPE, flat.panels, flat.seams)
