"""Drapes at two settings side by side in one run: seconds, gates and fold detail per outfit.

    python benchmarks/drape_speed.py --config pipelines/clointrinsics.yaml --outfits 48 \
        --new drape.quality_steps=3 --new drape.collision_quality=2 --new drape.settle_frames=20 \
        --out ~/cloth-runs/drape-speed

Draws are the `garments rates --outfits N` plan (same seed, same round-robin order), or with
`--plan generator --run-seed S` the first N drapes a generator run with seed S draws (its
drape groups 0..N-1, first attempt): then each arm's cache holds exactly the drapes that run
needs at that arm's settings, and a generator run pointed at it (`--set drape.cache_dir=...`,
the same drape settings, the same checkout) renders without simulating. Every
draw is draped at the old settings (the config, plus any `--old` overrides) and at the new
ones, one after the other in this process, the order alternating from draw to draw: whatever
else the machine does falls on both arms alike, so the ratios hold on a shared machine even
where the seconds do not. Each arm has its own drape cache and rows log under --out
(`old.rows.jsonl`, `new.rows.jsonl`: the `garments rates` format, so `rates --compare` and
`--summarize` read them), and a killed run resumes: a finished draw's row is reused.
`--shard I/N` drapes only every N-th draw from the I-th (N processes, one per core, share one
--out); a last run without it reuses every row and writes the verdict.

Printed (and written to summary.json): median and mean seconds per outfit (wall, and CPU of
this process: Blender's cloth runs in it), by garment count; gates passed; the draws a change
fixed and broke; and fold detail from the draped meshes (cloth_render/garments/folds.py) of
the draws both arms passed. `--sheet K` draws the first K outfits old | new into sheet.png.
"""

from __future__ import annotations

import argparse
import json
import resource
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from cloth_render.garments import rates  # noqa: E402
from cloth_render.garments.folds import fold_stats  # noqa: E402

ARMS = ("old", "new")


def cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def settings(config: str, overrides: list[str], cache: Path):
    from dataclasses import replace

    from cloth_render.config import load

    cfg = load(config, overrides)   # validated: a bad key or value is one clear error here
    return replace(cfg.drape, cache_dir=cache), cfg.drape.transition_frames


def generator_plan(config: str, run_seed: int | None, n: int) -> list:
    """The first n drape groups of a generator run (attempt 0), as rates draws."""
    from cloth_render.avatars import load_body_ranges, load_pose_library
    from cloth_render.config import load
    from cloth_render.garments.catalogue import load_catalogue
    from cloth_render.sample.spec import Libraries, draw_drape

    cfg = load(config, [f"run.seed={run_seed}"] if run_seed is not None else [])
    r = cfg.resolve
    # the drape draws read bodies, poses and garments only: no texture manifest needed
    libs = Libraries(bodies=load_body_ranges(r(cfg.avatar.bodies), r(cfg.avatar.skin_tones)),
                     poses=load_pose_library(r(cfg.avatar.poses)),
                     garments=load_catalogue(r(cfg.garments.manifest), r(cfg.garments.fabrics), cfg.garments.types),
                     textures=None)
    out = []
    for g in range(n):
        spec = draw_drape(cfg, libs, g, 0)
        out.append(rates.Draw("+".join(x.garment_type for x in spec.outfit.garments), spec.outfit, spec.body,
                              spec.pose, spec.seed))
    return out


def cache_file(s, key: str) -> Path:
    """Where drape.drape caches this key (garments/drape.py's layout: <dir>/<key[:2]>/<key>.npz)."""
    return Path(s.cache_dir) / key[:2] / f"{key}.npz"


def drape_arm(d, s, n_frames: int, log: Path) -> dict:
    logged = rates.read_log(log)
    c0 = cpu_s()
    row = rates.drape_one(d, s, n_frames, logged)
    if row["cached"] and not row.get("reused"):
        # draped by a run killed before it logged the row: its seconds are lost, so drape again
        cache_file(s, row["key"]).unlink()
        c0 = cpu_s()
        row = rates.drape_one(d, s, n_frames, logged)
    if not row.get("reused"):
        row["cpu_s"] = round(cpu_s() - c0, 1)
        meshes = cached_meshes(s, row["key"]) if row["passed"] else None
        if meshes:      # in the row, so the verdict needs no cache (a new machine keeps only the logs)
            row["folds"] = fold_stats(meshes)
        with open(log, "a") as f:
            f.write(json.dumps(row) + "\n")
    return row


def draw_key(d, s, n_frames: int) -> str:
    """The drape key a draw has at settings s (as rates.drape_one computes it)."""
    from cloth_render.avatars import get_model
    from cloth_render.garments.drape import drape_key

    model = get_model()
    return drape_key(d.outfit, model.transition(d.body, d.pose, n_frames), model.faces, s, d.seed)


def logged_arm(d, s, n_frames: int, log: Path) -> dict | None:
    """This draw's row of the log, or None where it has none (drapes nothing)."""
    row = rates.read_log(log).get(draw_key(d, s, n_frames))
    return None if row is None else {**row, "reused": True}


def row_folds(s, row: dict) -> dict | None:
    """The row's fold detail: logged with it, or else from the drape cache."""
    if "folds" in row:
        return row["folds"]
    meshes = cached_meshes(s, row["key"])
    return fold_stats(meshes) if meshes else None


def cached_meshes(s, key: str) -> list[tuple[np.ndarray, np.ndarray]] | None:
    from cloth_render.garments.drape import load_result

    path = cache_file(s, key)
    if not path.is_file():
        return None
    return [(g.vertices, g.faces) for g in load_result(path).garments]


def arm_summary(rows: list[dict]) -> dict:
    secs = [r["seconds"] for r in rows]
    cpu = [r["cpu_s"] for r in rows if "cpu_s" in r]
    by_layers: dict[int, list[float]] = {}
    for r in rows:
        by_layers.setdefault(r["name"].count("+") + 1, []).append(r["seconds"])
    return {"draws": len(rows), "passed": sum(bool(r["passed"]) for r in rows),
            "median_s": float(np.median(secs)), "mean_s": float(np.mean(secs)),
            "median_cpu_s": float(np.median(cpu)) if cpu else None,
            "median_s_by_layers": {k: float(np.median(v)) for k, v in sorted(by_layers.items())}}


def summarize(pairs: list[tuple[dict, dict]], arms: dict) -> dict:
    out = {a: arm_summary([p[i] for p in pairs]) for i, a in enumerate(ARMS)}
    out["median_ratio"] = out["new"]["median_s"] / out["old"]["median_s"]
    out["mean_ratio"] = out["new"]["mean_s"] / out["old"]["mean_s"]
    if out["old"]["median_cpu_s"] and out["new"]["median_cpu_s"]:
        out["median_cpu_ratio"] = out["new"]["median_cpu_s"] / out["old"]["median_cpu_s"]
    out["paired"] = rates.compare([p[0] for p in pairs], [p[1] for p in pairs])
    folds = []
    for old, new in pairs:
        if old["passed"] and new["passed"]:
            fo, fn = row_folds(arms["old"], old), row_folds(arms["new"], new)
            if fo and fn:
                folds.append((fo, fn))
    if folds:
        def ratio(k):   # None where the old value is 0 on every draw (no ratio to take)
            r = [f[1][k] / f[0][k] for f in folds if f[0][k] > 0]
            return float(np.median(r)) if r else None
        out["folds"] = {"draws": len(folds), **{
            k: {"old_median": float(np.median([f[0][k] for f in folds])),
                "new_median": float(np.median([f[1][k] for f in folds])), "paired_ratio_median": ratio(k)}
            for k in folds[0][0]}}
    return out


def report(s: dict) -> str:
    o, n = s["old"], s["new"]
    of = f" of the plan's {s['plan_draws']} (a partial verdict)" if s.get("plan_draws", o["draws"]) != o["draws"] else ""
    lines = [f"{o['draws']} draws{of}, side by side",
             f"seconds per outfit, median: old {o['median_s']:.1f}, new {n['median_s']:.1f} (ratio {s['median_ratio']:.2f})",
             f"seconds per outfit, mean:   old {o['mean_s']:.1f}, new {n['mean_s']:.1f} (ratio {s['mean_ratio']:.2f})"]
    if "median_cpu_ratio" in s:
        lines.append(f"CPU seconds, median: old {o['median_cpu_s']:.1f}, new {n['median_cpu_s']:.1f} "
                     f"(ratio {s['median_cpu_ratio']:.2f})")
    for k in o["median_s_by_layers"]:
        lines.append(f"  {k} garment(s): median old {o['median_s_by_layers'][k]:.1f} s, "
                     f"new {n['median_s_by_layers'].get(k, float('nan')):.1f} s")
    lines.append(f"gates passed: old {o['passed']}/{o['draws']}, new {n['passed']}/{n['draws']}")
    lines.append(rates.compare_table(s["paired"]))
    for k, v in s.get("folds", {}).items():
        if k != "draws":
            ratio = "n/a" if v["paired_ratio_median"] is None else f"{v['paired_ratio_median']:.3f}"
            lines.append(f"fold {k}: old {v['old_median']:.3f}, new {v['new_median']:.3f} "
                         f"(paired ratio, median {ratio}; {s['folds']['draws']} draws)")
    return "\n".join(lines)


def sheet(draws, pairs, arms, n_frames: int, k: int, path: Path) -> None:
    from PIL import Image, ImageDraw

    from cloth_render.avatars import get_model
    from cloth_render.garments.drape import load_result
    from cloth_render.garments.preview import draw_drape, stack

    model = get_model()
    rows = []
    for d, (old, new) in list(zip(draws, pairs))[:k]:
        body = model.transition(d.body, d.pose, n_frames)[-1]
        tiles = []
        for arm, r in zip(ARMS, (old, new)):
            p = cache_file(arms[arm], r["key"])
            tiles.append(draw_drape(body, model.faces, load_result(p).garments if p.is_file() else []))
        img = Image.new("RGB", (sum(t.width for t in tiles) + 20, tiles[0].height + 22), (255, 255, 255))
        img.paste(tiles[0], (0, 22))
        img.paste(tiles[1], (tiles[0].width + 20, 22))
        ImageDraw.Draw(img).text((6, 4), f"{r['models']} {r['pose']}: old {old['seconds']:.0f} s | "
                                          f"new {new['seconds']:.0f} s", fill=(0, 0, 0))
        rows.append(img)
    stack(rows).save(path)


def shard(text: str) -> tuple[int, int]:
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--shard {text!r}: expected I/N, e.g. 0/2") from None
    if not 0 <= i < n:
        raise argparse.ArgumentTypeError(f"--shard {text!r}: I must be in 0..N-1")
    return i, n


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", default="pipelines/clointrinsics.yaml", help="pipeline YAML (its drape section)")
    p.add_argument("--outfits", type=int, default=48, help="the rates plan's size")
    p.add_argument("--seed", type=int, default=0, help="the rates plan's seed")
    p.add_argument("--plan", choices=("rates", "generator"), default="rates",
                   help="draws: the rates plan, or a generator run's first drapes (see above)")
    p.add_argument("--run-seed", type=int, default=None, help="--plan generator: the run's seed (default: the config's)")
    p.add_argument("--old", action="append", default=[], help="KEY=VALUE override of the old arm")
    p.add_argument("--new", action="append", default=[], help="KEY=VALUE override of the new arm")
    p.add_argument("--limit", type=int, default=None, help="only the first N draws (round-robin order)")
    p.add_argument("--shard", type=shard, default=(0, 1), metavar="I/N",
                   help="drape only draws I, I+N, I+2N, ... (parallel processes on one --out); no verdict")
    p.add_argument("--logged-only", action="store_true",
                   help="drape nothing: the verdict over the draws both arms' rows logs already hold "
                        "(a partial one, saying how many; rows carry their fold detail, so no cache is needed)")
    p.add_argument("--sheet", type=int, default=8, help="outfits drawn old | new into sheet.png (0: none)")
    p.add_argument("--out", type=Path, required=True, help="folder: caches, rows logs, summary.json")
    a = p.parse_args(argv)
    if not a.new:
        raise SystemExit("error: --new needs at least one KEY=VALUE (else both arms are the same)")

    from cloth_render.garments.catalogue import load_catalogue

    a.out.mkdir(parents=True, exist_ok=True)
    arms, n_frames = {}, None
    for arm, overrides in (("old", a.old), ("new", a.new)):
        arms[arm], n_frames = settings(a.config, overrides, a.out / arm / "cache")
    if a.plan == "generator":
        draws = generator_plan(a.config, a.run_seed, a.outfits)[:a.limit]
    else:
        plan = rates.plan(load_catalogue(), [], 0, a.outfits, a.seed)
        draws = [plan[i] for i in rates.round_robin(plan)][:a.limit]
    k, n_shards = a.shard
    pairs = []
    for i, d in enumerate(draws):
        if i % n_shards != k:
            continue
        # alternate within this process: neither arm always runs first, nor always beside the
        # same arm of a parallel shard
        order = ARMS if (i // n_shards) % 2 == 0 else ARMS[::-1]
        if a.logged_only:
            got = {arm: logged_arm(d, arms[arm], n_frames, a.out / f"{arm}.rows.jsonl") for arm in order}
            if None in got.values():
                continue
        else:
            got = {arm: drape_arm(d, arms[arm], n_frames, a.out / f"{arm}.rows.jsonl") for arm in order}
        pairs.append((got["old"], got["new"]))
        print(f"[{i + 1}/{len(draws)}] {got['old']['models']} {got['old']['pose']}: "
              f"old {got['old']['seconds']:.0f} s {'pass' if got['old']['passed'] else 'FAIL'}, "
              f"new {got['new']['seconds']:.0f} s {'pass' if got['new']['passed'] else 'FAIL'}", flush=True)
    if n_shards > 1:
        return 0    # the verdict needs every draw: a run without --shard writes it
    if not pairs:
        raise SystemExit(f"error: no draw has rows in both {a.out}/old.rows.jsonl and new.rows.jsonl")
    summary = summarize(pairs, arms)
    summary.update(config=a.config, plan_draws=len(draws), old=summary["old"] | {"overrides": a.old},
                   new=summary["new"] | {"overrides": a.new})
    (a.out / "summary.json").write_text(json.dumps(summary, indent=1))
    print(report(summary))
    if a.sheet:
        sheet(draws, pairs, arms, n_frames, a.sheet, a.out / "sheet.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
