"""Seconds per training step: real batches (the loaders train.fit uses) vs the same model on
pre-made tensors (no loader), side by side, for several loader/thread settings.

    python benchmarks/train_step.py --data CACHE --real-images R/I_real --real-shading R/S_real
    python benchmarks/train_step.py --set run.precision=fp32          # tensors only (no --data)

Each setting runs in its own process (fresh thread pools and OpenMP wait policy, as a
train.fit run has; train.fit itself defaults to OMP_WAIT_POLICY=PASSIVE), times
`--steps` steps after `--warmup`, and reports wall s/step, the CPU time of the whole process
tree split into user and system, and ratio = tensors s/step / real s/step: 1.0 means the
loaders cost nothing; below ~0.85 the run is loader-bound.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# name -> (torch threads, data.workers, data.real_workers, OMP_WAIT_POLICY)
SETTINGS = {
    "old: 2 thr spin, 2+1 workers": (2, 2, 1, "ACTIVE"),
    "2 thr spin, in-process loaders": (2, 0, 0, "ACTIVE"),
    "2 thr passive, 2+1 workers": (2, 2, 1, "PASSIVE"),
    "2 thr passive, in-process (new)": (2, 0, 0, "PASSIVE"),
    "1 thr, in-process": (1, 0, 0, "PASSIVE"),
}


def tree_cpu() -> tuple[float, float]:
    """(user, system) CPU seconds of this process and every live or finished child."""
    ticks = os.sysconf("SC_CLK_TCK")
    t = os.times()
    user, sys_ = t.user + t.children_user, t.system + t.children_system
    for pid in _children(os.getpid()):
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
            user, sys_ = user + int(fields[11]) / ticks, sys_ + int(fields[12]) / ticks
        except (OSError, IndexError, ValueError):
            pass
    return user, sys_


def _children(pid: int) -> list[int]:
    try:
        kids = [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []
    return kids + [g for k in kids for g in _children(k)]


def one_setting(a) -> dict:
    """Runs inside a fresh process: time real-batch steps, then tensor steps, same model."""
    import torch

    from train import config, fit
    from train.data import loader as data
    from train.model import steps
    from train.model.runtime import setup

    threads, workers, real_workers = a.threads, a.workers, a.real_workers
    torch.set_num_threads(threads)
    overrides = list(a.set) + [f"data.workers={workers}", f"data.real_workers={real_workers}"]
    cfg = config.with_data_paths(config.load(a.config, overrides), a.real_images, a.real_shading)
    rt = setup("cpu", cfg.run)
    nets = fit.build_nets(cfg, rt)
    autocast = rt.autocast()
    res = {}
    if a.data:
        stream = data.ShardStream(data.resolve_shards([a.data]), cfg.data, cfg.run.seed, 0, 1, cfg.loss.mask_threshold)
        reals = fit.real_streams(cfg, rt, 0)
        it = endless(cfg, stream, reals, rt, fit)
        cache = []
        for i in range(a.warmup + a.steps):
            if i == a.warmup:
                t0, c0 = time.perf_counter(), tree_cpu()
            syn, extra = next(it)
            steps.train_step(nets, cfg, syn, extra.get("real"), extra.get("real_shading"), extra.get("textured"),
                             autocast, rt.memory_format)
            if len(cache) < 1:
                cache.append((syn, extra))
        wall, c1 = time.perf_counter() - t0, tree_cpu()
        res["real"] = {"s_per_step": wall / a.steps, "user": (c1[0] - c0[0]) / a.steps, "sys": (c1[1] - c0[1]) / a.steps}
        syn, extra = cache[0]
        del it
    else:
        syn, extra = _tensors(cfg)
    for i in range(a.warmup + a.steps):
        if i == a.warmup:
            t0, c0 = time.perf_counter(), tree_cpu()
        steps.train_step(nets, cfg, syn, extra.get("real"), extra.get("real_shading"), extra.get("textured"),
                         autocast, rt.memory_format)
    wall, c1 = time.perf_counter() - t0, tree_cpu()
    res["tensors"] = {"s_per_step": wall / a.steps, "user": (c1[0] - c0[0]) / a.steps, "sys": (c1[1] - c0[1]) / a.steps}
    return res


def endless(cfg, stream, reals, rt, fit):
    """fit.batches over epoch after epoch: a small stand-in set must not run out mid-timing."""
    epoch = 0
    while True:
        stream.set_position(epoch, 0)
        yield from fit.batches(cfg, stream, reals, rt)
        epoch += 1


def _tensors(cfg) -> tuple[dict, dict]:
    import torch
    b, size = cfg.data.batch_size, cfg.data.size

    def batch(c=3):
        return {"image": torch.rand(b, c, size, size), "albedo": torch.rand(b, 3, size, size),
                "shading": torch.rand(b, 3, size, size) * 2, "mask": torch.ones(b, 1, size, size)}
    real = cfg.adversarial and cfg.loss.ad_positives == "real_shading"
    return batch(), ({"real": batch(), "real_shading": batch(1), "textured": batch()} if real else {})


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", default="clothinnet")
    p.add_argument("--set", action="append", default=[], help="config override, e.g. data.size=128")
    p.add_argument("--data", help="training cache or run dir (omit: tensors only)")
    p.add_argument("--real-images")
    p.add_argument("--real-shading")
    p.add_argument("--steps", type=int, default=10, help="timed steps per setting")
    p.add_argument("--warmup", type=int, default=3)
    p.add_argument("--settings", nargs="+", default=list(SETTINGS), help="names of SETTINGS to run")
    p.add_argument("--_one", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--threads", type=int, default=2, help=argparse.SUPPRESS)
    p.add_argument("--workers", type=int, default=0, help=argparse.SUPPRESS)
    p.add_argument("--real-workers", type=int, default=0, help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    if a._one:
        print("RESULT " + json.dumps(one_setting(a)))
        return 0
    base = [sys.executable, __file__, "--config", a.config, "--steps", str(a.steps), "--warmup", str(a.warmup)]
    for s in a.set:
        base += ["--set", s]
    for k in ("data", "real_images", "real_shading"):
        if getattr(a, k):
            base += [f"--{k.replace('_', '-')}", getattr(a, k)]
    print(f"{a.config} {' '.join(a.set)}: {a.steps} timed steps after {a.warmup} warm-up, per setting")
    print(f"{'setting':<36}{'real s/step':>12}{'user':>7}{'sys':>7}{'tensors s/step':>16}{'user':>7}{'sys':>7}{'ratio':>7}")
    for name in a.settings:
        threads, workers, real_workers, policy = SETTINGS[name]
        cmd = base + ["--_one", "--threads", str(threads), "--workers", str(workers), "--real-workers", str(real_workers)]
        env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_WAIT_POLICY=policy)
        out = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=ROOT)
        line = next((ln for ln in out.stdout.splitlines() if ln.startswith("RESULT ")), None)
        if line is None:
            print(f"{name:<36} failed: {out.stderr.strip().splitlines()[-1:]}")
            continue
        r = json.loads(line[7:])
        t = r["tensors"]
        if "real" in r:
            q = r["real"]
            print(f"{name:<36}{q['s_per_step']:>12.3f}{q['user']:>7.2f}{q['sys']:>7.2f}"
                  f"{t['s_per_step']:>16.3f}{t['user']:>7.2f}{t['sys']:>7.2f}{t['s_per_step'] / q['s_per_step']:>7.2f}")
        else:
            print(f"{name:<36}{'-':>12}{'':>7}{'':>7}{t['s_per_step']:>16.3f}{t['user']:>7.2f}{t['sys']:>7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
