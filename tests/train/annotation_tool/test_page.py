"""The annotation page in a real headless Chromium: mouse-drawn regions and E_R scribbles are saved
as valid annotations whose metric masks match what the page showed; reload, undo / redo, the
unsaved-change guard, zoom, a malformed file on disk and a weak starting annotation."""

import json

import numpy as np
import pytest

from tests.helpers.annotation_photos import BOUNDARY_X, H, W, weak_annotation, write_json, write_photos
from train.annotation_tool.server import Running
from train.annotation_tool.store import PhotoStore
from train.evaluation import annotations as ann
from train.evaluation.autoannotate import AutoAnnotateConfig
from train.evaluation.evaluate import evaluate_edge_metric, make_method, read_srgb_image
from train.evaluation.metric import MetricConfig

from tests.train.annotation_tool.page_helpers import BLUE_POLY, RED_POLY, browser, sync_api  # noqa: F401


@pytest.fixture
def served(tmp_path):
    write_photos(tmp_path / "photos", 3)
    write_json(tmp_path / "weak" / "p2.json", weak_annotation("p2.png"))
    with Running(PhotoStore(tmp_path / "photos", tmp_path / "ann", tmp_path / "weak")) as s:
        yield s, tmp_path


@pytest.fixture
def page(browser):
    ctx = browser.new_context(viewport={"width": 1000, "height": 640})
    pg = ctx.new_page()
    errors = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    yield pg
    ctx.close()
    assert errors == []


def open_page(page, url, photo="p0"):
    page.goto(f"{url}/#{photo}")
    idle(page)
    assert page.inner_text("#photo-name") == photo


def idle(page):
    page.wait_for_selector("body[data-sync=idle]", state="attached", timeout=20000)


def at(page, x, y):
    """Client coordinates of image point (x, y) (pixel centres at integers), from the DOM alone."""
    box = page.locator("#photo").bounding_box()
    return box["x"] + (x + 0.5) * box["width"] / W, box["y"] + (y + 0.5) * box["height"] / H


def polygon(page, pts):
    page.keyboard.press("p")
    for x, y in pts:
        page.mouse.click(*at(page, x, y))
    page.keyboard.press("Enter")
    idle(page)


def drag(page, pts, steps=8):
    page.mouse.move(*at(page, *pts[0]))
    page.mouse.down()
    for x, y in pts[1:]:
        page.mouse.move(*at(page, x, y), steps=steps)
    page.mouse.up()
    idle(page)


def scribble(page, pts):
    page.keyboard.press("r")
    drag(page, pts)


def counts(page):
    return {k: int(page.inner_text(f"#count-{k}")) for k in ("regions", "nregions", "er", "es", "canny", "scribbles")}


def metric_counts(json_path, photo_path):
    m = ann.masks(ann.load(json_path), read_srgb_image(photo_path)[0], str(json_path))
    return {"regions": int(m.region_union.sum()), "nregions": len(m.region_ids), "er": int(m.e_r.sum()),
            "es": int(m.e_s.sum()), "canny": int(m.e_canny.sum())}, m


def test_draw_save_reload_and_score(page, served):
    s, root = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    page.keyboard.press("n")
    polygon(page, BLUE_POLY)
    scribble(page, [(BOUNDARY_X, 20), (BOUNDARY_X, 45), (BOUNDARY_X, 70)])
    shown = counts(page)
    assert shown["nregions"] == 2 and shown["er"] > 20 and shown["es"] > 50 and shown["scribbles"] == 1
    assert page.get_attribute("body", "data-dirty") == "1"
    page.keyboard.press("Control+s")
    idle(page)
    assert page.inner_text("#message").startswith("Saved ") and page.get_attribute("body", "data-dirty") == "0"

    saved = root / "ann" / "p0.json"
    d = json.loads(saved.read_text())
    ann.validate(d, str(saved))
    assert d["source"] == "human" and len(d["reflectance_edges"]) == 1
    got, m = metric_counts(saved, root / "photos" / "p0.png")
    assert got == {k: shown[k] for k in got}
    assert m.labels[45, 30] != m.labels[45, 75] and m.labels[45, 30] > 0 and m.labels[45, 75] > 0
    assert m.e_r[15:75, 46:54].sum() == m.e_r.sum()          # the scribble landed on the boundary

    page.reload()
    idle(page)
    assert counts(page) == shown and page.input_value("#status") == "in progress"
    assert page.get_attribute("body", "data-dirty") == "0"
    rows = evaluate_edge_metric(root / "ann", "annotated", [make_method("image-as-R")], MetricConfig(),
                                AutoAnnotateConfig(), None)
    assert rows[0]["per_item"][0]["n_er"] == shown["er"] and rows[0]["per_item"][0]["n_es"] == shown["es"]


def test_undo_redo_and_erase(page, served):
    s, _ = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    one = counts(page)
    scribble(page, [(BOUNDARY_X, 20), (BOUNDARY_X, 70)])
    two = counts(page)
    assert two["er"] > 0 and two["scribbles"] == 1
    page.keyboard.press("Control+z")
    idle(page)
    assert counts(page) == one
    page.keyboard.press("Control+Shift+z")
    idle(page)
    assert counts(page) == two
    page.keyboard.press("e")                     # erase mode: the scribble tool cuts E_R
    page.fill("#scribble-width", "8")
    page.dispatch_event("#scribble-width", "change")
    scribble(page, [(BOUNDARY_X, 10), (BOUNDARY_X, 80)])
    assert counts(page)["er"] == 0
    page.click("#undo")
    idle(page)
    assert counts(page) == two
    page.click("#redo")
    idle(page)
    polygon(page, [(5, 5), (60, 5), (60, 85), (5, 85)])      # erase mode: the polygon clears regions
    assert counts(page)["regions"] == 0


def test_unsaved_changes_are_guarded(page, served):
    s, root = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    page.keyboard.press(".")
    page.wait_for_selector("#guard:not([hidden])")
    page.click("#guard-cancel")
    assert page.inner_text("#photo-name") == "p0" and page.is_hidden("#guard")
    page.click("#next")
    page.click("#guard-save")
    page.wait_for_selector("#photo-name:text-is('p1')")
    idle(page)
    assert (root / "ann" / "p0.json").is_file() and counts(page)["regions"] == 0
    polygon(page, BLUE_POLY)
    page.keyboard.press(",")
    page.click("#guard-discard")
    page.wait_for_selector("#photo-name:text-is('p0')")
    idle(page)
    assert counts(page)["nregions"] == 1 and not (root / "ann" / "p1.json").exists()


def test_zoom_and_pan_keep_the_mouse_on_the_right_pixel(page, served):
    s, root = served
    open_page(page, s.url)
    before = page.locator("#photo").bounding_box()
    box = page.locator("#stage").bounding_box()
    page.mouse.move(*at(page, 30, 45))
    page.mouse.wheel(0, -400)                    # zoom in at the cursor
    page.keyboard.down(" ")
    page.mouse.move(box["x"] + 300, box["y"] + 300)
    page.mouse.down()
    page.mouse.move(box["x"] + 360, box["y"] + 330, steps=4)
    page.mouse.up()
    page.keyboard.up(" ")
    after = page.locator("#photo").bounding_box()
    assert after["width"] > 1.5 * before["width"] and after["x"] != before["x"]
    page.keyboard.press("b")
    drag(page, [(30, 45), (32, 45)])
    page.keyboard.press("Control+s")
    idle(page)
    _, m = metric_counts(root / "ann" / "p0.json", root / "photos" / "p0.png")
    ys, xs = np.nonzero(m.region_union)
    assert abs(xs.mean() - 31) < 1 and abs(ys.mean() - 45) < 1


def test_malformed_json_is_reported_and_never_overwritten(page, served):
    s, root = served
    bad = root / "ann" / "p0.json"
    bad.parent.mkdir(parents=True, exist_ok=True)
    bad.write_text('{"schema": "cloth-intrinsics/annotation", "version": 1, "regions": [')
    before = bad.read_bytes()
    open_page(page, s.url)
    msg = page.inner_text("#message")
    assert "p0.json: not a readable JSON file" in msg and "will not overwrite" in msg
    assert page.get_attribute("#message", "class") == "error"
    polygon(page, RED_POLY)
    page.click("#save")
    idle(page)
    msg = page.inner_text("#message")
    assert msg.startswith("Not saved: ") and "p0.json" in msg and "Not overwritten" in msg
    assert bad.read_bytes() == before and not (root / "ann" / ".annotate" / "history").exists()


def test_weak_annotation_as_start_and_open_json(page, served, tmp_path):
    s, root = served
    open_page(page, s.url, "p2")
    weak, _ = metric_counts(root / "weak" / "p2.json", root / "photos" / "p2.png")
    got = counts(page)
    assert {k: got[k] for k in weak} == weak and "--start-from" in page.inner_text("#message")
    page.click("#region-list li[data-id='1']")
    page.click("#region-list li[data-id='2'] button.merge")      # one reflectance split in two
    idle(page)
    merged = counts(page)
    assert merged["nregions"] == 1 and merged["regions"] == got["regions"]
    page.keyboard.press("Control+z")
    idle(page)
    assert counts(page) == got
    page.select_option("#status", "done")
    page.keyboard.press("Control+s")
    idle(page)
    d = json.loads((root / "ann" / "p2.json").read_text())
    assert d["source"] == "human" and d["image"] == "../photos/p2.png"
    assert "reflectance_edge_mask_rle" in d and page.inner_text("#photo-select").count("done") == 1
    # Open JSON: a file of the wrong size is refused with its name; a right one becomes the start.
    wrong = write_json(tmp_path / "wrong.json", ann.to_dict(ann.Annotation(5, 5, "human")))
    page.set_input_files("#open-file", str(wrong))
    page.wait_for_selector("#message:has-text('wrong.json')")
    assert "wrong.json cannot be used" in page.inner_text("#message") and counts(page) == got
    empty = write_json(tmp_path / "empty.json", ann.to_dict(ann.Annotation(H, W, "human")))
    page.set_input_files("#open-file", str(empty))
    page.wait_for_selector("#message:has-text('empty.json')")
    idle(page)
    assert counts(page)["regions"] == 0 and page.get_attribute("body", "data-dirty") == "1"


def test_help_lists_the_shortcuts(page, served):
    s, _ = served
    open_page(page, s.url)
    page.keyboard.press("?")
    text = page.inner_text("#help")
    for k in ("Ctrl+Z", "Ctrl+S", "Alt+click", "polygon", "snap"):
        assert k in text
    page.keyboard.press("Escape")
    assert page.is_hidden("#help")
