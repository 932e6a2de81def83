"""`garments rates`: gate pass rates and seconds per drape, per type or per generator outfit.

Draws are made up front in this process from one seeded stream (a type's model, a body, a
pose repaired or redrawn until the body does not pass through itself, as the generator
draws them), so a run's draws do not depend on how many processes drape them. Drapes go to
`workers` processes (a drape is one Blender cloth run on one core) and to the drape cache,
so an interrupted run resumes: finished draws are cache hits.  The rows log resumes too, on
any machine: a row holds its draw's drape key (code, settings, outfit, body frames, seed), so
a committed log of an earlier run at the same code is reused row by row without the cache.
Drapes are handed out round-robin over types, so a partial log covers every type evenly.
"""

from __future__ import annotations

import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np
from tqdm import tqdm

from cloth_render.atomic import atomic_write
from cloth_render.config import DrapeSection
from cloth_render.garments.spec import OutfitSpec


@dataclass(frozen=True)
class Draw:
    name: str                 # garment types joined by '+'
    outfit: OutfitSpec
    body: object              # avatars BodySpec
    pose: object              # avatars PoseSpec
    seed: int


def plan(cat, types: list[str], per_type: int, outfits: int, seed: int) -> list[Draw]:
    from cloth_render.avatars import draw_body, load_body_ranges, load_pose_library
    from cloth_render.avatars.fit import draw_fitting_pose
    from cloth_render.garments.catalogue import draw_outfit, garment_spec

    ranges, lib = load_body_ranges(), load_pose_library()
    rng = np.random.default_rng(seed)
    jobs = [(None, k) for k in range(outfits)] if outfits else [(t, k) for t in types for k in range(per_type)]
    draws = []
    for t, k in jobs:
        if t is None:
            outfit = draw_outfit(rng, cat)
        else:
            models = [x for x in cat.models if x.garment_type == t]
            outfit = OutfitSpec((garment_spec(models[int(rng.integers(len(models)))], 0),))
        body = draw_body(rng, ranges)
        pose, _ = draw_fitting_pose(rng, body, lib)
        draws.append(Draw("+".join(g.garment_type for g in outfit.garments), outfit, body, pose, k))
    return draws


def drape_one(d: Draw, s: DrapeSection, n_frames: int, logged: dict | None = None) -> dict:
    """Drape one draw -> its row; a row of `logged` (drape key -> row) with this draw's key is
    returned as it is (marked reused) instead."""
    from cloth_render.avatars import get_model
    from cloth_render.garments.drape import drape, drape_key

    model = get_model()
    frames = model.transition(d.body, d.pose, n_frames)
    key = drape_key(d.outfit, frames, model.faces, s, d.seed)
    if logged and key in logged:
        return {**logged[key], "reused": True}
    t0 = time.perf_counter()
    res = drape(d.outfit, frames, model.faces, s, seed=d.seed)
    return {"name": d.name, "key": key, "models": models_of(d),
            "pose": d.pose.name, "passed": bool(res.gates.passed),
            "seconds": round(time.perf_counter() - t0, 1), "cached": res.cached, "attempts": res.gates.attempts,
            "vertices": int(sum(len(g.vertices) for g in res.garments)),
            "failure": "" if res.gates.passed else
            f"{models_of(d)} pose {d.pose.name}: {res.gates.reason}"}


def read_log(path: Path) -> dict[str, dict]:
    """drape key -> row of a rows log (rows of older logs without a key are skipped; a torn
    last line of a killed run is ignored)."""
    out = {}
    if path is None or not Path(path).is_file():
        return out
    for line in Path(path).read_text().splitlines():
        try:
            r = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(r, dict) and r.get("key"):
            out[r["key"]] = r
    return out


def round_robin(draws: list[Draw]) -> list[int]:
    """Indices of `draws` taking one of each name in turn (the plan is type after type)."""
    by_name: dict[str, list[int]] = {}
    for i, d in enumerate(draws):
        by_name.setdefault(d.name, []).append(i)
    queues = list(by_name.values())
    return [q[k] for k in range(max(map(len, queues), default=0)) for q in queues if k < len(q)]


def _without_blender_script_paths() -> None:
    """Worker initializer. A parent that has imported bpy has Blender's script folders on
    sys.path (bpy/<version>/scripts/modules, ...); a spawned child inherits that sys.path and
    would then import Blender's inner `bpy` module instead of the package (no `_bpy`)."""
    sys.path[:] = [p for p in sys.path if not (f"{os.sep}bpy{os.sep}" in p and f"{os.sep}scripts" in p)]


def models_of(d: Draw) -> str:
    return "+".join(g.model_id for g in d.outfit.garments)


def split_retried(draws: list[Draw], rows: list[dict]) -> tuple[list[Draw], list[dict]]:
    """The draws an earlier log of the same plan retried or failed (to drape again), and that
    log's rows of the draws that passed on their first attempt (to keep). After a change to
    the retries alone those rows stand: their first attempt is the same simulation and no
    retry ran (up to Blender's cloth not being bit-stable between machines, which can flip a
    borderline draw: docs/garments.md). Draws the log does not hold are left out of both."""
    logged = _by_draw(rows)
    seen: dict[tuple, int] = {}
    redo, keep = [], []
    for d in draws:
        k = (models_of(d), d.pose.name)
        seen[k] = seen.get(k, 0) + 1
        r = logged.get(k + (seen[k],))
        if r is not None and r["passed"] and r.get("attempts", 1) == 1:
            keep.append(r)
        elif r is not None:
            redo.append(d)
    return redo, keep


def run(draws: list[Draw], s: DrapeSection, n_frames: int, workers: int = 1, rows_log: Path | None = None,
        resume: Path | None = None, kept: list[dict] = ()) -> dict:
    """Drape every draw; `rows_log` gets one JSON line per finished drape (a partial report,
    rewritten from the start); rows of `resume` (a rows log, by default `rows_log` itself) whose
    drape key matches a draw are taken from it instead of draped again. `kept` rows (of another
    log, split_retried) go into the report and the log first, marked `kept`."""
    logged = read_log(resume if resume is not None else rows_log)
    rows = []
    if rows_log is not None:
        atomic_write(rows_log, b"")   # the old log's rows are in `logged`: nothing is lost if we die here

    def done(r: dict) -> None:
        rows.append(r)
        if rows_log is not None:
            with open(rows_log, "a") as f:
                f.write(json.dumps({k: v for k, v in r.items() if k != "reused"}) + "\n")

    for r in kept:
        done({**r, "kept": True})
    order = [draws[i] for i in round_robin(draws)]
    if workers <= 1:
        for d in tqdm(order, desc="drapes"):
            done(drape_one(d, s, n_frames, logged))
    else:
        # spawn: a worker must not inherit a parent that has Blender or OpenMP state
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn"),
                                 initializer=_without_blender_script_paths) as pool:
            futs = [pool.submit(drape_one, d, s, n_frames, logged) for d in order]
            for f in tqdm(as_completed(futs), total=len(futs), desc="drapes"):
                done(f.result())
    return summarize(rows)


def summarize(rows: list[dict]) -> dict:
    """Rows (of a run or a rows log) -> {name: n, passed, seconds, vertices, failures}."""
    report: dict[str, dict] = {}
    for r in rows:
        e = report.setdefault(r["name"], {"n": 0, "passed": 0, "seconds": [], "vertices": [], "failures": []})
        e["n"] += 1
        e["passed"] += int(r["passed"])
        if not r["cached"]:   # a cache hit took no simulation time (a reused row kept its own)
            e["seconds"].append(r["seconds"])
        e["vertices"].append(r["vertices"])
        if r["failure"]:
            e["failures"].append(r["failure"])
    return report


def table(report: dict) -> str:
    """Markdown: type, pass rate, median seconds per drape, median vertices."""
    lines = ["| type | passed | rate | s/drape (median) | vertices (median) |", "|---|---|---|---|---|"]
    for t, r in sorted(report.items()):
        secs = f"{np.median(r['seconds']):.1f}" if r["seconds"] else "cached"
        lines.append(f"| {t} | {r['passed']}/{r['n']} | {100 * r['passed'] / r['n']:.0f} % | {secs} "
                     f"| {int(np.median(r['vertices']))} |")
    n, p = sum(r["n"] for r in report.values()), sum(r["passed"] for r in report.values())
    lines.append(f"| **all** | {p}/{n} | {100 * p / max(n, 1):.0f} % | | |")
    return "\n".join(lines)


def write(report: dict, out: Path) -> None:
    out.write_text(json.dumps(report, indent=1))
    out.with_suffix(".md").write_text(table(report) + "\n")


def _by_draw(rows: list[dict]) -> dict[tuple, dict]:
    """(models, pose, k) -> row: the k-th row of that model + pose (two draws can share both)."""
    seen: dict[tuple, int] = {}
    out = {}
    for r in rows:
        k = (r["models"], r["pose"])
        seen[k] = seen.get(k, 0) + 1
        out[k + (seen[k],)] = r
    return out


def compare(before: list[dict], after: list[dict]) -> dict:
    """Paired outcomes of the draws two rows logs share (the same plan at two checkouts: their
    drape keys differ, their models and poses do not). With tens of draws a rate moves by a few
    draws either way by chance; what a change did is which draws it fixed and broke, and the
    exact McNemar test says how likely that split is if the change did nothing."""
    from scipy.stats import binomtest

    a, b = _by_draw(before), _by_draw(after)
    common = [k for k in a if k in b]
    fixed = [k for k in common if not a[k]["passed"] and b[k]["passed"]]
    broken = [k for k in common if a[k]["passed"] and not b[k]["passed"]]
    n = len(fixed) + len(broken)
    return {"draws": len(common), "passed_before": sum(a[k]["passed"] for k in common),
            "passed_after": sum(b[k]["passed"] for k in common),
            "fixed": [f"{k[0]} {k[1]}" for k in fixed],
            "broken": [f"{k[0]} {k[1]}: {b[k]['failure'].split(': ', 1)[-1]}" for k in broken],
            "p_value": float(binomtest(len(fixed), n, 0.5).pvalue) if n else 1.0}


def compare_table(c: dict) -> str:
    lines = [f"{c['draws']} draws in both logs: {c['passed_before']} passed before, {c['passed_after']} after; "
             f"{len(c['fixed'])} fixed, {len(c['broken'])} broken (exact McNemar p = {c['p_value']:.2f})"]
    lines += [f"  fixed:  {d}" for d in c["fixed"]] + [f"  broken: {d}" for d in c["broken"]]
    return "\n".join(lines)


def sheet(draws: list[Draw], s: DrapeSection, n_frames: int, path: Path, top: float = 1.0,
          columns: int = 3, size: int = 420) -> Path:
    """A contact sheet of every draw's drape, front and side, labelled with its outfit and
    gate: to look at what a table counts. Run after `run` (the drapes come from the drape
    cache; a draw not cached yet is simulated). top: the share of the picture kept from the
    top (0.45: head to waist)."""
    from PIL import Image, ImageDraw

    from cloth_render.avatars import get_model
    from cloth_render.garments import preview
    from cloth_render.garments.drape import drape

    model = get_model()
    tiles = []
    for d in tqdm(draws, desc="sheet"):
        frames = model.transition(d.body, d.pose, n_frames)
        res = drape(d.outfit, frames, model.faces, s, seed=d.seed)
        im = preview.draw_drape(frames[-1], model.faces, res.garments, size=size)
        im = im.crop((0, 0, im.width, max(1, int(im.height * top))))
        tile = Image.new("RGB", (im.width, im.height + 18), (255, 255, 255))
        tile.paste(im, (0, 18))
        verdict = "PASS" if res.gates.passed else "FAIL " + res.gates.reason
        ImageDraw.Draw(tile).text((4, 3), f"{models_of(d)}  {d.pose.name}  {verdict}"[:110], fill=(0, 0, 0))
        tiles.append(tile)
    w, h = tiles[0].size
    rows = -(-len(tiles) // columns)
    out = Image.new("RGB", (w * min(columns, len(tiles)), h * rows), (255, 255, 255))
    for i, t in enumerate(tiles):
        out.paste(t, ((i % columns) * w, (i // columns) * h))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    out.save(path)
    return Path(path)
