"""What the annotation page draws is what the metric sees: the overlay read back from the screen
pixel by pixel equals the metric's E_R, E_S and region masks of the saved file; Alt+click takes
the id under the cursor and Shift+Alt+click merges (both answered by the render worker)."""

import numpy as np

from tests.helpers.annotation_photos import BOUNDARY_X, H, W, photo
from tests.train.annotation_tool.page_helpers import (  # noqa: F401  (fixtures)
    BLUE_POLY,
    RED_POLY,
    at,
    browser,
    counts,
    drag,
    idle,
    open_page,
    page,
    polygon,
    served,
)
from train.evaluation import annotations as ann

# The colour on screen at the centre of every image pixel, as an H x W x 3 array.
SAMPLE = """() => {
  const v = annotator.view, src = document.getElementById("view"), c = document.createElement("canvas");
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext("2d"); ctx.drawImage(src, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data, out = [];
  for (let y = 0; y < v.h; y++) for (let x = 0; x < v.w; x++) {
    const [sx, sy] = v.toScreen(x, y), o = 4 * (Math.floor(sy) * c.width + Math.floor(sx));
    out.push(d[o], d[o + 1], d[o + 2]);
  }
  return out;
}"""


def screen(page):
    page.wait_for_selector("#view[data-state=ready]", state="attached", timeout=20000)
    return np.array(page.evaluate(SAMPLE), np.int64).reshape(H, W, 3)


def test_the_overlay_on_screen_is_the_metrics_masks(page, served):
    s, root = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    polygon(page, BLUE_POLY)
    page.keyboard.press("r")
    drag(page, [(BOUNDARY_X, 20), (BOUNDARY_X, 45), (BOUNDARY_X, 70)])
    page.keyboard.press("Control+s")
    idle(page)
    m = ann.masks(ann.load(root / "ann" / "p0.json"), photo(0))
    assert m.e_r.sum() > 20 and m.e_s.sum() > 50
    page.keyboard.press("2")                       # regions off
    page.keyboard.press("4")                       # E_S off: photo + E_R
    shown = screen(page)
    assert ((shown == (255, 40, 40)).all(axis=2) == m.e_r).all()
    plain = ~m.e_r
    assert (shown[plain] == photo(0)[plain]).all()          # elsewhere the photo's own pixels
    page.keyboard.press("3")                       # E_R off, E_S on
    page.keyboard.press("4")
    assert ((screen(page) == (40, 220, 255)).all(axis=2) == m.e_s).all()
    page.keyboard.press("4")                       # regions only
    page.keyboard.press("2")
    shown = screen(page)
    assert ((shown != photo(0)).any(axis=2) == m.region_union).all()


def test_alt_click_takes_the_id_and_shift_alt_click_merges(page, served):
    s, _ = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    polygon(page, BLUE_POLY)
    assert counts(page)["nregions"] == 2 and page.input_value("#region-id") == "3"
    page.keyboard.down("Alt")
    page.mouse.click(*at(page, 30, 45))            # the red block's region
    page.keyboard.up("Alt")
    page.wait_for_function("() => document.getElementById('region-id').value === '1'", timeout=5000)
    page.keyboard.down("Shift")
    page.keyboard.down("Alt")
    page.mouse.click(*at(page, 75, 45))            # the blue one: merged into 1
    page.keyboard.up("Alt")
    page.keyboard.up("Shift")
    page.wait_for_selector("#count-nregions:text-is('1')", timeout=10000)
    idle(page)
    assert counts(page)["regions"] == 36 * 56 + 46 * 56
