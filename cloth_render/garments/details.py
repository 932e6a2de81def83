"""Construction details drawn on the flats: pockets, plackets, yokes, fly stitching.

Real garments carry more stitching than their seams: the patch pockets and yoke of jeans,
a shirt's placket, the flap pockets of coats and blazers. Here they are polylines on a
panel's flat (cm, the panel's own frame, `Panel.details`), stitched like seams by the
renderer (scene/stitching.py: thread at the stitch offset on both sides of the line). They
are thread in the albedo only, not separate cloth: a pocket's raised edge is not simulated.

Placement uses what every flat of a type has: named edges (a trouser leg's waist runs
from its outseam to its centre) and the body heights the panel is hung at (`Placement`).
Which models of a type carry an optional detail is a function of the model id (crc32),
so the manifest and every parameter draw stay as they are. A detail that would cross its
panel's outline (a narrow or short panel) is left off.
"""

from __future__ import annotations

import zlib
from dataclasses import replace

import numpy as np
from matplotlib.path import Path

from cloth_render.garments.flat import GarmentFlat, Panel, curve
from cloth_render.garments.measure import BodyMeasurements

# lines that run up to a seam stop this far short of it (the seam's own thread is 2-7 mm off)
EDGE_INSET_CM = 0.4
# pockets and other closed shapes keep this far inside their panel's outline
POCKET_MARGIN_CM = 1.5
# fitted bodices drawn with princess seam lines, front and back
PRINCESS_TYPES = ("blazer", "dress", "long_dress")


def _has(model_id: str, what: str) -> bool:
    """Half of a type's models carry an optional detail; which half depends on the detail."""
    return zlib.crc32(f"{model_id}:{what}".encode()) % 2 == 0


def panel_y(panel: Panel, m: BodyMeasurements, z: float) -> float:
    """The flat row (cm) a torso or leg panel hangs at body height z (metres)."""
    pl = panel.placement
    return pl.y_ref + 100.0 * (z - getattr(m, pl.level))


def _inside(panel: Panel, line: np.ndarray) -> bool:
    """Inside the outline: a line whose ends stop EDGE_INSET_CM short of a seam (a yoke, a pocket
    opening) anywhere inside, any other shape (pockets, welts) at least POCKET_MARGIN_CM in."""
    if not Path(panel.outline()).contains_points(line).all():
        return False
    d = _distance_to_outline(panel.outline(), line)
    meets_seam = d[0] < 2 * EDGE_INSET_CM or d[-1] < 2 * EDGE_INSET_CM
    return bool(d.min() > 0.1 if meets_seam else d.min() >= POCKET_MARGIN_CM)


def _distance_to_outline(outline: np.ndarray, pts: np.ndarray) -> np.ndarray:
    a, b = outline, np.roll(outline, -1, axis=0)
    d = b - a
    t = np.clip(((pts[:, None] - a) * d).sum(-1) / np.maximum((d * d).sum(-1), 1e-12), 0, 1)
    return np.linalg.norm(pts[:, None] - (a + t[..., None] * d), axis=-1).min(1)


def _row_extent(outline: np.ndarray, y: float) -> tuple[float, float]:
    """Leftmost and rightmost x where the outline crosses row y."""
    a, b = outline, np.roll(outline, -1, axis=0)
    hit = (a[:, 1] - y) * (b[:, 1] - y) <= 0
    a, b = a[hit], b[hit]
    t = (y - a[:, 1]) / np.where(b[:, 1] == a[:, 1], 1.0, b[:, 1] - a[:, 1])
    x = a[:, 0] + t * (b[:, 0] - a[:, 0])
    return (float(x.min()), float(x.max())) if len(x) else (0.0, 0.0)


def _rect(cx: float, top: float, w: float, h: float) -> np.ndarray:
    return np.array([[cx - w / 2, top], [cx - w / 2, top - h], [cx + w / 2, top - h], [cx + w / 2, top],
                     [cx - w / 2, top]])


def _patch_pocket(cx: float, top: float, w: float, h: float) -> np.ndarray:
    """The jeans back pocket: a pentagon pointed at the bottom (open along its top)."""
    return np.array([[cx - w / 2, top], [cx - w / 2, top - 0.85 * h], [cx, top - h],
                     [cx + w / 2, top - 0.85 * h], [cx + w / 2, top]])


def _walk(pts: np.ndarray, start: np.ndarray, dist: float) -> np.ndarray:
    """The point dist cm along the polyline from its end nearest `start`."""
    if np.linalg.norm(pts[-1] - start) < np.linalg.norm(pts[0] - start):
        pts = pts[::-1]
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    return np.array([np.interp(dist, s, pts[:, 0]), np.interp(dist, s, pts[:, 1])])


def _inward(panel: Panel, pt: np.ndarray, d: float = EDGE_INSET_CM) -> np.ndarray:
    """pt moved d cm towards the panel's centre: a line that meets a seam stops just short of it."""
    c = panel.outline().mean(axis=0)
    v = c - pt
    return pt + d * v / max(float(np.linalg.norm(v)), 1e-9)


def _waist_ends(panel: Panel) -> tuple[np.ndarray, np.ndarray]:
    """A trouser leg's waist corners: (at the outseam, at the centre seam)."""
    w = panel.edge("waist").array()
    o = panel.edge("outseam").array()
    outer_first = min(np.linalg.norm(w[0] - o[0]), np.linalg.norm(w[0] - o[-1])) < 1e-6
    return (w[0], w[-1]) if outer_first else (w[-1], w[0])


def _leg_details(panel: Panel, gtype: str, model_id: str) -> list[np.ndarray]:
    out_top, centre_top = _waist_ends(panel)
    across = centre_top - out_top
    width = float(np.linalg.norm(across))
    outseam, centre = panel.edge("outseam").array(), panel.edge("centre").array()
    lines = []
    if panel.name.startswith("back"):
        mid = out_top + 0.5 * across
        if gtype == "jeans":
            # a yoke across the back, deeper at the centre, and a patch pocket below it
            lines.append(np.array([_inward(panel, _walk(outseam, out_top, 5.0)),
                                   _inward(panel, _walk(centre, centre_top, 8.0))]))
            w = float(np.clip(0.55 * width, 11.0, 15.0))
            lines.append(_patch_pocket(mid[0], mid[1] - 10.0, w, 1.1 * w))
        elif _has(model_id, "back pocket"):
            lines.append(_rect(mid[0], mid[1] - 7.0, float(np.clip(0.5 * width, 10.0, 14.0)), 1.2))
        return lines
    # a scoop (jeans) or slant (trousers, shorts) pocket opening from the waist to the outseam
    start = _inward(panel, out_top + (0.38 if gtype == "jeans" else 0.28) * across)
    end = _inward(panel, _walk(outseam, out_top, 9.0 if gtype == "jeans" else 16.0))
    ctrl = (start[0], end[1]) if gtype == "jeans" else tuple((start + end) / 2)
    lines.append(np.asarray(curve([tuple(start), tuple(ctrl), tuple(end)], n=8)))
    if gtype == "jeans" and panel.name == "front_left":
        # the fly's J stitch on the wearer's left front, 3.5 cm off the centre seam
        top = _inward(panel, centre_top - 3.5 * across / max(width, 1e-9))
        lines.append(np.asarray(curve([tuple(top), tuple(top + (0.0, -14.0)),
                                       tuple(_inward(panel, _walk(centre, centre_top, 17.0)))], n=8)))
    return lines


def _top_details(panel: Panel, flat: GarmentFlat, m: BodyMeasurements, model_id: str) -> list[np.ndarray]:
    gtype = flat.garment_type
    out = panel.outline()
    lines = []
    chest, hip = panel_y(panel, m, m.chest_z), panel_y(panel, m, m.hip_z)
    closed_front = panel.name == "front"
    # the wearer's left: +x on a closed front; the left half of an open front is the panel at x >= 0
    on_left = closed_front or out[:, 0].mean() > 0
    if gtype == "shirt" and closed_front:
        neck = float(out[np.abs(out[:, 0]) < 2.0][:, 1].max()) if (np.abs(out[:, 0]) < 2.0).any() else chest
        for x in (-1.75, 1.75):   # the placket, hem to neckline
            lines.append(np.array([_inward(panel, np.array([x, out[:, 1].min()])),
                                   _inward(panel, np.array([x, neck]))]))
        if _has(model_id, "chest pocket"):
            top = chest - 2.0
            lines.append(_rect(0.5 * _row_extent(out, top)[1], top, 11.0, 12.5))
    if gtype in ("coat", "blazer") or (gtype in ("jacket", "cardigan") and _has(model_id, "pockets")):
        # at the hip, or a hand's width above the hem of a short garment; one a side
        w, h = (14.0, 15.0) if gtype == "cardigan" else (16.0, 5.5)   # patch pockets; flaps
        top = max(hip + 6.0, out[:, 1].min() + 5.0 + h)
        x0, x1 = _row_extent(out, top - h / 2)
        for cx in ((0.5 * x0, 0.5 * x1) if closed_front else (0.5 * (x0 + x1),)):
            lines.append(_rect(cx, top, w, h))
    if gtype == "hoodie" and closed_front:
        lines.append(_kangaroo(out))
    if gtype in PRINCESS_TYPES:
        lines += _princess(panel, out, chest)
    if gtype == "blazer" and on_left and not closed_front:
        # the breast welt, just below the armhole (the panel is too narrow between the lapel and the armhole above)
        x0, x1 = _row_extent(out, chest - 5.0)
        lines.append(_rect(0.5 * (x0 + x1), chest - 4.0, 9.0, 2.2))
    return lines


def _kangaroo(out: np.ndarray) -> np.ndarray:
    """A hoodie's kangaroo pocket: across the belly above the hem band, its hand openings slanted."""
    b = out[:, 1].min() + 7.0
    h = 20.0
    x0, x1 = _row_extent(out, b)
    w = 0.62 * (x1 - x0)
    c = 0.5 * (x0 + x1)
    pts = [(c - w / 2, b), (c + w / 2, b), (c + w / 2, b + 0.55 * h), (c + 0.28 * w, b + h),
           (c - 0.28 * w, b + h), (c - w / 2, b + 0.55 * h), (c - w / 2, b)]
    return np.asarray(pts)


def _princess(panel: Panel, out: np.ndarray, chest: float) -> list[np.ndarray]:
    """Princess seam lines: from the middle of each shoulder over the bust (or shoulder blade)
    line to the hem, a little wider there; stitched only, the panel's shape is its own."""
    lines = []
    for name in ("shoulder_l", "shoulder_r"):
        try:
            sh = panel.edge(name).array()
        except KeyError:
            continue
        top = _inward(panel, _walk(sh, sh[0], 0.5 * float(np.linalg.norm(sh[-1] - sh[0]))))
        x0, x1 = _row_extent(out, out[:, 1].min() + 0.5)
        bust = (top[0] * 0.85, chest)
        hem_x = top[0] * 0.95 if x0 < top[0] < x1 else 0.5 * (x0 + x1)
        lines.append(np.asarray(curve([tuple(top), bust, (hem_x, out[:, 1].min() + EDGE_INSET_CM)], n=12)))
    return lines


def add_details(flat: GarmentFlat, m: BodyMeasurements) -> GarmentFlat:
    """The flat with its type's details on its panels (Panel.details); others unchanged."""
    gtype, panels = flat.garment_type, []
    for p in flat.panels:
        lines: list[np.ndarray] = []
        if p.facing:
            pass
        elif p.placement.anchor.startswith("leg") and gtype in ("jeans", "trousers", "shorts"):
            lines = _leg_details(p, gtype, flat.name)
        elif p.placement.anchor == "torso" and p.name.startswith("front"):
            lines = _top_details(p, flat, m, flat.name)
        elif p.placement.anchor == "torso" and p.name == "back" and gtype in PRINCESS_TYPES:
            lines = _princess(p, p.outline(), panel_y(p, m, m.chest_z))
        kept = tuple(tuple(map(tuple, np.round(line, 3))) for line in lines if _inside(p, line))
        panels.append(replace(p, details=p.details + kept) if kept else p)
    return replace(flat, panels=tuple(panels))
