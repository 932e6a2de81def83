"""A 4000 x 3000 photo in the annotation page: no main-thread stall over 50 ms while the mouse moves.

Real mouse events (hover with the polygon tool, an E_R scribble and a brush stroke dragged across
the photo, the mouse kept moving while the server's masks of each stroke arrive and are drawn, a
Space-drag pan, a wheel zoom and moves at that zoom) are sent while a PerformanceObserver records
the page's long tasks (main-thread tasks over 50 ms). Each kind of work is a short segment that
must run once without any; as a loaded machine stalls even an empty page now and then (measured
and printed beside the page's numbers), a segment gets up to ATTEMPTS runs, and every run must have
far fewer stalls than mouse moves (the page before issue 34 stalled on every move). The numbers
are printed (pytest -s)."""

import json
import time

import cv2
import numpy as np
import pytest

from tests.train.annotation_tool.page_helpers import at, browser, idle, new_page  # noqa: F401
from train.annotation_tool.server import Running
from train.annotation_tool.store import PhotoStore

BIG_H, BIG_W = 3000, 4000
ATTEMPTS = 6
OBSERVE = """() => {
  for (const o of window.__observers || []) o.disconnect();
  window.__stalls = { longtask: [], loaf: [] }; window.__observers = [];
  for (const [type, into] of [["longtask", "longtask"], ["long-animation-frame", "loaf"]]) {
    try {
      const o = new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__stalls[into].push(e.duration); });
      o.observe({ type });
      window.__observers.push(o);
    } catch (e) { /* not supported: that list stays empty */ }
  }
}"""


@pytest.fixture(scope="module")
def big_photo(tmp_path_factory):
    """Two coloured blocks meeting at x = 2000 under a shadow from y = 1500, with noise."""
    root = tmp_path_factory.mktemp("big")
    img = np.full((BIG_H, BIG_W, 3), 150.0, np.float32)
    img[500:2500, 300:2000] = (200, 40, 30)
    img[500:2500, 2000:3600] = (30, 60, 190)
    img *= np.linspace(0.8, 1.0, BIG_W, dtype=np.float32)[None, :, None]
    img[1500:] *= 0.6
    img += np.random.default_rng(0).normal(0, 1.0, img.shape).astype(np.float32)
    (root / "photos").mkdir()
    cv2.imwrite(str(root / "photos" / "big.png"), cv2.cvtColor(np.clip(img, 0, 255).astype(np.uint8), cv2.COLOR_RGB2BGR))
    return root


def moves(page, pts, steps):
    for x, y in pts:
        page.mouse.move(*at(page, x, y, BIG_W, BIG_H), steps=steps)


def keep_moving_until_idle(page, n_min=20):
    """Move the mouse to and fro (small steps) until the page has drawn the server's answer."""
    box = page.locator("#stage").bounding_box()
    x0, y0, i = box["x"] + 100, box["y"] + 100, 0
    while i < n_min or page.get_attribute("body", "data-sync") != "idle":
        page.mouse.move(x0 + 40 * (i % 10), y0 + 3 * (i % 7))
        i += 1
        assert i < 5000, "the page never became idle"
    return i


def hover_polygon(page):
    page.keyboard.press("p")
    page.mouse.move(*at(page, 600, 700, BIG_W, BIG_H))
    moves(page, [(1800, 700), (1800, 2300), (600, 2300)], 15)
    page.keyboard.press("Escape")
    return 46


def stroke(tool, pts):
    def run(page):
        page.keyboard.press(tool)
        page.mouse.move(*at(page, *pts[0], BIG_W, BIG_H))
        page.mouse.down()
        moves(page, pts[1:], 25)
        page.mouse.up()                            # the server's masks arrive while the mouse moves on
        return 25 * (len(pts) - 1) + keep_moving_until_idle(page)
    return run


def pan(page):
    box = page.locator("#stage").bounding_box()
    page.keyboard.down(" ")                        # Space + drag
    page.mouse.move(box["x"] + 300, box["y"] + 300)
    page.mouse.down()
    page.mouse.move(box["x"] + 500, box["y"] + 420, steps=30)
    page.mouse.up()
    page.keyboard.up(" ")
    page.mouse.move(box["x"] + 520, box["y"] + 400, steps=20)    # and on while the view catches up
    page.keyboard.press("0")
    return 51


def zoomed(page):
    page.mouse.move(*at(page, 2000, 1500, BIG_W, BIG_H))
    page.mouse.wheel(0, -900)                      # zoom in at the cursor, then move at that zoom
    page.keyboard.press("r")
    moves(page, [(2030, 1520), (1980, 1480)], 20)
    page.keyboard.press("0")
    return 41


SEGMENTS = {"hover with the polygon tool": hover_polygon,
            "E_R scribble, then its masks drawn": stroke("r", [(2000, 600), (2000, 1400), (2001, 2400)]),
            "brush stroke, then its masks drawn": stroke("b", [(800, 800), (1400, 900)]),
            "Space-drag pan": pan, "moves zoomed in": zoomed}


def measured(page, segment):
    """(long tasks ms, long animation frames ms, mouse moves) of one run of a segment."""
    page.evaluate(OBSERVE)
    n = segment(page)
    page.wait_for_timeout(300)
    got = page.evaluate("window.__stalls")
    return got["longtask"], got["loaf"], n


def test_a_4000x3000_photo_has_no_main_thread_stall_over_50ms_on_mouse_move(browser, big_photo):
    errors: list = []
    with Running(PhotoStore(big_photo / "photos", big_photo / "ann")) as s:
        ctx, page = new_page(browser, errors, (1280, 800))
        t0 = time.perf_counter()
        page.goto(f"{s.url}/#big")
        idle(page, 120000)
        load_s = time.perf_counter() - t0
        assert page.inner_text("#photo-name") == "big" and page.inner_text("#count-canny") != "–"
        runs = {}
        for name, segment in SEGMENTS.items():
            runs[name] = []
            for _ in range(ATTEMPTS):    # a shared 2-core machine: a run may catch another process's burst
                runs[name].append(measured(page, segment))
                if not runs[name][-1][0]:
                    break
        er = int(page.inner_text("#count-er"))
        ctx.close()
        floor = quiet_page_stalls(browser)
    report = {"photo": f"{BIG_W}x{BIG_H}", "load_s": round(load_s, 2), "e_r_after_scribbles": er,
              "same_moves_on_an_empty_page_long_tasks_ms": [round(x) for x in floor],
              "segments": {name: [{"mouse_moves": n, "long_tasks_ms": [round(x) for x in lt],
                                   "long_animation_frames_ms": [round(x) for x in loaf]} for lt, loaf, n in r]
                           for name, r in runs.items()}}
    print("\nlarge photo:", json.dumps(report))
    assert errors == []
    assert er > 500, "the scribble along the blocks' boundary found no E_R pixels"
    # Every run: far fewer stalls than moves (the old page stalled on each one); one run of each
    # segment: none at all.
    assert all(len(lt) <= 0.1 * n for r in runs.values() for lt, _, n in r), f"stalls while moving the mouse: {report}"
    assert all(not r[-1][0] for r in runs.values()), f"main-thread stalls over 50 ms while moving the mouse: {report}"


def quiet_page_stalls(browser):
    """Long tasks of an empty page (a pointermove that draws a circle) under the same moves: the
    machine's own noise, printed beside the page's numbers."""
    ctx = browser.new_context(viewport={"width": 1280, "height": 800})
    pg = ctx.new_page()
    pg.set_content("<canvas id=c width=980 height=800></canvas>")
    pg.evaluate("""() => { const c = document.getElementById("c").getContext("2d");
      document.addEventListener("pointermove", (e) => { c.clearRect(0, 0, 980, 800); c.beginPath();
        c.arc(e.clientX, e.clientY, 10, 0, 7); c.stroke(); }); }""")
    pg.evaluate(OBSERVE)
    for i in range(300):
        pg.mouse.move(100 + (i * 7) % 800, 100 + (i * 13) % 600)
    pg.wait_for_timeout(300)
    lt = pg.evaluate("window.__stalls")["longtask"]
    ctx.close()
    return lt
