"""The table1 experiment end to end at a tiny scale: a few 64² renders, a few steps, a fixture
CCP folder and MIT object. Every table, figure and file of the report is written; a second run
skips every stage; the released weights load safely and predict finite, positive outputs."""

import json

import numpy as np
import pytest
import torch
import yaml

from cloth_render.dataset import shards
from cloth_render.dataset.passes import Pass
from tests.helpers import results_md as rmd
from tests.helpers.intrinsic_scene import write_mit_object
from tests.helpers.realdata_fixture import MIN_AREA, write_ccp
from train import experiment
from train.model import release
from train.predict import Predictor

pytestmark = [pytest.mark.blender, pytest.mark.slow, pytest.mark.timeout(2400)]


def tiny_config(tmp_path):
    ccp = write_ccp(tmp_path / "ccp", copies=2)        # photos 0001..0004
    mit = tmp_path / "mit"
    y, x = np.mgrid[0:48, 0:40] / 48.0
    write_mit_object(mit / "blob", np.dstack([0.2 + 0.5 * (x > 0.4)] * 3).astype(np.float32),
                     (0.3 + 0.7 * y).astype(np.float32), np.ones((48, 40), bool))
    cfg = {
        "render": {"config": "pipelines/smoke.yaml", "resolution": 64, "samples": 2, "renders_per_drape": 2,
                   "shard_size": 2, "set": ["garments.types=[trousers,shorts,skirt]",
                                            f"drape.cache_dir={tmp_path / 'drapes'}"],
                   "splits": {"train": {"n": 4, "seed": 11}, "val": {"n": 2, "seed": 12},
                              "test": {"n": 2, "seed": 13}}},
        "cache_size": 72,
        "real": {"source": f"ccp:{ccp}", "labels": None, "train_photos": "0001-0001",
                 "val_photos": "0002-0002", "test_photos": "0003-0004", "min_area": MIN_AREA},
        "train": {"steps": 3, "threads": 1,
                  "set": ["data.size=64", "data.batch_size=2", "data.workers=0", "data.real_workers=0",
                          "data.shuffle_buffer=4", "model.width=8", "model.depth=3", "model.max_width=32",
                          "model.disc_width=8", "optim.epochs=100", "run.log_every=1", "run.ckpt_every=2",
                          "run.image_every=100", "run.precision=fp32", "run.channels_last=false"]},
        "evaluate": {"mit": str(mit), "max_side_candidates": [32, 64], "validation_tables": True},
        "report": {"qualitative": 2},
    }
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


@pytest.fixture(scope="module")
def table1(tmp_path_factory):
    """One tiny table1 experiment, run once for the tests of this module."""
    tmp_path = tmp_path_factory.mktemp("table1")
    cfg = tiny_config(tmp_path)
    out, docs, models = tmp_path / "run", tmp_path / "docs", tmp_path / "models"
    args = [str(cfg), "--out", str(out), "--report", str(docs), "--release", str(models)]
    assert experiment.main(args) == 0
    return args, out, docs, models


def test_table1_results_tables_are_the_eval_numbers(table1):
    """Every row of the real and synthetic test tables (and MIT's) is its method's numbers in the
    eval JSON, so a table of "–" cells, or one filled from the other test set, fails."""
    _, out, docs, _ = table1
    found = rmd.tables((docs / "results.md").read_text())
    for name, prefix, columns, best in (("real-test", "Real clothing photos", rmd.TABLE1, rmd.TABLE1_BEST),
                                        ("synthetic-test", "Synthetic test split", rmd.TABLE1, rmd.TABLE1_BEST),
                                        ("mit", "MIT Intrinsic Images", rmd.MIT, rmd.MIT_BEST)):
        result = json.loads((out / "eval" / f"{name}.json").read_text())
        labels = [rmd.label(m["method"], out) for m in result["methods"]]
        assert set(rmd.MODEL_LABELS.values()) <= set(labels) and len(labels) >= 6, labels   # the 3 models, baselines
        rows = next(v for k, v in found.items() if k.startswith(prefix))
        assert rows == rmd.expected_rows(result, columns, best, out), name
        # numbers, not dashes: every row has a measured value beside its timing
        assert all(any(c.strip("*") != "–" for c in r[1:-1]) for r in rows), (name, rows)
        real = result if name == "real-test" else real
    assert real["methods"][0]["per_item"], "real-test.json scores no photo"


def test_table1_runs_end_to_end_resumes_and_releases(table1):
    args, out, docs, models = table1
    # the splits share no drape, the real splits no photo
    disjoint = json.loads((out / "render/disjoint.json").read_text())
    assert set(disjoint["drapes"]) == {"train", "val", "test"} and not any(disjoint["shared"].values())
    train_ids = {p.stem for p in (out / "real/train/annotated").glob("*.json")}
    test_ids = {p.stem for p in (out / "real/test/annotated").glob("*.json")}
    assert test_ids and not train_ids & test_ids
    # every table and figure
    md = (docs / "results.md").read_text()
    assert json.loads((out / "eval/select.json").read_text())["max_side"] in (32, 64)
    for heading in ("Real clothing photos", "Synthetic test split", "MIT Intrinsic Images", "Stages and wall time",
                    "Validation: real", "picked on the real validation photos",
                    "Acc_R^(E_S)", "RegionError_S", "+ Grad constraint (ClothInNet)", "Retinex (colour)"):
        assert heading in md, heading
    for fig in ("loss_curves.png", "qualitative.png"):
        assert (docs / "results" / fig).stat().st_size > 1000
    synthetic = json.loads((out / "eval/synthetic-test.json").read_text())
    oracle = next(r for r in synthetic["methods"] if r["method"] == "ground-truth")["summary"]
    # the oracle scores perfectly on every accuracy the split defines (a tiny split may draw only
    # single-colour garments, which have no reflectance edge: Acc_R^ER, Acc_S^ER and F are then undefined)
    accuracies = {k: oracle[k] for k in ("Acc_R^ES", "Acc_R^ER", "Acc_S^ER", "Acc_S^ES", "F_R", "F_S")}
    assert oracle["n_images_with_E_S"] > 0 and accuracies["Acc_R^ES"] is not None
    assert all(v == pytest.approx(1.0) for v in accuracies.values() if v is not None), accuracies
    assert oracle["RegionError_R"] == pytest.approx(0.0, abs=1e-9)
    assert oracle["siMSE_R_gt"] == pytest.approx(0.0, abs=1e-9)
    assert all(r["summary"]["s_per_image"] >= 0 for r in synthetic["methods"])
    # a second run finds every stage done
    n_lines = len((out / "stages.jsonl").read_text().splitlines())
    assert experiment.main(args) == 0
    rerun = [json.loads(line) for line in (out / "stages.jsonl").read_text().splitlines()[n_lines:]]
    assert rerun and all(r["status"] == "skipped" for r in rerun)
    # released weights: fp16, safe to load, and they predict on a rendered sample
    files = sorted(models.glob("*.pt"))
    assert sorted(f.name.rsplit("-", 1)[0] for f in files) == ["clothinnet", "unet-clo", "unet-clo-ad"]
    assert (models / "README.md").exists()
    sample = next(shards.read_shard(shards.shard_paths(out / "render/test")[0]))
    for f in files:
        raw = torch.load(f, weights_only=True)
        assert all(v.dtype == torch.float16 for v in raw["generator"].values() if v.is_floating_point())
        assert release.resolve_model(f.name.rsplit("-", 1)[0], models) == f
        r, s = Predictor.from_checkpoint(f, "cpu")(sample.passes[Pass.IMAGE])
        assert np.isfinite(r).all() and np.isfinite(s).all() and (r > 0).all() and (s > 0).all()
