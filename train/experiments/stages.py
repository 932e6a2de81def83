"""The experiment's stages. Each one is skipped when its outputs exist, so re-running the
command continues where it stopped; each runs the project's own CLIs in a subprocess (their
own progress bars, resumption and error messages) and its wall time goes to OUT/stages.jsonl.

    OUT/render/{train,val,test}/   generator runs (cloth_render.generate)
    OUT/render/disjoint.json       drapes (outfit, body, pose) shared between the splits: none expected
    OUT/cache/train/               the training cache (train.prepare)
    OUT/real/{train,val,test}/     CCP builds over disjoint photo ranges (train.realdata build --photos)
    OUT/models/<model>/            train.fit runs; done.json when the step budget is reached
    OUT/eval/<set>.json            train.evaluate results (synthetic test, real test, MIT, validation)
"""

from __future__ import annotations

import json
import logging
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from cloth_render.dataset import shards
from train.experiments.config import ExperimentConfig

log = logging.getLogger(__name__)

ADVERSARIAL = ("unet-clo-ad", "clothinnet")   # the models that see {I_real} / {S_real}


class StageError(RuntimeError):
    pass


@dataclass
class Stage:
    name: str
    done: Callable[[], bool]
    run: Callable[[], None]


@dataclass
class Plan:
    cfg: ExperimentConfig
    out: Path
    stages: list[Stage] = field(default_factory=list)

    def add(self, name: str, done: Callable[[], bool], run: Callable[[], None]) -> None:
        self.stages.append(Stage(name, done, run))


def log_stage(out: Path, name: str, status: str, seconds: float) -> None:
    with open(out / "stages.jsonl", "a") as f:
        f.write(json.dumps({"stage": name, "status": status, "seconds": round(seconds, 1), "t": time.time()}) + "\n")


def stage_times(out: Path) -> dict[str, float]:
    """Wall seconds per stage, summed over the sessions that ran it (resumed stages add up)."""
    times: dict[str, float] = {}
    path = out / "stages.jsonl"
    if path.exists():
        for line in path.read_text().splitlines():
            rec = json.loads(line)
            if rec["status"] in ("done", "interrupted"):
                times[rec["stage"]] = times.get(rec["stage"], 0.0) + rec["seconds"]
    return times


def run_cmd(stage: str, cmd: list[str], cwd: Path) -> None:
    log.info("[%s] $ %s", stage, " ".join(cmd))
    rc = subprocess.run(cmd, cwd=cwd).returncode
    if rc != 0:
        raise StageError(f"stage {stage}: `{' '.join(cmd[1:4])} …` exited with {rc}; fix what it printed "
                         f"above and run the same experiment command again (finished stages are kept)")


def python(*args: str) -> list[str]:
    return [sys.executable, "-m", *args]


# ------------------------------------------------------------------ render
def n_published(run_dir: Path) -> int:
    try:
        return int(shards.load_index(run_dir).get("n_samples", 0))
    except (shards.ShardError, OSError, ValueError):
        return 0


def drape_ids(run_dir: Path) -> set[str]:
    """Canonical (outfit, body, pose) of every published sample: what a drape is made of."""
    ids = set()
    for path in shards.shard_paths(run_dir):
        for key, members in shards.iter_shard(path):
            meta = json.loads(members[f"{key}.json"])
            d = meta["spec"]["drape"]
            ids.add(json.dumps({k: d[k] for k in ("outfit", "body", "pose")}, sort_keys=True))
    return ids


def check_disjoint(out: Path, splits: list[str]) -> dict:
    ids = {s: drape_ids(out / "render" / s) for s in splits}
    report = {"drapes": {s: len(v) for s, v in ids.items()}, "shared": {}}
    for i, a in enumerate(splits):
        for b in splits[i + 1:]:
            report["shared"][f"{a}&{b}"] = len(ids[a] & ids[b])
    (out / "render" / "disjoint.json").write_text(json.dumps(report, indent=1))
    if any(report["shared"].values()):
        raise StageError(f"{out / 'render/disjoint.json'}: splits share drapes {report['shared']}; "
                         f"give each split its own render.splits.<name>.seed")
    return report


def own_split(name: str) -> list[str]:
    """The experiment splits by run (one seed each), so each run's samples all carry its own
    split (shards.SPLIT_FIELD): train.fit's default split then reads the whole train cache.
    A run named otherwise keeps the config's shares."""
    if name not in shards.SPLITS:
        return []
    shares = ", ".join(f"{s}: {float(s == name)}" for s in shards.SPLITS)
    return ["--set", f"run.split={{{shares}}}"]


def add_render(plan: Plan, root: Path) -> None:
    r = plan.cfg.render
    for name, split in r.splits.items():
        run_dir = plan.out / "render" / name
        cmd = python("cloth_render.generate", "--config", str(plan.cfg.resolve(r.config)), "--out", str(run_dir),
                     "--n", str(split.n), "--seed", str(split.seed), "--resolution", str(r.resolution),
                     "--samples", str(r.samples), "--set", f"run.renders_per_drape={r.renders_per_drape}",
                     "--set", f"run.shard_size={r.shard_size}", *own_split(name))
        for item in r.set:
            cmd += ["--set", item]
        plan.add(f"render:{name}", lambda d=run_dir, n=split.n: n_published(d) >= n,
                 lambda c=cmd, s=f"render:{name}": run_cmd(s, c, root))
    names = list(r.splits)
    plan.add("render:disjoint", lambda: (plan.out / "render" / "disjoint.json").exists(),
             lambda: log.info("%s", json.dumps(check_disjoint(plan.out, names))))
    for name in ("train",):   # validation and test are scored on the renders themselves (ground truth)
        cache = plan.out / "cache" / name
        cmd = python("train.prepare", str(plan.out / "render" / name), "--size", str(plan.cfg.cache_size),
                     "--out", str(cache), "--workers", "1")
        plan.add(f"prepare:{name}", lambda d=cache, n=r.splits[name].n: n_published(d) >= n,
                 lambda c=cmd, s=f"prepare:{name}": run_cmd(s, c, root))


# ---------------------------------------------------------------- real data
def resolved_source(cfg: ExperimentConfig) -> str:
    kind, _, path = cfg.real.source.partition(":")
    return f"{kind}:{cfg.resolve(path)}"


def add_real(plan: Plan, root: Path) -> None:
    rs = plan.cfg.real
    for name, photos in (("train", rs.train_photos), ("val", rs.val_photos), ("test", rs.test_photos)):
        dest = plan.out / "real" / name
        cmd = python("train.realdata", "build", "--source", resolved_source(plan.cfg), "--out", str(dest),
                     "--photos", photos, "--min-area", str(rs.min_area), "--force")
        if rs.labels:
            cmd += ["--labels", str(plan.cfg.resolve(rs.labels))]
        plan.add(f"real:{name}", lambda d=dest: (d / "manifest.json").exists(),
                 lambda c=cmd, s=f"real:{name}": run_cmd(s, c, root))


# ------------------------------------------------------------------ training
def model_dir(out: Path, model: str) -> Path:
    return out / "models" / model


def checkpoint_of(out: Path, model: str) -> Path:
    return model_dir(out, model) / "ckpt-last.pt"


def fit_command(plan: Plan, model: str, name: str | None = None, extra: tuple[str, ...] = ()) -> list[str]:
    """train.fit for `model` (a train.fit config) into OUT/models/<name> (default: the model's
    name), with train.set and then `extra` (a variant's settings) as --set overrides."""
    t = plan.cfg.train
    cmd = python("train.fit", "--config", model, "--data", str(plan.out / "cache" / "train"),
                 "--out", str(model_dir(plan.out, name or model)), "--resume", "auto", "--max-steps", str(t.steps))
    if t.threads:
        cmd += ["--threads", str(t.threads)]
    if model in ADVERSARIAL:   # UNet-CLO is the paper's renders-only baseline
        real = plan.out / "real" / "train"
        cmd += ["--real-images", str(real / "I_real"), "--real-shading", str(real / "S_real")]
    for item in (*t.set, *extra):
        cmd += ["--set", item]
    if t.keep_every:
        cmd += ["--set", f"run.keep_every={t.keep_every}"]
    return cmd


def train_done(plan: Plan, model: str) -> bool:
    p = model_dir(plan.out, model) / "done.json"
    return p.exists() and json.loads(p.read_text()).get("steps") == plan.cfg.train.steps


def add_training(plan: Plan, root: Path, name: str, model: str, extra: tuple[str, ...] = ()) -> None:
    """The stage train:<name>: train.fit to the step budget (resumes), then OUT/models/<name>/done.json."""
    def run():
        t0 = time.perf_counter()
        run_cmd(f"train:{name}", fit_command(plan, model, name, extra), root)
        (model_dir(plan.out, name) / "done.json").write_text(json.dumps(
            {"steps": plan.cfg.train.steps, "seconds_this_session": round(time.perf_counter() - t0, 1)}))
    plan.add(f"train:{name}", lambda: train_done(plan, name), run)


def add_train(plan: Plan, root: Path) -> None:
    for model in plan.cfg.train.models:
        add_training(plan, root, model, model)


# ---------------------------------------------------------------- evaluation
def eval_sets(plan: Plan) -> dict[str, tuple[Path, str]]:
    """name -> (data, kind). Validation sets come first: settings are picked there, never on a test set."""
    out = plan.out
    sets = {"synthetic-val": (out / "render" / "val", "shards"),
            "real-val": (out / "real" / "val" / "annotated", "annotated"),
            "synthetic-test": (out / "render" / "test", "shards"),
            "real-test": (out / "real" / "test" / "annotated", "annotated")}
    if not plan.cfg.evaluate.validation_tables:
        sets = {k: v for k, v in sets.items() if not k.endswith("-val") or k == "real-val"}
    if plan.cfg.evaluate.mit:
        sets["mit"] = (plan.cfg.resolve(plan.cfg.evaluate.mit), "mit")
    return sets


def method_specs(plan: Plan, kind: str) -> list[str]:
    specs = list(plan.cfg.evaluate.baselines)
    specs += [f"clothinnet:{checkpoint_of(plan.out, m)}" for m in plan.cfg.train.models]
    if kind in ("shards", "mit"):
        specs.append("ground-truth")
    return specs


def eval_done(path: Path, specs: list[str]) -> bool:
    if not path.exists():
        return False
    return [r["method"] for r in json.loads(path.read_text())["methods"]] == specs


def chosen_max_side(plan: Plan) -> int:
    ev = plan.cfg.evaluate
    if ev.max_side is not None:
        return ev.max_side
    sel = plan.out / "eval" / "select.json"
    if not sel.exists():
        raise StageError(f"{sel}: missing; the select:max_side stage picks evaluate.max_side on the validation photos")
    return int(json.loads(sel.read_text())["max_side"])


def select_max_side(plan: Plan, root: Path) -> None:
    """Score the trained models on the real validation photos at each candidate size; keep the best
    mean (F_R + F_S) / 2 over the models. Only validation data is looked at."""
    data, _ = eval_sets(plan)["real-val"]
    specs = [f"clothinnet:{checkpoint_of(plan.out, m)}" for m in plan.cfg.train.models]
    scores = {}
    for px in plan.cfg.evaluate.max_side_candidates:
        dest = plan.out / "eval" / f"select-{px}.json"
        if not eval_done(dest, specs):
            cmd = python("train.evaluate", "--data", str(data), "--kind", "annotated", "--out", str(dest),
                         "--max-side", str(px), "--bootstrap", "0")   # a choice, not a table: no intervals
            for s in specs:
                cmd += ["--method", s]
            run_cmd(f"select:max_side {px}", cmd, root)
        rows = json.loads(dest.read_text())["methods"]
        # NaN (no E_R / E_S anywhere) is written as null: such a row does not vote
        f = [(r["summary"]["F_R"] + r["summary"]["F_S"]) / 2 for r in rows
             if r["summary"].get("F_R") is not None and r["summary"].get("F_S") is not None]
        scores[px] = sum(f) / len(f) if f else float("-inf")
    best = max(scores, key=lambda px: scores[px])   # ties and all-NaN: the first candidate
    (plan.out / "eval" / "select.json").write_text(json.dumps({"max_side": best, "mean_F": scores}, indent=1))


def add_evaluate(plan: Plan, root: Path) -> None:
    ev = plan.cfg.evaluate
    if ev.max_side is None:
        plan.add("select:max_side", lambda: (plan.out / "eval" / "select.json").exists(),
                 lambda: select_max_side(plan, root))
    if plan.cfg.train.keep_every:
        curves = plan.out / "eval" / "curves.json"

        def run_curves():
            cmd = python("train.experiments.curves", *(str(model_dir(plan.out, m)) for m in plan.cfg.train.models),
                         "--data", str(eval_sets(plan)["real-val"][0]), "--max-side", str(chosen_max_side(plan)),
                         "--out", str(curves))
            run_cmd("curves", cmd, root)
        plan.add("curves", lambda: curves.exists(), run_curves)
    for name, (data, kind) in eval_sets(plan).items():
        if name == "real-val" and not ev.validation_tables:
            continue   # used by select:max_side only
        dest = plan.out / "eval" / f"{name}.json"
        specs = method_specs(plan, kind)

        def run(data=data, kind=kind, dest=dest, specs=specs, name=name):
            cmd = python("train.evaluate", "--data", str(data), "--kind", kind, "--out", str(dest),
                         "--max-side", str(chosen_max_side(plan)))
            for s in specs:
                cmd += ["--method", s]
            if ev.limit and kind != "mit":
                cmd += ["--limit", str(ev.limit)]
            if kind == "annotated":   # the report's sensitivity row: does the ranking hold at τ 0.025 / 0.05 / 0.1?
                cmd += ["--tau-sensitivity"]
            run_cmd(f"evaluate:{name}", cmd, root)
        plan.add(f"evaluate:{name}", lambda p=dest, s=specs: eval_done(p, s), run)


def variant_specs(plan: Plan) -> list[str]:
    """The models the variants start from, then every variant: clothinnet:CKPT method specs."""
    v = plan.cfg.train.variants
    bases = [m for m in plan.cfg.train.models if any(x.model == m for x in v.values())]
    return [f"clothinnet:{checkpoint_of(plan.out, n)}" for n in (*bases, *v)]


def add_variants(plan: Plan, root: Path) -> None:
    """train.variants: each trained like its base model with its settings added, after the main
    models are scored; then select:variants scores bases and variants side by side on the real
    validation photos at the chosen input size, with bootstrap intervals (OUT/eval/variants.json):
    a change is kept only where it beats its base there, never judged on a test set."""
    variants = plan.cfg.train.variants
    if not variants:
        return
    for name, v in variants.items():
        add_training(plan, root, name, v.model, v.set)
    dest, specs = plan.out / "eval" / "variants.json", variant_specs(plan)

    def run():
        cmd = python("train.evaluate", "--data", str(eval_sets(plan)["real-val"][0]), "--kind", "annotated",
                     "--out", str(dest), "--max-side", str(chosen_max_side(plan)))
        for spec in specs:
            cmd += ["--method", spec]
        run_cmd("select:variants", cmd, root)
    plan.add("select:variants", lambda: eval_done(dest, specs), run)


def build_plan(cfg: ExperimentConfig, out: Path, root: Path) -> Plan:
    plan = Plan(cfg, out)
    add_render(plan, root)
    add_real(plan, root)
    add_train(plan, root)
    add_evaluate(plan, root)
    add_variants(plan, root)
    return plan


def execute(plan: Plan, only: list[str] | None = None) -> dict[str, str]:
    """Run every stage not yet done (or the `only` prefixes); a failure stops the run."""
    status = {}
    todo = [s for s in plan.stages if not only or any(s.name.startswith(o) for o in only)]
    for i, s in enumerate(todo, 1):
        if s.done():
            status[s.name] = "skipped"
            log_stage(plan.out, s.name, "skipped", 0.0)
            log.info("[%d/%d] %s: done already, skipped", i, len(todo), s.name)
            continue
        log.info("[%d/%d] %s …", i, len(todo), s.name)
        t0 = time.perf_counter()
        try:
            s.run()
        except BaseException:
            log_stage(plan.out, s.name, "interrupted", time.perf_counter() - t0)
            raise
        dt = time.perf_counter() - t0
        log_stage(plan.out, s.name, "done", dt)
        status[s.name] = "done"
        log.info("[%d/%d] %s: %.1f min", i, len(todo), s.name, dt / 60)
    return status
