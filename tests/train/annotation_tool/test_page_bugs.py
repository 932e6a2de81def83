"""The annotation page's bugs of issue 34, each driven with real mouse and keyboard events in
headless Chromium: strokes outside the photo, following #id in the URL, degenerate polygons,
shortcuts after typing in a width field, and the mode of the files a save writes."""

import os
import stat

import pytest

from tests.train.annotation_tool.page_helpers import (  # noqa: F401  (fixtures)
    RED_POLY,
    at,
    browser,
    counts,
    drag,
    idle,
    open_page,
    page,
    polygon,
    saved,
    served,
)


def zoom_out(page, times=3):
    for _ in range(times):
        page.keyboard.press("-")


def test_a_scribble_outside_the_photo_adds_nothing(page, served):
    s, root = served
    open_page(page, s.url)
    zoom_out(page)                               # a wide margin round the photo
    page.keyboard.press("s")                     # snap off: the points are where the mouse was
    page.keyboard.press("r")
    drag(page, [(-12, 10), (-12, 45), (-8, 80)])         # in the margin left of the photo
    c = counts(page)
    assert c["scribbles"] == 0 and c["er"] == 0, c
    assert page.get_attribute("body", "data-dirty") == "0"
    assert "outside the photo" in page.inner_text("#message")
    # A stroke that enters the photo keeps only its part inside, starting on the border.
    drag(page, [(-20, 30), (-5, 30), (30, 30)])
    page.keyboard.press("Control+s")
    idle(page)
    (scribble,) = saved(root)["reflectance_edges"]
    xs = [p[0] for p in scribble["points"]]
    assert min(xs) >= -0.5 and sum(abs(x + 0.5) < 1e-6 for x in xs) == 1, scribble["points"]
    assert abs(max(xs) - 30) < 0.6 and all(abs(p[1] - 30) < 0.6 for p in scribble["points"])


def test_changing_the_hash_opens_that_photo(page, served):
    s, root = served
    open_page(page, s.url)
    page.goto(f"{s.url}/#p1")                     # typed into the address bar: same document
    page.wait_for_selector("#photo-name:text-is('p1')", timeout=5000)
    idle(page)
    polygon(page, RED_POLY)
    page.keyboard.press("Control+s")
    idle(page)
    assert (root / "ann" / "p1.json").is_file() and not (root / "ann" / "p0.json").exists()
    polygon(page, [(60, 20), (90, 20), (90, 60)])          # unsaved: leaving asks first
    page.goto(f"{s.url}/#p2")
    page.wait_for_selector("#guard:not([hidden])", timeout=5000)
    page.click("#guard-cancel")
    assert page.inner_text("#photo-name") == "p1" and page.evaluate("location.hash") == "#p1"
    page.goto(f"{s.url}/#nope")
    page.wait_for_selector("#message:has-text('#nope')", timeout=5000)
    assert page.inner_text("#photo-name") == "p1" and page.evaluate("location.hash") == "#p1"


def test_degenerate_polygons_are_refused_with_a_message(page, served):
    s, _ = served
    open_page(page, s.url)
    page.keyboard.press("p")
    for pt in [(10, 20), (40, 20)]:
        page.mouse.click(*at(page, *pt))
    page.keyboard.press("Enter")
    idle(page)
    assert "at least 3 corners" in page.inner_text("#message") and counts(page)["regions"] == 0
    page.mouse.click(*at(page, 40, 60))           # the two corners are still there: add a third
    page.keyboard.press("Enter")
    idle(page)
    assert counts(page)["nregions"] == 1 and counts(page)["regions"] > 500
    before = counts(page)
    page.keyboard.press("Escape")
    for pt in [(60, 10), (80, 10), (100, 10)]:     # three corners on one line
        page.mouse.click(*at(page, *pt))
    page.keyboard.press("Enter")
    idle(page)
    assert "no area" in page.inner_text("#message") and counts(page) == before


def test_shortcuts_work_after_typing_a_width(page, served):
    s, _ = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    assert counts(page)["nregions"] == 1
    page.click("#brush-width")
    page.keyboard.press("Control+a")
    page.keyboard.type("25")
    page.keyboard.press("r")                      # a letter: the shortcut, not the field
    assert page.get_attribute("button[data-tool=scribble]", "aria-pressed") == "true"
    assert page.input_value("#brush-width") == "25" and page.evaluate("annotator.settings.brushWidth") == 25
    page.click("#scribble-width")
    page.keyboard.press("Control+a")
    page.keyboard.type("6")
    page.keyboard.press("Control+z")              # undoes the polygon, not the typing
    idle(page)
    assert counts(page)["nregions"] == 0
    assert page.input_value("#scribble-width") == "6" and page.evaluate("annotator.settings.scribbleWidth") == 6
    page.click("#region-id")
    page.keyboard.press("Control+a")
    page.keyboard.type("7")
    page.keyboard.press("Enter")                  # Enter ends the typing; then keys are shortcuts
    page.keyboard.press("b")
    assert page.get_attribute("button[data-tool=brush]", "aria-pressed") == "true"
    assert page.evaluate("annotator.settings.regionId") == 7


@pytest.fixture
def umask_022():
    old = os.umask(0o022)
    yield
    os.umask(old)


def test_saved_files_are_readable_like_any_other_file(page, served, umask_022):
    s, root = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    page.keyboard.press("Control+s")
    idle(page)
    polygon(page, [(60, 20), (90, 20), (90, 60)])
    page.keyboard.press("Control+s")
    idle(page)
    files = [root / "ann" / "p0.json", root / "ann" / ".annotate" / "status.json",
             *(root / "ann" / ".annotate" / "history" / "p0").glob("*.json")]
    assert len(files) == 3
    for f in files:
        assert stat.S_IMODE(f.stat().st_mode) == 0o644, (f, oct(f.stat().st_mode))
