"""Label quality against throughput: plain Cycles at 16…512 spp vs denoised shading at 4…128 spp.

    python benchmarks/render_quality.py --scenes 8 --drapes 4 --resolution 512 --ref-spp 1024 \\
        --out docs/render_quality

On paper-config scenes (sample indices spread over --drapes simulated drapes) a high-spp plain
render is the reference (cached in --cache, with each scene's rows: a killed run resumes at the
next scene). Every setting renders the same scene with the sample's own seed; the denoising variants
(cloth_render/dataset/denoise.py: SOURCE_SHADING with and without clean_aux, SOURCE_IMAGE) denoise
the same noisy render.
Seconds per image = Cycles + readback + denoising + rounding and encoding for the shard (what the
worker pays per image, without the drape simulation, which runs beside it and is the same for
every setting). Figures per setting, averaged over scenes (benchmarks/quality_metrics.py): images
per hour, PSNR and SSIM of shading and image, label noise (rms of log S - log S_ref in garments),
texture leak (corr. of high-passed log S and log albedo), edge energy at albedo edges and crease
detail kept. Writes table.md, results.json and quality_vs_throughput.png to --out and prints the
goal figures: speed-up at equal shading PSNR (>= plain at the highest spp), label noise at equal time.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import quality_metrics as qm

# (name in the table, denoise source, clean_aux): the same noisy render denoised three ways.
VARIANTS = (("shading", "shading", False), ("shading, clean aux", "shading", True), ("image", "image", False))
METRICS = ("psnr_S", "ssim_S", "psnr_I", "ssim_I", "logS_rms", "tex_corr", "edge_energy", "crease_kept")


def spp_list(text: str, cap: int) -> list[int]:
    return [s for s in (int(x) for x in text.split(",")) if s <= cap]


def load_cfg(args):
    from cloth_render import config

    return config.load(args.config, [f"render.resolution={args.resolution}", *args.set])


def scene_indices(cfg, n: int, drapes: int) -> dict[int, list[int]]:
    """n sample indices spread over `drapes` drape groups: {group: [index, ...]}."""
    from cloth_render.sample.spec import group_of

    rpd = cfg.run.renders_per_drape
    by_group: dict[int, list[int]] = defaultdict(list)
    for s in range(n):
        i = (s % drapes) * rpd + (s // drapes) % rpd + rpd * drapes * (s // (drapes * rpd))
        by_group[group_of(cfg, i)].append(i)
    return dict(by_group)


def store_seconds(cfg, passes) -> float:
    """What the worker pays after the render: rounding with the identity kept, shard encoding."""
    from cloth_render.dataset import intrinsics, shards
    from cloth_render.dataset.passes import Pass

    t0 = time.perf_counter()
    img, alb, shd = intrinsics.for_storage(passes[Pass.IMAGE], passes[Pass.ALBEDO], passes[Pass.SHADING],
                                           cfg.render.precision)
    shards.encode_sample(shards.Sample("k", dict(passes, **{Pass.IMAGE: img, Pass.ALBEDO: alb,
                                                             Pass.SHADING: shd}), {}),
                         cfg.render.precision, cfg.render.compression)
    return time.perf_counter() - t0


def render_at(bs, spp: int, seed: int):
    bs.scene.cycles.samples = spp
    bs.seed = seed
    return bs.render()


def reference(bs, cfg, index: int, spp: int, seed: int, cache: Path) -> dict[str, np.ndarray]:
    """The high-spp plain render of this sample (a different seed from the settings'), cached."""
    from cloth_render.dataset.passes import Pass

    key = hashlib.sha256(f"{cfg.content_hash()}-{index}-{spp}".encode()).hexdigest()[:16]
    path = cache / f"ref-{key}.npz"
    if path.exists():
        return dict(np.load(path))
    p = render_at(bs, spp, seed + 7919).passes
    ref = {"shading": p[Pass.SHADING], "image": p[Pass.IMAGE], "albedo": p[Pass.ALBEDO],
           "alpha": p[Pass.ALPHA], "seg": p[Pass.SEGMENTATION], "normal": p[Pass.NORMAL]}
    cache.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **ref)
    return ref


def measure_scene(bs, cfg, index: int, seed: int, args, cache: Path) -> list[dict]:
    from cloth_render.dataset import denoise
    from cloth_render.dataset.passes import Pass

    render_at(bs, 1, seed)                      # warm-up: kernels, BVH, images
    ref = reference(bs, cfg, index, args.ref_spp, seed, cache)
    m = qm.masks(ref["alpha"], ref["seg"], ref["albedo"], ref["normal"])
    rows = [{"scene": index, "mode": "reference", "source": "", "spp": args.ref_spp,
             **qm.reference_metrics(ref, m)}]
    for spp in spp_list(args.plain_spp, args.max_spp):
        res = render_at(bs, spp, seed)
        p = res.passes
        sec = res.seconds_cycles + res.seconds_readback + store_seconds(cfg, p)
        rows.append({"scene": index, "mode": "plain", "source": "", "spp": spp, "seconds": sec,
                     **qm.label_metrics(p[Pass.SHADING], p[Pass.IMAGE], ref, m)})
    for spp in spp_list(args.denoised_spp, args.max_spp):
        res = render_at(bs, spp, seed)
        p = res.passes
        base = res.seconds_cycles + res.seconds_readback + store_seconds(cfg, p)
        for name, source, clean_aux in VARIANTS:
            t0 = time.perf_counter()
            shd = denoise.denoised_shading(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], p[Pass.NORMAL],
                                           p[Pass.ALPHA], source, clean_aux)
            img = p[Pass.ALBEDO] * shd
            sec = base + time.perf_counter() - t0
            rows.append({"scene": index, "mode": "denoised", "source": name, "spp": spp, "seconds": sec,
                         **qm.label_metrics(shd, img, ref, m)})
    return rows


def rows_path(cfg, index: int, args) -> Path:
    """Where a scene's rows are kept: a killed run resumes at the next scene."""
    settings = f"{cfg.content_hash()}-{index}-{args.ref_spp}-{args.plain_spp}-{args.denoised_spp}-{args.max_spp}"
    return args.cache / f"rows-{hashlib.sha256(settings.encode()).hexdigest()[:16]}.json"


def save_rows(path: Path, rows: list[dict]) -> None:
    from cloth_render.atomic import atomic_write

    atomic_write(path, json.dumps(rows))


def run_scenes(args) -> tuple[list[dict], dict]:
    from cloth_render.avatars.model import get_model
    from cloth_render.blender.scene import BlenderScene
    from cloth_render.dataset.passes import Pass
    from cloth_render.pipeline.drape_jobs import draped_scene, panel_groups, simulate_group
    from cloth_render.sample import compose
    from cloth_render.sample.spec import Libraries, draw_variant

    cfg = load_cfg(args)
    libs = Libraries.load(cfg)
    av = get_model()
    rows: list[dict] = []
    for group, indices in scene_indices(cfg, args.scenes, args.drapes).items():
        done = {i: rows_path(cfg, i, args) for i in indices}
        if all(p.exists() for p in done.values()):
            for i, p in done.items():
                rows += json.loads(p.read_text())
            print(f"drape group {group}: {len(indices)} scene(s) from {args.cache}")
            continue
        out = simulate_group(cfg, libs, group)
        if out.spec is None:
            print(f"drape group {group} failed its gates ({out.reasons}); skipping {len(indices)} scene(s)")
            continue
        ds = draped_scene(out, av)
        bs = BlenderScene(ds.desc, cfg.render, tuple(Pass(p) for p in cfg.render.passes))
        groups, items = panel_groups(out), tuple(ds.item_parts.items())
        try:
            for i in indices:
                v = draw_variant(cfg, libs, i, out.spec, groups, 0, items)
                var, _ = compose.variant(out.spec, v, ds, libs.textures, cfg.render.resolution)
                if done[i].exists():
                    rows += json.loads(done[i].read_text())
                    continue
                bs.apply(var)
                scene = measure_scene(bs, cfg, i, var.seed, args, args.cache)
                save_rows(done[i], scene)
                rows += scene
                print(f"scene {i} done ({len(rows)} rows)", flush=True)
        finally:
            bs.close()
    cfg_name = args.config.relative_to(ROOT) if args.config.is_relative_to(ROOT) else args.config
    return rows, {"config": str(cfg_name), "resolution": args.resolution, "ref_spp": args.ref_spp,
                  "scenes": sorted({r["scene"] for r in rows}), "cpu_count": os.cpu_count(),
                  "render_device": cfg.render.device}


def summarise(rows: list[dict]) -> list[dict]:
    """One row per (mode, source, spp): means over scenes; images/hour from the mean seconds."""
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in rows:
        groups[(r["mode"], r["source"], r["spp"])].append(r)
    out = []
    for (mode, source, spp), rs in groups.items():
        s = {"mode": mode, "source": source, "spp": spp, "n": len(rs)}
        for k in ("seconds", *METRICS):
            vals = [r[k] for r in rs if k in r and np.isfinite(r[k])]
            s[k] = float(np.mean(vals)) if vals else float("nan")
        s["images_per_hour"] = 3600 / s["seconds"] if np.isfinite(s["seconds"]) else float("nan")
        out.append(s)
    order = {"reference": 0, "plain": 1, "denoised": 2}
    return sorted(out, key=lambda s: (order[s["mode"]], s["source"], s["spp"]))


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", type=Path, default=ROOT / "pipelines/clointrinsics.yaml")
    ap.add_argument("--scenes", type=int, default=8)
    ap.add_argument("--drapes", type=int, default=4, help="drape groups the scenes are spread over")
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--ref-spp", type=int, default=1024)
    ap.add_argument("--plain-spp", default="16,32,64,128,256,512")
    ap.add_argument("--denoised-spp", default="4,8,16,32,64,128")
    ap.add_argument("--max-spp", type=int, default=512, help="drop settings above this (reduced runs)")
    ap.add_argument("--cache", type=Path, default=ROOT / ".cache/render_quality", help="reference renders")
    ap.add_argument("--out", type=Path, default=ROOT / "docs/render_quality")
    ap.add_argument("--set", action="append", default=[], help="config overrides, section.key=value")
    return ap.parse_args(argv)


def main(argv=None) -> None:
    import render_quality_report as report

    args = parse_args(argv)
    os.environ.setdefault("ANNY_CACHE_DIR", str(ROOT / ".cache/anny"))
    t0 = time.perf_counter()
    rows, meta = run_scenes(args)
    meta["wall_s"] = time.perf_counter() - t0
    summary = summarise(rows)
    goals = report.goals(summary)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps({"meta": meta, "summary": summary, "goals": goals,
                                                       "rows": rows}, indent=1))
    text = report.table_md(summary, goals, meta)
    (args.out / "table.md").write_text(text)
    report.plot(summary, args.out / "quality_vs_throughput.png")
    print(text)


if __name__ == "__main__":
    main()
