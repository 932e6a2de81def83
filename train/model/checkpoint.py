"""Checkpoints: networks, optimisers, RNG state and the data position, written atomically.

A checkpoint holds everything the next step depends on, so a resumed run
computes the same losses as an uninterrupted one: model and optimiser state,
the step counter, the epoch and how many of its steps were taken (the loader
skips them undecoded), and the torch RNG states.
"""

from __future__ import annotations

import os
from pathlib import Path

import torch

from train import config as config_mod
from train.model.steps import Nets, unwrap

VERSION = 1


class CheckpointError(ValueError):
    pass


def save(path: str | Path, nets: Nets, cfg, step: int, epoch: int, step_in_epoch: int) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    state = {
        "version": VERSION,
        "config": config_mod.to_plain(cfg),
        "step": step, "epoch": epoch, "step_in_epoch": step_in_epoch,
        "g": unwrap(nets.g).state_dict(), "d": unwrap(nets.d).state_dict(),
        "opt_g": nets.opt_g.state_dict(), "opt_d": nets.opt_d.state_dict(),
        "rng_cpu": torch.get_rng_state(),
        "rng_cuda": torch.cuda.get_rng_state_all() if torch.cuda.is_available() else None,
    }
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        torch.save(state, tmp)
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return path


def read(path: str | Path, map_location="cpu") -> dict:
    path = Path(path)
    if not path.exists():
        raise CheckpointError(f"{path}: checkpoint not found")
    try:
        state = torch.load(path, map_location=map_location, weights_only=False)
    except Exception as exc:  # torch raises a zoo of pickle/zip errors
        raise CheckpointError(f"{path}: not a readable checkpoint ({exc})") from exc
    if not isinstance(state, dict) or state.get("version") != VERSION:
        raise CheckpointError(f"{path}: field 'version' is {state.get('version') if isinstance(state, dict) else None!r}, "
                              f"expected {VERSION}")
    return state


def restore(state: dict, nets: Nets) -> None:
    unwrap(nets.g).load_state_dict(state["g"])
    unwrap(nets.d).load_state_dict(state["d"])
    nets.opt_g.load_state_dict(state["opt_g"])
    nets.opt_d.load_state_dict(state["opt_d"])
    torch.set_rng_state(state["rng_cpu"])
    if state.get("rng_cuda") is not None and torch.cuda.is_available():
        torch.cuda.set_rng_state_all(state["rng_cuda"])


def config_of(state: dict):
    return config_mod.from_plain(state["config"])
