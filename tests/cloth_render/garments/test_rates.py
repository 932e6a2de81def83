"""`garments rates` (garments/rates.py): draws fixed up front, parallel = serial, resumable by cache."""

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
    again = rates.run(draws, replace(s, cache_dir=tmp_path / "a"), 6, workers=1)
    assert again["skirt"]["seconds"] == [] and again["skirt"]["passed"] == serial["skirt"]["passed"]
