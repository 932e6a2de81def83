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


def test_cache_holds_the_area_resized_render(run_and_cache):
    run, cache, _ = run_and_cache
    raw = {s.key: s.passes for p in shards.shard_paths(run) for s in shards.read_shard(p)}
    for key, members in shards.iter_shard(shards.shard_paths(cache)[1]):
        arrays = data.decode_arrays({"__key__": key, **{m.split(".", 1)[1]: b for m, b in members.items()}})
        src = raw[key]
        expect = augment.resize_short_side(src[Pass.ALBEDO], 16)
        np.testing.assert_allclose(arrays[Pass.ALBEDO].astype(np.float32), expect, rtol=1e-3, atol=1e-4)
        # seg by nearest neighbour: every label comes from the source
        assert set(np.unique(arrays[Pass.SEGMENTATION])) <= set(np.unique(src[Pass.SEGMENTATION]))


def test_loader_reads_cache_like_raw_shards(run_and_cache):
    run, cache, _ = run_and_cache
    cfg = DataConfig(size=16, batch_size=2, crop_scale=(1.0, 1.0), hflip=False, shuffle_buffer=0)
    a = list(data.synthetic_loader(data.ShardStream(data.resolve_shards(run), cfg), 0))
    b = list(data.synthetic_loader(data.ShardStream(data.resolve_shards(cache), cfg), 0))
    assert [x["key"] for x in a] == [x["key"] for x in b]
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
