"""Quality gates measured on every drape, and seam welding of the result (pure numpy)."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.spatial import cKDTree

from cloth_render.garments.body import BodySurface
from cloth_render.garments.triangulate import unique_edges
from cloth_render.garments.welding import weld_map


@dataclass(frozen=True)
class GateThresholds:
    max_inside_fraction: float = 0.005
    max_seam_gap_m: float = 0.01
    max_stretch_p99: float = 1.3
    inside_tolerance_m: float = 0.002  # deeper than this under the skin counts as inside
    max_extent_m: float = 1.5          # cloth farther than this from the body = explosion
    max_band_slide_m: float = 0.05     # a waistband sunk further down the body has slid off the waist


@dataclass(frozen=True)
class GateReport:
    passed: bool
    inside_fraction: float
    max_seam_gap_m: float
    stretch_p99: float
    reason: str
    finite: bool = True
    attempts: int = 1
    seconds: float = 0.0
    band_slide_m: float = 0.0  # how far the stiffened bands sank down the body (band_slide)

    def to_dict(self) -> dict:
        return asdict(self)


def band_slide(band: np.ndarray, start: np.ndarray, cloth: np.ndarray, rest_body: np.ndarray,
               body: np.ndarray) -> float:
    """How far the worst garment's stiffened band (waistband) sank down the body, m.

    band (N,) int: 0 off a band, else the garment's band label.  A band vertex's height is
    taken over the rest-body vertex nearest to where it was placed (start, rest pose) and
    again over that body vertex at the end (it moves with the pose): the drop is the median
    over the garment's band.  A skirt worn at its waist drops a centimetre or two as it
    settles; one that slid over the hips drops by the waist-to-hip height (15-25 cm).
    """
    band = np.asarray(band)
    if not band.any():
        return 0.0
    idx = np.flatnonzero(band)
    _, j = cKDTree(np.asarray(rest_body, np.float64)).query(start[idx])
    drop = (start[idx, 2] - rest_body[j, 2]) - (cloth[idx, 2] - body[j, 2])
    return float(max(np.median(drop[band[idx] == g]) for g in np.unique(band[idx])))


def measure(cloth: np.ndarray, faces: np.ndarray, rest: np.ndarray, seam_pairs: np.ndarray,
            body: np.ndarray, body_faces: np.ndarray, th: GateThresholds,
            sewn: np.ndarray | None = None, band: np.ndarray | None = None,
            start: np.ndarray | None = None, rest_body: np.ndarray | None = None) -> GateReport:
    """Gates of a simulated cloth against the body it ends on.

    cloth (N, 3) final positions; rest (N, 3) rest shape (the flats); seam_pairs (K, 2) sewn
    vertex pairs; sewn (N, 3) positions at the end of sewing, where the seam gap is measured
    when given (the drape welds the seams after sewing, so they cannot open later); band (N,)
    garment labels of stiffened-band vertices with start (N, 3) and rest_body: the band gate.
    """
    cloth = np.asarray(cloth, np.float64)
    if not np.isfinite(cloth).all():
        return GateReport(False, 1.0, float("inf"), float("inf"), "non-finite cloth vertices", finite=False)
    centre = body.mean(axis=0)
    far = float(np.linalg.norm(cloth - centre, axis=1).max())
    body_r = float(np.linalg.norm(body - centre, axis=1).max())
    if far > body_r + th.max_extent_m:
        return GateReport(False, 1.0, float("inf"), float("inf"),
                          f"explosion: cloth reaches {far:.2f} m from the body centre", finite=False)
    sd, _ = BodySurface(body, body_faces).signed_distance(cloth)
    inside = float((sd < -th.inside_tolerance_m).mean())
    p, at = seam_pairs, (cloth if sewn is None else np.asarray(sewn, np.float64))
    gap = float(np.linalg.norm(at[p[:, 0]] - at[p[:, 1]], axis=1).max()) if len(p) else 0.0
    e = unique_edges(faces)
    rest_len = np.linalg.norm(rest[e[:, 0]] - rest[e[:, 1]], axis=1)
    now = np.linalg.norm(cloth[e[:, 0]] - cloth[e[:, 1]], axis=1)
    stretch = float(np.percentile(now / np.maximum(rest_len, 1e-9), 99))
    slide = band_slide(band, start, cloth, rest_body, body) if band is not None else 0.0
    why = []
    if inside > th.max_inside_fraction:
        why.append(f"{100 * inside:.2f}% of cloth vertices inside the body (max {100 * th.max_inside_fraction:.2f}%)")
    if gap > th.max_seam_gap_m:
        why.append(f"seam gap {100 * gap:.1f} cm (max {100 * th.max_seam_gap_m:.1f} cm)")
    if stretch > th.max_stretch_p99:
        why.append(f"edge stretch p99 {stretch:.2f} (max {th.max_stretch_p99:.2f})")
    if slide > th.max_band_slide_m:
        why.append(f"waistband slid {100 * slide:.1f} cm down the body (max {100 * th.max_band_slide_m:.1f} cm)")
    return GateReport(not why, inside, gap, stretch, "; ".join(why), band_slide_m=slide)


def weld(vertices: np.ndarray, faces: np.ndarray, seam_pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Merge sewn vertices at their mean position.

    -> (welded vertices (W, 3), faces re-indexed (M, 3), map old vertex -> welded id (N,)).
    """
    wm = weld_map(len(vertices), faces, seam_pairs)
    return wm.merge(np.asarray(vertices, np.float64)).astype(np.float32), wm.faces, wm.new_id
