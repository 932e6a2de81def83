"""Quality gates measured on every drape, and seam welding of the result (pure numpy)."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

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

    def to_dict(self) -> dict:
        return asdict(self)


def measure(cloth: np.ndarray, faces: np.ndarray, rest: np.ndarray, seam_pairs: np.ndarray,
            body: np.ndarray, body_faces: np.ndarray, th: GateThresholds,
            sewn: np.ndarray | None = None) -> GateReport:
    """Gates of a simulated cloth against the body it ends on.

    cloth (N, 3) final positions; rest (N, 3) rest shape (the flats); seam_pairs (K, 2) sewn
    vertex pairs; sewn (N, 3) positions at the end of sewing, where the seam gap is measured
    when given (the drape welds the seams after sewing, so they cannot open later).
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
    why = []
    if inside > th.max_inside_fraction:
        why.append(f"{100 * inside:.2f}% of cloth vertices inside the body (max {100 * th.max_inside_fraction:.2f}%)")
    if gap > th.max_seam_gap_m:
        why.append(f"seam gap {100 * gap:.1f} cm (max {100 * th.max_seam_gap_m:.1f} cm)")
    if stretch > th.max_stretch_p99:
        why.append(f"edge stretch p99 {stretch:.2f} (max {th.max_stretch_p99:.2f})")
    return GateReport(not why, inside, gap, stretch, "; ".join(why))


def weld(vertices: np.ndarray, faces: np.ndarray, seam_pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Merge sewn vertices at their mean position.

    -> (welded vertices (W, 3), faces re-indexed (M, 3), map old vertex -> welded id (N,)).
    """
    wm = weld_map(len(vertices), faces, seam_pairs)
    return wm.merge(np.asarray(vertices, np.float64)).astype(np.float32), wm.faces, wm.new_id
