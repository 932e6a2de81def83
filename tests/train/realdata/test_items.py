import numpy as np
import pytest

from tests.helpers.realdata_fixture import (
    LABEL_MAP,
    MIN_AREA,
    SKIRT,
    TOP,
    parsed,
    photos,
)
from train.realdata.items import (
    ItemParams,
    extract_items,
    item_id,
    masked_crop,
    photo_of,
)
from train.realdata.parsing import ParsedPhoto

PARAMS = ItemParams(min_area=MIN_AREA)


def test_items_are_components_of_garment_labels_with_specks_dropped():
    ex = extract_items(parsed("0001"), PARAMS)
    # skin is excluded; the skirt speck (16 px, raster-first: component 0) and the hat are too small
    assert [i.item_id for i in ex.items] == ["0001_skirt_1", "0001_t-shirt_0"]
    assert (ex.n_small, ex.n_fragments) == (2, 0)
    skirt, top = ex.items
    assert (skirt.group, top.group) == ("skirt", "upper-clothes")
    assert skirt.area == top.area == 900
    # bounding box of rows 40..69, cols 15..44 plus the 4 px margin
    assert skirt.bbox == (36, 11, 74, 49)
    expected = np.zeros((38, 38), bool)
    expected[4:34, 4:34] = True
    np.testing.assert_array_equal(skirt.mask, expected)
    assert top.bbox == (6, 11, 44, 49)


def test_masked_crop_keeps_the_item_and_zeroes_the_rest():
    photo = parsed("0001")
    skirt = extract_items(photo, PARAMS).items[0]
    crop = masked_crop(skirt, photo.image)
    np.testing.assert_array_equal(crop[4:34, 4:34], photo.image[SKIRT])
    assert crop[~skirt.mask].sum() == 0
    assert crop.shape == (38, 38, 3)


def test_small_fraction_of_the_labels_largest_piece_is_a_fragment():
    img, lab = photos()["0001"]
    lab = lab.copy()
    lab[TOP] = 0
    lab[0:20, 50:60] = 2             # 200 px: not below min_area, but below 0.25 x the 900 px main piece
    lab[5:35, 10:40] = 2             # the t-shirt's main piece, second in raster order
    photo = ParsedPhoto("0001", None, img, lab, LABEL_MAP)
    ex = extract_items(photo, ItemParams(min_area=MIN_AREA, min_fraction_of_label=0.25))
    assert [i.item_id for i in ex.items] == ["0001_skirt_1", "0001_t-shirt_1"]
    assert ex.items[1].area == 900 and ex.n_fragments == 1


def test_item_ids_round_trip_to_photo_ids():
    assert item_id("img_07", "Upper Clothes", 3) == "img_07_upper-clothes_3"
    assert photo_of("img_07_upper-clothes_3") == "img_07"
    assert photo_of("0001_t-shirt_0") == "0001"


@pytest.mark.parametrize("margin", [0, 10])
def test_margin_is_clipped_to_the_photo(margin):
    img, lab = photos()["0002"]
    photo = ParsedPhoto("0002", None, img, lab, LABEL_MAP)
    dress = extract_items(photo, ItemParams(min_area=MIN_AREA, margin=margin)).items[0]
    assert dress.item_id == "0002_dress_0"
    assert dress.bbox == (max(10 - margin, 0), max(5 - margin, 0), min(70 + margin, 80), min(35 + margin, 60))
