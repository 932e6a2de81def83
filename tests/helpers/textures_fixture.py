"""Small texture manifests and user images for the texture tests, written into tmp dirs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from PIL import Image

from cloth_render.dataset import exr


def procedural(tid: str, family: str = "solid", params=None, seed: int = 1, size: int = 64, **extra) -> dict:
    d = {"id": tid, "family": family, "source": "procedural", "seed": seed, "size": size,
         "params": params if params is not None else {"colour": "#336699"},
         "repeat_cm": 10.0, "single_colour": family == "solid", "licence": "CC0-1.0"}
    d.update(extra)
    return d


def user(tid: str, file: str, **extra) -> dict:
    d = {"id": tid, "source": "file", "file": file, "repeat_cm": 12.0, "licence": "CC-BY-4.0 test"}
    d.update(extra)
    return d


def write(root: Path, entries: list, name: str = "manifest.yaml", **top) -> Path:
    root.mkdir(parents=True, exist_ok=True)
    doc = {"version": 1, "textures": entries}
    doc.update(top)
    path = root / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def rgb_image(path: Path, size: int = 64, seed: int = 0, mode: str = "RGB", fmt: str | None = None) -> Path:
    rng = np.random.default_rng(seed)
    arr = rng.integers(40, 230, (size, size, 3), dtype=np.uint8)
    im = Image.fromarray(arr, "RGB")
    if mode != "RGB":
        im = im.convert(mode)
    path.parent.mkdir(parents=True, exist_ok=True)
    im.save(path, format=fmt)
    return path


def exr_image(path: Path, size: int = 64, value=(0.2, 0.4, 0.6)) -> Path:
    arr = np.broadcast_to(np.asarray(value, np.float32), (size, size, 3))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(exr.encode(arr, ("R", "G", "B"), "float"))
    return path
