"""`garments rates`: gate pass rates and seconds per drape, per type or per generator outfit.

Draws are made up front in this process from one seeded stream (a type's model, a body, a
pose repaired or redrawn until the body does not pass through itself, as the generator
draws them), so a run's draws do not depend on how many processes drape them. Drapes go to
`workers` processes (a drape is one Blender cloth run on one core) and to the drape cache,
so an interrupted run resumes: finished draws are cache hits.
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


def drape_one(d: Draw, s: DrapeSection, n_frames: int) -> dict:
    from cloth_render.avatars import get_model
    from cloth_render.garments.drape import drape

    model = get_model()
    frames = model.transition(d.body, d.pose, n_frames)
    t0 = time.perf_counter()
    res = drape(d.outfit, frames, model.faces, s, seed=d.seed)
    return {"name": d.name, "passed": bool(res.gates.passed), "seconds": round(time.perf_counter() - t0, 1),
            "cached": res.cached, "attempts": res.gates.attempts,
            "vertices": int(sum(len(g.vertices) for g in res.garments)),
            "failure": "" if res.gates.passed else
            f"{'+'.join(g.model_id for g in d.outfit.garments)} pose {d.pose.name}: {res.gates.reason}"}


def _without_blender_script_paths() -> None:
    """Worker initializer. A parent that has imported bpy has Blender's script folders on
    sys.path (bpy/<version>/scripts/modules, ...); a spawned child inherits that sys.path and
    would then import Blender's inner `bpy` module instead of the package (no `_bpy`)."""
    sys.path[:] = [p for p in sys.path if not (f"{os.sep}bpy{os.sep}" in p and f"{os.sep}scripts" in p)]


def run(draws: list[Draw], s: DrapeSection, n_frames: int, workers: int = 1, rows_log: Path | None = None) -> dict:
    """Drape every draw; `rows_log` gets one JSON line per finished drape (a partial report)."""
    rows = []

    def done(r: dict) -> None:
        rows.append(r)
        if rows_log is not None:
            with open(rows_log, "a") as f:
                f.write(json.dumps(r) + "\n")

    if workers <= 1:
        for d in tqdm(draws, desc="drapes"):
            done(drape_one(d, s, n_frames))
    else:
        # spawn: a worker must not inherit a parent that has Blender or OpenMP state
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn"),
                                 initializer=_without_blender_script_paths) as pool:
            futs = [pool.submit(drape_one, d, s, n_frames) for d in draws]
            for f in tqdm(as_completed(futs), total=len(futs), desc="drapes"):
                done(f.result())
    report: dict[str, dict] = {}
    for r in rows:
        e = report.setdefault(r["name"], {"n": 0, "passed": 0, "seconds": [], "vertices": [], "failures": []})
        e["n"] += 1
        e["passed"] += int(r["passed"])
        if not r["cached"]:   # a cache hit took no simulation time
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
