"""Where and how a run computes: device, precision, memory format, torchrun/DDP.

bf16 autocast + channels_last are switched on ("auto") where they were measured
to help: CUDA GPUs with bf16, and CPUs with native bf16 (AVX512-BF16 / AMX),
where an 8 M-parameter UNet step at 256^2 / batch 8 ran ~5-8x faster than
fp32 (docs/training.md has the numbers). Elsewhere fp32, contiguous.
"""

from __future__ import annotations

import contextlib
import functools
import os
from dataclasses import dataclass
from pathlib import Path

import torch
import torch.distributed as dist

from train.config import LoopConfig


@dataclass(frozen=True)
class Runtime:
    device: torch.device
    rank: int = 0
    world: int = 1
    local_rank: int = 0
    bf16: bool = False
    channels_last: bool = False

    @property
    def main(self) -> bool:
        return self.rank == 0

    @property
    def distributed(self) -> bool:
        return self.world > 1

    @property
    def memory_format(self):
        return torch.channels_last if self.channels_last else torch.contiguous_format

    def autocast(self):
        if not self.bf16:
            return contextlib.nullcontext
        return functools.partial(torch.autocast, self.device.type, dtype=torch.bfloat16)


def cpu_has_native_bf16() -> bool:
    try:
        flags = Path("/proc/cpuinfo").read_text()
    except OSError:
        return False
    return "avx512_bf16" in flags or "amx_bf16" in flags


def pick_device(name: str, local_rank: int = 0) -> torch.device:
    if name != "auto":
        return torch.device(name)
    if torch.cuda.is_available():
        return torch.device("cuda", local_rank % torch.cuda.device_count())
    return torch.device("cpu")


def setup(device: str, run: LoopConfig) -> Runtime:
    """Join the torchrun process group if there is one; choose device and precision."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    rank, local_rank = int(os.environ.get("RANK", "0")), int(os.environ.get("LOCAL_RANK", "0"))
    dev = pick_device(device, local_rank)
    if world > 1 and not dist.is_initialized():
        dist.init_process_group("nccl" if dev.type == "cuda" else "gloo")
    if dev.type == "cuda":
        torch.cuda.set_device(dev)
    if run.precision == "auto":
        bf16 = (dev.type == "cuda" and torch.cuda.is_bf16_supported()) or (dev.type == "cpu" and cpu_has_native_bf16())
    else:
        bf16 = run.precision == "bf16"
    cl = bf16 if run.channels_last == "auto" else bool(run.channels_last)
    return Runtime(dev, rank, world, local_rank, bf16, cl)


def all_mean(values: dict[str, float], rt: Runtime) -> dict[str, float]:
    """Average logged scalars over ranks (logging only; training never needs it)."""
    if not rt.distributed or not values:
        return values
    keys = sorted(values)
    t = torch.tensor([values[k] for k in keys], dtype=torch.float64,
                     device=rt.device if rt.device.type == "cuda" else "cpu")
    dist.all_reduce(t)
    return {k: float(v) / rt.world for k, v in zip(keys, t.tolist())}


def barrier(rt: Runtime) -> None:
    if rt.distributed:
        dist.barrier()


def teardown(rt: Runtime) -> None:
    if rt.distributed and dist.is_initialized():
        dist.destroy_process_group()
