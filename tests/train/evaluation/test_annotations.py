import copy
import json

import numpy as np
import pytest

from tests.helpers.intrinsic_scene import annotation_doc
from train.evaluation import annotations as an


# ---------------------------------------------------------------- RLE
def test_rle_hand_case_starts_with_zero_run():
    m = np.array([[0, 1, 1], [1, 0, 0]], bool)
    assert an.rle_encode(m) == {"size": [2, 3], "counts": [1, 3, 2]}


def test_rle_mask_starting_with_one_has_empty_first_run():
    m = np.array([[1, 1, 0], [0, 0, 1]], bool)
    rle = an.rle_encode(m)
    assert rle["counts"] == [0, 2, 3, 1]
    assert (an.rle_decode(rle) == m).all()


def test_rle_round_trip_and_index_forms_agree():
    rng = np.random.default_rng(0)
    m = rng.random((17, 23)) > 0.6
    rle = an.rle_encode(m)
    assert (an.rle_decode(rle) == m).all()
    assert (an.rle_indices(rle) == np.flatnonzero(m)).all()
    assert an.rle_from_indices(np.flatnonzero(m), 17, 23) == rle
    assert an.rle_from_indices(np.array([], int), 2, 2) == {"size": [2, 2], "counts": [4]}


# ---------------------------------------------------------------- files
def test_load_names_file_on_bad_json(tmp_path):
    p = tmp_path / "x.json"
    p.write_text("{nope")
    with pytest.raises(an.AnnotationError, match="x.json"):
        an.load(p)


def test_save_load_round_trip(tmp_path):
    d = annotation_doc()
    d["regions"].append({"id": 4, "points": [[6, 0], [7, 0]],
                         "mask_rle": an.rle_encode(np.eye(6, 8, dtype=bool))})
    d["image"] = "x.png"
    a = an.from_dict(copy.deepcopy(d))
    an.save(a, tmp_path / "x.json")
    b = an.load(tmp_path / "x.json")
    assert b == a
    assert json.loads((tmp_path / "x.json").read_text())["regions"][1]["points"] == [[6.0, 0.0], [7.0, 0.0]]


# ---------------------------------------------------------------- raster
def test_polygon_includes_boundary_pixels_and_points_round_to_nearest():
    r = an.Region(1, polygons=(((1, 1), (3, 1), (3, 3), (1, 3)),), points=((5.4, 4.6),))
    m = an.region_mask(r, 6, 8)
    expect = np.zeros((6, 8), bool)
    expect[1:4, 1:4] = True
    expect[5, 5] = True
    assert (m == expect).all()


def test_subpixel_polygon_keeps_only_pixel_centres_inside():
    r = an.Region(1, polygons=(((0.6, 0.6), (2.4, 0.6), (2.4, 2.4), (0.6, 2.4)),))
    assert np.argwhere(an.region_mask(r, 5, 5)).tolist() == [[1, 1], [1, 2], [2, 1], [2, 2]]


def test_scribble_width_is_distance_to_polyline():
    thin = an.scribble_mask([an.Scribble(((0, 2), (4, 2)), 1)], 5, 5)
    wide = an.scribble_mask([an.Scribble(((0, 2), (4, 2)), 3)], 5, 5)
    assert np.argwhere(thin.any(axis=1)).ravel().tolist() == [2]
    assert np.argwhere(wide.any(axis=1)).ravel().tolist() == [1, 2, 3]
    assert wide.sum() == 15
    diag = an.scribble_mask([an.Scribble(((0, 0), (4, 4)), 1)], 5, 5)
    assert (diag == np.eye(5, dtype=bool)).all()


def test_regions_sharing_an_id_merge_and_different_ids_may_not_overlap():
    a = an.from_dict(annotation_doc(regions=[{"id": 2, "points": [[0, 0]]}, {"id": 2, "points": [[1, 0]]},
                                   {"id": 9, "points": [[7, 5]]}]))
    ids, labels = an.region_labels(a)
    assert ids == (2, 9)
    assert labels[0, 0] == labels[0, 1] == 1 and labels[5, 7] == 2 and (labels > 0).sum() == 3
    bad = an.from_dict(annotation_doc(regions=[{"id": 1, "points": [[0, 0]]}, {"id": 5, "points": [[0, 0]]}]))
    with pytest.raises(an.AnnotationError, match="b.json: field 'regions'.*id 1.*id 5"):
        an.region_labels(bad, "b.json")


def test_masks_compose_canny_scribbles_and_regions():
    # Left half dark, right half bright: Canny fires on the vertical step at x = 3.5.
    img = np.zeros((6, 8, 3), np.uint8)
    img[:, 4:] = 200
    canny = an.canny_edges(img, an.CannySettings(blur_sigma=0.0))
    cols = np.unique(np.argwhere(canny)[:, 1])
    assert set(cols) <= {3, 4} and canny.sum() >= 4
    rows_marked = [0, 1, 2]
    d = annotation_doc(regions=[{"id": 1, "polygons": [[[0, 3], [7, 3], [7, 5], [0, 5]]]}],
             reflectance_edges=[{"points": [[0, 1], [7, 1]], "width": 3}])
    m = an.masks(an.from_dict(d), img)
    assert (m.e_canny == canny).all()
    expect_r = canny.copy()
    expect_r[3:] = False
    assert (m.e_r == expect_r).all()
    expect_s = canny.copy()
    expect_s[:3] = False
    assert (m.e_s == expect_s).all() and not (m.e_r & m.e_s).any()
    assert m.regions.shape == (1, 6, 8) and m.regions[0, 3:].all() and not m.regions[0, :3].any()
    assert rows_marked == sorted(set(np.argwhere(m.e_r)[:, 0]))


def test_edge_mask_rle_counts_as_reflectance_and_is_removed_from_e_s():
    img = np.zeros((6, 8, 3), np.uint8)
    img[:, 4:] = 200
    edge = np.zeros((6, 8), bool)
    edge[:, 3:5] = True
    d = annotation_doc(regions=[{"id": 1, "mask_rle": an.rle_encode(np.ones((6, 8), bool))}],
             reflectance_edges=[], reflectance_edge_mask_rle=an.rle_encode(edge))
    m = an.masks(an.from_dict(d), img)
    assert m.e_r.sum() == m.e_canny.sum() > 0 and not m.e_s.any()


def test_masks_reject_image_of_other_size():
    with pytest.raises(an.AnnotationError, match="c.json: field 'height'/'width'"):
        an.masks(an.from_dict(annotation_doc()), np.zeros((5, 8, 3), np.uint8), "c.json")


def test_linear_to_srgb8_matches_the_standard_curve():
    # 0.0031308 -> 12.92 * 0.0031308 * 255 = 10.3; 0.2158605 is sRGB code 128 exactly.
    x = np.array([[[0.0, 0.0031308, 0.2158605]], [[-1.0, 1.0, 2.0]]], np.float32)
    assert an.linear_to_srgb8(x).tolist() == [[[0, 10, 128]], [[0, 255, 255]]]
