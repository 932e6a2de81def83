"""Shared pieces of the annotation page's browser tests (test_page_*.py): a headless Chromium, a
served folder of small photos, and mouse / keyboard helpers that address image pixels through the
DOM (the #photo element is placed exactly over the image, whatever the zoom)."""

from __future__ import annotations

import json

import pytest

from tests.helpers.annotation_photos import H, W, write_photos
from tests.helpers.browser import launch
from train.annotation_tool.server import Running
from train.annotation_tool.store import PhotoStore

sync_api = pytest.importorskip("playwright.sync_api")
RED_POLY = [(12, 17), (47, 17), (47, 72), (12, 72)]
BLUE_POLY = [(52, 17), (97, 17), (97, 72), (52, 72)]


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()


@pytest.fixture
def served(tmp_path):
    write_photos(tmp_path / "photos", 3)
    with Running(PhotoStore(tmp_path / "photos", tmp_path / "ann")) as s:
        yield s, tmp_path


def new_page(browser, errors: list, viewport=(1000, 640)):
    ctx = browser.new_context(viewport={"width": viewport[0], "height": viewport[1]})
    pg = ctx.new_page()
    pg.on("pageerror", lambda e: errors.append(str(e)))
    return ctx, pg


@pytest.fixture
def page(browser):
    errors: list = []
    ctx, pg = new_page(browser, errors)
    yield pg
    ctx.close()
    assert errors == []


def idle(page, timeout=20000):
    page.wait_for_selector("body[data-sync=idle]", state="attached", timeout=timeout)


def open_page(page, url, photo="p0"):
    page.goto(f"{url}/#{photo}")
    idle(page)
    assert page.inner_text("#photo-name") == photo


def at(page, x, y, w=W, h=H):
    """Client coordinates of image point (x, y) (pixel centres at integers), from the DOM alone."""
    box = page.locator("#photo").bounding_box()
    return box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h


def polygon(page, pts, close="Enter"):
    page.keyboard.press("p")
    for x, y in pts:
        page.mouse.click(*at(page, x, y))
    page.keyboard.press(close)
    idle(page)


def drag(page, pts, steps=8, w=W, h=H):
    page.mouse.move(*at(page, *pts[0], w, h))
    page.mouse.down()
    for x, y in pts[1:]:
        page.mouse.move(*at(page, x, y, w, h), steps=steps)
    page.mouse.up()
    idle(page)


def counts(page):
    return {k: int(page.inner_text(f"#count-{k}")) for k in ("regions", "nregions", "er", "es", "canny", "scribbles")}


def region_pixels(page) -> dict:
    """{region id: pixels} from the page's region list."""
    return {li.get_attribute("data-id"): int(li.inner_text().split(":")[1].split()[0])
            for li in page.locator("#region-list li").all()}


def saved(root, photo="p0") -> dict:
    return json.loads((root / "ann" / f"{photo}.json").read_text())
