import numpy as np
import pytest

from cloth_render.accessories.colours import draw_hair_colour, melanin_albedo
from cloth_render.textures.colour import ALBEDO_MAX, ALBEDO_MIN
from cloth_render.accessories.odds import Odds
from cloth_render.sample.accessories import AccessorySpec, draw_accessories
from cloth_render.config import AccessorySection
from cloth_render.configio import ConfigError, from_dict

ODDS = Odds(0.4, 0.1, 0.2, {"sneakers": 0.5, "boots": 0.25, "ankle_boots": 0.25}, 100)


def test_same_seed_same_accessories_and_round_trip():
    cfg = AccessorySection()
    a, b = draw_accessories(7, ODDS, cfg), draw_accessories(7, ODDS, cfg)
    assert a == b and AccessorySpec.from_dict(a.to_dict()) == a
    assert len({draw_accessories(s, ODDS, cfg).to_dict()["hair_albedo"][0] for s in range(20)}) > 10


def test_odds_are_the_measured_ones():
    specs = [draw_accessories(s, ODDS, AccessorySection(scarves=True)) for s in range(3000)]
    for name, p in (("bag", 0.4), ("scarf", 0.2), ("hat", 0.1)):
        share = np.mean([getattr(s, name) not in (None, False) for s in specs])
        assert abs(share - p) < 3.5 * np.sqrt(p * (1 - p) / len(specs)), name
    assert not any(s.hat and s.hair_style == "bun" for s in specs)        # a bun does not fit a hat
    shoes = [s.shoes for s in specs]
    assert abs(shoes.count("sneakers") / len(shoes) - 0.5) < 0.04 and "flats" not in shoes


def test_hat_odds_are_kept_although_buns_take_no_hat():
    specs = [draw_accessories(s, ODDS, AccessorySection(hat_odds=0.8)) for s in range(1000)]
    share = np.mean([s.hat is not None for s in specs])
    assert abs(share - 0.8) < 3.5 * np.sqrt(0.8 * 0.2 / len(specs))


def test_switches_and_overrides_leave_the_other_draws_alone():
    base = [draw_accessories(s, ODDS, AccessorySection(scarves=True)) for s in range(50)]
    off = [draw_accessories(s, ODDS, AccessorySection(scarves=True, bags=False, hair=False)) for s in range(50)]
    assert all(o.bag is None and o.hair_style is None for o in off)
    assert [b.shoes for b in base] == [o.shoes for o in off] and [b.scarf for b in base] == [o.scarf for o in off]
    always = [draw_accessories(s, ODDS, AccessorySection(scarves=True, scarf_odds=1.0)) for s in range(20)]
    assert all(a.scarf for a in always)


def test_config_section_validates():
    assert from_dict(AccessorySection, {"hat_odds": 0.5}).hat_odds == 0.5
    with pytest.raises(ConfigError, match="bag_odds"):
        from_dict(AccessorySection, {"bag_odds": 1.5})
    with pytest.raises(ConfigError, match="unknown key"):
        from_dict(AccessorySection, {"umbrellas": True})


def test_spec_rejects_unknown_items():
    with pytest.raises(ValueError, match="tophat"):
        AccessorySpec(1, "bob", "natural", (0.1, 0.1, 0.1), "flats", hat="tophat")


def test_hair_colours_follow_melanin_and_stay_in_range():
    light, brown, dark = (melanin_albedo(e, 0.0) for e in (0.03, 0.3, 4.0))
    assert light[0] > brown[0] > dark[0] and light[0] > light[2]        # blond is warm and bright
    assert dark == (ALBEDO_MIN,) * 3
    rng = np.random.default_rng(0)
    cols = [draw_hair_colour(rng) for _ in range(500)]
    assert {"natural", "grey"} <= {c[0] for c in cols} and any(c[0].startswith("dyed") for c in cols)
    assert all(ALBEDO_MIN <= x <= ALBEDO_MAX for _, a in cols for x in a)
