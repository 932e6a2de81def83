import math

import numpy as np
import pytest

from tests.helpers.realdata_fixture import MIN_AREA, parsed
from train.realdata import classify
from train.realdata.classify import (
    ClassifierParams,
    Features,
    features,
    fit,
    measure,
    score,
)
from train.realdata.items import ItemParams, extract_items


def test_constant_colour_has_no_outliers_and_no_texture():
    img = np.full((40, 40, 3), (150, 60, 30), np.uint8)
    f = features(img, np.ones((40, 40), bool))
    assert f.chroma_outliers == 0.0
    assert f.fine_texture == pytest.approx(0.0, abs=1e-4)


def test_chroma_outliers_is_the_share_of_the_second_colour():
    img = np.zeros((10, 10, 3), np.uint8)
    img[:6] = (200, 30, 30)     # 60 % red: the median (a*, b*) is red's
    img[6:] = (30, 30, 200)     # 40 % blue, far outside the 8-unit radius
    f = features(img, np.ones((10, 10), bool), ClassifierParams(erode_px=0))
    assert f.chroma_outliers == pytest.approx(0.4)


def test_big_items_are_measured_at_max_area():
    # vertical stripes 1 px wide at 200 x 200 become uniform grey when scaled to 100 x 100 (area 10^4)
    img = np.zeros((200, 200, 3), np.uint8)
    img[:, ::2] = 255
    full = features(img, np.ones((200, 200), bool), ClassifierParams(max_area=10**6))
    small = features(img, np.ones((200, 200), bool), ClassifierParams(max_area=10**4))
    assert full.fine_texture == pytest.approx(50.0, abs=0.5)   # L* 0 and 100 around a blurred 50
    assert small.fine_texture == pytest.approx(0.0, abs=1e-3)


def test_score_is_the_documented_logistic():
    p = ClassifierParams()
    f = Features(0.02, 0.5)
    z = p.bias + p.w_chroma * math.log(0.02 + 0.01) + p.w_texture * math.log(0.5 + 0.01)
    assert score(f, p) == pytest.approx(1 / (1 + math.exp(-z)))
    assert score(Features(0.0, 0.1), p) > score(Features(0.2, 0.1), p) > score(Features(0.2, 3.0), p)


def test_fixture_items_are_classified_as_built():
    got = {}
    for pid in ("0001", "0002"):
        photo = parsed(pid)
        for it in extract_items(photo, ItemParams(min_area=MIN_AREA)).items:
            s = score(classify.item_features(it, photo.image))
            got[it.item_id] = classify.is_single_colour(s)
    assert got == {"0001_skirt_1": True, "0001_t-shirt_0": False, "0002_dress_0": True, "0002_bag_0": False}


def test_shading_alone_leaves_the_skirt_features_near_zero():
    photo = parsed("0001")
    skirt = extract_items(photo, ItemParams(min_area=MIN_AREA)).items[0]
    f = classify.item_features(skirt, photo.image)
    assert f.chroma_outliers == 0.0       # the ramp changes a*b* by < 8 units
    assert f.fine_texture < 0.3           # only 8-bit rounding of a linear ramp is left


def test_fit_finds_the_separating_direction():
    rng = np.random.default_rng(0)
    plain = [Features(float(c), float(t)) for c, t in zip(rng.uniform(0, 0.02, 30), rng.uniform(0.1, 0.6, 30))]
    busy = [Features(float(c), float(t)) for c, t in zip(rng.uniform(0.1, 0.6, 30), rng.uniform(1.5, 6, 30))]
    w_c, w_t, b = fit(plain + busy, [True] * 30 + [False] * 30)
    assert w_c < 0 and w_t < 0
    p = ClassifierParams(w_chroma=w_c, w_texture=w_t, bias=b, threshold=0.5)
    assert all(score(f, p) > 0.5 for f in plain) and all(score(f, p) < 0.5 for f in busy)


def test_measure_counts_by_hand():
    m = measure([True, True, False, False, True], [True, False, True, False, True])
    assert (m.true_pos, m.false_pos, m.false_neg) == (2, 1, 1)
    assert m.precision == pytest.approx(2 / 3) and m.recall == pytest.approx(2 / 3)
    assert math.isnan(measure([False], [False]).precision)
