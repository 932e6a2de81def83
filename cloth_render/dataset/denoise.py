"""render.denoise: shading — clean shading labels from a low-spp render, identity kept exact.

Only the light is noisy: albedo (Cycles' Diffuse Color) converges in a few samples and is
exact. So the denoiser (Intel Open Image Denoise through `pyoidn`) cleans the shading, and
the image is re-derived from it:

    shading = OIDN(light, guides: albedo, normal)      image = albedo * shading

which keeps image = albedo x shading exact by construction (then `intrinsics.for_storage`
rounds the triple as for plain renders). Two ways to get the light, compared by
benchmarks/render_quality.py:

- SOURCE_SHADING: denoise Cycles' DiffDir + DiffInd directly, as the image of a white
  garment (guide albedo = coverage, so silhouettes stay edges); texture never reaches the
  denoiser, so it cannot be printed into the label.
- SOURCE_IMAGE: denoise Cycles' image with the true albedo as guide, then divide by albedo;
  what a renderer's built-in denoiser would do. Albedo edges the denoiser softens in the
  image come back as steps in image / albedo.

`pyoidn` is imported on first use: reading datasets (train/) never needs it.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from cloth_render.dataset.passes import Pass

SOURCE_SHADING = "shading"
SOURCE_IMAGE = "image"
SOURCES = (SOURCE_SHADING, SOURCE_IMAGE)
# What render.denoise: shading uses, picked by benchmarks/render_quality.py (docs/render_quality/:
# 8 paper-config scenes at 512², 1024-spp reference): the light denoised on its own, with the
# albedo/normal guides taken as clean (Cycles' antialiased aux passes are; prefiltering them
# cost 0.6 dB of shading PSNR at every sample count).
DEFAULT_SOURCE = SOURCE_SHADING
DEFAULT_CLEAN_AUX = True


@dataclass(frozen=True)
class Denoised:
    passes: dict[Pass, np.ndarray]   # IMAGE and SHADING replaced; *_NOISY hold Cycles' own
    seconds: float


def _oidn(color: np.ndarray, albedo: np.ndarray, normal: np.ndarray, clean_aux: bool) -> np.ndarray:
    import pyoidn

    c = np.ascontiguousarray(np.maximum(color, 0.0), np.float32)   # HDR input must be >= 0
    a = np.ascontiguousarray(np.clip(albedo, 0.0, 1.0), np.float32)
    n = np.ascontiguousarray(np.clip(normal, -1.0, 1.0), np.float32)
    # hdr: shading is unbounded radiance. clean_aux=True trusts the albedo/normal guides as they
    # are; False lets OIDN prefilter them first (benchmarks/render_quality.py compares both).
    return np.asarray(pyoidn.denoise(c, a, n, hdr=True, clean_aux=clean_aux), np.float32)


def denoised_shading(image: np.ndarray, albedo: np.ndarray, shading: np.ndarray,
                     normal: np.ndarray, alpha: np.ndarray, source: str = DEFAULT_SOURCE,
                     clean_aux: bool = DEFAULT_CLEAN_AUX) -> np.ndarray:
    """The denoised shading (HxWx3 float32, >= 0, finite) from one render's noisy passes."""
    if source not in SOURCES:
        raise ValueError(f"denoise source must be one of {SOURCES}, got {source!r}")
    cover = np.repeat(np.clip(np.asarray(alpha, np.float32).reshape(shading.shape[:2]), 0, 1)[..., None], 3, -1)
    if source == SOURCE_SHADING:
        out = _oidn(shading, cover, normal, clean_aux)
    else:
        lit = _oidn(image, albedo, normal, clean_aux)
        out = np.asarray(shading, np.float32).copy()   # kept where albedo is zero (image is zero there)
        nz = albedo > 0
        out[nz] = lit[nz] / albedo[nz]
    # OIDN can return tiny negatives next to black; the light passes never are.
    out = np.maximum(np.nan_to_num(out, nan=0.0, posinf=0.0), 0.0)
    background = cover[..., 0] <= 0.0
    out[background] = np.asarray(shading, np.float32)[background]   # keep Cycles' sky pixels as they were
    return out


def apply(passes: dict[Pass, np.ndarray], source: str = DEFAULT_SOURCE) -> Denoised:
    """Replace IMAGE and SHADING by albedo x denoised shading and the denoised shading.

    Needs IMAGE, ALBEDO, SHADING, NORMAL and ALPHA; Cycles' own image and shading are
    returned as IMAGE_NOISY / SHADING_NOISY (the caller keeps them if asked for).
    """
    missing = [p.value for p in (Pass.IMAGE, Pass.ALBEDO, Pass.SHADING, Pass.NORMAL, Pass.ALPHA)
               if p not in passes]
    if missing:
        raise ValueError(f"render.denoise: shading needs the passes {missing}")
    t0 = time.perf_counter()
    albedo = np.asarray(passes[Pass.ALBEDO], np.float32)
    shading = denoised_shading(passes[Pass.IMAGE], albedo, passes[Pass.SHADING], passes[Pass.NORMAL],
                               passes[Pass.ALPHA], source)
    out = dict(passes)
    out[Pass.IMAGE_NOISY] = passes[Pass.IMAGE]
    out[Pass.SHADING_NOISY] = passes[Pass.SHADING]
    out[Pass.SHADING] = shading
    out[Pass.IMAGE] = albedo * shading
    return Denoised(out, time.perf_counter() - t0)
