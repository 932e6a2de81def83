"""Annotations of rendered samples from their ground truth, in the human schema.

So that every rendered split is scored with the same metric as the real test set:

- regions R_c: connected areas of constant albedo. Albedo is binned per channel in
  log space (bins `albedo_tol` wide, 1 % by default); a pixel is "constant" when its
  whole 3×3 neighbourhood shares its bin and lies in the interior (fully covered
  film, eroded by `erode_px`), so the metric's 3×3 gradient never sees an albedo
  change inside a region. 4-connected components below `min_region_px` are
  dropped; the `max_regions` largest are kept.
- edges: Canny of the 8-bit sRGB image (the same function and settings the loader
  uses), inside the interior, classified with the metric's own operator and τ on
  the ground truth: reflectance-only where ‖∇Ã‖ > τ and ‖∇S̃‖ < τ (stored as the
  reflectance-edge mask), shading-only where ‖∇Ã‖ < τ and ‖∇S̃‖ > τ. Canny pixels
  that are neither (both change, or neither does at τ) are cut out of the regions,
  so E_S = E_Canny ∩ ∪R_c \\ E_R holds exactly the shading-only pixels and the
  ground truth scores Acc = 1 and RegionError = 0 by construction.
The valid mask (film coverage >= `min_alpha`) must be passed to the metric too: its
local means ignore the transparent background.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from cloth_render.dataset.passes import Pass
from train.evaluation.annotations import (
    Annotation,
    CannySettings,
    Region,
    canny_edges,
    linear_to_srgb8,
    rle_from_indices,
)
from train.evaluation.metric import MetricConfig, normalised_gradient


@dataclass(frozen=True)
class AutoAnnotateConfig:
    canny: CannySettings = field(default_factory=CannySettings)
    albedo_tol: float = 0.01
    min_region_px: int = 64
    max_regions: int = 64
    erode_px: int = 2
    min_alpha: float = 0.999


@dataclass
class AutoAnnotation:
    annotation: Annotation
    valid: np.ndarray          # film fully covered: where the metric may take local means
    interior: np.ndarray       # valid, eroded: where edges and regions may lie
    srgb8: np.ndarray          # the 8-bit sRGB image Canny ran on (for annotations.masks)


def _neighbourhood_constant(key: np.ndarray) -> np.ndarray:
    """True where the 3x3 neighbourhood (border replicated) carries one value of `key`."""
    k3 = np.ones((3, 3), np.uint8)
    lo = cv2.erode(key, k3, borderType=cv2.BORDER_REPLICATE)
    hi = cv2.dilate(key, k3, borderType=cv2.BORDER_REPLICATE)
    return lo == hi


def constant_albedo_labels(albedo: np.ndarray, interior: np.ndarray, cfg: AutoAnnotateConfig) -> np.ndarray:
    """int32 label image: 0 = no region, 1..C regions of constant albedo, largest first."""
    a = np.clip(np.asarray(albedo, np.float64), 1e-6, 1e3)
    q = np.floor(np.log(a) / np.log1p(cfg.albedo_tol))
    q -= q.min()
    # One float64 code per bin triple (exact: far below 2^53) so that morphology can compare.
    span = q.max() + 1
    key = q[..., 0] + span * (q[..., 1] + span * q[..., 2]) if q.ndim == 3 else q
    flat = _neighbourhood_constant(np.ascontiguousarray(key)) & interior
    n, lab, stats, _ = cv2.connectedComponentsWithStats(flat.astype(np.uint8), connectivity=4)
    areas = stats[1:, cv2.CC_STAT_AREA]
    order = [i + 1 for i in np.argsort(-areas, kind="stable") if areas[i] >= cfg.min_region_px]
    order = order[:cfg.max_regions]
    remap = np.zeros(n, np.int32)
    remap[order] = np.arange(1, len(order) + 1, dtype=np.int32)
    return remap[lab]


def annotate(image: np.ndarray, albedo: np.ndarray, shading: np.ndarray, alpha: np.ndarray,
             cfg: AutoAnnotateConfig = AutoAnnotateConfig(),
             metric: MetricConfig = MetricConfig()) -> AutoAnnotation:
    """Annotation (source "auto-synthetic") of one rendered sample; arrays HxWx3 / HxW."""
    h, w = image.shape[:2]
    valid = np.asarray(alpha, np.float32).reshape(h, w) >= cfg.min_alpha
    k = 2 * cfg.erode_px + 1
    interior = cv2.erode(valid.astype(np.uint8), np.ones((k, k), np.uint8),
                         borderType=cv2.BORDER_CONSTANT, borderValue=0).astype(bool)

    srgb8 = linear_to_srgb8(image)
    e = np.flatnonzero(canny_edges(srgb8, cfg.canny) & interior)
    g_a = normalised_gradient(albedo, metric, valid, at=e)
    g_s = normalised_gradient(shading, metric, valid, at=e)
    refl = (g_a > metric.tau) & (g_s < metric.tau)
    shad = (g_a < metric.tau) & (g_s > metric.tau)
    refl_only, ambiguous = e[refl], e[~refl & ~shad]

    labels = constant_albedo_labels(albedo, interior, cfg).ravel()
    labels[ambiguous] = 0
    pix = np.flatnonzero(labels)
    # Stable (radix) sort by region keeps each region's pixels in raster order.
    small = np.int16 if cfg.max_regions < 32767 else np.int64
    pix = pix[np.argsort(labels[pix].astype(small), kind="stable")]
    counts = np.bincount(labels[pix], minlength=int(labels.max()) + 1)[1:]
    parts = np.split(pix, np.cumsum(counts)[:-1]) if counts.size else []
    regions = tuple(Region(i, mask_rle=rle_from_indices(p, h, w))
                    for i, p in enumerate((p for p in parts if p.size), start=1))
    ann = Annotation(height=h, width=w, source="auto-synthetic", regions=regions,
                     reflectance_edges=(), canny=cfg.canny,
                     reflectance_edge_mask_rle=rle_from_indices(refl_only, h, w))
    return AutoAnnotation(ann, valid, interior, srgb8)


def annotate_sample(passes: dict, cfg: AutoAnnotateConfig = AutoAnnotateConfig(),
                    metric: MetricConfig = MetricConfig()) -> AutoAnnotation:
    """`passes` as in cloth_render.dataset.shards.Sample.passes (image, albedo, shading, alpha)."""
    missing = [p.value for p in (Pass.IMAGE, Pass.ALBEDO, Pass.SHADING, Pass.ALPHA) if p not in passes]
    if missing:
        raise ValueError(f"auto-annotation needs passes {missing}")
    return annotate(passes[Pass.IMAGE], passes[Pass.ALBEDO], passes[Pass.SHADING], passes[Pass.ALPHA],
                    cfg, metric)
