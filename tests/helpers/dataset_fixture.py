"""A small generator-shaped dataset made from synthetic arrays (no Blender), for tool tests."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from cloth_render.dataset import intrinsics, shards
from cloth_render.dataset.passes import Pass


def sample_arrays(rng: np.random.Generator, h: int = 32, w: int = 32) -> dict:
    yy, xx = np.mgrid[0:h, 0:w] / max(h, w)
    alpha = ((xx - 0.5) ** 2 + (yy - 0.5) ** 2 < 0.16).astype(np.float32)
    stripes = (np.floor(xx * 8) % 2)[..., None]
    albedo = (0.2 + 0.6 * stripes * rng.uniform(0.3, 1.0, 3)).astype(np.float32) * alpha[..., None]
    shading = (0.3 + 1.5 * np.exp(-((xx - 0.3) ** 2 + (yy - 0.4) ** 2) * 4))[..., None].repeat(3, -1)
    shading = shading.astype(np.float32)
    img, alb, shd = intrinsics.for_storage(albedo * shading, albedo, shading, "half")
    seg = np.where(alpha > 0, np.where(xx < 0.5, 2, 1), 0).astype(np.uint8)
    normal = np.zeros((h, w, 3), np.float32)
    normal[..., 2] = alpha
    depth = (2.5 * alpha).astype(np.float32)
    return {Pass.IMAGE: img, Pass.ALBEDO: alb, Pass.SHADING: shd, Pass.ALPHA: alpha,
            Pass.SEGMENTATION: seg, Pass.NORMAL: normal, Pass.DEPTH: depth}


def meta(key: str, i: int) -> dict:
    return {"spec": {"key": key, "run_id": "fixture", "render": {"resolution": 32},
                     "drape": {"body": {}, "pose": {"name": f"pose{i % 3}"},
                               "outfit": {"garments": [{"garment_type": "tshirt"}]}, "seed": i},
                     "variant": {"textures": [[{"texture_id": f"solid-{i:03d}"}]],
                                 "lighting": {"points": [0] * (10 + i % 5)}, "camera": {}, "render_seed": i}},
            "realised": {}, "versions": {"bpy": "5.0.1"},
            # the measured fit of the one garment (cloth_render/garments/fit.py); every other sample fitted
            "fit": [{"model_id": "tshirt-000", "at": "chest", "ease_cm": 6.0 if i % 2 == 0 else 12.0,
                     "class": "fitted" if i % 2 == 0 else "regular"}]}


def make_dataset(root: Path, n_shards: int = 2, per_shard: int = 3, seed: int = 0) -> list[str]:
    root = Path(root)
    (root / "shards").mkdir(parents=True, exist_ok=True)
    (root / "config.yaml").write_text(yaml.safe_dump({"render": {"resolution": 32}}))
    rng = np.random.default_rng(seed)
    index = {"version": shards.INDEX_VERSION, "shards": {}}
    keys_all = []
    for sid in range(n_shards):
        keys, samples = [], []
        for j in range(per_shard):
            i = sid * per_shard + j
            key = f"fixture-{i:07d}"
            samples.append(shards.encode_sample(shards.Sample(key, sample_arrays(rng), meta(key, i))))
            keys.append(key)
        name = shards.SHARD_PATTERN.format(sid)
        digest = shards.write_shard(root / "shards" / name, samples)
        index["shards"][name] = shards.shard_entry(name, digest, samples, keys)
        keys_all += keys
    shards.save_index(root, index)
    return keys_all
