"""The soak's verdict (benchmarks/soak.py): render-loop swings are flat, a leak is not."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("soak", ROOT / "benchmarks/soak.py")
soak = importlib.util.module_from_spec(spec)
spec.loader.exec_module(soak)


KEYS = ("worker_rss_mb", "worker_fds", "side_rss_mb", "side_fds", "coordinator_rss_mb", "coordinator_fds",
        "temp_bytes")


def rows(rss, fds=16.0, left_bytes=0, **series):
    """One row per 4-sample shard, as the soak records them, plus the after-exit row. `series` gives
    any other column (side_*, coordinator_*, temp_bytes, worker_pid) one value per row."""
    n = len(rss)
    cols = {"worker_pid": 1, "worker_rss_mb": rss, "worker_fds": fds, "side_rss_mb": 800.0, "side_fds": 11.0,
            "coordinator_rss_mb": 480.0, "coordinator_fds": 10.0, "temp_bytes": 0.0, **series}
    cols = {k: np.broadcast_to(np.asarray(v), n) for k, v in cols.items()}
    out = [{"samples": 4 * (i + 1), "staging_bytes": 0.0,
            **{k: (int(v[i]) if k == "worker_pid" else float(v[i])) for k, v in cols.items()}} for i in range(n)]
    return out + [{"samples": 4 * n, "after_exit": True, "worker_pid": None, "temp_bytes": left_bytes,
                   "temp_entries": ["cloth_render_x"] if left_bytes else []}]


def grows(lines):
    return [x.split()[0] for x in lines if x.endswith("GROWS")]


def test_readings_that_swing_between_render_phases_are_flat():
    # the worker's three phases (740 / 815 / 1100 MiB) in proportions that change block to block:
    # the old median-of-five level called this +35 % and GROWS
    first = [740.0] * 8 + [815.0] * 15 + [1100.0] * 2          # 25 shards: the first 100 samples
    later = [740.0] * 3 + [815.0] * 5 + [1100.0] * 17          # the peak phase caught more often
    rss = first + later * 19
    lines, ok = soak.verdict(rows(rss, fds=[16.0] * 499 + [18.0]))
    assert ok, lines
    assert [x.split()[0] for x in lines[:len(KEYS)]] == list(KEYS) and grows(lines) == []


def test_a_leak_that_lifts_every_reading_grows():
    rss = 740.0 + np.arange(500) * 0.5 + 300.0 * (np.arange(500) % 3 == 0)   # +250 MiB over the run
    lines, ok = soak.verdict(rows(rss))
    assert not ok and "worker_rss_mb" in next(x for x in lines if "GROWS" in x)


def test_a_leaked_file_descriptor_per_drape_grows():
    lines, ok = soak.verdict(rows([800.0] * 500, fds=16.0 + np.arange(500) // 25))
    assert not ok and "worker_fds" in next(x for x in lines if "GROWS" in x)


FLAT_RSS = [740.0, 815.0, 1100.0] * 166 + [740.0, 815.0]     # 500 shards, three phases, no trend


def test_flat_run_passes_every_check():
    lines, ok = soak.verdict(rows(FLAT_RSS))
    assert ok, lines
    assert [x.split()[0] for x in lines[:len(KEYS)]] == list(KEYS) and all(x.endswith("flat") for x in lines[:7])
    assert "worker processes seen: 1 (1 = never replaced)" in lines
    assert "left in TMPDIR after the run: 0 bytes in []" in lines


def test_a_peak_that_rises_while_the_floor_stays_grows():
    # the render phase's peak creeps up by a third; the idle floor is unchanged
    rss = np.array(FLAT_RSS)
    rss[100:] = np.where(rss[100:] == 1100.0, 1100.0 + np.linspace(0, 400, 400), rss[100:])
    lines, ok = soak.verdict(rows(rss))
    assert not ok and grows(lines) == ["worker_rss_mb"], lines


def test_temp_files_left_between_drapes_grow():
    temp = np.minimum(np.arange(500) // 25, 10) * 8 * 2 ** 20        # 8 MiB more every drape, up to 80 MiB
    lines, ok = soak.verdict(rows(FLAT_RSS, temp_bytes=temp))
    assert not ok and grows(lines) == ["temp_bytes"], lines
    # a point cache coming and going within the slack is not growth
    lines, ok = soak.verdict(rows(FLAT_RSS, temp_bytes=(np.arange(500) % 2) * 12 * 2 ** 20))
    assert ok, lines


def test_files_left_in_tmpdir_after_exit_fail_and_so_does_a_missing_after_exit_row():
    lines, ok = soak.verdict(rows(FLAT_RSS, left_bytes=5 * 2 ** 20))
    assert not ok and grows(lines) == [], lines
    assert "left in TMPDIR after the run: 5242880 bytes in ['cloth_render_x']" in lines
    lines, ok = soak.verdict(rows(FLAT_RSS)[:-1])
    assert not ok and not any(x.startswith("left in TMPDIR") for x in lines), lines


def test_a_replaced_worker_fails_the_soak():
    pids = np.where(np.arange(500) < 300, 1, 2)         # the worker died and was respawned at shard 300
    lines, ok = soak.verdict(rows(FLAT_RSS, worker_pid=pids))
    assert not ok and grows(lines) == [], lines
    assert "worker processes seen: 2 (1 = never replaced)" in lines


@pytest.mark.parametrize("key, base, per_row", [("side_rss_mb", 800.0, 0.5), ("side_fds", 11.0, 1 / 25),
                                                ("coordinator_rss_mb", 480.0, 0.3), ("coordinator_fds", 10.0, 1 / 25)])
def test_side_process_and_coordinator_leaks_grow(key, base, per_row):
    series = base + np.floor(np.arange(500) * per_row)
    lines, ok = soak.verdict(rows(FLAT_RSS, **{key: series}))
    assert not ok and grows(lines) == [key], lines
