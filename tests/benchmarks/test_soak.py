"""The soak's verdict (benchmarks/soak.py): render-loop swings are flat, a leak is not."""

import importlib.util
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("soak", ROOT / "benchmarks/soak.py")
soak = importlib.util.module_from_spec(spec)
spec.loader.exec_module(soak)


def rows(rss, fds=16.0):
    """One row per 4-sample shard, as the soak records them, plus the after-exit row."""
    out = [{"samples": 4 * (i + 1), "worker_pid": 1, "worker_rss_mb": float(v), "worker_fds": float(f),
            "side_rss_mb": 800.0, "side_fds": 11.0, "coordinator_rss_mb": 480.0, "coordinator_fds": 10.0,
            "temp_bytes": 0.0, "staging_bytes": 0.0}
           for i, (v, f) in enumerate(zip(rss, np.broadcast_to(fds, len(rss))))]
    return out + [{"samples": 4 * len(rss), "after_exit": True, "worker_pid": None, "temp_bytes": 0,
                   "temp_entries": []}]


def test_readings_that_swing_between_render_phases_are_flat():
    # the worker's three phases (740 / 815 / 1100 MiB) in proportions that change block to block:
    # the old median-of-five level called this +35 % and GROWS
    first = [740.0] * 8 + [815.0] * 15 + [1100.0] * 2          # 25 shards: the first 100 samples
    later = [740.0] * 3 + [815.0] * 5 + [1100.0] * 17          # the peak phase caught more often
    rss = first + later * 19
    lines, ok = soak.verdict(rows(rss, fds=[16.0] * 499 + [18.0]))
    assert ok, lines


def test_a_leak_that_lifts_every_reading_grows():
    rss = 740.0 + np.arange(500) * 0.5 + 300.0 * (np.arange(500) % 3 == 0)   # +250 MiB over the run
    lines, ok = soak.verdict(rows(rss))
    assert not ok and "worker_rss_mb" in next(x for x in lines if "GROWS" in x)


def test_a_leaked_file_descriptor_per_drape_grows():
    lines, ok = soak.verdict(rows([800.0] * 500, fds=16.0 + np.arange(500) // 25))
    assert not ok and "worker_fds" in next(x for x in lines if "GROWS" in x)
