"""The page's edit log, replayed onto an annotation with the metric's own rasterisers.

The page never rasterises anything that is saved: it sends the starting annotation (`base`, any
valid annotation JSON, e.g. a weak one from `train.realdata build`) and the list of edits made
since, and this module turns them into pixels with the functions the metric uses
(train/evaluation/annotations.py: `region_indices` for polygons, `scribble_mask` for brush strokes
and E_R scribbles, `masks` for E_Canny / E_R / E_S). What the page shows is therefore what
`train.evaluate` will score.

Edits (docs/annotate.md), points are [x, y] image pixels (x = column, pixel centres at integers):
    {"op": "polygon", "id": ID | null, "points": [[x, y], ...]}      region by polygon
    {"op": "brush",   "id": ID | null, "width": W, "points": [...]}  region by brush stroke
    {"op": "scribble",       "width": W, "points": [...]}            add an E_R scribble
    {"op": "scribble-erase", "width": W, "points": [...]}            cut E_R marks under the stroke
id null erases regions under the shape; an id paints the shape into that region, taking the
pixels from any other region (regions of different ids may not overlap).
"""

from __future__ import annotations

import hashlib
import json
import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from train.evaluation import annotations as ann
from train.evaluation.annotations import (
    AnnotationError,
    CannySettings,
    EvalMasks,
    Scribble,
)

NONE = np.iinfo(np.int32).min     # "no region" in a state's label map (any other int32 is a valid id)
MAX_OPS = 20000
MAX_POINTS = 100000               # per edit
REGION_OPS = ("polygon", "brush")
OPS = REGION_OPS + ("scribble", "scribble-erase", "merge")


class EditError(ValueError):
    """A bad edit or starting annotation; the message names the edit (or file) and the field."""


@dataclass(frozen=True)
class State:
    """An annotation being edited. Arrays are never changed in place (states are cached and shared)."""
    labels: np.ndarray                # H x W int32 region ids, NONE where there is no region
    scribbles: tuple                  # of annotations.Scribble: the E_R scribbles
    edge_mask: np.ndarray | None      # H x W bool: the base's reflectance_edge_mask_rle minus erasures
    canny: CannySettings


# ------------------------------------------------------------------ edits
def _points(v, h: int, w: int, where: str, min_n: int) -> np.ndarray:
    try:
        p = np.asarray(v, np.float64)
    except (TypeError, ValueError):
        p = np.zeros((0, 3))
    if p.ndim != 2 or p.shape[1] != 2 or len(p) < min_n:
        raise EditError(f"{where}: field 'points': must be a list of at least {min_n} [x, y] numbers")
    if len(p) > MAX_POINTS:
        raise EditError(f"{where}: field 'points': {len(p)} points, at most {MAX_POINTS}")
    if not np.isfinite(p).all():
        raise EditError(f"{where}: field 'points': numbers must be finite")
    # The page clamps to the image; anything else is outside it (the validator's rule).
    if (p < -0.5).any() or (p[:, 0] > w - 0.5).any() or (p[:, 1] > h - 0.5).any():
        raise EditError(f"{where}: field 'points': a point lies outside the {w}x{h} image")
    return p


def _width(v, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or not 0 < v <= 1000:
        raise EditError(f"{where}: field 'width': must be a number of pixels in (0, 1000], got {v!r}")
    return float(v)


def _region_id(op: dict, where: str, key: str = "id", nullable: bool = True) -> int | None:
    if key not in op:
        raise EditError(f"{where}: field '{key}': missing (an integer{', or null to erase' if nullable else ''})")
    rid = op[key]
    if rid is None and nullable:
        return None
    if isinstance(rid, bool) or not isinstance(rid, int) or not NONE < rid <= np.iinfo(np.int32).max:
        raise EditError(f"{where}: field '{key}': must be a 32-bit integer{' or null' if nullable else ''}, got {rid!r}")
    return rid


def check_op(op, index: int, h: int, w: int) -> dict:
    """The edit with its fields checked and converted; EditError names edit `index` and the field."""
    where = f"edit {index}"
    if not isinstance(op, dict) or op.get("op") not in OPS:
        got = op.get("op") if isinstance(op, dict) else op
        raise EditError(f"{where}: field 'op': must be one of {list(OPS)}, got {got!r}")
    kind = op["op"]
    if kind == "merge":
        extra = sorted(set(op) - {"op", "id", "into"})
        if extra:
            raise EditError(f"{where} (merge): field '{extra[0]}': unknown (allowed: ['id', 'into', 'op'])")
        return {"op": kind, "id": _region_id(op, f"{where} (merge)", "id", False),
                "into": _region_id(op, f"{where} (merge)", "into", False)}
    allowed = {"op", "points"} | ({"id"} if kind in REGION_OPS else set()) | ({"width"} if kind != "polygon" else set())
    extra = sorted(set(op) - allowed)
    if extra:
        raise EditError(f"{where} ({kind}): field '{extra[0]}': unknown (allowed: {sorted(allowed)})")
    out = {"op": kind, "points": _points(op.get("points"), h, w, f"{where} ({kind})", 3 if kind == "polygon" else 1)}
    if kind in REGION_OPS:
        out["id"] = _region_id(op, f"{where} ({kind})")
    if kind != "polygon":
        out["width"] = _width(op.get("width"), f"{where} ({kind})")
    return out


def _stroke(points: np.ndarray, width: float) -> Scribble:
    return Scribble(tuple((float(x), float(y)) for x, y in points), width)


def _dist_to_polyline(p: np.ndarray, line: np.ndarray) -> np.ndarray:
    """Distance of each point of p (N, 2) to the polyline `line` (M, 2)."""
    if len(line) == 1:
        return np.linalg.norm(p - line[0], axis=1)
    a, d = line[:-1], line[1:] - line[:-1]
    out = np.full(len(p), np.inf)
    for s in range(0, len(a), 256):           # chunks keep N x 256 x 2 small
        aa, dd = a[s:s + 256], d[s:s + 256]
        l2 = np.maximum((dd * dd).sum(axis=1), 1e-12)
        rel = p[:, None, :] - aa[None]
        t = np.clip((rel * dd[None]).sum(axis=2) / l2, 0.0, 1.0)
        gap = rel - t[..., None] * dd[None]
        out = np.minimum(out, np.sqrt((gap * gap).sum(axis=2)).min(axis=1))
    return out


def _densify(pts: np.ndarray, step: float) -> np.ndarray:
    """The same polyline with a vertex at least every `step` px (same pixels under scribble_mask)."""
    out = [pts[:1]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step)))
        out.append(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.concatenate(out)


def cut_scribbles(scribbles: tuple, eraser: np.ndarray, width: float) -> tuple:
    """Scribbles with the parts under the eraser stroke removed (a scribble may split in two).

    A scribble is cut where its centre line comes within (eraser + scribble) half-widths of the
    eraser's path, so what remains no longer marks pixels under the eraser; untouched scribbles are
    kept as they were (not densified), so saving does not rewrite them."""
    r_e = max(width / 2.0, 0.5)
    lo, hi = eraser.min(axis=0), eraser.max(axis=0)
    out = []
    for s in scribbles:
        pts = np.asarray(s.points, np.float64)
        reach = r_e + max(s.width / 2.0, 0.5)
        if (pts.max(axis=0) < lo - reach).any() or (pts.min(axis=0) > hi + reach).any():
            out.append(s)
            continue
        dense = _densify(pts, 0.5)
        keep = _dist_to_polyline(dense, eraser) > reach
        if keep.all():
            out.append(s)
            continue
        # Split the kept vertices into runs of consecutive ones: each run is one scribble.
        edges = np.flatnonzero(np.diff(np.concatenate([[0], keep.astype(np.int8), [0]])))
        out.extend(_stroke(dense[a:b], s.width) for a, b in zip(edges[::2], edges[1::2]))
    return tuple(out)


def apply_op(state: State, op: dict) -> State:
    """The state after one checked edit (check_op)."""
    h, w = state.labels.shape
    kind, pts = op["op"], op.get("points")
    if kind == "merge":
        labels = np.where(state.labels == op["id"], np.int32(op["into"]), state.labels)
        return State(labels, state.scribbles, state.edge_mask, state.canny)
    if kind in REGION_OPS:
        if kind == "polygon":
            idx = ann.region_indices(ann.Region(0, polygons=(tuple(map(tuple, pts)),)), h, w)
        else:
            idx = np.flatnonzero(ann.scribble_mask([_stroke(pts, op["width"])], h, w))
        labels = state.labels.copy()
        labels.reshape(-1)[idx] = NONE if op["id"] is None else op["id"]
        return State(labels, state.scribbles, state.edge_mask, state.canny)
    if kind == "scribble":
        return State(state.labels, state.scribbles + (_stroke(pts, op["width"]),), state.edge_mask, state.canny)
    edge = state.edge_mask
    if edge is not None:
        edge = edge & ~ann.scribble_mask([_stroke(pts, op["width"])], h, w)
    return State(state.labels, cut_scribbles(state.scribbles, pts, op["width"]), edge, state.canny)


# ------------------------------------------------------------ base <-> state
def state_from_base(base: dict | None, h: int, w: int, source: str) -> State:
    """The editing state of an annotation JSON dict (None: an empty annotation of an h x w photo)."""
    if base is None:
        return State(np.full((h, w), NONE, np.int32), (), None, CannySettings())
    a = ann.from_dict(base, source)              # the schema validator: AnnotationError names the field
    if (a.height, a.width) != (h, w):
        raise AnnotationError(f"{source}: field 'height'/'width': annotation is {a.height}x{a.width} "
                              f"(HxW), the photo is {h}x{w}")
    ids, lab = ann.region_labels(a, source)      # overlapping regions of different ids: error
    if any(not NONE < i <= np.iinfo(np.int32).max for i in ids):
        raise AnnotationError(f"{source}: field 'regions': the tool needs 32-bit region ids")
    labels = np.asarray((NONE,) + ids, np.int64)[lab].astype(np.int32)
    edge = ann.rle_decode(a.reflectance_edge_mask_rle) if a.reflectance_edge_mask_rle is not None else None
    return State(labels, a.reflectance_edges, edge, a.canny)


def region_entries(state: State) -> tuple:
    """One annotations.Region (an RLE mask) per region id that still has pixels, by id."""
    flat = state.labels.reshape(-1)
    h, w = state.labels.shape
    ids = np.unique(flat[flat != NONE])
    return tuple(ann.Region(int(i), mask_rle=ann.rle_from_indices(np.flatnonzero(flat == i), h, w)) for i in ids)


def to_annotation(state: State, image: str | None) -> ann.Annotation:
    """The human annotation the state stands for (what is saved)."""
    h, w = state.labels.shape
    edge = state.edge_mask
    edge_rle = ann.rle_encode(edge) if edge is not None and edge.any() else None
    return ann.Annotation(h, w, "human", region_entries(state), state.scribbles, state.canny, image, edge_rle)


# --------------------------------------------------------------- replaying
def _key(prev: str, item) -> str:
    return hashlib.sha256((prev + json.dumps(item, sort_keys=True, separators=(",", ":"))).encode()).hexdigest()


class Replayer:
    """Replays (base, edits) to a State, resuming from the longest cached prefix.

    Each request carries the whole edit log, so without the cache every stroke would re-run all
    earlier ones; undo and redo land on prefixes seen before. Keys chain hashes of the photo, the
    base and each edit, so a prefix is recognised without comparing logs."""

    def __init__(self, size: int = 32, max_bytes: int = 768 << 20):
        self.size = size
        self.max_bytes = max_bytes        # a 4000 x 3000 state is ~60 MB: 32 of them would not fit
        self._states: OrderedDict[str, State] = OrderedDict()
        self._bytes = 0
        self._scribble_px: OrderedDict[Scribble, np.ndarray] = OrderedDict()
        self._lock = threading.Lock()

    def _get(self, key: str) -> State | None:
        with self._lock:
            s = self._states.get(key)
            if s is not None:
                self._states.move_to_end(key)
            return s

    @staticmethod
    def _nbytes(s: State) -> int:
        return s.labels.nbytes + (0 if s.edge_mask is None else s.edge_mask.nbytes)

    def _put(self, key: str, s: State) -> None:
        with self._lock:
            old = self._states.pop(key, None)
            self._bytes -= 0 if old is None else self._nbytes(old)
            self._states[key] = s
            self._bytes += self._nbytes(s)
            while len(self._states) > 1 and (len(self._states) > self.size or self._bytes > self.max_bytes):
                _, gone = self._states.popitem(last=False)
                self._bytes -= self._nbytes(gone)

    def replay(self, photo_id: str, base: dict | None, ops, h: int, w: int, source: str) -> State:
        if not isinstance(ops, list):
            raise EditError("field 'ops': must be a list of edits")
        if len(ops) > MAX_OPS:
            raise EditError(f"field 'ops': {len(ops)} edits, at most {MAX_OPS}; save and reload to start a new log")
        keys = [_key(f"{photo_id}\0{h}x{w}\0", base)]
        for op in ops:
            keys.append(_key(keys[-1], op))
        start = next((i for i in range(len(keys) - 1, -1, -1) if self._get(keys[i]) is not None), None)
        if start is None:
            state, start = state_from_base(base, h, w, source), 0
            self._put(keys[0], state)
        else:
            state = self._get(keys[start])
        for i in range(start, len(ops)):
            state = apply_op(state, check_op(ops[i], i, h, w))
        self._put(keys[-1], state)
        return state

    def scribble_pixels(self, s: Scribble, h: int, w: int) -> np.ndarray:
        """Flat indices of scribble_mask([s]) (the metric's rasteriser), cached per scribble."""
        with self._lock:
            idx = self._scribble_px.get(s)
        if idx is None:
            idx = np.flatnonzero(ann.scribble_mask([s], h, w))
            with self._lock:
                self._scribble_px[s] = idx
                while len(self._scribble_px) > 50 * self.size:
                    self._scribble_px.popitem(last=False)
        return idx

    def masks(self, state: State, srgb8: np.ndarray) -> EvalMasks:
        """annotations.masks of the state's annotation, as train.evaluate computes them.

        scribble_mask is a union over scribbles, so the scribbles go in pre-rasterised (cached, one
        scribble at a time, same function) as the edge mask; masks() then does Canny, E_R and E_S."""
        h, w = state.labels.shape
        marked = np.zeros(h * w, bool)
        for s in state.scribbles:
            marked[self.scribble_pixels(s, h, w)] = True
        if state.edge_mask is not None:
            marked |= state.edge_mask.reshape(-1)
        a = ann.Annotation(h, w, "human", region_entries(state), (), state.canny, None,
                           ann.rle_encode(marked.reshape(h, w)))
        return ann.masks(a, srgb8)


# ------------------------------------------------------------ for the page
def label_runs(labels: np.ndarray) -> dict:
    """Runs of equal ids over the row-major label map; null for "no region"."""
    flat = labels.reshape(-1)
    starts = np.concatenate([[0], np.flatnonzero(flat[1:] != flat[:-1]) + 1])
    lengths = np.diff(np.concatenate([starts, [flat.size]]))
    values = [None if v == NONE else int(v) for v in flat[starts].tolist()]
    return {"size": list(labels.shape), "values": values, "lengths": lengths.tolist()}


def counts(state: State, m: EvalMasks) -> dict:
    """The pixel counts the page shows, from the metric's masks."""
    per = {str(rid): int((m.labels == n).sum()) for n, rid in enumerate(m.region_ids, start=1)}
    return {"regions": per, "n_regions": len(per), "region_pixels": int(m.region_union.sum()),
            "e_r": int(m.e_r.sum()), "e_s": int(m.e_s.sum()), "e_canny": int(m.e_canny.sum()),
            "scribbles": len(state.scribbles)}
