"""The annotation page's workflow for a hundred photos, driven with real mouse and keyboard events:
autosaved drafts offered back after a crash, editable polygon vertices, a new region id after each
polygon, undo kept per photo, and the progress counter with its next-unfinished key."""

import numpy as np

from tests.helpers.annotation_photos import H, W
from tests.train.annotation_tool.page_helpers import (  # noqa: F401  (fixtures)
    BLUE_POLY,
    RED_POLY,
    at,
    browser,
    counts,
    drag,
    idle,
    new_page,
    open_page,
    page,
    polygon,
    region_pixels,
    saved,
    served,
)
from train.evaluation import annotations as ann


def draft_file(root, photo="p0"):
    return root / "ann" / ".annotate" / "drafts" / f"{photo}.json"


def test_autosave_offers_the_draft_back_after_a_crash(browser, served):
    s, root = served
    errors: list = []
    ctx, pg = new_page(browser, errors)
    open_page(pg, s.url)
    polygon(pg, RED_POLY)
    pg.keyboard.press("r")
    drag(pg, [(49.5, 20), (49.5, 70)])
    shown = counts(pg)
    pg.wait_for_selector("body[data-draft=saved]", state="attached", timeout=10000)
    assert draft_file(root).is_file() and not (root / "ann" / "p0.json").exists()
    ctx.close()                                   # the tab dies without saving

    ctx, pg = new_page(browser, errors)
    open_page(pg, s.url)
    pg.wait_for_selector("#draft:not([hidden])", timeout=5000)
    assert "2 edits" in pg.inner_text("#draft-text") and counts(pg)["nregions"] == 0
    pg.click("#draft-restore")
    idle(pg)
    assert counts(pg) == shown and pg.get_attribute("body", "data-dirty") == "1"
    pg.keyboard.press("Control+z")                # the restored edits are undo steps again
    idle(pg)
    assert counts(pg)["scribbles"] == 0
    pg.keyboard.press("Control+Shift+z")
    idle(pg)
    pg.keyboard.press("Control+s")
    idle(pg)
    assert not draft_file(root).exists()
    assert len(saved(root)["reflectance_edges"]) == 1 and len(saved(root)["regions"]) == 1

    pg.keyboard.press(".")                        # p1: an edit, autosaved, then discarded on reopen
    idle(pg)
    polygon(pg, BLUE_POLY)
    pg.wait_for_selector("body[data-draft=saved]", state="attached", timeout=10000)
    assert draft_file(root, "p1").is_file()
    ctx.close()
    ctx, pg = new_page(browser, errors)
    open_page(pg, s.url, "p1")
    pg.wait_for_selector("#draft:not([hidden])", timeout=5000)
    pg.click("#draft-discard")
    idle(pg)
    assert not draft_file(root, "p1").exists() and counts(pg)["nregions"] == 0
    assert pg.get_attribute("body", "data-dirty") == "0"
    ctx.close()
    assert errors == []


def test_polygon_vertices_can_be_dragged_inserted_and_deleted(page, served):
    s, root = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    rect = counts(page)["regions"]

    def vertex_drag(a, b):
        page.mouse.move(*at(page, *a))
        page.mouse.down()
        page.mouse.move(*at(page, *b), steps=5)
        page.mouse.up()
        idle(page)

    vertex_drag((47, 72), (60, 72))                        # drag a corner
    assert counts(page)["regions"] > rect and counts(page)["nregions"] == 1
    vertex_drag((29.5, 17), (29.5, 5))                     # drag from the middle of an edge: a new corner
    page.mouse.move(*at(page, 12, 72))
    page.keyboard.press("Delete")                          # the corner under the cursor
    idle(page)
    want = [(12, 17), (29.5, 5), (47, 17), (60, 72)]
    (op,) = page.evaluate("annotator.doc.ops()")
    assert len(op["points"]) == 4 and np.abs(np.array(op["points"]) - want).max() < 0.6, op["points"]
    page.keyboard.press("Control+z")                       # undoes the delete only
    idle(page)
    (op,) = page.evaluate("annotator.doc.ops()")
    assert len(op["points"]) == 5
    page.keyboard.press("Delete")
    idle(page)
    page.keyboard.press("Enter")                           # commit: the corners are no longer handles
    vertex_drag((60, 72), (70, 80))
    page.keyboard.press("Escape")
    (op,) = page.evaluate("annotator.doc.ops()")
    page.keyboard.press("Control+s")
    idle(page)
    a = ann.from_dict(saved(root))
    got = np.zeros(H * W, bool)
    got[ann.region_indices(a.regions[0], H, W)] = True
    want_px = np.zeros(H * W, bool)
    want_px[ann.region_indices(ann.Region(1, polygons=(tuple(map(tuple, op["points"])),)), H, W)] = True
    assert (got == want_px).all() and got.sum() == counts(page)["regions"]
    page.keyboard.press("Control+z")                       # after the commit: one step removes it
    idle(page)
    assert counts(page)["regions"] == 0


def test_region_id_advances_after_each_polygon_unless_shift(page, served):
    s, _ = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    polygon(page, BLUE_POLY)
    assert counts(page)["nregions"] == 2
    polygon(page, [(102, 20), (115, 20), (115, 40)], close="Shift+Enter")   # keep the id...
    polygon(page, [(102, 50), (115, 50), (115, 70)])                        # ...for this one too
    px = region_pixels(page)
    assert sorted(px) == ["1", "2", "3"] and counts(page)["nregions"] == 3
    assert px["3"] > 2 * 80 and page.input_value("#region-id") == "4"


def test_undo_history_survives_switching_photos(page, served):
    s, _ = served
    open_page(page, s.url)
    polygon(page, RED_POLY)
    page.keyboard.press("Control+s")
    idle(page)
    page.keyboard.press(".")
    page.wait_for_selector("#photo-name:text-is('p1')")
    idle(page)
    polygon(page, BLUE_POLY)
    page.keyboard.press("Control+s")
    idle(page)
    page.keyboard.press(",")
    page.wait_for_selector("#photo-name:text-is('p0')")
    idle(page)
    assert counts(page)["nregions"] == 1
    page.keyboard.press("Control+z")
    idle(page)
    assert counts(page)["nregions"] == 0 and page.get_attribute("body", "data-dirty") == "1"
    page.keyboard.press("Control+Shift+z")
    idle(page)
    assert counts(page)["nregions"] == 1 and page.get_attribute("body", "data-dirty") == "0"
    page.keyboard.press(".")
    page.wait_for_selector("#photo-name:text-is('p1')")
    idle(page)
    page.keyboard.press("Control+z")
    idle(page)
    assert counts(page)["nregions"] == 0


def test_progress_counter_and_next_unfinished_key(page, served):
    s, _ = served
    open_page(page, s.url)
    assert page.inner_text("#progress") == "0 / 3 done"

    def done_and_save():
        page.keyboard.press("d")
        page.keyboard.press("Control+s")
        idle(page)

    def next_unfinished(want):
        page.keyboard.press("u")
        page.wait_for_selector(f"#photo-name:text-is('{want}')", timeout=5000)
        idle(page)

    done_and_save()
    assert page.inner_text("#progress") == "1 / 3 done"
    next_unfinished("p1")
    next_unfinished("p2")
    done_and_save()
    assert page.inner_text("#progress") == "2 / 3 done"
    next_unfinished("p1")                          # wraps round, past p0 (done)
    done_and_save()
    assert page.inner_text("#progress") == "3 / 3 done"
    page.keyboard.press("u")
    page.wait_for_selector("#message:has-text('All 3 photos are done')", timeout=5000)
    assert page.inner_text("#photo-name") == "p1"
