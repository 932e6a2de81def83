"""`garments rates` (garments/rates.py): draws fixed up front, parallel = serial, resumable by
cache and by a rows log (on another machine)."""

import json
from dataclasses import replace
from pathlib import Path

import pytest

from cloth_render.garments import rates
from cloth_render.garments.catalogue import load_catalogue

ROOT = Path(__file__).resolve().parents[3]


def test_plan_is_one_seeded_stream_of_the_asked_types():
    cat = load_catalogue()
    a = rates.plan(cat, ["skirt", "tank"], 2, 0, seed=3)
    b = rates.plan(cat, ["skirt", "tank"], 2, 0, seed=3)
    assert [d.name for d in a] == ["skirt", "skirt", "tank", "tank"]
    assert [(d.outfit, d.pose.name, d.seed) for d in a] == [(d.outfit, d.pose.name, d.seed) for d in b]
    outfits = rates.plan(cat, [], 0, 3, seed=3)
    assert len(outfits) == 3 and all(d.name == "+".join(g.garment_type for g in d.outfit.garments)
                                     for d in outfits)


def test_drapes_are_handed_out_round_robin_over_types():
    cat = load_catalogue()
    draws = rates.plan(cat, ["skirt", "tank", "coat"], 3, 0, seed=3)
    order = rates.round_robin(draws)
    assert sorted(order) == list(range(9))
    assert [draws[i].name for i in order[:3]] == ["skirt", "tank", "coat"]
    assert [draws[i].name for i in order] == ["skirt", "tank", "coat"] * 3
    assert rates.round_robin(draws[:4]) == [0, 3, 1, 2]   # uneven counts: every index once


def test_rows_log_is_read_by_key_skipping_old_and_torn_rows(tmp_path):
    row = {"name": "skirt", "key": "k1", "passed": True, "seconds": 9.0, "cached": False, "vertices": 900,
           "failure": ""}
    log = tmp_path / "r.rows.jsonl"
    log.write_text(json.dumps(row) + "\n" + json.dumps({**row, "key": ""}) + "\n"
                   + json.dumps({**row, "key": "k2", "passed": False, "failure": "seam"}) + "\n" + '{"name": "sk')
    logged = rates.read_log(log)
    assert set(logged) == {"k1", "k2"}
    report = rates.summarize(list(logged.values()))
    assert report["skirt"]["n"] == 2 and report["skirt"]["passed"] == 1 and report["skirt"]["failures"] == ["seam"]
    assert rates.read_log(tmp_path / "missing.jsonl") == {}


def test_table_counts_rates_and_marks_cached_rows():
    report = {"skirt": {"n": 4, "passed": 3, "seconds": [10.0, 12.0, 20.0], "vertices": [900] * 4, "failures": ["x"]},
              "tank": {"n": 2, "passed": 2, "seconds": [], "vertices": [800, 1000], "failures": []}}
    t = rates.table(report)
    assert "| skirt | 3/4 | 75 % | 12.0 | 900 |" in t and "| tank | 2/2 | 100 % | cached | 900 |" in t
    assert "| **all** | 5/6 | 83 % |" in t


@pytest.mark.blender
@pytest.mark.slow
def test_two_workers_give_the_serial_result_and_a_rerun_is_all_cache_hits(tmp_path):
    pytest.importorskip("bpy")
    from cloth_render import config

    cat = load_catalogue()
    draws = rates.plan(cat, ["skirt"], 2, 0, seed=1)
    s = config.load(ROOT / "pipelines/smoke.yaml").drape
    serial = rates.run(draws, replace(s, cache_dir=tmp_path / "a"), 6, workers=1)
    parallel = rates.run(draws, replace(s, cache_dir=tmp_path / "b"), 6, workers=2)
    assert serial["skirt"]["n"] == parallel["skirt"]["n"] == 2
    assert serial["skirt"]["passed"] == parallel["skirt"]["passed"]
    assert sorted(serial["skirt"]["vertices"]) == sorted(parallel["skirt"]["vertices"])
    again = rates.run(draws, replace(s, cache_dir=tmp_path / "a"), 6, workers=1, rows_log=tmp_path / "r.rows.jsonl")
    assert again["skirt"]["seconds"] == [] and again["skirt"]["passed"] == serial["skirt"]["passed"]
    # another machine: no cache, the committed rows log -> every row reused, nothing draped
    moved = tmp_path / "committed.rows.jsonl"
    (tmp_path / "r.rows.jsonl").rename(moved)
    resumed = rates.run(draws, replace(s, cache_dir=tmp_path / "c"), 6, workers=1,
                        rows_log=tmp_path / "new.rows.jsonl", resume=moved)
    assert resumed == again and not (tmp_path / "c").exists()
    assert len(rates.read_log(tmp_path / "new.rows.jsonl")) == 2
    # the contact sheet: one tile per draw from the cache (nothing simulated again), top kept
    from PIL import Image
    import numpy as np

    sheet = np.asarray(Image.open(rates.sheet(draws, replace(s, cache_dir=tmp_path / "a"), 6, tmp_path / "s.png",
                                              top=0.5, columns=1, size=200)))
    full = np.asarray(Image.open(rates.sheet(draws[:1], replace(s, cache_dir=tmp_path / "a"), 6, tmp_path / "f.png",
                                             columns=1, size=200)))
    assert sheet.shape[0] == 2 * (int(0.5 * (full.shape[0] - 18)) + 18) and sheet.shape[1] == full.shape[1]
    for tile in np.split(sheet, 2):
        assert (tile[18:].min(axis=2) < 200).mean() > 0.01    # a body and a skirt drawn in each


def test_summarize_prints_and_writes_a_logs_table_without_blender(tmp_path, capsys):
    from cloth_render.garments.__main__ import main

    log = tmp_path / "t.rows.jsonl"
    rows = [{"name": "coat", "key": f"k{i}", "passed": i != 2, "seconds": 30.0 + i, "cached": False,
             "vertices": 4000, "failure": "seam gap 2.0 cm" if i == 2 else ""} for i in range(4)]
    log.write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert main(["rates", "--summarize", str(log), "--out", str(tmp_path / "t.json")]) == 0
    assert "| coat | 3/4 | 75 % | 31.5 | 4000 |" in capsys.readouterr().out
    assert json.loads((tmp_path / "t.json").read_text())["coat"]["failures"] == ["seam gap 2.0 cm"]
    assert "| coat | 3/4 |" in (tmp_path / "t.md").read_text()


def test_compare_pairs_two_logs_by_model_and_pose_and_names_what_was_fixed_and_broken(tmp_path, capsys):
    from cloth_render.garments.__main__ import main

    def row(i, key, passed, k=0):
        return {"name": "coat", "key": f"{key}{i}-{k}", "models": f"coat-00{i}", "pose": "a_pose", "passed": passed,
                "seconds": 30.0, "cached": False, "vertices": 4000, "failure": "" if passed else
                f"coat-00{i} pose a_pose: seam gap 1.5 cm (max 1.0 cm)"}

    # draw 0 fixed, draw 1 broken, draw 2 passes in both, draw 3 (twice: two bodies) fixed once, draw 4 only before
    before = [row(0, "a", False), row(1, "a", True), row(2, "a", True), row(3, "a", False), row(3, "a", False, 1),
              row(4, "a", True)]
    after = [row(0, "b", True), row(1, "b", False), row(2, "b", True), row(3, "b", True), row(3, "b", False, 1)]
    c = rates.compare(before, after)
    assert (c["draws"], c["passed_before"], c["passed_after"]) == (5, 2, 3)
    assert c["fixed"] == ["coat-000 a_pose", "coat-003 a_pose"]
    assert c["broken"] == ["coat-001 a_pose: seam gap 1.5 cm (max 1.0 cm)"]
    assert c["p_value"] == 1.0                        # 2 fixed against 1 broken: no evidence either way
    assert rates.compare(before, before)["p_value"] == 1.0
    many = rates.compare([row(i, "a", False) for i in range(9)], [row(i, "b", True) for i in range(9)])
    assert many["p_value"] < 0.01                      # 9 fixed, none broken
    for name, rows in (("before", before), ("after", after)):
        (tmp_path / f"{name}.rows.jsonl").write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert main(["rates", "--compare", str(tmp_path / "before.rows.jsonl"), str(tmp_path / "after.rows.jsonl")]) == 0
    out = capsys.readouterr().out
    assert "5 draws in both logs: 2 passed before, 3 after; 2 fixed, 1 broken" in out and "broken: coat-001" in out


def test_split_retried_keeps_first_attempt_passes_and_redrapes_the_rest_of_the_logged_draws():
    cat = load_catalogue()
    draws = rates.plan(cat, ["skirt", "tank"], 3, 0, seed=3)

    def row(d, passed, attempts):
        return {"name": d.name, "key": f"old-{id(d)}", "models": rates.models_of(d), "pose": d.pose.name,
                "passed": passed, "attempts": attempts, "seconds": 30.0, "cached": False, "vertices": 900,
                "failure": "" if passed else "seam gap 1.5 cm"}

    # the log holds 5 of the 6 draws: first-attempt passes, a retry that passed, a failure
    logged = [row(draws[0], True, 1), row(draws[1], True, 2), row(draws[2], False, 2), row(draws[3], True, 1),
              row(draws[4], True, 1)]
    redo, keep = rates.split_retried(draws, logged)
    assert redo == [draws[1], draws[2]]                 # retried, passed or not: its retry is what changed
    assert keep == [logged[0], logged[3], logged[4]]    # draws[5] is in no log: neither kept nor draped
    assert rates.split_retried(draws, []) == ([], [])


def test_set_overrides_the_configs_sim_settings_and_needs_a_config(tmp_path):
    from argparse import Namespace

    from cloth_render.config import PROJECT_ROOT
    from cloth_render.garments.__main__ import rate_settings

    base = dict(config=str(PROJECT_ROOT / "pipelines/clointrinsics.yaml"), retries=None,
                cache_dir=str(tmp_path), resolution=0.025, frames=20)
    plain, n = rate_settings(Namespace(**base, set=[]))
    fast, n_fast = rate_settings(Namespace(**base, set=["drape.quality_steps=4", "drape.collision_quality=3"]))
    assert (fast.quality_steps, fast.collision_quality) == (4, 3) != (plain.quality_steps, plain.collision_quality)
    assert fast.settle_frames == plain.settle_frames and n == n_fast
    with pytest.raises(SystemExit, match="--set needs --config"):
        rate_settings(Namespace(**{**base, "config": ""}, set=["drape.quality_steps=3"]))
