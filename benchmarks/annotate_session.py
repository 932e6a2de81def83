"""One annotation session through the annotation page, timed: CCP photo 0001 from its weak annotation.

    python -m train.realdata build --source ccp:../shared/data/ccp --out data/real --limit 1
    python benchmarks/annotate_session.py --photos ../shared/data/ccp/photos \
        --start-from data/real/annotated --annotations /tmp/ann --screenshot docs/annotate_tool.png

Plays, in headless Chromium with real mouse and key events, the corrections a person makes to the
weak annotation of 0001 (docs/annotate.md "Measured"): the coat's two halves are one black fabric
(merge), its buttons and the knit stripes of collar and cuffs are reflectance edges inside the coat
that the parsing masks cannot know (E_R scribbles), then done + save. Prints the time of every step
(mouse up -> the server's masks drawn), the whole session, and checks that the saved file's metric
counts equal the page's. The plan is in image pixels of 0001; --plan FILE.json replaces it.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from playwright.sync_api import sync_playwright  # noqa: E402

from tests.helpers.browser import CHROMIUM_ARGS, chromium_path  # noqa: E402
from train.annotation_tool.server import Running  # noqa: E402
from train.annotation_tool.store import PhotoStore  # noqa: E402
from train.evaluation import annotations as ann  # noqa: E402

BUTTONS = [(273.8, 185.8), (269.5, 219.3), (263.0, 269.5), (260.8, 324.3), (316.8, 312.0)]
PLAN_0001 = (
    [{"do": "merge", "id": 4, "into": 3}, {"do": "tool", "key": "r"}, {"do": "width", "px": 12}]
    + [{"do": "stroke", "points": [p]} for p in BUTTONS]                     # a dot over each button
    + [{"do": "snap", "on": False}, {"do": "width", "px": 6},
       {"do": "stroke", "points": [(260.0, 138.0), (261.0, 154.0), (262.5, 170.0)]},   # collar stripes
       {"do": "stroke", "points": [(267.0, 135.0), (268.0, 152.0), (269.0, 168.0)]},
       {"do": "width", "px": 4},
       {"do": "stroke", "points": [(366.0, 248.5), (376.0, 248.0), (386.0, 245.0)]},   # right cuff stripes
       {"do": "stroke", "points": [(367.0, 253.0), (377.0, 253.0), (387.0, 250.0)]},
       {"do": "status", "value": "done"}, {"do": "save"}])


def idle(page) -> None:
    page.wait_for_selector("body[data-sync=idle]", state="attached", timeout=60000)


def at(page, w: int, h: int, x: float, y: float) -> tuple[float, float]:
    box = page.locator("#photo").bounding_box()
    return box["x"] + (x + 0.5) * box["width"] / w, box["y"] + (y + 0.5) * box["height"] / h


def step(page, s: dict, w: int, h: int) -> None:
    """Play one step of the plan with the page's own controls."""
    if s["do"] == "merge":
        page.click(f"#region-list li[data-id='{s['into']}']")
        page.click(f"#region-list li[data-id='{s['id']}'] button.merge")
    elif s["do"] == "tool":
        page.keyboard.press(s["key"])
    elif s["do"] == "width":
        page.fill("#scribble-width", str(s["px"]))
        page.dispatch_event("#scribble-width", "change")
    elif s["do"] == "snap":
        if page.is_checked("#snap") != s["on"]:
            page.keyboard.press("s")
    elif s["do"] == "stroke":
        pts = s["points"]
        page.mouse.move(*at(page, w, h, *pts[0]))
        page.mouse.down()
        for x, y in pts[1:]:
            page.mouse.move(*at(page, w, h, x, y), steps=6)
        page.mouse.up()
    elif s["do"] == "status":
        page.select_option("#status", s["value"])
    elif s["do"] == "save":
        page.keyboard.press("Control+s")
    else:
        raise SystemExit(f"plan: unknown step {s!r}")
    idle(page)


def counts(page) -> dict:
    return {k: int(page.inner_text(f"#count-{k}")) for k in ("regions", "nregions", "er", "es", "canny")}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--photos", type=Path, required=True)
    p.add_argument("--start-from", type=Path, default=None, help="folder of weak <id>.json")
    p.add_argument("--annotations", type=Path, default=None, help="where to save (default: a temporary folder)")
    p.add_argument("--id", default="0001")
    p.add_argument("--plan", type=Path, default=None, help="JSON list of steps (default: the plan for CCP 0001)")
    p.add_argument("--screenshot", type=Path, default=None)
    p.add_argument("--zoom-at", type=float, nargs=2, default=(300.0, 330.0), metavar=("X", "Y"),
                   help="image point the screenshot zooms in on")
    p.add_argument("--zoom", type=float, default=330, help="wheel delta of that zoom (0: the whole photo)")
    a = p.parse_args()
    plan = json.loads(a.plan.read_text()) if a.plan else PLAN_0001
    out = a.annotations or Path(tempfile.mkdtemp(prefix="annotate-session-"))
    chromium = chromium_path()
    if chromium is None:
        raise SystemExit("no chromium: apt-get install chromium (or set CHROMIUM)")
    store = PhotoStore(a.photos, out, a.start_from)
    with Running(store) as server, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium, args=CHROMIUM_ARGS)
        page = browser.new_page(viewport={"width": 1280, "height": 900})
        t0 = time.perf_counter()
        page.goto(f"{server.url}/#{a.id}")
        idle(page)
        t_open = time.perf_counter() - t0
        h, w = store.srgb8(a.id).shape[:2]
        before = counts(page)
        times = []        # (step, wall s of the step as driven, ms from the edit to its masks drawn)
        for s in plan:
            t = time.perf_counter()
            page.evaluate("delete document.body.dataset.deriveMs")
            step(page, s, w, h)
            ms = page.get_attribute("body", "data-derive-ms")
            times.append((s["do"], time.perf_counter() - t, None if ms is None else int(ms)))
        total = time.perf_counter() - t0
        after = counts(page)
        message = page.inner_text("#message")
        if a.screenshot:
            page.keyboard.press("0")
            page.mouse.move(*at(page, w, h, *a.zoom_at))
            page.mouse.wheel(0, -a.zoom)        # zoom at the cursor, as a person would to check edges
            page.wait_for_timeout(300)
            page.screenshot(path=str(a.screenshot))
        browser.close()
    saved = out / f"{a.id}.json"
    m = ann.masks(ann.load(saved), store.srgb8(a.id), str(saved))
    metric = {"regions": int(m.region_union.sum()), "nregions": len(m.region_ids), "er": int(m.e_r.sum()),
              "es": int(m.e_s.sum()), "canny": int(m.e_canny.sum())}
    edits = [(t, ms) for d, t, ms in times if d in ("stroke", "merge")]
    print(json.dumps({"photo": a.id, "open_s": round(t_open, 2), "steps": len(plan), "edits": len(edits),
                      "edit_step_s_as_driven": {"median": round(statistics.median(t for t, _ in edits), 3),
                                                "max": round(max(t for t, _ in edits), 3)},
                      "edit_to_masks_drawn_ms": {"median": statistics.median(ms for _, ms in edits),
                                                 "max": max(ms for _, ms in edits)},
                      "session_s": round(total, 2), "weak": before, "after": after,
                      "saved_file_metric": metric, "page_equals_metric": metric == after,
                      "message": message, "saved": str(saved)}, indent=1))
    return 0 if metric == after else 1


if __name__ == "__main__":
    sys.exit(main())
