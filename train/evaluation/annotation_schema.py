"""Validator of the annotation JSON (schema "cloth-intrinsics/annotation"), one per version.

Every problem raises one AnnotationError naming the file and the field, e.g.
`a.json: field 'regions[2].polygons[0]': must be a list of at least 3 [x, y] points`.
Unknown keys are errors too (they are usually typos). The format itself is
documented in docs/CONTRACTS.md and docs/metric.md; train/evaluation/annotations.py reads it.
"""

from __future__ import annotations

import math

SCHEMA = "cloth-intrinsics/annotation"
VERSION = 1
SOURCES = ("human", "auto-synthetic", "auto-parsing")


class AnnotationError(ValueError):
    """Bad annotation; the message names the file and the field."""


def _fail(source: str, where: str, msg: str):
    raise AnnotationError(f"{source}: field '{where}': {msg}")


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _check_keys(obj, allowed: set, required: set, source: str, where: str):
    if not isinstance(obj, dict):
        _fail(source, where, f"must be an object, got {type(obj).__name__}")
    for k in obj:
        if k not in allowed:
            _fail(source, f"{where}.{k}" if where else k, f"unknown key (allowed: {sorted(allowed)})")
    for k in required:
        if k not in obj:
            _fail(source, f"{where}.{k}" if where else k, "missing")


def _check_point(p, h: int, w: int, source: str, where: str):
    if not (isinstance(p, (list, tuple)) and len(p) == 2 and all(_is_num(v) for v in p)):
        _fail(source, where, f"must be [x, y] numbers, got {p!r}")
    x, y = p
    if not (-0.5 <= x <= w - 0.5 and -0.5 <= y <= h - 0.5):
        _fail(source, where, f"point {p!r} lies outside the {w}x{h} image")


def _check_points(pts, h, w, source, where, min_n: int):
    if not isinstance(pts, list) or len(pts) < min_n:
        _fail(source, where, f"must be a list of at least {min_n} [x, y] points")
    for i, p in enumerate(pts):
        _check_point(p, h, w, source, f"{where}[{i}]")


def _check_rle(rle, h, w, source, where):
    _check_keys(rle, {"size", "counts"}, {"size", "counts"}, source, where)
    if rle["size"] != [h, w]:
        _fail(source, f"{where}.size", f"is {rle['size']!r}, the annotation is [{h}, {w}]")
    counts = rle["counts"]
    if not isinstance(counts, list) or not all(_is_int(c) and c >= 0 for c in counts):
        _fail(source, f"{where}.counts", "must be a list of non-negative integers")
    if sum(counts) != h * w:
        _fail(source, f"{where}.counts", f"runs sum to {sum(counts)}, expected {h * w} (= H*W)")


def _validate_v1(d: dict, source: str) -> None:
    top = {"schema", "version", "height", "width", "image", "source", "regions",
           "reflectance_edges", "reflectance_edge_mask_rle", "canny"}
    _check_keys(d, top, {"schema", "version", "height", "width", "source", "regions",
                         "reflectance_edges", "canny"}, source, "")
    for k in ("height", "width"):
        if not (_is_int(d[k]) and d[k] > 0):
            _fail(source, k, f"must be a positive integer, got {d[k]!r}")
    h, w = d["height"], d["width"]
    if d["source"] not in SOURCES:
        _fail(source, "source", f"must be one of {list(SOURCES)}, got {d['source']!r}")
    if "image" in d and not isinstance(d["image"], str):
        _fail(source, "image", "must be a path string relative to the JSON")
    if not isinstance(d["regions"], list):
        _fail(source, "regions", "must be a list")
    for i, r in enumerate(d["regions"]):
        where = f"regions[{i}]"
        _check_keys(r, {"id", "polygons", "points", "mask_rle"}, {"id"}, source, where)
        if not _is_int(r["id"]):
            _fail(source, f"{where}.id", f"must be an integer, got {r['id']!r}")
        if not any(k in r for k in ("polygons", "points", "mask_rle")):
            _fail(source, where, "needs at least one of 'polygons', 'points', 'mask_rle'")
        if "polygons" in r:
            if not isinstance(r["polygons"], list):
                _fail(source, f"{where}.polygons", "must be a list of polygons")
            for j, poly in enumerate(r["polygons"]):
                _check_points(poly, h, w, source, f"{where}.polygons[{j}]", 3)
        if "points" in r:
            _check_points(r["points"], h, w, source, f"{where}.points", 1)
        if "mask_rle" in r:
            _check_rle(r["mask_rle"], h, w, source, f"{where}.mask_rle")
    if not isinstance(d["reflectance_edges"], list):
        _fail(source, "reflectance_edges", "must be a list")
    for i, s in enumerate(d["reflectance_edges"]):
        where = f"reflectance_edges[{i}]"
        _check_keys(s, {"points", "width"}, {"points", "width"}, source, where)
        _check_points(s["points"], h, w, source, f"{where}.points", 1)
        if not (_is_num(s["width"]) and s["width"] > 0):
            _fail(source, f"{where}.width", f"must be a positive number of pixels, got {s['width']!r}")
    if "reflectance_edge_mask_rle" in d:
        _check_rle(d["reflectance_edge_mask_rle"], h, w, source, "reflectance_edge_mask_rle")
    c = d["canny"]
    _check_keys(c, {"low", "high", "aperture", "l2gradient", "blur_sigma"},
                {"low", "high", "aperture", "l2gradient", "blur_sigma"}, source, "canny")
    for k in ("low", "high", "blur_sigma"):
        if not (_is_num(c[k]) and c[k] >= 0):
            _fail(source, f"canny.{k}", f"must be a non-negative number, got {c[k]!r}")
    if c["high"] < c["low"]:
        _fail(source, "canny.high", f"{c['high']} is below canny.low {c['low']}")
    if c["aperture"] not in (3, 5, 7) or not _is_int(c["aperture"]):
        _fail(source, "canny.aperture", f"must be 3, 5 or 7, got {c['aperture']!r}")
    if not isinstance(c["l2gradient"], bool):
        _fail(source, "canny.l2gradient", f"must be true or false, got {c['l2gradient']!r}")


_VALIDATORS = {1: _validate_v1}


def validate(d, source: str = "<annotation>") -> None:
    """Raise AnnotationError naming `source` and the first bad field."""
    if not isinstance(d, dict):
        raise AnnotationError(f"{source}: an annotation must be a JSON object")
    if d.get("schema") != SCHEMA:
        _fail(source, "schema", f"must be {SCHEMA!r}, got {d.get('schema')!r}")
    version = d.get("version")
    if version not in _VALIDATORS:
        _fail(source, "version", f"{version!r} is not a supported version {sorted(_VALIDATORS)}")
    _VALIDATORS[version](d, source)
