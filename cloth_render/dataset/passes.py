"""Render passes as typed data: one enum, one dataclass per pass.

Every other module (renderer, shard writer, validator, loaders) asks this table
what a pass is called, how many channels it has and how it is stored, instead of
repeating strings.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum


class Pass(str, Enum):
    IMAGE = "image"          # linear RGB radiance, premultiplied by coverage (transparent film)
    ALBEDO = "albedo"        # Cycles Diffuse Color, premultiplied by coverage
    SHADING = "shading"      # Diffuse Direct + Indirect; image = albedo * shading per channel
    ALPHA = "alpha"          # coverage of the film (0 = background)
    SEGMENTATION = "seg"     # uint8 labels: 0 background, 1 skin, 2-9 garments in outfit order, 10+ accessories
    NORMAL = "normal"        # world-space unit normals (Z-up)
    DEPTH = "depth"          # camera-space distance along the view axis, metres; 0 = background
    UV = "uv"                # garment UV (flat coordinates, metres); only when asked for
    # With render.denoise: shading, Cycles' own (noisy) image and shading, kept on request for
    # research (the stored image/shading are then albedo x denoised shading and the denoised shading).
    IMAGE_NOISY = "image_noisy"
    SHADING_NOISY = "shading_noisy"


class Storage(str, Enum):
    HALF = "half"
    FLOAT = "float"
    UINT8 = "uint8"


@dataclass(frozen=True)
class PassSpec:
    kind: Pass
    channels: tuple[str, ...]
    storage: Storage
    # Names of the Blender render passes whose sum gives this pass.
    blender_passes: tuple[str, ...]
    # Albedo/shading must stay exact: they may never go through a lossy codec.
    lossless_only: bool = True
    # Whether `storage` follows the run's `precision` setting (half/float).
    follows_precision: bool = False

    @property
    def ext(self) -> str:
        return ".png" if self.storage is Storage.UINT8 else ".exr"

    def member(self, key: str) -> str:
        """Name of this pass inside a shard tar."""
        return f"{key}.{self.kind.value}{self.ext}"


RGB = ("R", "G", "B")

PASSES: dict[Pass, PassSpec] = {
    Pass.IMAGE: PassSpec(Pass.IMAGE, RGB, Storage.HALF, ("Combined",), follows_precision=True),
    Pass.ALBEDO: PassSpec(Pass.ALBEDO, RGB, Storage.HALF, ("DiffCol",), follows_precision=True),
    Pass.SHADING: PassSpec(Pass.SHADING, RGB, Storage.HALF, ("DiffDir", "DiffInd"), follows_precision=True),
    Pass.ALPHA: PassSpec(Pass.ALPHA, ("A",), Storage.HALF, ("Combined",)),
    Pass.SEGMENTATION: PassSpec(Pass.SEGMENTATION, ("L",), Storage.UINT8, ("IndexOB",)),
    Pass.NORMAL: PassSpec(Pass.NORMAL, ("X", "Y", "Z"), Storage.HALF, ("Normal",)),
    # Depth in half would quantise to ~2 mm at 3 m: keep float.
    Pass.DEPTH: PassSpec(Pass.DEPTH, ("Z",), Storage.FLOAT, ("Depth",)),
    Pass.UV: PassSpec(Pass.UV, ("U", "V"), Storage.FLOAT, ("UV",)),
    Pass.IMAGE_NOISY: PassSpec(Pass.IMAGE_NOISY, RGB, Storage.HALF, ("Combined",), follows_precision=True),
    Pass.SHADING_NOISY: PassSpec(Pass.SHADING_NOISY, RGB, Storage.HALF, ("DiffDir", "DiffInd"),
                                 follows_precision=True),
}

# Passes that are not rendered themselves but kept copies of a rendered pass before denoising.
NOISY_OF: dict[Pass, Pass] = {Pass.IMAGE_NOISY: Pass.IMAGE, Pass.SHADING_NOISY: Pass.SHADING}


def rendered(passes: tuple[Pass, ...]) -> tuple[Pass, ...]:
    """The passes Cycles must produce for `passes` (noisy copies come from their source pass)."""
    return tuple(p for p in passes if p not in NOISY_OF)

# Passes every sample carries; UV is opt-in (used by texture tests and debugging).
DEFAULT_PASSES: tuple[Pass, ...] = (
    Pass.IMAGE, Pass.ALBEDO, Pass.SHADING, Pass.ALPHA,
    Pass.SEGMENTATION, Pass.NORMAL, Pass.DEPTH,
)

SEG_BACKGROUND = 0
SEG_SKIN = 1
SEG_FIRST_GARMENT = 2          # garments in outfit order: 2, 3, ... up to SEG_LAST_GARMENT
SEG_LAST_GARMENT = 9
# one label per accessory kind (cloth_render/accessories/place.py); the sample JSON names them too
SEG_ACCESSORIES = {"hair": 10, "shoes": 11, "bag": 12, "hat": 13, "scarf": 14}


def garment_label(i: int, garment_type: str) -> int:
    """The segmentation value of garment i of an outfit: a scarf (cloth, simulated with the
    garments, always the outermost) is an accessory and takes the scarf's label."""
    return SEG_ACCESSORIES["scarf"] if garment_type == "scarf" else SEG_FIRST_GARMENT + i


def seg_names(n_garments: int, kinds=()) -> dict[int, str]:
    """Label value -> what it is, for one sample's segmentation (its JSON's "labels")."""
    out = {SEG_BACKGROUND: "background", SEG_SKIN: "skin"}
    out.update({SEG_FIRST_GARMENT + i: f"garment{i}" for i in range(n_garments)})
    out.update({SEG_ACCESSORIES[k]: k for k in kinds})
    return out


def spec(p: Pass | str) -> PassSpec:
    return PASSES[Pass(p)]
