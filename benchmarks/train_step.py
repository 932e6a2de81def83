"""Seconds per ClothInNet training step on this machine: fp32 vs bf16 autocast + channels_last.

    python benchmarks/train_step.py                       # clothinnet config, 256^2, batch 8
    python benchmarks/train_step.py --config unet-clo --modes fp32 bf16-cl bf16 cl

Runs `train.model.steps.train_step` on random tensors shaped like a real batch
(synthetic batch, plus I_real / S_real / textured batches when the config is
adversarial with real positives), so it times the model and the losses, not
the loader. The first step of each mode is a warm-up and is not timed.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import sys
import time
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from train import config
from train.model import networks as model  # noqa: E402
from train.model import steps


def batch(b: int, size: int, channels: int = 3) -> dict:
    return {"image": torch.rand(b, channels, size, size), "albedo": torch.rand(b, 3, size, size),
            "shading": torch.rand(b, 3, size, size) * 2, "mask": torch.ones(b, 1, size, size)}


def time_mode(cfg, mode: str, n: int) -> float:
    torch.manual_seed(0)
    fmt = torch.channels_last if "cl" in mode else torch.contiguous_format
    ac = functools.partial(torch.autocast, "cpu", dtype=torch.bfloat16) if "bf16" in mode else contextlib.nullcontext
    g, d = model.build(cfg.model)
    g, d = g.to(memory_format=fmt), d.to(memory_format=fmt)
    nets = steps.Nets(g, d, torch.optim.Adam(g.parameters(), cfg.optim.lr), torch.optim.Adam(d.parameters(), cfg.optim.lr))
    b, size = cfg.data.batch_size, cfg.data.size
    real = cfg.adversarial and cfg.loss.ad_positives == "real_shading"
    args = (batch(b, size), batch(b, size) if real else None, batch(b, size, 1) if real else None,
            batch(b, size) if real else None)
    steps.train_step(nets, cfg, *args, autocast=ac, memory_format=fmt)
    t = time.perf_counter()
    for _ in range(n):
        steps.train_step(nets, cfg, *args, autocast=ac, memory_format=fmt)
    return (time.perf_counter() - t) / n


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--config", default="clothinnet")
    p.add_argument("--set", action="append", default=[], help="config override, e.g. data.batch_size=4")
    p.add_argument("--modes", nargs="+", default=["fp32", "bf16-cl"], help="fp32, cl, bf16, bf16-cl")
    p.add_argument("--steps", type=int, default=2, help="timed steps per mode")
    p.add_argument("--threads", type=int, default=None)
    args = p.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    cfg = config.load(args.config, args.set)
    g = model.UNet(cfg.model)
    print(f"{args.config}: G {model.n_params(g) / 1e6:.2f} M params, D {model.n_params(model.Discriminator(1, cfg.model.disc_width)) / 1e6:.2f} M, "
          f"{cfg.data.size}^2, batch {cfg.data.batch_size}, {torch.get_num_threads()} threads")
    for mode in args.modes:
        s = time_mode(cfg, mode, args.steps)
        print(f"{mode:>8}: {s:6.2f} s/step  {1 / s:6.3f} steps/s  {cfg.data.batch_size / s:6.2f} synthetic samples/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
