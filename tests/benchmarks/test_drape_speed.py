"""The side-by-side drape benchmark's verdict (benchmarks/drape_speed.py), from rows and cached
meshes written here: no Blender."""

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from cloth_render.garments.drape import DrapedGarment, DrapeResult, save_result
from cloth_render.garments.gates import GateReport

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("drape_speed", ROOT / "benchmarks/drape_speed.py")
bench = importlib.util.module_from_spec(spec)
spec.loader.exec_module(bench)


def tube(r: float, n: int = 48) -> tuple[np.ndarray, np.ndarray]:
    t = 2 * np.pi * np.arange(n) / n
    v = np.array([[r * np.cos(a), r * np.sin(a), h] for h in (0.0, 0.5, 1.0) for a in t], np.float32)
    f = [(k * n + i, k * n + (i + 1) % n, k * n + (i + 1) % n + n) for k in range(2) for i in range(n)]
    f += [(k * n + i, k * n + (i + 1) % n + n, k * n + i + n) for k in range(2) for i in range(n)]
    return v, np.array(f, np.int32)


def cache(arm_dir: Path, key: str, radius: float):
    v, f = tube(radius)
    g = DrapedGarment("shirt-001", "shirt", v, f, np.zeros((len(f), 3, 2), np.float32), np.zeros(len(f), np.int32))
    save_result(arm_dir / key[:2] / f"{key}.npz", DrapeResult([g], GateReport(True, 0, 0, 1, ""), key))


def row(key, name, seconds, passed=True, cpu=None):
    r = {"key": key, "name": name, "models": f"m-{key[-1]}", "pose": "walk", "seconds": seconds,
         "passed": passed, "cached": False, "failure": "" if passed else "m walk: seam gap"}
    return r | ({"cpu_s": cpu} if cpu is not None else {})


def test_ratios_gates_and_folds(tmp_path):
    arms = {a: SimpleNamespace(cache_dir=tmp_path / a) for a in bench.ARMS}
    pairs = [(row("aa1", "dress", 60, cpu=40), row("bb1", "dress", 20, cpu=10)),
             (row("aa2", "jeans+shirt", 150, cpu=100), row("bb2", "jeans+shirt", 40, cpu=30)),
             (row("aa3", "jeans+shirt+coat", 300, cpu=200), row("bb3", "jeans+shirt+coat", 90, False, cpu=70))]
    for (o, n), (ro, rn) in zip(pairs, [(0.10, 0.10), (0.10, 0.20), (0.05, 0.05)]):
        cache(arms["old"].cache_dir, o["key"], ro)
        cache(arms["new"].cache_dir, n["key"], rn)
    s = bench.summarize(pairs, arms)
    assert s["old"]["median_s"] == 150 and s["new"]["median_s"] == 40
    assert s["median_ratio"] == pytest.approx(40 / 150)
    assert s["mean_ratio"] == pytest.approx((150 / 3) / (510 / 3))
    assert s["median_cpu_ratio"] == pytest.approx(30 / 100)
    assert s["old"]["median_s_by_layers"] == {1: 60, 2: 150, 3: 300}
    assert (s["old"]["passed"], s["new"]["passed"]) == (3, 2)
    assert s["paired"]["broken"] and not s["paired"]["fixed"]
    # folds only over draws both arms passed (the first two): a tube of twice the radius has half the curvature
    f = s["folds"]
    assert f["draws"] == 2
    assert f["curvature_per_m"]["paired_ratio_median"] == pytest.approx((1.0 + 0.5) / 2, rel=1e-3)
    text = bench.report(s)
    assert "ratio 0.27" in text and "gates passed: old 3/3, new 2/3" in text


def test_a_drape_whose_row_was_lost_is_draped_again(tmp_path, monkeypatch):
    s = SimpleNamespace(cache_dir=tmp_path / "c")
    calls = []

    def fake_drape_one(d, settings, n_frames, logged):
        calls.append(bool(logged))
        key = "cd9"
        path = bench.cache_file(settings, key)
        cached = path.is_file()
        if not cached:
            cache(settings.cache_dir, key, 0.1)
        return row(key, "dress", 0.1 if cached else 55.0) | {"cached": cached}

    monkeypatch.setattr(bench.rates, "drape_one", fake_drape_one)
    cache(s.cache_dir, "cd9", 0.1)                   # a drape from a run killed before its row
    log = tmp_path / "new.rows.jsonl"
    r = bench.drape_arm(None, s, 30, log)
    assert r["seconds"] == 55.0 and len(calls) == 2   # not the 0.1 s of reading the cache
    logged = bench.rates.read_log(log)["cd9"]
    assert logged["seconds"] == 55.0
    # the row carries its fold detail: a verdict on another machine needs no cache
    assert logged["folds"]["curvature_per_m"] == pytest.approx(1 / (2 * 0.1), rel=0.05)


def test_shards_split_the_draws_and_a_last_run_reuses_every_row(tmp_path, monkeypatch):
    seen = []

    def fake_drape_one(d, settings, n_frames, logged):
        arm = Path(settings.cache_dir).parent.name
        key = f"{arm}-{d.name}-{d.seed}"
        if logged and key in logged:
            return {**logged[key], "reused": True}
        seen.append((d.name, d.seed, arm))
        return row(key, d.name, 30.0 if arm == "old" else 10.0)

    monkeypatch.setattr(bench.rates, "drape_one", fake_drape_one)
    common = ["--outfits", "17", "--limit", "6", "--new", "drape.settle_frames=20", "--sheet", "0",
              "--out", str(tmp_path)]
    for k in (0, 1):
        assert bench.main(common + ["--shard", f"{k}/2"]) == 0
    assert not (tmp_path / "summary.json").exists()       # a shard writes no verdict
    draws = [(n, s) for n, s, _ in seen]
    assert len(seen) == 12 and len(set(seen)) == 12        # 6 draws x 2 arms, none twice
    assert all(draws.count(d) == 2 for d in draws)
    first = [seen[i][2] for i in range(0, 12, 2)]          # the arm each draw started with
    assert first == ["old", "new", "old", "old", "new", "old"]   # alternating within each shard
    seen.clear()
    assert bench.main(common) == 0
    assert not seen                                        # every row reused
    s = __import__("json").loads((tmp_path / "summary.json").read_text())
    assert s["old"]["draws"] == 6 and s["median_ratio"] == pytest.approx(1 / 3)


def test_logged_only_gives_a_partial_verdict_and_drapes_nothing(tmp_path, monkeypatch, capsys):
    def fake_drape_one(d, settings, n_frames, logged):
        arm = Path(settings.cache_dir).parent.name
        return row(f"{arm}-{d.name}-{d.seed}", d.name, 30.0 if arm == "old" else 12.0)

    monkeypatch.setattr(bench.rates, "drape_one", fake_drape_one)
    common = ["--outfits", "17", "--limit", "6", "--new", "drape.settle_frames=20", "--sheet", "0",
              "--out", str(tmp_path)]
    assert bench.main(common + ["--shard", "1/2"]) == 0       # draws 1, 3, 5 of 6
    monkeypatch.setattr(bench.rates, "drape_one", lambda *a: pytest.fail("--logged-only draped"))
    monkeypatch.setattr(bench, "draw_key", lambda d, s, n: f"{Path(s.cache_dir).parent.name}-{d.name}-{d.seed}")
    assert bench.main(common + ["--logged-only"]) == 0
    s = __import__("json").loads((tmp_path / "summary.json").read_text())
    assert (s["old"]["draws"], s["plan_draws"]) == (3, 6) and s["median_ratio"] == pytest.approx(0.4)
    assert "3 draws of the plan's 6 (a partial verdict)" in capsys.readouterr().out
    (tmp_path / "new.rows.jsonl").unlink()
    with pytest.raises(SystemExit, match="no draw has rows in both"):
        bench.main(common + ["--logged-only"])


@pytest.mark.parametrize("bad", ["2/2", "x", "1/0", "-1/2"])
def test_a_bad_shard_is_one_clear_error(bad, tmp_path, capsys):
    with pytest.raises(SystemExit):
        bench.main(["--new", "drape.settle_frames=20", "--shard", bad, "--out", str(tmp_path)])
    assert "--shard" in capsys.readouterr().err
