"""Garment flats: panels (2D outlines in centimetres with named edges), seams, placements.

A panel outline is a closed polyline made of consecutive named edges, counter-clockwise
when seen from the outside of the garment (its 2D normal +z points away from the body).
Each edge lists its points from its start corner to its end corner, both included; an
edge's end corner is the next edge's start corner.

A seam sews edge `a` to edge `b`.  With `reverse=True` (the usual case for two outlines
that are both counter-clockwise and sit side by side on the body) a's start meets b's end.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np


class GarmentError(ValueError):
    """A garment flat that cannot be built or sewn; the message names garment and part."""


@dataclass(frozen=True)
class Edge:
    name: str
    points: tuple[tuple[float, float], ...]

    def array(self) -> np.ndarray:
        return np.asarray(self.points, dtype=np.float64)

    def length(self) -> float:
        return polyline_length(self.array())


@dataclass(frozen=True)
class Placement:
    """Where a panel starts the simulation: wrapped around a tube of the body.

    anchor: 'torso', 'arm_l', 'arm_r', 'leg_l', 'leg_r' (the tube's axis and cross-sections).
    phi_deg: the tube angle that the panel's column x = x_centre faces (0 = front, -Y for the
        torso; 90 = the tube's side given by axis x front, +X on the torso).
    x_centre: panel x (cm) placed at phi_deg; x grows with phi.
    y_ref, level: panel row y = y_ref (cm) sits at the height `level` (a BodyMeasurements
        height field such as 'waist_z'; torso and leg anchors); on arm anchors row y_ref sits
        at the top of the arm axis (the shoulder point) and `level` is not used.
    span_deg: the share of the tube's circumference the panel covers (180 for a front).
    fold_above: panel rows above this y (cm) fold over towards the tube's centre plane
        (shoulder seams of a top start almost closed); None = no fold.
    layer: 0 for the innermost garment; each layer starts further out.
    """

    anchor: str
    phi_deg: float
    x_centre: float
    y_ref: float
    level: str
    span_deg: float = 180.0
    fold_above: float | None = None
    layer: int = 0


@dataclass(frozen=True)
class Panel:
    name: str
    edges: tuple[Edge, ...]
    placement: Placement
    group: int = 0  # texture group (0 = main fabric; e.g. 1 = ribbing, pockets, a contrast yoke)
    # A facing lies on top of the panel it is sewn to (a lapel, a collar folded down): doubled
    # cloth. It starts one layer gap further out and the drape turns on self-collision so it
    # stays outside; its seam runs the same way as its partner's edge (reverse=False).
    facing: bool = False
    # stitched lines on the flat (cm, this panel's frame): pockets, plackets, yokes (details.py)
    details: tuple[tuple[tuple[float, float], ...], ...] = ()
    # stiffened bands along edges, (edge name, width cm): a waistband or cuff is doubled and
    # interfaced cloth, far stiffer than the panel; the drape gives the cloth within `width` of
    # that edge DrapeSection.band_stiffness times the fabric's stiffness (a skirt's waist edge
    # as soft as the cloth stretched 25-46 % and slid over the hips: docs/garments.md)
    bands: tuple[tuple[str, float], ...] = ()

    def outline(self) -> np.ndarray:
        """(N, 2) corner-to-corner outline without the repeated closing point."""
        return np.concatenate([e.array()[:-1] for e in self.edges])

    def edge(self, name: str) -> Edge:
        for e in self.edges:
            if e.name == name:
                return e
        raise KeyError(name)

    def area_cm2(self) -> float:
        return polygon_area(self.outline())


@dataclass(frozen=True)
class Seam:
    name: str
    a: tuple[str, str]
    b: tuple[str, str]
    reverse: bool = True


@dataclass(frozen=True)
class GarmentFlat:
    name: str
    garment_type: str
    panels: tuple[Panel, ...]
    seams: tuple[Seam, ...]
    meta: dict = field(default_factory=dict, compare=False)

    def panel(self, name: str) -> Panel:
        for p in self.panels:
            if p.name == name:
                return p
        raise GarmentError(f"garment {self.name!r}: no panel named {name!r}")

    def edge(self, ref: tuple[str, str], seam: str) -> Edge:
        try:
            return self.panel(ref[0]).edge(ref[1])
        except (KeyError, GarmentError):
            raise GarmentError(f"garment {self.name!r}: seam {seam!r} names missing edge {ref[0]}.{ref[1]}") from None

    @property
    def has_facings(self) -> bool:
        return any(p.facing for p in self.panels)

    def with_layer(self, layer: int) -> "GarmentFlat":
        panels = tuple(replace(p, placement=replace(p.placement, layer=layer)) for p in self.panels)
        return replace(self, panels=panels)


# ------------------------------------------------------------------ geometry helpers
def polyline_length(pts: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())


def polygon_area(pts: np.ndarray) -> float:
    x, y = pts[:, 0], pts[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def resample_polyline(pts: np.ndarray, n_segments: int) -> np.ndarray:
    """n_segments + 1 points spaced evenly by arc length, end points kept exactly."""
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    t = np.linspace(0.0, s[-1], n_segments + 1)
    out = np.stack([np.interp(t, s, pts[:, 0]), np.interp(t, s, pts[:, 1])], axis=1)
    out[0], out[-1] = pts[0], pts[-1]
    return out


def _segments_cross(p1, p2, q1, q2) -> bool:
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    return d1 * d2 < 0 and d3 * d4 < 0


def curve(points: list[tuple[float, float]], n: int = 12) -> tuple[tuple[float, float], ...]:
    """A smooth edge through control points (quadratic B-spline style corner cutting).

    End points are kept; used for necklines, armholes and sleeve caps.
    """
    p = np.asarray(points, dtype=np.float64)
    for _ in range(3):  # Chaikin subdivision keeps the ends, converges to a quadratic B-spline
        q = 0.75 * p[:-1] + 0.25 * p[1:]
        r = 0.25 * p[:-1] + 0.75 * p[1:]
        mid = np.empty((2 * len(q), 2))
        mid[0::2], mid[1::2] = q, r
        p = np.vstack([p[:1], mid[1:-1], p[-1:]])
    return tuple(map(tuple, resample_polyline(p, n)))


def mirror_panel(panel: Panel, name: str, placement: Placement) -> Panel:
    """Mirror x -> -x (a left piece from a right one), keeping the outline counter-clockwise."""
    edges = tuple(Edge(e.name, tuple((-x, y) for x, y in reversed(e.points))) for e in reversed(panel.edges))
    details = tuple(tuple((-x, y) for x, y in line) for line in panel.details)
    return replace(panel, name=name, edges=edges, placement=placement, details=details)


# ------------------------------------------------------------------ validation
def validate(flat: GarmentFlat, rel_tol: float = 0.03, abs_tol_cm: float = 1.0) -> None:
    """Raise GarmentError naming the garment and the part that is wrong."""
    names = [p.name for p in flat.panels]
    if len(set(names)) != len(names):
        raise GarmentError(f"garment {flat.name!r}: duplicate panel names {names}")
    for p in flat.panels:
        where = f"garment {flat.name!r} panel {p.name!r}"
        if len(p.edges) < 2:
            raise GarmentError(f"{where}: needs at least two edges")
        enames = [e.name for e in p.edges]
        if len(set(enames)) != len(enames):
            raise GarmentError(f"{where}: duplicate edge names {enames}")
        for e, nxt in zip(p.edges, p.edges[1:] + p.edges[:1]):
            a = e.array()
            if a.ndim != 2 or a.shape[1] != 2 or len(a) < 2 or not np.isfinite(a).all():
                raise GarmentError(f"{where} edge {e.name!r}: needs >= 2 finite (x, y) points")
            if np.linalg.norm(a[-1] - nxt.array()[0]) > 1e-6:
                raise GarmentError(f"{where}: edge {e.name!r} ends at {tuple(a[-1])}, "
                                   f"but edge {nxt.name!r} starts at {tuple(nxt.array()[0])}")
        ring = p.outline()
        if polygon_area(ring) <= 0:
            raise GarmentError(f"{where}: outline is clockwise or degenerate (area {polygon_area(ring):.1f} cm²)")
        n = len(ring)
        for i in range(n):
            for j in range(i + 2, n):
                if i == 0 and j == n - 1:
                    continue
                if _segments_cross(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]):
                    raise GarmentError(f"{where}: outline crosses itself near {tuple(ring[i].round(1))}")
    used: dict[tuple[str, str], str] = {}
    for s in flat.seams:
        la = flat.edge(s.a, s.name).length()
        lb = flat.edge(s.b, s.name).length()
        for ref in (s.a, s.b):
            if ref in used:
                raise GarmentError(f"garment {flat.name!r}: edge {ref[0]}.{ref[1]} is in seams "
                                   f"{used[ref]!r} and {s.name!r}")
            used[ref] = s.name
        tol = max(abs_tol_cm, rel_tol * max(la, lb))
        if abs(la - lb) > tol:
            raise GarmentError(f"garment {flat.name!r}: seam {s.name!r} joins edges of {la:.1f} cm "
                               f"({s.a[0]}.{s.a[1]}) and {lb:.1f} cm ({s.b[0]}.{s.b[1]}); "
                               f"they differ by {abs(la - lb):.1f} cm > tolerance {tol:.1f} cm")
