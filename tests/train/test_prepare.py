import io

import numpy as np
import pytest
import torch

from cloth_render.dataset import intrinsics, shards
from cloth_render.dataset.passes import Pass
from train import prepare
from train.config import DataConfig
from train.data import augment, synthetic
from train.data import loader as data


@pytest.fixture(scope="module")
def run_and_cache(tmp_path_factory):
    root = tmp_path_factory.mktemp("prep")
    synthetic.write_run(root / "run", 6, size=32, per_shard=4)
    index = prepare.prepare([str(root / "run")], 16, root / "cache")
    return root / "run", root / "cache", index


def test_cache_layout_index_and_dtypes(run_and_cache):
    run, cache, index = run_and_cache
    assert [p.name for p in shards.shard_paths(cache)] == ["shard-000000.tar", "shard-000001.tar"]
    assert index["n_samples"] == 6 and shards.load_index(cache)["cache"]["size"] == 16
    assert data.count_samples([cache]) == 6
    key, members = next(shards.iter_shard(shards.shard_paths(cache)[0]))
    assert sorted(m.split(".", 1)[1] for m in members) == [
        "albedo.npy", "alpha.npy", "image.npy", "json", "seg.npy", "shading.npy"]
    arrays = data.decode_arrays({"__key__": key, **{m.split(".", 1)[1]: b for m, b in members.items()}})
    assert arrays[Pass.IMAGE].dtype == np.float16 and arrays[Pass.IMAGE].shape == (16, 16, 3)
    assert arrays[Pass.SEGMENTATION].dtype == np.uint8 and arrays[Pass.ALPHA].shape == (16, 16)
    rep = intrinsics.check(arrays[Pass.IMAGE], arrays[Pass.ALBEDO], arrays[Pass.SHADING], arrays[Pass.ALPHA])
    assert rep.ok, rep.reason()


def block_mean(a: np.ndarray) -> np.ndarray:
    """The exact 2x area downscale (32 -> 16), by numpy: the reference, independent of cv2 and augment."""
    a = np.asarray(a, np.float64)
    return a.reshape(a.shape[0] // 2, 2, a.shape[1] // 2, 2, *a.shape[2:]).mean(axis=(1, 3))


def cached(members: dict, name: str) -> np.ndarray:
    key = next(m for m in members if m.endswith(f".{name}.npy"))
    return np.load(io.BytesIO(members[key])).astype(np.float32)


def test_cached_labels_are_the_downscaled_render_not_just_consistent(run_and_cache):
    """The cache's own shading against the source render's shading averaged over each 2x2 block
    (where the block is fully covered and of one albedo, that is the true label of the pixel), and
    its image against the source image's block mean; not against image / albedo, which any
    shading satisfies once prepare re-derives it."""
    run, cache, _ = run_and_cache
    raw = {s.key: s.passes for p in shards.shard_paths(run) for s in shards.read_shard(p)}
    n_samples, n_uniform = 0, 0
    for path in shards.shard_paths(cache):
        for key, members in shards.iter_shard(path):
            src = raw[key]
            img, alb, shd = (cached(members, p.value) for p in (Pass.IMAGE, Pass.ALBEDO, Pass.SHADING))
            np.testing.assert_allclose(img, block_mean(src[Pass.IMAGE]), rtol=2e-3, atol=1e-4)
            np.testing.assert_allclose(alb, block_mean(src[Pass.ALBEDO]), rtol=2e-3, atol=1e-4)
            a, al = np.asarray(src[Pass.ALPHA], np.float64), np.asarray(src[Pass.ALBEDO], np.float64)
            blocks = al.reshape(16, 2, 16, 2, 3)
            uniform = ((np.ptp(blocks, axis=(1, 3)).max(-1) < 1e-3)
                       & (a.reshape(16, 2, 16, 2).min(axis=(1, 3)) > 0.999))
            assert uniform.sum() > 30, (key, uniform.sum())
            np.testing.assert_allclose(shd[uniform], block_mean(src[Pass.SHADING])[uniform], rtol=2e-3, atol=1e-4)
            n_samples += 1
            n_uniform += int(uniform.sum())
    assert n_samples == 6 and n_uniform > 6 * 30


def test_cache_holds_the_area_resized_render(run_and_cache):
    run, cache, _ = run_and_cache
    raw = {s.key: s.passes for p in shards.shard_paths(run) for s in shards.read_shard(p)}
    seen = []
    for path in shards.shard_paths(cache):
        for key, members in shards.iter_shard(path):
            arrays = data.decode_arrays({"__key__": key, **{m.split(".", 1)[1]: b for m, b in members.items()}})
            src = raw[key]
            expect = augment.resize_short_side(src[Pass.ALBEDO], 16)
            np.testing.assert_allclose(arrays[Pass.ALBEDO].astype(np.float32), expect, rtol=1e-3, atol=1e-4)
            # seg by nearest neighbour: every label comes from the source
            assert set(np.unique(arrays[Pass.SEGMENTATION])) <= set(np.unique(src[Pass.SEGMENTATION]))
            seen.append(key)
    assert sorted(seen) == sorted(raw) and len(seen) == 6


def test_loader_reads_cache_like_raw_shards(run_and_cache):
    run, cache, _ = run_and_cache
    cfg = DataConfig(size=16, batch_size=2, crop_scale=(1.0, 1.0), hflip=False, shuffle_buffer=0)
    a = list(data.synthetic_loader(data.ShardStream(data.resolve_shards(run), cfg), 0))
    b = list(data.synthetic_loader(data.ShardStream(data.resolve_shards(cache), cfg), 0))
    assert [x["key"] for x in a] == [x["key"] for x in b]
    assert sum(len(x["key"]) for x in a) == 6 and len(a) == len(b) == 3
    for x, y in zip(a, b):
        for k in ("image", "albedo", "alpha"):
            torch.testing.assert_close(y[k], x[k], rtol=2e-3, atol=2e-4)   # half rounding only


def test_prepare_keeps_finished_shards_and_cli_errors(run_and_cache, tmp_path, capsys):
    run, cache, index = run_and_cache
    first = shards.shard_paths(cache)[0]
    before = first.stat().st_mtime_ns
    again = prepare.prepare([str(run)], 16, cache)
    assert first.stat().st_mtime_ns == before and again["shards"] == index["shards"]
    assert prepare.main([str(tmp_path / "nothing.tar"), "--size", "16", "--out", str(tmp_path / "c")]) == 2
    assert "nothing.tar" in capsys.readouterr().err
