"""Measured ease and fit classes (garments/fit.py): analytic rows, then real templates."""

import numpy as np
import pytest

from cloth_render.garments.fit import FIT_CLASSES, measured_fit, width_at_row
from cloth_render.garments.templates import TEMPLATES


def test_width_at_row_of_a_rectangle_and_a_u_shape():
    rect = np.array([[0, 0], [10, 0], [10, 4], [0, 4]], float)
    assert width_at_row(rect, 2.0) == pytest.approx(10.0)
    assert width_at_row(rect, 5.0) == 0.0
    # a U: two 2-wide arms above y = 2, one 10-wide bar below
    u = np.array([[0, 0], [10, 0], [10, 6], [8, 6], [8, 2], [2, 2], [2, 6], [0, 6]], float)
    assert width_at_row(u, 1.0) == pytest.approx(10.0)
    assert width_at_row(u, 4.0) == pytest.approx(4.0)


@pytest.fixture(scope="module")
def body():
    from cloth_render.avatars import default_body, get_model
    from cloth_render.garments.measure import measure_body

    mdl = get_model()
    return measure_body(mdl.rest(default_body()), mdl.faces)


def mid(gtype, **over):
    t = TEMPLATES[gtype]
    return {**{k: 0.5 * (lo + hi) for k, (lo, hi) in t.PARAM_RANGES.items()}, **over}


def fit_of(gtype, m, **over):
    t = TEMPLATES[gtype]
    return measured_fit(t.build("g", mid(gtype, **over), m), t.ROLE, m)


def test_measured_ease_follows_the_pattern_parameter(body):
    lo, hi = TEMPLATES["tshirt"].PARAM_RANGES["chest_ease_cm"]
    a, b = fit_of("tshirt", body, chest_ease_cm=lo), fit_of("tshirt", body, chest_ease_cm=hi)
    assert a["at"] == "chest" and b["ease_cm"] - a["ease_cm"] == pytest.approx(hi - lo, abs=0.5)
    lo, hi = TEMPLATES["jeans"].PARAM_RANGES["hip_ease_cm"]
    a, b = fit_of("jeans", body, hip_ease_cm=lo), fit_of("jeans", body, hip_ease_cm=hi)
    # the outseam is a smoothed curve through the hip point: a little under the full step there
    assert a["at"] == "hip" and b["ease_cm"] - a["ease_cm"] == pytest.approx(hi - lo, abs=1.0)


@pytest.mark.parametrize("gtype", sorted(t for t in TEMPLATES if t != "scarf"))
def test_every_type_measures_a_positive_ease_and_a_class(body, gtype):
    f = fit_of(gtype, body)
    assert f["class"] in FIT_CLASSES and 0.0 < f["ease_cm"] < 80.0


def test_a_scarf_has_no_chest_or_hip_fit(body):
    # its ends cross the chest line: measured there it read as a garment ~70 cm too tight
    assert fit_of("scarf", body) == {}


def test_leggings_are_fitted_and_coats_loose(body):
    assert fit_of("leggings", body)["class"] == "fitted"
    assert fit_of("coat", body)["class"] == "loose"
    # facings (lapels, collar) are doubled cloth, not girth: a blazer measures like its bodice
    assert fit_of("blazer", body)["ease_cm"] < fit_of("coat", body)["ease_cm"]
