"""docs/results.md from an experiment's outputs: the paper's Table 1 layout for the synthetic
and the real test sets, the MIT LMSE table, stage times, data facts, and the figures.

Everything in the generated file is read from OUT (eval JSONs, stages.jsonl, manifests,
metrics.jsonl); a hand-written discussion can be appended with `--notes FILE`.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from cloth_render import config as generator_config
from train.evaluation.metric import TABLE1_COLUMNS
from train.experiments import figures
from train.experiments.stages import (
    Plan,
    checkpoint_of,
    eval_sets,
    model_dir,
    stage_times,
)

MODEL_LABELS = {"unet-clo": "UNet-CLO", "unet-clo-ad": "+ Ad supervision", "clothinnet": "+ Grad constraint (ClothInNet)"}
BASELINE_LABELS = {"retinex": "Retinex (grey)", "retinex-color": "Retinex (colour)", "image-as-R": "image as R",
                   "grey-as-S": "grey as S", "zhao": "Zhao et al. 2012", "ground-truth": "ground truth"}
COLUMN_TEX = {"Acc_R^ES": "Acc_R^(E_S)", "Acc_R^ER": "Acc_R^(E_R)", "Acc_S^ER": "Acc_S^(E_R)", "Acc_S^ES": "Acc_S^(E_S)",
              "F_R": "F_R", "F_S": "F_S", "RegionError_R": "RegionError_R", "RegionError_S": "RegionError_S"}


def label(plan: Plan, spec: str) -> str:
    for m in plan.cfg.train.models:
        if spec == f"clothinnet:{checkpoint_of(plan.out, m)}":
            return MODEL_LABELS.get(m, m)
    for name, v in plan.cfg.train.variants.items():
        if spec == f"clothinnet:{checkpoint_of(plan.out, name)}":
            return f"{name}: {MODEL_LABELS.get(v.model, v.model)} + {', '.join(v.set) or 'nothing'}"
    return BASELINE_LABELS.get(spec, spec)


def variants_section(plan: Plan) -> list[str]:
    """Each variant beside the model it starts from, on the real validation photos, with the
    bootstrap intervals of F_R and F_S: what a recipe change is kept or dropped on."""
    res = load_eval(plan, "variants")
    if res is None:
        return []
    cols = ("F_R", "F_R_ci95_low", "F_R_ci95_high", "F_S", "F_S_ci95_low", "F_S_ci95_high", "Acc_S^ER", "Acc_S^ES")
    return ["## Recipe variants (real validation photos, CCP 0451–0500)", "",
            "Each trained like the model it starts from with the settings named, the same step budget and "
            "seed; 95 % bootstrap intervals over photos. Kept only where it beats its base here.", "",
            *table(plan, res, cols), ""]


def fmt(v) -> str:
    return "–" if v is None or (isinstance(v, float) and not math.isfinite(v)) else f"{v:.4f}"


def load_eval(plan: Plan, name: str) -> dict | None:
    p = plan.out / "eval" / f"{name}.json"
    return json.loads(p.read_text()) if p.exists() else None


def table(plan: Plan, result: dict, columns: tuple, best: dict[str, str] | None = None) -> list[str]:
    """Markdown rows; `best` marks the best value per column ('max' or 'min') among non-oracle rows."""
    rows = [r for r in result["methods"]]
    marks = {}
    for c, how in (best or {}).items():
        vals = [(r["summary"].get(c), r["method"]) for r in rows if r["method"] != "ground-truth"]
        vals = [(v, m) for v, m in vals if v is not None and math.isfinite(v)]
        if vals:
            marks[c] = (max if how == "max" else min)(vals)[1]
    out = ["| method | " + " | ".join(COLUMN_TEX.get(c, c) for c in columns) + " |",
           "|---|" + "---|" * len(columns)]
    for r in rows:
        cells = [(f"**{fmt(r['summary'].get(c))}**" if marks.get(c) == r["method"] else fmt(r["summary"].get(c)))
                 for c in columns]
        out.append(f"| {label(plan, r['method'])} | " + " | ".join(cells) + " |")
    return out


def coverage(result: dict, annotated: Path) -> dict:
    """Photos with E_S / E_R, regions per photo: how much of the real test set the metric sees."""
    items = result["methods"][0]["per_item"]
    n = len(items)
    def present(r, key):   # NaN is written as null in the JSON
        v = r.get(key)
        return v is not None and math.isfinite(v)
    with_es = sum(present(r, "Acc_R^ES") for r in items)
    with_er = sum(present(r, "Acc_S^ER") for r in items)
    regions = [len(json.loads(p.read_text()).get("regions", [])) for p in sorted(annotated.glob("*.json"))]
    return {"photos": n, "with_E_S": with_es, "with_E_R": with_er,
            "regions_per_photo": float(np.mean(regions)) if regions else 0.0}


def stage_section(plan: Plan) -> list[str]:
    times = stage_times(plan.out)
    # A session killed without a chance to log (SIGKILL, a closed shell) leaves no line in
    # stages.jsonl, so a resumed render would show only its last session. The generator's own
    # event log has every session: render rows come from it, as the Data section's do.
    for name in plan.cfg.render.splits:
        seconds, sessions = render_wall(plan.out / "render" / name)
        if sessions:
            times[f"render:{name}"] = seconds
    lines = ["| stage | wall time |", "|---|---|"]
    for s in plan.stages:
        if s.name in times:
            lines.append(f"| {s.name} | {times[s.name] / 60:.1f} min |")
    lines.append(f"| **total** | **{sum(times.values()) / 60:.1f} min** |")
    lines += ["", "Render rows: the generator's event log, summed over its sessions; other rows: `stages.jsonl`."]
    return lines


def render_wall(run_dir: Path) -> tuple[float, int]:
    """(seconds, sessions) the generator ran on a split, from its own event log: each session from its
    run_start to its last event (a session killed mid-shard ends at its last logged event)."""
    path = run_dir / "log" / "events.jsonl"
    if not path.exists():
        return float("nan"), 0
    total, start, last, sessions = 0.0, None, None, 0
    for line in path.read_text().splitlines():
        e = json.loads(line)
        if e.get("event") == "run_start":
            if start is not None:
                total += last - start
            start = last = e["t"]
            sessions += 1
        elif start is not None:
            last = e["t"]
    if start is not None:
        total += last - start
    return total, sessions


def render_overrides(r) -> str:
    """The experiment's extra generator overrides, as the report must name them: the committed
    Table 1 pins plain labels (`render.denoise=none`) over the main config's denoised ones."""
    return " with " + " ".join(f"`--set {item}`" for item in r.set) if r.set else ""


def data_section(plan: Plan) -> list[str]:
    out, lines = plan.out, []
    dis = out / "render" / "disjoint.json"
    r = plan.cfg.render
    lines.append(f"- Renders: {r.resolution}² / {r.samples} spp, {r.renders_per_drape} renders per drape, "
                 f"config `{r.config}`{render_overrides(r)}; splits " + ", ".join(f"{k} {v.n} (seed {v.seed})" for k, v in r.splits.items()) + ".")
    walls = {k: render_wall(out / "render" / k) for k in r.splits}
    lines.append("- Render wall time per split (the generator's event log, summed over its sessions): "
                 + ", ".join(f"{k} {s / 60:.0f} min in {n} session(s)" for k, (s, n) in walls.items()) + ".")
    if dis.exists():
        d = json.loads(dis.read_text())
        lines.append(f"- Drapes per split: {d['drapes']}; drapes (outfit, body, pose) shared between splits: "
                     f"{d['shared']} (`render/disjoint.json`).")
    for name, photos in (("train", plan.cfg.real.train_photos), ("val", plan.cfg.real.val_photos),
                         ("test", plan.cfg.real.test_photos)):
        m = out / "real" / name / "manifest.json"
        if m.exists():
            c = json.loads(m.read_text())["counts"]
            lines.append(f"- Real {name}: CCP photos {photos}: {c.get('items', '?')} garment items, "
                         f"{c.get('single_colour', '?')} single-colour, {c.get('annotated_photos', '?')} "
                         f"weakly annotated photos.")
    return lines


def train_section(plan: Plan) -> list[str]:
    t = plan.cfg.train
    lines = [f"- Models: {', '.join(t.models)}; {t.steps} steps each, the same seed; overrides "
             f"`{' '.join(t.set)}`; {t.threads or 'default'} torch threads."]
    for m in t.models:
        mets = figures.read_metrics(model_dir(plan.out, m) / "metrics.jsonl")
        rate = [r["perf/samples_per_s"] for r in mets[len(mets) // 4:] if "perf/samples_per_s" in r]
        if rate:
            bs = next((int(s.split("=")[1]) for s in t.set if s.startswith("data.batch_size=")), 8)
            lines.append(f"- {m}: {np.median(rate) / bs:.2f} steps/s median ({np.median(rate):.1f} synthetic "
                         f"samples/s); final L_G {mets[-1].get('L_G', float('nan')):.4f}.")
    return lines


def write(plan: Plan, report_dir: Path, qualitative: list | None, notes: Path | None = None,
          header: str = "") -> Path:
    report_dir.mkdir(parents=True, exist_ok=True)
    figs = report_dir / "results"
    curves = figures.loss_curves({m: model_dir(plan.out, m) for m in plan.cfg.train.models},
                                 figs / "loss_curves.png")
    lines = ["# Results: Table 1 at CPU scale", "", header.strip(), "",
             "Generated by `python -m train.experiment table1` (train/experiments/report.py) from the run's "
             "outputs; numbers are per-image means (NaN-free images only, docs/metric.md).", "",
             "## Stages and wall time", "", *stage_section(plan), "", "## Data", "", *data_section(plan), "",
             "## Training", "", *train_section(plan), "", f"![loss curves](results/{curves.name})", ""]
    best = {"Acc_R^ES": "max", "Acc_R^ER": "max", "Acc_S^ER": "max", "Acc_S^ES": "max", "F_R": "max",
            "F_S": "max", "RegionError_R": "min", "RegionError_S": "min"}
    sets = eval_sets(plan)
    for name, title in (("real-test", "Real clothing photos (CCP 0501–0700, weak annotations)"),
                        ("synthetic-test", "Synthetic test split (renders, auto-annotated from ground truth)"),
                        ("real-val", "Validation: real (CCP 0451–0500)"),
                        ("synthetic-val", "Validation: synthetic")):
        res = load_eval(plan, name)
        if res is None:
            continue
        lines += [f"## {title}", "", *table(plan, res, TABLE1_COLUMNS + ("s_per_image",), best), ""]
        if res["kind"] == "annotated":
            c = coverage(res, sets[name][0])
            lines += [f"Coverage: {c['photos']} photos, E_S in {c['with_E_S']}, E_R in {c['with_E_R']}, "
                      f"{c['regions_per_photo']:.2f} regions per photo.", ""]
    sel = plan.out / "eval" / "select.json"
    if sel.exists():
        s = json.loads(sel.read_text())
        lines += [f"Model input size on photos, picked on the real validation photos: {s['max_side']} px "
                  f"(mean (F_R + F_S) / 2 of the three models per candidate: "
                  + ", ".join(f"{k} px {v:.4f}" for k, v in s["mean_F"].items()) + ").", ""]
    lines += variants_section(plan)
    mit_res = load_eval(plan, "mit")
    if mit_res is not None:
        lines += ["## MIT Intrinsic Images (the four shared objects), LMSE", "",
                  *table(plan, mit_res, ("LMSE_R", "LMSE_S", "LMSE", "s_per_image"),
                         {"LMSE_R": "min", "LMSE_S": "min", "LMSE": "min"}), ""]
    if qualitative:
        q = figures.qualitative_grid(*qualitative, figs / "qualitative.png")
        lines += ["## Real test photos", "", "Each row: the photo, then R̂ and Ŝ of each model and of colour "
                  "Retinex (Ŝ scaled to its own 99th percentile). The first photos of the test split in id "
                  "order, not picked.", "", f"![qualitative](results/{q.name})", ""]
    if notes is not None and notes.exists():
        lines += [notes.read_text().strip(), ""]
    dest = report_dir / "results.md"
    dest.write_text("\n".join(lines) + "\n")
    return dest


def release_tag(plan: Plan) -> str:
    """`s1500w16px128`: steps, generator width, training crop — no '-' (release.resolve_model)."""
    sets = dict(s.split("=", 1) for s in plan.cfg.train.set if "=" in s)
    return f"s{plan.cfg.train.steps}w{sets.get('model.width', 'cfg')}px{sets.get('data.size', 'cfg')}"


def training_meta(plan: Plan, code: str) -> dict:
    """What the models of this run were trained on, for each release file's `meta.training` (the
    model card prints it): the renders' effective generator settings, drapes per split, the cache."""
    r = plan.cfg.render
    # The generator settings the renders used: the config with the experiment's overrides applied.
    gen = generator_config.load(plan.cfg.resolve(r.config), list(r.set))
    disjoint = plan.out / "render" / "disjoint.json"
    report = json.loads(disjoint.read_text()) if disjoint.exists() else {}
    drapes = report.get("drapes", {})
    return {"code": code,
            "renders": {"generator_config": r.config, "overrides": list(r.set), "resolution": r.resolution,
                        "spp": r.samples, "denoise": gen.render.denoise,
                        "stitching_probability": gen.stitching.probability,
                        "renders_per_drape": r.renders_per_drape,
                        "splits": {name: {"renders": s.n, "seed": s.seed, "drapes": drapes.get(name)}
                                   for name, s in r.splits.items()}},
            "drapes_shared_between_splits": report.get("shared"),
            "cache_size": plan.cfg.cache_size,
            "real_photos": {"source": plan.cfg.real.source.partition(":")[0], "train": plan.cfg.real.train_photos,
                            "val": plan.cfg.real.val_photos, "test": plan.cfg.real.test_photos}}
