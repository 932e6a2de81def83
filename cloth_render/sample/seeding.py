"""Per-sample seeds by hashing; no global RNG anywhere.

A seed is derived from the run seed and a path of labels, e.g.
(run_seed, "drape", group, attempt): adding a new random choice elsewhere never
shifts the numbers an existing choice draws, and any index can be redrawn alone.
"""

from __future__ import annotations

import hashlib

import numpy as np


def derive_seed(run_seed: int, *path: object) -> int:
    text = "/".join([str(int(run_seed))] + [str(p) for p in path])
    return int.from_bytes(hashlib.blake2b(text.encode(), digest_size=8).digest(), "little")


def rng(run_seed: int, *path: object) -> np.random.Generator:
    return np.random.default_rng(derive_seed(run_seed, *path))


def uniform(g: np.random.Generator, bounds: tuple[float, float]) -> float:
    lo, hi = bounds
    return float(lo) if lo == hi else float(g.uniform(lo, hi))


def integer(g: np.random.Generator, bounds: tuple[int, int]) -> int:
    lo, hi = bounds
    return int(g.integers(lo, hi + 1))


def sample_key(run_id: str, index: int) -> str:
    # WebDataset splits member names at the first dot: keys carry none.
    return f"{run_id[:8]}-{index:07d}"
