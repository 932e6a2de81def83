"""The real sets of training: {I_real} crops and {S_real} shading from folders.

Folders of `<id>.png` + `<id>.mask.png` (+ optional manifest.json), the layout
train.realdata writes; batches are drawn with rng(seed, stream, rank, step) so
they resume exactly, like the synthetic stream. See docs/training.md for the
folder format.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterator

import numpy as np
from torch.utils.data import DataLoader, Dataset, Sampler

from train.config import DataConfig
from train.data import augment, imageio
from train.data.loader import DataError, collate

_SINGLE_COLOUR = {"single_colour", "single-colour", "single_color", "single-color", "single", "plain"}


class FolderSet:
    """A folder of `<id>.png` crops with `<id>.mask.png` masks and an optional manifest.json.

    The PNG files are the truth: ids are the crops on disk. manifest.json, when
    present, may say `"colour_space": "linear"` (default sRGB) and may list
    items (`{"items": [{"id": ..., "label": ...}]}` or a bare list) whose
    labels mark single-colour items; unknown manifest fields are ignored.
    """

    def __init__(self, root: str | Path):
        self.root = Path(root)
        if not self.root.is_dir():
            raise DataError(f"{self.root}: real-image folder not found")
        self.manifest = self._manifest()
        self.ids = sorted(p.name[:-4] for p in self.root.glob("*.png") if not p.name.endswith(".mask.png"))
        if not self.ids:
            raise DataError(f"{self.root}: no <id>.png crops")
        for i in self.ids:
            if not (self.root / f"{i}.mask.png").exists():
                raise DataError(f"{self.root / (i + '.png')}: mask {i}.mask.png is missing")
        space = str(self.manifest.get("colour_space", self.manifest.get("color_space", "srgb"))).lower()
        if space not in ("srgb", "linear"):
            raise DataError(f"{self.root / 'manifest.json'}: colour_space must be srgb or linear, got {space!r}")
        self.linear = space == "linear"

    def _manifest(self) -> dict:
        path = self.root / "manifest.json"
        if not path.exists():
            return {}
        try:
            data = json.loads(path.read_text())
        except json.JSONDecodeError as exc:
            raise DataError(f"{path}: not valid JSON ({exc})") from exc
        return {"items": data} if isinstance(data, list) else dict(data)

    def labels(self) -> dict[str, str]:
        items = self.manifest.get("items", [])
        return {str(it["id"]): str(it.get("label", it.get("class", "")))
                for it in items if isinstance(it, dict) and "id" in it}

    def subset(self, ids: list[str]) -> "FolderSet":
        other = object.__new__(FolderSet)
        other.root, other.manifest, other.linear, other.ids = self.root, self.manifest, self.linear, list(ids)
        return other

    def __len__(self) -> int:
        return len(self.ids)

    def read(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """(H, W, 3) linear RGB premultiplied by the mask, (H, W) float mask."""
        stem = self.root / self.ids[i]
        rgb = imageio.read_linear_rgb(f"{stem}.png", linear=self.linear)
        mask = imageio.read_mask(f"{stem}.mask.png")
        if mask.shape != rgb.shape[:2]:
            raise DataError(f"{stem}.mask.png: size {mask.shape} differs from its crop {rgb.shape[:2]}")
        m = mask.astype(np.float32)
        return rgb * m[..., None], m


def textured_subset(real_images: FolderSet, real_shading: FolderSet | None) -> FolderSet:
    """Richly-textured items of {I_real}: not in {S_real} and not labelled single-colour."""
    plain = set(real_shading.ids) if real_shading else set()
    labels = real_images.labels()
    ids = [i for i in real_images.ids if i not in plain and labels.get(i, "").lower() not in _SINGLE_COLOUR]
    if not ids:
        raise DataError(f"{real_images.root}: every crop is single-colour; no textured negatives left")
    return real_images.subset(ids)


def mean_luminance(folder: FolderSet, i: int) -> float:
    """Mean linear luminance (Rec. 709 Y) of crop i inside its mask."""
    rgb, m = folder.read(i)
    y = rgb @ np.asarray([0.2126, 0.7152, 0.0722], np.float32)
    return float(y.sum() / max(float(m.sum()), 1e-6))


def bright_subset(folder: FolderSet, min_luminance: float) -> FolderSet:
    """The crops whose mean linear luminance is at least `min_luminance` (data.real_shading_min_luminance)."""
    ids = [i for k, i in enumerate(folder.ids) if mean_luminance(folder, k) >= min_luminance]
    if not ids:
        raise DataError(f"{folder.root}: no crop has a mean linear luminance >= {min_luminance} "
                        f"(data.real_shading_min_luminance); lower it or use a brighter {{S_real}}")
    return folder.subset(ids)


class RealCrops(Dataset):
    """Items are (index, step, slot); augmentation is drawn from rng(seed, stream, rank, step, slot)."""

    def __init__(self, folder: FolderSet, cfg: DataConfig, grey: bool, seed: int, stream: int, rank: int):
        self.folder, self.cfg, self.grey = folder, cfg, grey
        self.seed, self.stream, self.rank = seed, stream, rank

    def __len__(self) -> int:
        return len(self.folder)

    def __getitem__(self, item: tuple[int, int, int]) -> dict:
        i, step, slot = item
        rng = np.random.default_rng([self.seed, self.stream, self.rank, step, slot])
        rgb, m = self.folder.read(i)
        layers = imageio.grey(rgb)[..., None] if self.grey else rgb
        h, w = m.shape
        crop = augment.draw_crop(rng, h, w, self.cfg.crop_scale, self.cfg.hflip, self.cfg.vflip)
        mask = (augment.apply(m, crop, self.cfg.size) > 0.5).astype(np.float32)[..., None]
        return {"image": augment.apply(layers, crop, self.cfg.size) * mask, "mask": mask, "key": self.folder.ids[i]}


class StepSampler(Sampler):
    """Endless batches of (index, step, slot), one batch per training step from `start`."""

    def __init__(self, n: int, batch: int, seed: int, stream: int, rank: int, start: int = 0):
        self.n, self.batch, self.seed, self.stream, self.rank, self.start = n, batch, seed, stream, rank, start

    def __iter__(self):
        step = self.start
        while True:
            idx = np.random.default_rng([self.seed, self.stream, self.rank, step]).integers(0, self.n, self.batch)
            yield [(int(i), step, j) for j, i in enumerate(idx)]
            step += 1


def real_loader(folder: FolderSet, cfg: DataConfig, grey: bool, seed: int, stream: int,
                rank: int = 0, start_step: int = 0) -> Iterator[dict]:
    ds = RealCrops(folder, cfg, grey, seed, stream, rank)
    sampler = StepSampler(len(folder), cfg.batch_size, seed, stream, rank, start_step)
    return iter(DataLoader(ds, batch_sampler=sampler, num_workers=cfg.real_workers, collate_fn=collate))
