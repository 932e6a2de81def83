"""The procedural families: name -> (parameter schema, generator), and rendering.

A generator takes validated params, a numpy Generator seeded from the
manifest's seed, and an edge length in pixels; it returns linear RGB
(n, n, 3). Everything a generator draws comes from that Generator, and
draws never depend on n, so (family, params, seed) fixes the pattern.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Callable

import numpy as np

from cloth_render.textures import params as P
from cloth_render.textures.colour import clip_albedo, to_srgb8
from cloth_render.textures.raster import spectral_noise

_MODULES = ("families_woven", "families_print", "families_graphic", "families_organic", "families_yarn")


@dataclass(frozen=True)
class Family:
    name: str
    schema: dict
    generate: Callable[[dict, np.random.Generator, int], np.ndarray]
    description: str
    # Cross-parameter rules (e.g. thread count divisible by the weave period);
    # raises params.ParamError naming the key.
    check: Callable[[dict], None] | None = None


_REGISTERED: dict[str, Family] = {}

# Parameters every family accepts, applied after the family's own pattern.
COMMON = {
    # Multiplicative fibre noise, stretched along v (the warp): yarn unevenness.
    "grain": P.Num(0.0, 0.2, default=0.0),
}


def family(name: str, schema: dict, description: str, check=None):
    def register(fn):
        overlap = set(schema) & set(COMMON)
        if overlap:
            raise ValueError(f"family {name!r} redeclares common parameters {sorted(overlap)}")
        _REGISTERED[name] = Family(name, schema, fn, description, check)
        return fn
    return register


def families() -> dict[str, Family]:
    for mod in _MODULES:
        importlib.import_module(f"{__package__}.{mod}")
    return dict(sorted(_REGISTERED.items()))


def get(name: str) -> Family:
    fams = families()
    if name not in fams:
        raise KeyError(f"unknown texture family {name!r}; known: {sorted(fams)}")
    return fams[name]


def validate_params(name: str, params) -> dict:
    fam = get(name)
    p = P.validate({**fam.schema, **COMMON}, params)
    if fam.check is not None:
        fam.check(p)
    return p


def render_linear(name: str, params, seed: int, size: int = 512) -> np.ndarray:
    """Linear RGB float64 (size, size, 3), clipped to the albedo range."""
    fam = get(name)
    p = validate_params(name, params)
    img = np.asarray(fam.generate(p, np.random.default_rng(seed), size), dtype=np.float64)
    if img.shape != (size, size, 3):
        raise AssertionError(f"family {name!r} returned shape {img.shape}, expected {(size, size, 3)}")
    if p["grain"] > 0:
        # A separate stream, so adding grain never changes the family's own draws.
        g = spectral_noise(np.random.default_rng([seed, 0x6172]), size, fmax=256, beta=0.5, aniso=(1.0, 5.0))
        img = img * (1.0 + p["grain"] * np.clip(g, -3, 3))[..., None]
    return clip_albedo(img)


def render(name: str, params, seed: int, size: int = 512) -> np.ndarray:
    """sRGB uint8 (size, size, 3): what goes into the PNG."""
    return to_srgb8(render_linear(name, params, seed, size))
