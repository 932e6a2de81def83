"""Weak annotations of real photos for the edge-aware metric, derived from parsing masks.

Approximate by construction (docs/realdata.md):
- regions R_c: one per single-colour item, its mask eroded by `region_erode_px`
  so that parsing masks that overshoot the garment by a pixel or two do not
  pull the garment's outline (a reflectance/occlusion edge) into E_S; plus the
  constant-reflectance parts of the other items (uniform chroma, no texture:
  train/realdata/parts.py), as the paper's annotators marked parts of garments;
- E_R (as `reflectance_edge_mask_rle`): bands of half-width `edge_px` on both
  sides of the boundary between two parsed person segments (connected pieces of
  any non-background label: garments, skin, hair, shoes...) whose colours differ
  clearly: CIELAB distance >= `min_delta_e` between the medians of the strips
  `strip_px` wide on either side. Person/background outlines are left out: there
  shading changes too (occlusion), so they are not reflectance-only edges.
The metric then takes E_R = Canny ∩ band and E_S = Canny ∩ regions \\ E_R.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np
import scipy.ndimage as ndi

from train.evaluation import annotations
from train.realdata.groups import EXCLUDE
from train.realdata.items import Item
from train.realdata.parts import PartParams, uniform_parts
from train.realdata.parsing import ParsedPhoto, present_labels

BACKGROUND_NAMES = frozenset({"null", "background", "bg"})
_EIGHT = np.ones((3, 3), bool)


@dataclass(frozen=True)
class AnnotateParams:
    region_erode_px: int = 3
    strip_px: int = 5            # width of the strips whose colours are compared
    edge_px: int = 2             # E_R band: pixels within this distance of the other segment
    min_delta_e: float = 20.0    # "clearly different colour", CIELAB ΔE*ab (1976)
    min_strip_pixels: int = 30   # shorter shared boundaries are too short to judge
    canny: annotations.CannySettings = field(default_factory=annotations.CannySettings)
    parts: PartParams = field(default_factory=PartParams)


def _disk(r: int) -> np.ndarray:
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))


def person_segments(photo: ParsedPhoto) -> np.ndarray:
    """int32 map: 0 background, 1..n connected pieces of each non-background label."""
    seg = np.zeros(photo.labels.shape, np.int32)
    n = 0
    for index in present_labels(photo.labels):
        if photo.label_map.names[int(index)].strip().lower() in BACKGROUND_NAMES:
            continue
        comp, k = ndi.label(photo.labels == index, structure=_EIGHT)
        seg[comp > 0] = comp[comp > 0] + n
        n += k
    return seg


def _adjacent_pairs(seg: np.ndarray) -> set[tuple[int, int]]:
    pairs: set[tuple[int, int]] = set()
    for a, b in ((seg[:, :-1], seg[:, 1:]), (seg[:-1, :], seg[1:, :])):
        touch = (a != b) & (a > 0) & (b > 0)
        for u, v in zip(a[touch].tolist(), b[touch].tolist()):
            pairs.add((min(u, v), max(u, v)))
    return pairs


@dataclass(frozen=True)
class EdgePair:
    a: int
    b: int
    delta_e: float
    kept: bool


def reflectance_edge_mask(photo: ParsedPhoto, params: AnnotateParams = AnnotateParams()
                          ) -> tuple[np.ndarray, list[EdgePair]]:
    """Bool H x W band around boundaries between person segments of clearly different colour."""
    seg = person_segments(photo)
    lab = cv2.cvtColor(photo.image.astype(np.float32) / 255.0, cv2.COLOR_RGB2Lab)
    strip_k, edge_k = _disk(params.strip_px), _disk(params.edge_px)
    boxes = ndi.find_objects(seg)
    pad = max(params.strip_px, params.edge_px) + 1
    h, w = seg.shape
    band = np.zeros(seg.shape, bool)
    report: list[EdgePair] = []
    for a, b in sorted(_adjacent_pairs(seg)):
        # Work in the pair's padded bounding box: segments are small next to the photo.
        ba, bb = boxes[a - 1], boxes[b - 1]
        y0, x0 = max(min(ba[0].start, bb[0].start) - pad, 0), max(min(ba[1].start, bb[1].start) - pad, 0)
        y1, x1 = min(max(ba[0].stop, bb[0].stop) + pad, h), min(max(ba[1].stop, bb[1].stop) + pad, w)
        win = seg[y0:y1, x0:x1]
        in_a, in_b = (win == a).astype(np.uint8), (win == b).astype(np.uint8)
        strip_a = in_a.astype(bool) & (cv2.dilate(in_b, strip_k) > 0)
        strip_b = in_b.astype(bool) & (cv2.dilate(in_a, strip_k) > 0)
        if strip_a.sum() < params.min_strip_pixels or strip_b.sum() < params.min_strip_pixels:
            continue
        colours = lab[y0:y1, x0:x1]
        de = float(np.linalg.norm(np.median(colours[strip_a], axis=0) - np.median(colours[strip_b], axis=0)))
        kept = de >= params.min_delta_e
        if kept:
            band[y0:y1, x0:x1] |= ((in_a.astype(bool) & (cv2.dilate(in_b, edge_k) > 0))
                                   | (in_b.astype(bool) & (cv2.dilate(in_a, edge_k) > 0)))
        report.append(EdgePair(a, b, de, kept))
    return band, report


def region_masks(photo: ParsedPhoto, single: list[Item], params: AnnotateParams = AnnotateParams()
                 ) -> list[tuple[Item, np.ndarray]]:
    """(item, full-size eroded mask) for each single-colour item that survives the erosion."""
    h, w = photo.labels.shape
    out = []
    kernel = _disk(params.region_erode_px) if params.region_erode_px else None
    for item in single:
        full = np.zeros((h, w), np.uint8)
        y0, x0, y1, x1 = item.bbox
        full[y0:y1, x0:x1] = item.mask
        if kernel is not None:
            full = cv2.erode(full, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=0)
        if full.any():
            out.append((item, full > 0))
    return out


def part_masks(photo: ParsedPhoto, others: list[Item], params: AnnotateParams = AnnotateParams()
               ) -> list[tuple[Item, np.ndarray]]:
    """(item, full-size mask) for each constant-reflectance part of the items that are not single-colour."""
    if not params.parts.enabled:
        return []
    h, w = photo.labels.shape
    out = []
    for item in others:
        y0, x0, y1, x1 = item.bbox
        for part in uniform_parts(item, photo.image, params.parts):
            full = np.zeros((h, w), bool)
            full[y0:y1, x0:x1] = part
            out.append((item, full))
    return out


def annotate(photo: ParsedPhoto, single: list[Item], image_name: str,
             params: AnnotateParams = AnnotateParams(), others: list[Item] = ()) -> tuple[annotations.Annotation, dict]:
    """The annotation of `photo` (image file `image_name` beside the JSON) and a summary for the manifest.

    `single`: single-colour items (whole regions); `others`: the rest, searched for uniform parts."""
    if any(i.group == EXCLUDE for i in list(single) + list(others)):
        raise ValueError("excluded labels cannot be regions")
    h, w = photo.labels.shape
    regions = region_masks(photo, single, params)
    n_whole = len(regions)
    regions += part_masks(photo, list(others), params)
    band, pairs = reflectance_edge_mask(photo, params)
    ann = annotations.Annotation(
        height=h, width=w, source="auto-parsing",
        regions=tuple(annotations.Region(k + 1, mask_rle=annotations.rle_encode(m))
                      for k, (_, m) in enumerate(regions)),
        canny=params.canny, image=image_name,
        reflectance_edge_mask_rle=annotations.rle_encode(band))
    summary = {"regions": {str(k + 1): it.item_id + ("" if k < n_whole else "#part") for k, (it, _) in enumerate(regions)},
               "part_regions": len(regions) - n_whole,
               "region_pixels": int(sum(int(m.sum()) for _, m in regions)),
               "edge_band_pixels": int(band.sum()),
               "boundaries_judged": len(pairs), "boundaries_kept": sum(p.kept for p in pairs)}
    return ann, summary
