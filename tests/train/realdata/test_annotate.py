import numpy as np

from tests.helpers.realdata_fixture import (
    LABEL_MAP,
    MIN_AREA,
    H,
    W,
    band_0002,
    parsed,
    photos,
)
from train.evaluation import annotations
from train.realdata.annotate import (
    AnnotateParams,
    annotate,
    person_segments,
    reflectance_edge_mask,
)
from train.realdata.items import ItemParams, extract_items
from train.realdata.parsing import ParsedPhoto


def band_0001() -> np.ndarray:
    """By hand, from OpenCV's 5 x 5 elliptic kernel (|dy| <= 1 and |dx| <= 2, or dy = +-2, dx = 0)."""
    b = np.zeros((H, W), bool)
    b[38:40, 15:45] = True    # t-shirt side of the t-shirt / skirt boundary
    b[40:42, 15:45] = True    # skirt side
    b[68, 20:40] = True       # skirt two rows above the legs: straight up only
    b[69, 18:42] = True       # skirt one row above: two columns either side
    b[70:72, 20:40] = True    # legs side
    return b


def test_reflectance_edges_are_the_bands_between_clearly_different_segments():
    for pid, expected in (("0001", band_0001()), ("0002", band_0002())):
        band, pairs = reflectance_edge_mask(parsed(pid))
        np.testing.assert_array_equal(band, expected, err_msg=pid)
        assert all(p.kept and p.delta_e >= AnnotateParams().min_delta_e for p in pairs)
    assert len(reflectance_edge_mask(parsed("0001"))[1]) == 2   # t-shirt/skirt and skirt/skin


def test_boundaries_between_similar_colours_are_not_reflectance_edges():
    img, lab = photos()["0001"]
    img = img.copy()
    img[10:40, 15:45] = img[40, 15:45]          # t-shirt now the skirt's top-row colour
    band, pairs = reflectance_edge_mask(ParsedPhoto("x", None, img, lab, LABEL_MAP))
    judged = {p.kept for p in pairs}
    assert judged == {True, False}               # skirt/skin kept, t-shirt/skirt dropped
    assert not band[38:42].any() and band[69, 18:42].all()


def test_background_is_not_a_person_segment():
    seg = person_segments(parsed("0001"))
    assert seg[0, 30] == 0 and len(np.unique(seg)) == 1 + 5   # speck, skirt, t-shirt, skin, hat


def test_annotation_regions_are_eroded_single_colour_items_and_validate():
    photo = parsed("0001")
    skirt = extract_items(photo, ItemParams(min_area=MIN_AREA)).items[0]
    ann, summary = annotate(photo, [skirt], "0001.png")
    d = annotations.to_dict(ann)
    annotations.validate(d, "fixture")
    assert d["source"] == "auto-parsing" and d["image"] == "0001.png"
    assert [r["id"] for r in d["regions"]] == [1]
    region = np.zeros((H, W), bool)
    region[43:67, 18:42] = True                  # rows 40..69, cols 15..44 eroded by 3 px
    np.testing.assert_array_equal(annotations.rle_decode(d["regions"][0]["mask_rle"]), region)
    np.testing.assert_array_equal(annotations.rle_decode(d["reflectance_edge_mask_rle"]), band_0001())
    assert summary == {"regions": {"1": "0001_skirt_1"}, "part_regions": 0, "region_pixels": 24 * 24,
                       "edge_band_pixels": int(band_0001().sum()), "boundaries_judged": 2, "boundaries_kept": 2}
    assert d["canny"] == {"low": 20.0, "high": 50.0, "aperture": 3, "l2gradient": True, "blur_sigma": 1.0}


def test_metric_masks_follow_from_the_annotation():
    photo = parsed("0001")
    skirt = extract_items(photo, ItemParams(min_area=MIN_AREA)).items[0]
    ann, _ = annotate(photo, [skirt], "0001.png", AnnotateParams())
    m = annotations.masks(ann, photo.image)
    assert m.e_r.any() and not (m.e_r & ~band_0001()).any()
    # the skirt's interior is a smooth ramp: no Canny edge, hence no E_S, inside the region
    assert not m.e_s.any()
