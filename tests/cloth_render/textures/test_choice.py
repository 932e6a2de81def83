import math
from collections import Counter

import numpy as np
import pytest

from cloth_render.textures import TextureChoice, draw_choice, load_library, uv_transform
from tests.helpers.textures_fixture import procedural, write

STRIPES = {"colours": ["#8a3030", "#d0c8b0"], "widths": [1, 1], "repeats": 4}


@pytest.fixture
def lib(tmp_path):
    entries = [procedural(f"s{i}", params={"colour": f"#{40 + 10 * i:02x}3060"}) for i in range(6)]
    entries += [procedural("st0", "stripes", STRIPES, repeat_cm=20.0), procedural("st1", "stripes", STRIPES)]
    return load_library(write(tmp_path, entries))


def apply(m, uv):
    return (m @ np.array([uv[0], uv[1], 1.0]))[:2]


def test_scale_only(lib):
    e = lib.by_id("st0")                       # 20 cm tile
    m = uv_transform(TextureChoice("st0", 1.0, 0.0, (0.0, 0.0)), e)
    np.testing.assert_allclose(apply(m, (0.2, 0.1)), [1.0, 0.5])
    m = uv_transform(TextureChoice("st0", 2.0, 0.0, (0.25, 0.5)), e)   # 40 cm tile, shifted
    np.testing.assert_allclose(apply(m, (0.2, 0.1)), [0.75, 0.75])
    np.testing.assert_allclose(m[2], [0, 0, 1])


def test_rotation_turns_the_pattern_counter_clockwise(lib):
    e = lib.by_id("st0")
    m = uv_transform(TextureChoice("st0", 1.0, 90.0, (0.0, 0.0)), e)
    # Vertical stripes vary along s; turned by +90 degrees on the flat they vary along v.
    np.testing.assert_allclose(apply(m, (0.0, 0.2)), [1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(apply(m, (0.2, 0.0)), [0.0, -1.0], atol=1e-12)
    m30 = uv_transform(TextureChoice("st0", 1.0, 30.0, (0.0, 0.0)), e)
    # Walking one tile edge along the pattern's own s axis (at +30 degrees) advances s by exactly 1.
    d = 0.2 * np.array([math.cos(math.radians(30)), math.sin(math.radians(30))])
    np.testing.assert_allclose(apply(m30, d), [1.0, 0.0], atol=1e-12)
    # Distances are preserved up to the tile scale: the linear part is a scaled rotation.
    np.testing.assert_allclose(m30[:2, :2] @ m30[:2, :2].T, np.eye(2) / 0.2 ** 2, atol=1e-9)


def test_transform_refuses_the_wrong_entry(lib):
    with pytest.raises(ValueError, match="'s0'.*'st0'"):
        uv_transform(TextureChoice("s0", 1.0, 0.0, (0.0, 0.0)), lib.by_id("st0"))


def test_choice_round_trip_and_validation():
    c = TextureChoice("plaid-003", 1.2, -7.5, (0.25, 0.75))
    assert TextureChoice.from_dict(c.to_dict()) == c
    assert c.to_dict() == {"texture_id": "plaid-003", "scale": 1.2, "rotation_deg": -7.5, "offset": [0.25, 0.75]}
    with pytest.raises(ValueError, match="offset"):
        TextureChoice("x", 1.0, 0.0, (1.0, 0.0))
    with pytest.raises(ValueError, match="scale"):
        TextureChoice("x", 0.0, 0.0, (0.0, 0.0))
    with pytest.raises(ValueError, match="exactly the keys"):
        TextureChoice.from_dict({"texture_id": "x", "scale": 1.0})


def test_draw_is_reproducible_and_in_range(lib):
    a = [draw_choice(np.random.default_rng(7), lib) for _ in range(3)]
    assert a[0] == a[1] == a[2]
    rng = np.random.default_rng(1)
    draws = [draw_choice(rng, lib, scale_range=(0.5, 2.0), rotation_range=(-10.0, 20.0)) for _ in range(2000)]
    s = np.array([d.scale for d in draws])
    assert s.min() >= 0.5 and s.max() <= 2.0
    # log-uniform: the median is the geometric mean of the range
    assert np.median(s) == pytest.approx(1.0, abs=0.05)
    r = np.array([d.rotation_deg for d in draws])
    assert r.min() >= -10 and r.max() <= 20 and np.mean(r) == pytest.approx(5.0, abs=0.5)
    off = np.array([d.offset for d in draws])
    assert off.min() >= 0 and off.max() < 1


def test_draw_balances_families_and_honours_single_colour(lib):
    rng = np.random.default_rng(2)
    fams = Counter(lib.by_id(draw_choice(rng, lib).texture_id).family for _ in range(2000))
    # Six solids and two stripes, but each family is drawn half the time.
    assert fams["solid"] / 2000 == pytest.approx(0.5, abs=0.04)
    assert all(lib.by_id(draw_choice(rng, lib, single_colour=True).texture_id).single_colour for _ in range(50))
    assert not any(lib.by_id(draw_choice(rng, lib, single_colour=False).texture_id).single_colour
                   for _ in range(50))


def test_draw_with_empty_pool(tmp_path):
    only_stripes = load_library(write(tmp_path, [procedural("st", "stripes", STRIPES)]))
    with pytest.raises(ValueError, match="single_colour=True"):
        draw_choice(np.random.default_rng(0), only_stripes, single_colour=True)
