"""Throughput of the generator against a naive baseline and Cycles' own bound, side by side.

    python benchmarks/render_throughput.py --resolution 512 --samples 64 --n 16

(a) pipeline  `python -m cloth_render.generate` on N images with a cold drape cache
(b) naive     a fresh process per image: import bpy, re-simulate the drape, build, render, write
(c) bound     one scene, the same settings, renders in a loop: no sim, no I/O
Prints images/hour of each, a/b and a/c, the fraction of (a)'s worker time inside Cycles,
and peak RSS per worker. `--memory M` instead renders M tiny samples in one worker and
prints its RSS after every shard (flatness between sample 50 and M).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def overrides(args, cache: Path) -> list[str]:
    o = ["--resolution", str(args.resolution), "--samples", str(args.samples),
         "--set", f"drape.cache_dir={cache}", "--set", f"run.workers={args.workers}"]
    if args.renders_per_drape:
        o += ["--set", f"run.renders_per_drape={args.renders_per_drape}"]
    if args.shard_size:
        o += ["--set", f"run.shard_size={args.shard_size}"]
    for s in args.set:
        o += ["--set", s]
    return o


def load_cfg(args, cache: Path):
    from cloth_render import config
    from cloth_render.pipeline.generate import overrides_from, parse_args

    ns = parse_args(["--config", str(args.config), "--n", str(args.n), *overrides(args, cache)])
    return config.load(ns.config, overrides_from(ns))


def pipeline(args, tmp: Path) -> dict:
    out = tmp / "pipeline"
    cmd = [sys.executable, "-m", "cloth_render.generate", "--config", str(args.config), "--out", str(out),
           "--n", str(args.n), "--no-progress", *overrides(args, tmp / "cache-a")]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit(f"pipeline run failed:\n{r.stdout}\n{r.stderr}")
    index = json.loads((out / "index.json").read_text())
    n = index["n_samples"]
    stages: dict[str, float] = {}
    rss = []
    for e in index["shards"].values():
        for k, v in e.get("seconds", {}).items():
            stages[k] = stages.get(k, 0.0) + v
        rss.append(e.get("peak_rss_mb", float("nan")))
    busy = sum(v for k, v in stages.items() if k != "drape_sim")  # drape_sim runs beside, not inside
    # Steady state: from the first published shard to the last.  Before it the run pays its
    # one-off start-up (Blender import, the first drape simulated with nothing to overlap it),
    # which a 5000-image run pays once and a 48-image benchmark would spread over every image.
    events = [json.loads(line) for line in (out / "log" / "events.jsonl").read_text().splitlines()]
    start = next(e["t"] for e in events if e["event"] == "run_start")
    published = [e for e in events if e["event"] == "shard_published"]
    first_t = min(e["t"] for e in published)
    later = sum(e["n"] for e in published if e["t"] > first_t)
    steady_s = max(e["t"] for e in published) - first_t
    steady = 3600 * later / steady_s if later and steady_s > 0 else float("nan")
    return {"images": n, "wall_s": wall, "per_hour": 3600 * n / wall, "stages": stages,
            "startup_s": first_t - start, "steady_images": later, "steady_per_hour": steady,
            "cycles_fraction_of_wall": stages.get("cycles", 0.0) / wall,
            "cycles_fraction_of_worker": stages.get("cycles", 0.0) / busy if busy else 0.0,
            "peak_rss_mb": max(rss) if rss else float("nan"), "rejected": index.get("n_rejected", 0)}


def naive_one(args, index: int, cache: Path) -> None:
    """One image the naive way (runs in its own fresh process)."""
    from cloth_render.blender.scene import BlenderScene
    from cloth_render.dataset import intrinsics
    from cloth_render.dataset.passes import Pass
    from cloth_render.pipeline.drape_jobs import draped_scene, panel_groups, simulate_group
    from cloth_render.sample import compose
    from cloth_render.sample.spec import Libraries, draw_variant, group_of

    cfg = load_cfg(args, cache)
    libs = Libraries.load(cfg)
    out = simulate_group(cfg, libs, group_of(cfg, index))
    if out.spec is None:
        raise SystemExit(f"drape failed: {out.reasons}")
    from cloth_render.avatars.model import get_model

    av = get_model()
    ds = draped_scene(out, av)
    passes = tuple(Pass(p) for p in cfg.render.passes)
    bs = BlenderScene(ds.desc, cfg.render, passes)
    groups, items = panel_groups(out), tuple(ds.item_parts.items())
    v = draw_variant(cfg, libs, index, out.spec, groups, 0, items)
    var, _ = compose.variant(out.spec, v, ds, libs.textures, cfg.render.resolution)
    bs.apply(var)
    p = bs.render().passes
    img, alb, shd = intrinsics.for_storage(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], cfg.render.precision)
    from cloth_render.dataset import shards

    members = shards.encode_sample(shards.Sample(f"naive-{index:07d}", dict(p, **{Pass.IMAGE: img,
                                   Pass.ALBEDO: alb, Pass.SHADING: shd}), {}))
    shards.write_shard(cache.parent / f"naive-{index}.tar", [members])


def naive(args, tmp: Path) -> dict:
    t0 = time.perf_counter()
    for i in range(args.naive):
        cache = tmp / f"cache-b{i}"          # cold: the naive way simulates for every image
        cache.mkdir()
        cmd = [sys.executable, __file__, "--_naive-one", str(i), *sys.argv[1:]]
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True,
                           env=dict(os.environ, CLOTH_BENCH_CACHE=str(cache)))
        if r.returncode != 0:
            raise SystemExit(f"naive run failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    wall = time.perf_counter() - t0
    return {"images": args.naive, "wall_s": wall, "per_hour": 3600 * args.naive / wall if args.naive else 0.0}


def bound(args, tmp: Path) -> dict:
    """Cycles alone: the pipeline's first drape, built once, its variants rendered in a loop."""
    from cloth_render.avatars.model import get_model
    from cloth_render.blender.render import render_discard
    from cloth_render.blender.scene import BlenderScene
    from cloth_render.dataset.passes import Pass
    from cloth_render.pipeline.drape_jobs import draped_scene, panel_groups, simulate_group
    from cloth_render.sample import compose
    from cloth_render.sample.spec import Libraries, draw_variant

    cfg = load_cfg(args, tmp / "cache-a")       # warm: (a) simulated these drapes already
    libs = Libraries.load(cfg)
    out = simulate_group(cfg, libs, 0)
    av = get_model()
    ds = draped_scene(out, av)
    bs = BlenderScene(ds.desc, cfg.render, tuple(Pass(p) for p in cfg.render.passes))
    groups, items = panel_groups(out), tuple(ds.item_parts.items())
    variants = [compose.variant(out.spec, draw_variant(cfg, libs, i, out.spec, groups, 0, items), ds,
                                libs.textures, cfg.render.resolution)[0] for i in range(args.bound)]
    bs.apply(variants[0])
    render_discard(bs.scene)                     # warm-up: kernels, BVH, images
    t0 = time.perf_counter()
    for v in variants:
        bs.apply(v)
        render_discard(bs.scene, v.seed)
    wall = time.perf_counter() - t0
    return {"images": len(variants), "wall_s": wall, "per_hour": 3600 * len(variants) / wall}


def memory(args, tmp: Path) -> None:
    """RSS of one worker over many samples. Every drape group reuses group 0's simulated drape
    (the sim runs in a side process and is not what grows here): each group still builds,
    renders and tears down its own Blender scene, which is what must not leak."""
    import dataclasses

    from cloth_render.pipeline import worker as worker_mod
    from cloth_render.pipeline.drape_jobs import simulate_group
    from cloth_render.pipeline.run_dir import RunDir
    from cloth_render.pipeline.worker import Worker, current_rss_mb

    cfg = load_cfg(args, tmp / "cache-m")
    cfg = dataclasses.replace(cfg, run=dataclasses.replace(cfg.run, overlap_sim=False))
    run = RunDir(tmp / "mem", cfg)
    run.open()
    w = Worker(cfg, tmp / "mem")
    first = {}

    def one_drape(cfg_, libs, group):
        if "out" not in first:
            first["out"] = simulate_group(cfg_, libs, 0)
        return dataclasses.replace(first["out"], group=group)

    worker_mod.simulate_group = one_drape
    from cloth_render.pipeline.procs import quiet

    out = os.fdopen(os.dup(1), "w")   # Blender prints a line per frame: send that to a log instead
    quiet(tmp / "blender.log")
    done, t0 = 0, time.perf_counter()
    print("samples  rss_mb  seconds", file=out, flush=True)
    trace = []
    for sid in range(run.n_shards(args.memory)):
        entry = w.run_shard(sid, args.memory)
        run.publish(entry)
        run.clear_staging(sid, args.memory)
        done += len(run.shard_indices(sid, args.memory))
        trace.append((done, current_rss_mb()))
        print(f"{done:7d} {trace[-1][1]:7.0f} {time.perf_counter() - t0:8.1f}", file=out, flush=True)
    w.close()
    at50 = next((r for d, r in trace if d >= 50), trace[0][1])
    peak_after = max(r for d, r in trace if d >= 50) if any(d >= 50 for d, _ in trace) else float("nan")
    print(f"RSS at sample 50: {at50:.0f} MB; highest after it: {peak_after:.0f} MB "
          f"({100 * (peak_after - at50) / at50:+.1f} %); at the end: {trace[-1][1]:.0f} MB", file=out, flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", type=Path, default=ROOT / "pipelines/clointrinsics.yaml")
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--samples", type=int, default=64)
    ap.add_argument("--n", type=int, default=16, help="images for the pipeline (a)")
    ap.add_argument("--naive", type=int, default=3, help="images for the naive baseline (b); 0 skips it")
    ap.add_argument("--bound", type=int, default=8, help="images for the render-loop bound (c)")
    ap.add_argument("--renders-per-drape", type=int, default=0, help="0 = the config's value")
    ap.add_argument("--shard-size", type=int, default=0, help="0 = the config's value")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], help="extra config overrides")
    ap.add_argument("--memory", type=int, default=0, help="instead: RSS over this many tiny samples")
    ap.add_argument("--_naive-one", dest="naive_one", type=int, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    os.environ.setdefault("ANNY_CACHE_DIR", str(ROOT / ".cache/anny"))
    if args.naive_one is not None:
        naive_one(args, args.naive_one, Path(os.environ["CLOTH_BENCH_CACHE"]))
        return
    with tempfile.TemporaryDirectory(prefix="cloth_bench_") as d:
        tmp = Path(d)
        if args.memory:
            memory(args, tmp)
            return
        cfg = load_cfg(args, tmp / "cache-a")
        print(f"config {args.config.name}: {args.resolution}² / {args.samples} spp, "
              f"renders_per_drape {cfg.run.renders_per_drape}, shard_size {cfg.run.shard_size}, "
              f"overlap_sim {cfg.run.overlap_sim}, {args.workers} worker(s), cpu count {os.cpu_count()}")
        a = pipeline(args, tmp)
        b = naive(args, tmp)
        c = bound(args, tmp)
    print(f"(a) pipeline : {a['images']:3d} images in {a['wall_s']:7.1f} s = {a['per_hour']:7.0f} images/hour "
          f"(rejected {a['rejected']}); Cycles {100 * a['cycles_fraction_of_wall']:.0f} % of wall, "
          f"{100 * a['cycles_fraction_of_worker']:.0f} % of worker time; peak RSS/worker {a['peak_rss_mb']:.0f} MB")
    print(f"     steady  : {a['steady_images']:3d} images after the first shard (published "
          f"{a['startup_s']:.0f} s after start) = {a['steady_per_hour']:7.0f} images/hour")
    print("     stages  : " + ", ".join(f"{k} {v:.1f}s" for k, v in sorted(a["stages"].items(), key=lambda kv: -kv[1])))
    print(f"(b) naive    : {b['images']:3d} images in {b['wall_s']:7.1f} s = {b['per_hour']:7.0f} images/hour")
    print(f"(c) bound    : {c['images']:3d} images in {c['wall_s']:7.1f} s = {c['per_hour']:7.0f} images/hour")
    def ab(x):      # --naive 0 skips the naive baseline: no a/b
        return f"{x / b['per_hour']:.2f}x" if b["per_hour"] else "n/a"
    print(f"a/b = {ab(a['per_hour'])}   a/c = {a['per_hour'] / c['per_hour']:.2f}   (whole run, start-up included)")
    print(f"a/b = {ab(a['steady_per_hour'])}   a/c = {a['steady_per_hour'] / c['per_hour']:.2f}   "
          f"(steady state, after the first shard)")


if __name__ == "__main__":
    main()
