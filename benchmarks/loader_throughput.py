"""Loader throughput: samples/s at 256^2 crops, raw EXR shards vs the training cache, 0/1/2 workers.

    python benchmarks/loader_throughput.py                    # synthetic 512^2 shards made here
    python benchmarks/loader_throughput.py --shards out/run   # a real rendered run

Without --shards it writes stand-in shards (train/data/synthetic.py: same layout and
codecs as the generator's, 512^2 half/ZIP EXRs) to a temporary folder, builds
the cache with train.prepare at --cache-size, then times full passes of the
training loader (decode, random crop, resize, flip, collate) over both.
Target from the issue: cache >= 500 samples/s on the 2-core dev machine.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from train import prepare  # noqa: E402
from train.config import DataConfig  # noqa: E402
from train.data import loader as data
from train.data import synthetic


def measure(specs: list[str], cfg: DataConfig, workers: int, repeat: int) -> tuple[float, float, float]:
    """(steady samples/s, seconds to the first batch, this process's CPU ms per sample) over one
    epoch of `repeat` passes of the shards. With 0 workers the CPU figure is the whole cost of a
    sample and does not depend on how busy the machine is; with workers it is the main process's share.

    The clock starts at the first batch: worker start-up is paid once per
    epoch, which on a real dataset is thousands of steps, so it is reported apart.
    """
    stream = data.ShardStream(data.resolve_shards(specs) * repeat, cfg, seed=0)
    start = time.perf_counter()
    batches = iter(data.synthetic_loader(stream, workers))
    next(batches)
    t0, c0 = time.perf_counter(), time.process_time()
    n = sum(b["image"].shape[0] for b in batches)
    return n / (time.perf_counter() - t0), t0 - start, 1e3 * (time.process_time() - c0) / n


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--shards", nargs="+", help="EXR shards (run dir, files, globs); default: synthetic")
    p.add_argument("--samples", type=int, default=96, help="synthetic samples to write")
    p.add_argument("--render-size", type=int, default=512)
    p.add_argument("--cache-size", type=int, default=256, help="short side of the cache (train.prepare --size)")
    p.add_argument("--size", type=int, default=256, help="training crop size")
    p.add_argument("--batch", type=int, default=8)
    p.add_argument("--repeat-raw", type=int, default=2, help="passes over the raw shards in the timed epoch")
    p.add_argument("--repeat-cache", type=int, default=8, help="passes over the cache in the timed epoch")
    p.add_argument("--workers", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--batch-dtypes", nargs="+", default=["float16", "float32"],
                   help="DataConfig.batch_dtype values timed on the cache")
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        raw = args.shards
        if raw is None:
            t = time.perf_counter()
            synthetic.write_run(tmp / "raw", args.samples, args.render_size, per_shard=16)
            raw = [str(tmp / "raw")]
            print(f"wrote {args.samples} synthetic {args.render_size}^2 samples in {time.perf_counter() - t:.1f} s")
        t = time.perf_counter()
        index = prepare.prepare(raw, args.cache_size, tmp / "cache", workers=2)
        print(f"train.prepare --size {args.cache_size}: {index['n_samples']} samples in "
              f"{time.perf_counter() - t:.1f} s (2 processes)")
        cfg = DataConfig(size=args.size, batch_size=args.batch, shuffle_buffer=64)
        cache = [str(tmp / "cache")]
        measure(cache, cfg, 0, 1)   # warm the page cache
        rows = [(w, measure(raw, cfg, w, args.repeat_raw),
                 [measure(cache, replace(cfg, batch_dtype=d), w, args.repeat_cache) for d in args.batch_dtypes])
                for w in args.workers]
    print(f"\nsamples/s at {args.size}^2 crops, batch {args.batch} (cache short side {args.cache_size}); "
          f"start-up = seconds to the first batch")
    head = f"{'workers':>8} {'raw EXR':>10} {'start-up':>9} {'main CPU':>9}"
    for d in args.batch_dtypes:
        head += f" {'cache ' + d[5:]:>10} {'start-up':>9} {'main CPU':>9}"
    print(head + f"   (raw EXR batches: {cfg.batch_dtype})")
    for w, (r, rs, rc), caches in rows:
        line = f"{w:>8} {r:>10.0f} {rs:>8.2f}s {rc:>6.2f} ms"
        for c, cs, cc in caches:
            line += f" {c:>10.0f} {cs:>8.2f}s {cc:>6.2f} ms"
        print(line)
    print("main CPU = CPU time of this process per sample (with 0 workers: the whole cost of a sample)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
