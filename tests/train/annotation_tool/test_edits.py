"""The edit log replays with the metric's rasterisers, and derive() sees what train.evaluate sees."""

import numpy as np
import pytest

from tests.helpers.annotation_photos import BLUE, H, RED, W, photo, weak_annotation
from train.annotation_tool import edits
from train.annotation_tool.edits import NONE, EditError, Replayer
from train.evaluation import annotations as ann

POLY_RED = [[10, 15], [49, 15], [49, 74], [10, 74]]
SCRIBBLE = {"op": "scribble", "width": 3, "points": [[49.5, 16], [49.5, 73]]}


def replay(ops, base=None, r=None):
    return (r or Replayer()).replay("p0", base, ops, H, W, "test")


def test_polygon_uses_the_metrics_fill_and_brush_its_scribble_raster():
    s = replay([{"op": "polygon", "id": 7, "points": POLY_RED},
                {"op": "brush", "id": 8, "width": 5, "points": [[70, 40], [90, 40]]}])
    want_poly = ann.region_mask(ann.Region(7, polygons=(tuple(map(tuple, POLY_RED)),)), H, W)
    want_brush = ann.scribble_mask([ann.Scribble(((70.0, 40.0), (90.0, 40.0)), 5.0)], H, W)
    assert np.array_equal(s.labels == 7, want_poly & ~want_brush)
    assert np.array_equal(s.labels == 8, want_brush)
    assert ((s.labels == NONE) == ~(want_poly | want_brush)).all()


def test_painting_takes_pixels_from_other_ids_and_null_erases():
    s = replay([{"op": "polygon", "id": 1, "points": POLY_RED},
                {"op": "brush", "id": 2, "width": 9, "points": [[30, 45]]},
                {"op": "polygon", "id": None, "points": [[10, 15], [20, 15], [20, 25]]}])
    assert (s.labels == 2).sum() > 0 and (s.labels[43:48, 28:33] == 2).all()
    assert s.labels[15, 12] == NONE and s.labels[60, 20] == 1
    a = edits.to_annotation(s, "p0.png")
    ids, _ = ann.region_labels(a)          # no overlap error: one id per pixel by construction
    assert ids == (1, 2)


def test_saved_annotation_gives_the_masks_the_page_was_shown():
    r = Replayer()
    img = photo()
    s = replay([{"op": "polygon", "id": 1, "points": POLY_RED},
                {"op": "polygon", "id": 2, "points": [[50, 15], [99, 15], [99, 74], [50, 74]]}, SCRIBBLE], r=r)
    shown = r.masks(s, img)
    d = ann.to_dict(edits.to_annotation(s, "p0.png"))
    ann.validate(d, "saved")
    again = ann.masks(ann.from_dict(d), img)
    for name in ("e_canny", "e_r", "e_s", "labels"):
        assert np.array_equal(getattr(shown, name), getattr(again, name)), name
    assert again.e_r.sum() > 20 and again.e_s.sum() > 50
    assert d["source"] == "human" and d["reflectance_edges"][0]["width"] == 3


def test_weak_base_round_trips_and_the_eraser_cuts_its_band_and_scribbles():
    base = weak_annotation("p0.png")
    img = photo()
    r = Replayer()
    s0 = replay([], base, r)
    assert np.array_equal(r.masks(s0, img).e_r, ann.masks(ann.from_dict(base), img).e_r)
    s = replay([SCRIBBLE, {"op": "scribble-erase", "width": 12, "points": [[49.5, 10], [49.5, 80]]}], base, r)
    assert s.scribbles == () and not s.edge_mask.any()
    assert r.masks(s, img).e_r.sum() == 0
    # A partial erase splits the scribble in two and leaves the rest marked.
    s = replay([SCRIBBLE, {"op": "scribble-erase", "width": 4, "points": [[40, 45], [60, 45]]}], None, r)
    assert len(s.scribbles) == 2
    m = ann.scribble_mask(s.scribbles, H, W)
    assert not m[43:48, 48:52].any() and m[20, 49] and m[70, 50]


def test_merge_joins_two_regions():
    base = weak_annotation()
    s = replay([{"op": "merge", "id": 2, "into": 1}], base)
    assert set(np.unique(s.labels)) == {NONE, 1} and (s.labels == 1).sum() == (60 * 90)
    with pytest.raises(EditError, match=r"edit 0 \(merge\): field 'into': must be a 32-bit integer, got None"):
        replay([{"op": "merge", "id": 2, "into": None}], base)


def test_untouched_scribbles_are_kept_as_drawn():
    far = {"op": "scribble", "width": 2, "points": [[5, 5], [5, 30]]}
    s = replay([far, {"op": "scribble-erase", "width": 4, "points": [[90, 80]]}])
    assert s.scribbles == (ann.Scribble(((5.0, 5.0), (5.0, 30.0)), 2.0),)


def test_replay_resumes_from_a_cached_prefix(monkeypatch):
    r = Replayer()
    ops = [{"op": "polygon", "id": 1, "points": POLY_RED}, SCRIBBLE]
    first = replay(ops, r=r)
    calls = []
    monkeypatch.setattr(edits, "apply_op", lambda st, op: calls.append(op) or first)
    assert replay(ops, r=r) is first and calls == []                   # same log: nothing re-run
    replay(ops + [SCRIBBLE], r=r)
    assert len(calls) == 1                                               # one new edit: one step


@pytest.mark.parametrize("op, msg", [
    ({"op": "lasso", "points": [[1, 1]]}, "edit 0: field 'op'"),
    ({"op": "polygon", "id": 1, "points": [[1, 1], [2, 2]]}, "edit 0 (polygon): field 'points': must be a list of at least 3"),
    ({"op": "brush", "id": 1, "width": 3, "points": [[1, 1], [500, 2]]}, "lies outside the 120x90 image"),
    ({"op": "brush", "id": "a", "width": 3, "points": [[1, 1]]}, "field 'id': must be a 32-bit integer"),
    ({"op": "brush", "width": 3, "points": [[1, 1]]}, "field 'id': missing"),
    ({"op": "scribble", "width": 0, "points": [[1, 1]]}, "field 'width'"),
    ({"op": "scribble", "width": 2, "points": [[1, 1]], "colour": "red"}, "field 'colour': unknown"),
    ({"op": "scribble", "width": 2, "points": [[1, float("nan")]]}, "must be finite"),
])
def test_bad_edits_name_the_edit_and_field(op, msg):
    with pytest.raises(EditError, match=msg.replace("(", r"\(").replace(")", r"\)")):
        replay([op])


def test_bad_base_names_the_field():
    base = weak_annotation()
    base["regions"][0]["id"] = "one"
    with pytest.raises(ann.AnnotationError, match=r"test: field 'regions\[0\].id'"):
        replay([], base)
    small = ann.to_dict(ann.Annotation(10, 10, "human"))
    with pytest.raises(ann.AnnotationError, match="annotation is 10x10 .* the photo is 90x120"):
        replay([], small)


def test_label_runs_and_counts_describe_the_masks():
    r = Replayer()
    s = replay([{"op": "polygon", "id": 3, "points": POLY_RED}, SCRIBBLE], r=r)
    runs = edits.label_runs(s.labels)
    assert sum(runs["lengths"]) == H * W and set(runs["values"]) == {None, 3}
    flat = np.repeat([NONE if v is None else v for v in runs["values"]], runs["lengths"])
    assert np.array_equal(flat.reshape(H, W), s.labels)
    c = edits.counts(s, r.masks(s, photo()))
    assert c["regions"] == {"3": int((s.labels == 3).sum())} and c["scribbles"] == 1
    assert c["region_pixels"] == (s.labels == 3).sum() and c["e_r"] > 0
    assert BLUE[1].start == 50 and RED[1].stop == 50
