"""Per-garment texture choice and the UV map that places the texture on the flats.

Garment UVs are flat-pattern coordinates in metres (docs/CONTRACTS.md). A
choice scales the texture's physical repeat, rotates it and offsets it; the
whole placement is one 3x3 affine matrix, so the Blender side only multiplies.
Texture coordinates follow Blender's image convention: s to the right, t up
from the bottom row, one unit per tile, repeating.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cloth_render.textures.manifest import TextureEntry, TextureLibrary


@dataclass(frozen=True)
class TextureChoice:
    texture_id: str
    scale: float                    # multiplier on the texture's repeat_cm
    rotation_deg: float             # pattern rotation on the flat, counter-clockwise in UV space
    offset: tuple[float, float]     # (s, t) shift in tiles, each in [0, 1)

    def __post_init__(self):
        if not (self.scale > 0 and math.isfinite(self.scale)):
            raise ValueError(f"TextureChoice.scale must be positive and finite, got {self.scale!r}")
        if not math.isfinite(self.rotation_deg):
            raise ValueError(f"TextureChoice.rotation_deg must be finite, got {self.rotation_deg!r}")
        if len(self.offset) != 2 or not all(0.0 <= o < 1.0 for o in self.offset):
            raise ValueError(f"TextureChoice.offset must be two numbers in [0, 1), got {self.offset!r}")

    def to_dict(self) -> dict:
        return {"texture_id": self.texture_id, "scale": float(self.scale),
                "rotation_deg": float(self.rotation_deg), "offset": [float(o) for o in self.offset]}

    @staticmethod
    def from_dict(d: dict) -> "TextureChoice":
        keys = {"texture_id", "scale", "rotation_deg", "offset"}
        if not isinstance(d, dict) or set(d) != keys:
            got = sorted(d) if isinstance(d, dict) else type(d).__name__
            raise ValueError(f"texture choice must have exactly the keys {sorted(keys)}, got {got}")
        return TextureChoice(str(d["texture_id"]), float(d["scale"]), float(d["rotation_deg"]),
                             (float(d["offset"][0]), float(d["offset"][1])))


def draw_choice(rng: np.random.Generator, library: TextureLibrary, *, single_colour: bool | None = None,
                scale_range=(0.7, 1.4), rotation_range=(-15.0, 15.0)) -> TextureChoice:
    """Draw a texture and its placement.

    The texture is drawn family first, then within the family, so the 32
    solids do not outweigh the 10 paisleys; single_colour=True/False restricts
    to flagged/unflagged textures, None takes all. Scale is log-uniform (a
    ratio), rotation and offset uniform.
    """
    pool = library.select(single_colour=single_colour)
    if not pool:
        raise ValueError(f"{library.manifest_path}: no textures with single_colour={single_colour}")
    lo, hi = float(scale_range[0]), float(scale_range[1])
    if not 0 < lo <= hi:
        raise ValueError(f"scale_range must satisfy 0 < low <= high, got {scale_range!r}")
    families = sorted({e.family for e in pool})
    fam = families[int(rng.integers(len(families)))]
    members = [e for e in pool if e.family == fam]
    entry = members[int(rng.integers(len(members)))]
    scale = float(np.exp(rng.uniform(np.log(lo), np.log(hi))))
    rotation = float(rng.uniform(rotation_range[0], rotation_range[1]))
    offset = (float(rng.random()), float(rng.random()))
    return TextureChoice(entry.id, scale, rotation, offset)


def uv_transform(choice: TextureChoice, entry: TextureEntry) -> np.ndarray:
    """3x3 M with (s, t, 1) = M @ (u_m, v_m, 1): garment UV (metres) -> texture tiles.

    M = translate(offset) @ rotate(-rotation) @ scale(1 / edge), edge = repeat_cm / 100 * scale
    metres: the pattern turns by +rotation on the garment when the lookup turns by -rotation.
    """
    if choice.texture_id != entry.id:
        raise ValueError(f"choice is for texture {choice.texture_id!r} but entry is {entry.id!r}")
    edge = entry.repeat_cm / 100.0 * choice.scale
    a = math.radians(choice.rotation_deg)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c / edge, s / edge, choice.offset[0]],
                     [-s / edge, c / edge, choice.offset[1]],
                     [0.0, 0.0, 1.0]])
