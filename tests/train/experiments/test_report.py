"""docs/results.md's tables hold the eval JSONs' numbers (train/experiments/report.py), cell by cell:
each method's row, 4 decimals, "–" only where the JSON has no finite value, the best non-oracle value
bold. Fixture JSONs with distinct numbers per set, no run needed."""

import json
import math

import numpy as np
import pytest

from tests.helpers import results_md as rmd
from train.experiments import config as exp_config
from train.experiments import report
from train.experiments.stages import Plan, checkpoint_of

pytestmark = pytest.mark.filterwarnings("ignore:No artists with labels found")
MODELS = ("unet-clo", "unet-clo-ad", "clothinnet")
BASELINES = ("retinex", "retinex-color", "zhao", "image-as-R", "ground-truth")


def eval_json(out, name, columns, seed, kind):
    """An eval result with one row per model and baseline, distinct numbers, one missing and one NaN."""
    rng = np.random.default_rng(seed)
    specs = [f"clothinnet:{checkpoint_of(out, m)}" for m in MODELS] + list(BASELINES)
    methods = []
    for i, spec in enumerate(specs):
        summary = {c: round(float(rng.uniform(0.05, 0.95)), 6) for c in columns}
        if i == 1:
            summary[columns[1]] = None          # an accuracy the split does not define
        if i == 2:
            summary[columns[0]] = float("nan")  # written as NaN by json.dumps
        methods.append({"method": spec, "summary": summary,
                        "per_item": [{"item": f"p{j}", "Acc_R^ES": 0.5, "Acc_S^ER": None} for j in range(3)]})
    res = {"kind": kind, "methods": methods}
    (out / "eval").mkdir(parents=True, exist_ok=True)
    (out / "eval" / f"{name}.json").write_text(json.dumps(res))
    return json.loads((out / "eval" / f"{name}.json").read_text())


@pytest.fixture
def report_md(tmp_path):
    out = tmp_path / "run"
    cfg = exp_config.load("table1", overrides=["evaluate.validation_tables=false", "evaluate.mit=null"])
    results = {"real-test": eval_json(out, "real-test", rmd.TABLE1, 1, "annotated"),
               "synthetic-test": eval_json(out, "synthetic-test", rmd.TABLE1, 2, "shards"),
               "mit": eval_json(out, "mit", rmd.MIT, 3, "mit")}
    md = report.write(Plan(cfg, out), tmp_path / "docs", None).read_text()
    return md, results, out


@pytest.mark.parametrize("name, prefix, columns, best", [
    ("real-test", "Real clothing photos", rmd.TABLE1, rmd.TABLE1_BEST),
    ("synthetic-test", "Synthetic test split", rmd.TABLE1, rmd.TABLE1_BEST),
    ("mit", "MIT Intrinsic Images", rmd.MIT, rmd.MIT_BEST),
])
def test_each_table_cell_is_its_eval_number(report_md, name, prefix, columns, best):
    md, results, out = report_md
    found = rmd.tables(md)
    section = [k for k in found if k.startswith(prefix)]
    assert len(section) == 1, list(found)
    rows = found[section[0]]
    want = rmd.expected_rows(results[name], columns, best, out)
    assert len(rows) == len(want) == len(MODELS) + len(BASELINES)
    assert rows == want
    numeric = [c for r in rows for c in r[1:] if c.strip("*") != "–"]
    assert len(numeric) == len(rows) * len(columns) - 2      # only the planted None and NaN are blank
    assert sum(c.startswith("**") for r in rows for c in r[1:]) == len(best)


def test_the_two_test_sets_are_not_the_same_numbers(report_md):
    md, results, out = report_md
    found = rmd.tables(md)
    real = next(v for k, v in found.items() if k.startswith("Real clothing photos"))
    synthetic = next(v for k, v in found.items() if k.startswith("Synthetic test split"))
    assert real != synthetic
    first = results["real-test"]["methods"][0]["summary"]
    assert real[0][1 + rmd.TABLE1.index("F_R")].strip("*") == f"{first['F_R']:.4f}"
    assert math.isnan(results["real-test"]["methods"][2]["summary"]["Acc_R^ES"])


def test_render_times_are_the_generators_and_the_data_line_names_the_overrides(tmp_path):
    """A render resumed after a killed session: stages.jsonl holds only the last session (330 s), the
    generator's event log both (3000 + 2560 s); the stage table must agree with the Data section, and
    the Data line must say the experiment's --set overrides (the committed Table 1 renders plain)."""
    from pathlib import Path

    from train.experiments.stages import build_plan, log_stage
    out = tmp_path / "run"
    log = out / "render" / "train" / "log"
    log.mkdir(parents=True)
    events = [{"event": "run_start", "t": 0.0}, {"event": "shard_done", "t": 3000.0},
              {"event": "run_start", "t": 5000.0}, {"event": "shard_done", "t": 7560.0}]
    (log / "events.jsonl").write_text("".join(json.dumps(e) + "\n" for e in events))
    log_stage(out, "render:train", "done", 330.0)
    log_stage(out, "prepare:train", "done", 60.0)
    plan = build_plan(exp_config.load("table1"), out, Path.cwd())
    table = "\n".join(report.stage_section(plan))
    assert "| render:train | 92.7 min |" in table        # 5560 s, not the last session's 5.5 min
    assert "| **total** | **93.7 min** |" in table
    data = "\n".join(report.data_section(plan))
    assert "train 93 min in 2 session(s)" in data
    assert "`--set render.denoise=none`" in data and "`--set stitching.probability=0`" in data


def test_the_variants_table_names_each_variant_and_its_base_with_the_validation_numbers(tmp_path):
    out = tmp_path / "run"
    cfg = exp_config.load("shading", overrides=["train.variants={dark: {model: clothinnet, "
                                                "set: [data.real_shading_min_luminance=0.03]}}"])
    rows = [("clothinnet", 0.71, 0.25), ("dark", 0.69, 0.31)]
    methods = [{"method": f"clothinnet:{checkpoint_of(out, n)}",
                "summary": {"F_R": fr, "F_S": fs, "F_R_ci95_low": fr - 0.04, "F_R_ci95_high": fr + 0.04,
                            "F_S_ci95_low": fs - 0.05, "F_S_ci95_high": fs + 0.05, "Acc_S^ER": 0.5, "Acc_S^ES": 0.2}}
               for n, fr, fs in rows]
    (out / "eval").mkdir(parents=True)
    (out / "eval" / "variants.json").write_text(json.dumps({"kind": "annotated", "methods": methods}))
    md = report.write(Plan(cfg, out), tmp_path / "docs", None).read_text()
    section = md.split("## Recipe variants")[1].split("\n## ")[0]
    base = report.MODEL_LABELS["clothinnet"]
    assert f"| dark: {base} + data.real_shading_min_luminance=0.03 | 0.6900 | 0.6500 | 0.7300 | 0.3100 |" in section
    assert f"| {base} | 0.7100 | 0.6700 | 0.7500 | 0.2500 |" in section
    assert "## Recipe variants" not in report.write(Plan(exp_config.load("shading"), tmp_path / "none"),
                                                    tmp_path / "docs2", None).read_text()
