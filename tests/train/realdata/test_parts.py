"""Constant-reflectance parts of items that are not single-colour (train/realdata/parts.py)."""

import numpy as np

from train.realdata.items import Item
from train.realdata.parts import PartParams, uniform_parts

H, W = 120, 100
PARAMS = PartParams(min_area_px=400, erode_px=2)


def item(mask: np.ndarray) -> Item:
    return Item("0001_coat_0", "0001", 1, "coat", "upper-clothes", 0, (0, 0, H, W), int(mask.sum()), mask)


def coat(rng) -> np.ndarray:
    """A coat: a red body shaded top to bottom, a blue block on the right, a print at the bottom."""
    shade = np.linspace(1.0, 0.55, H)[:, None, None]        # smooth shading: lightness only
    img = np.zeros((H, W, 3))
    img[:, :60] = (200, 40, 40)
    img[:, 60:] = (40, 60, 190)
    img = img * shade
    yy, xx = np.mgrid[80:H, 0:60]
    img[80:H, 0:60] = np.where(((yy // 3 + xx // 3) % 2)[..., None] == 0, (250, 250, 250), (20, 20, 20))
    img += rng.normal(0, 0.8, img.shape)                     # sensor noise
    return np.clip(img, 0, 255).astype(np.uint8)


def test_colour_blocks_are_separate_parts_and_the_print_is_left_out():
    img = coat(np.random.default_rng(0))
    parts = uniform_parts(item(np.ones((H, W), bool)), img, PARAMS)
    assert len(parts) == 2
    red, blue = sorted(parts, key=lambda p: np.argwhere(p)[:, 1].mean())
    assert red[:80, :60].mean() > 0.6 and not red[:, 62:].any() and not red[82:].any()   # shading kept in
    assert blue[:, 60:].mean() > 0.6 and not blue[:, :58].any()
    for p in parts:                                          # parts stay off the item's outline
        assert not p[:2].any() and not p[-2:].any() and not p[:, :2].any() and not p[:, -2:].any()


def test_a_textured_item_has_no_part_and_small_pieces_are_dropped():
    rng = np.random.default_rng(1)
    noise = rng.integers(0, 255, (H, W, 3)).astype(np.uint8)             # texture everywhere
    assert uniform_parts(item(np.ones((H, W), bool)), noise, PARAMS) == []
    img = coat(rng)
    small = np.zeros((H, W), bool)
    small[10:30, 10:30] = True                                            # 400 px before erosion
    assert uniform_parts(item(small), img, PARAMS) == []
    assert uniform_parts(item(np.ones((H, W), bool)), img, PartParams(enabled=True, max_chroma_std=0.01)) == []
