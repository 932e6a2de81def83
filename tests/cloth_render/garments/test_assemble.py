"""Outfits prepared for the cloth (garments/assemble.py): a garment worn over a top is drafted
round it, one worn alone or over a bottom is not."""

import math

import pytest

from cloth_render.garments.assemble import prepare_outfit
from cloth_render.garments.catalogue import GARMENTS_YAML, garment_spec, load_catalogue
from cloth_render.garments.fabrics import FABRICS_YAML
from cloth_render.garments.fit import measured_fit
from cloth_render.garments.spec import OutfitSpec

SKIN, SPACING = 0.008, 0.01


@pytest.fixture(scope="module")
def rest_body():
    from cloth_render.avatars import default_body, get_model

    mdl = get_model()
    return mdl.rest(default_body()), mdl.faces


def prepared(rest_body, *types):
    cat = load_catalogue(GARMENTS_YAML, FABRICS_YAML)
    first = {t: next(x for x in cat.models if x.garment_type == t) for t in types}
    outfit = OutfitSpec(tuple(garment_spec(first[t], layer) for layer, t in enumerate(types)))
    return prepare_outfit(outfit, *rest_body, 0.05, 0.02, 0.012, SKIN, SPACING)


def test_an_outer_layer_is_drafted_round_the_top_under_it(rest_body):
    prep = prepared(rest_body, "trousers", "tshirt", "cardigan")
    # the t-shirt over the trousers is not grown (they meet at its hem), the cardigan over it is
    assert [g.drafted_offset_m for g in prep.garments] == pytest.approx([SKIN, SKIN, SKIN + SPACING])
    alone = prepared(rest_body, "cardigan").garments[0]
    assert alone.drafted_offset_m == pytest.approx(SKIN)
    m = prep.measurements
    over, bare = (measured_fit(g.flat, "outer", m)["ease_cm"] for g in (prep.garments[2], alone))
    # one layer spacing round the body: 2 pi x 1 cm more girth at the chest
    assert over - bare == pytest.approx(2 * math.pi * SPACING * 100, abs=0.5)


def test_a_garment_alone_is_drafted_for_the_body_grown_by_the_skin_offset_only(rest_body):
    for t in ("tshirt", "dress", "coat"):
        assert prepared(rest_body, t).garments[0].drafted_offset_m == pytest.approx(SKIN)
