"""Soak: one worker over thousands of smoke samples; nothing may grow.

    python benchmarks/soak.py --n 2000 --renders-per-drape 10   # the full soak (issue 17)
    python benchmarks/soak.py --n 200 --renders-per-drape 10    # a shorter check

Runs the real generator (`python -m cloth_render.generate`, smoke config, one worker, drape
prefetch on, no worker recycling) with its own TMPDIR, and after every published shard reads
from /proc: RSS and open file descriptors of the worker, of its drape side process and of the
coordinator, and the temporary files that stay (the run's own TMPDIR, which here also holds
Blender's per-frame EXR folders via $CLOTH_RENDER_FRAME_DIR; the least of five looks 0.1 s
apart, so the frame in flight does not count). Staging (finished samples of the shard in
flight) is reported beside them. At the end `validate` checks the whole output.

Verdict, each quantity in the first BLOCK samples (up to sample 100) against every later block:
- process RSS and fds by their floor and peak per block (least and highest reading): readings swing
  between the phases of a render loop (scene built, rendering, writing: 740 / 815 / 1100 MiB at
  smoke) in proportions that vary with timing, so a median of a few readings jumps between phases;
  a leak lifts the floor, a growing scene or buffer the peak: both flat within 10 % (descriptors:
  the floor, since a leaked one stays open while a shard being written holds one or two for a moment);
- temporary files: flat within 10 % or 16 MiB (the drape being simulated keeps its body point
  cache there, ~4 MiB at smoke settings), and at most 1 MiB left behind once the run ends;
- one worker process throughout (never replaced), and validate: 0 problems.
Exit code 0 when all hold.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

FLAT = 0.10
# Temporary files come and go with the work in flight: the body's point cache of the drape being
# simulated (~4 MiB at smoke settings) and a frame's EXR. A leak of either grows past this in a
# few drapes (a point cache per drape), so "flat" for them is within 10 % or TEMP_SLACK.
TEMP_SLACK = 16 * 2 ** 20
BASE_AT = 100
BLOCK = BASE_AT     # samples per block of the verdict: the first block ends at sample BASE_AT


def children(pid: int) -> list[int]:
    out = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out += [int(c) for c in (task / "children").read_text().split()]
        except OSError:
            pass
    return out


def cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def probe(pid: int | None) -> tuple[float, int]:
    """(RSS MiB, open fds) of a live process, (nan, -1) if it is gone."""
    if pid is None:
        return float("nan"), -1
    try:
        status = Path(f"/proc/{pid}/status").read_text()
        rss = next(int(line.split()[1]) for line in status.splitlines() if line.startswith("VmRSS:")) / 1024
        return rss, len(os.listdir(f"/proc/{pid}/fd"))
    except (OSError, StopIteration):
        return float("nan"), -1


def tree_size(*roots: Path) -> int:
    total = 0
    for root in roots:
        for dirpath, _, files in os.walk(root):
            for f in files:
                try:
                    total += os.lstat(os.path.join(dirpath, f)).st_size
                except OSError:
                    pass   # removed while we looked: a frame's EXR, a renamed shard
    return total


def worker_pids(coordinator: int) -> tuple[int | None, int | None]:
    """The rendering worker (a spawned child of the coordinator) and its drape side process."""
    worker = next((c for c in children(coordinator) if "spawn_main" in cmdline(c)), None)
    side = next((c for c in children(worker) if "spawn_main" in cmdline(c)), None) if worker else None
    return worker, side


def sample_row(done: int, coord: int, tmpdir: Path, staging: Path, t0: float) -> dict:
    worker, side = worker_pids(coord)
    w_rss, w_fds = probe(worker)
    s_rss, s_fds = probe(side)
    c_rss, c_fds = probe(coord)
    return {"samples": done, "t_s": round(time.monotonic() - t0, 1), "worker_pid": worker,
            "worker_rss_mb": w_rss, "worker_fds": w_fds, "side_rss_mb": s_rss, "side_fds": s_fds,
            "coordinator_rss_mb": c_rss, "coordinator_fds": c_fds,
            "temp_bytes": temp_size(tmpdir), "staging_bytes": tree_size(staging)}


def temp_size(tmpdir: Path, probes: int = 5) -> int:
    """Bytes of temporary files that stay: the least of a few looks 0.1 s apart, because the frame
    being rendered has its EXR there for a moment (3.8 MiB at 96²) and is gone the next; a leak
    stays in every look."""
    sizes = []
    for _ in range(probes):
        sizes.append(tree_size(tmpdir))
        time.sleep(0.1)
    return min(sizes)


def published(out: Path) -> int:
    """Samples and rejects in published shards (index.json is replaced atomically)."""
    try:
        index = json.loads((out / "index.json").read_text())
    except (OSError, ValueError):
        return 0
    return sum(s["n"] + len(s.get("rejected", [])) for s in index.get("shards", {}).values())


def soak(args, base: Path) -> list[dict]:
    out, tmpdir = base / "out", base / "tmp"
    tmpdir.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "cloth_render.generate", "--config", str(ROOT / "pipelines/smoke.yaml"),
           "--n", str(args.n), "--out", str(out), "--workers", "1", "--no-progress",
           "--set", f"drape.cache_dir={base / 'cache'}", "--set", "run.recycle_after=0"]
    if args.renders_per_drape:
        cmd += ["--set", f"run.renders_per_drape={args.renders_per_drape}"]
    # Every temporary file of the run in one place: Python's and Blender's (TMPDIR) and the frames'
    # EXR round trip (normally /dev/shm, shared with every other run on the machine).
    env = dict(os.environ, TMPDIR=str(tmpdir), CLOTH_RENDER_FRAME_DIR=str(tmpdir), PYTHONPATH=str(ROOT))
    env.setdefault("ANNY_CACHE_DIR", str(ROOT / ".cache/anny"))
    rows, last, t0 = [], -1, time.monotonic()
    with open(base / "generate.log", "w") as log:
        p = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT)
        while p.poll() is None:
            done = published(out)
            if done != last:
                rows.append(sample_row(done, p.pid, tmpdir, out / "staging", t0))
                last = done
                r = rows[-1]
                print(f"{r['samples']:6d} {r['t_s']:8.0f} s  worker {r['worker_rss_mb']:7.1f} MiB "
                      f"{r['worker_fds']:4d} fds  side {r['side_rss_mb']:7.1f} MiB {r['side_fds']:4d} fds  "
                      f"coordinator {r['coordinator_rss_mb']:6.1f} MiB {r['coordinator_fds']:4d} fds  "
                      f"temp {r['temp_bytes'] / 2 ** 20:6.2f} MiB  staging {r['staging_bytes'] / 2 ** 20:6.2f} MiB",
                      flush=True)
            time.sleep(args.poll_s)
    if p.returncode != 0:
        sys.exit(f"generate failed (exit {p.returncode}); see {base / 'generate.log'}")
    rows.append({"samples": published(out), "after_exit": True, "worker_pid": None,
                 "temp_bytes": tree_size(tmpdir), "temp_entries": sorted(x.name for x in tmpdir.iterdir())})
    return rows


def blocks(seen: list[tuple[int, float]]) -> list[tuple[int, float, float]]:
    """(last sample, floor, peak) of the readings of each BLOCK samples."""
    out: dict[int, list[float]] = {}
    for n, v in seen:
        out.setdefault(max(0, n - 1) // BLOCK, []).append(v)
    return [(min((k + 1) * BLOCK, seen[-1][0]), min(v), max(v)) for k, v in sorted(out.items())]


def verdict(rows: list[dict]) -> tuple[list[str], bool]:
    """Lines comparing the first block (to sample BASE_AT) with every block after it, and whether all are flat."""
    live = [r for r in rows if r["worker_pid"]]
    lines, ok = [], True
    for key, unit in (("worker_rss_mb", "MiB"), ("worker_fds", "fds"), ("side_rss_mb", "MiB"), ("side_fds", "fds"),
                      ("coordinator_rss_mb", "MiB"), ("coordinator_fds", "fds"), ("temp_bytes", "bytes")):
        seen = [(r["samples"], r[key]) for r in live if r[key] == r[key] and r[key] >= 0]   # process alive
        b = blocks(seen) if seen else []
        if len(b) < 2:
            lines.append(f"{key}: no readings after sample {BASE_AT}: run with a larger --n")
            ok = False
            continue
        (n0, floor0, peak0), after = b[0], b[1:]
        floor1, peak1 = max(x[1] for x in after), max(x[2] for x in after)
        if key == "temp_bytes":   # what stays between drapes: the floor, within 10 % or TEMP_SLACK
            flat = floor1 <= floor0 + max(FLAT * floor0, TEMP_SLACK)
        elif key.endswith("_fds"):  # a leaked descriptor stays open: the floor; a write in flight lifts a peak
            flat = floor1 <= (1 + FLAT) * floor0
        else:
            flat = floor1 <= (1 + FLAT) * floor0 and peak1 <= (1 + FLAT) * peak0
        ok &= flat

        def rel(a: float, b: float) -> str:
            return f"{100 * (b - a) / a:+.1f} %" if a else "n/a"

        lines.append(f"{key:19s} samples 1-{n0}: floor {floor0:.1f}, peak {peak0:.1f} {unit}; highest of the "
                     f"{len(after)} later blocks: floor {floor1:.1f} ({rel(floor0, floor1)}), peak {peak1:.1f} "
                     f"({rel(peak0, peak1)})  {'flat' if flat else 'GROWS'}")
    pids = {r["worker_pid"] for r in rows if r["worker_pid"]}
    lines.append(f"worker processes seen: {len(pids)} (1 = never replaced)")
    left = rows[-1] if rows[-1].get("after_exit") else None
    clean = left is not None and left["temp_bytes"] <= 2 ** 20
    if left is not None:
        lines.append(f"left in TMPDIR after the run: {left['temp_bytes']} bytes in {left['temp_entries']}")
    return lines, ok and len(pids) == 1 and clean


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=2000, help="samples (the soak asks for at least 2000)")
    ap.add_argument("--renders-per-drape", type=int, default=0, help="0 = the smoke config's value")
    ap.add_argument("--dir", type=Path, default=None, help="work directory (default: a temporary one, removed)")
    ap.add_argument("--json", type=Path, default=None, help="write every row and the verdict here")
    ap.add_argument("--poll-s", type=float, default=1.0)
    ap.add_argument("--from-json", type=Path, default=None,
                    help="no run: the verdict again from a --json of an earlier run (and validate its --dir)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="cloth_soak_") as d:
        base = args.dir or Path(d)
        t0 = time.monotonic()
        rows = json.loads(args.from_json.read_text())["rows"] if args.from_json else soak(args, base)
        from cloth_render.dataset import validate

        problems, stats = validate.validate(base / "out", progress=False)
        lines, flat = verdict(rows)
        lines.append(f"validate: {stats.get('samples', 0)} samples in {stats.get('shards', 0)} shards, "
                     f"{len(problems)} problem(s)")
        if args.from_json:   # the run's own wall time
            lines += [x for x in json.loads(args.from_json.read_text())["verdict"] if x.startswith("wall time")]
        else:
            lines.append(f"wall time {time.monotonic() - t0:.0f} s for {args.n} samples")
        print("\n".join(lines))
        if args.json:
            args.json.write_text(json.dumps({"n": args.n, "rows": rows, "verdict": lines,
                                             "ok": flat and not problems}, indent=1))
    return 0 if flat and not problems else 1


if __name__ == "__main__":
    sys.exit(main())
