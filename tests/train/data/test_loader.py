from dataclasses import replace

import numpy as np
import pytest
import torch

from cloth_render.dataset import shards
from cloth_render.dataset.passes import Pass
from train.config import DataConfig
from train.data import loader as data
from train.data import synthetic

N, SIZE = 14, 32


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    synthetic.write_run(out, N, size=SIZE, per_shard=4)
    return out


def stored(run_dir):
    return {s.key: s for p in shards.shard_paths(run_dir) for s in shards.read_shard(p)}


def batches(run_dir, cfg, workers=0, epoch=0, skip=0, rank=0, world=1, seed=3):
    stream = data.ShardStream(data.resolve_shards(run_dir), cfg, seed, rank, world)
    stream.set_position(epoch, skip)
    return list(data.synthetic_loader(stream, workers))


EXACT = DataConfig(size=SIZE, batch_size=2, crop_scale=(1.0, 1.0), hflip=False, shuffle_buffer=4,
                   batch_dtype="float32")


def test_uncropped_batches_are_the_stored_passes(run_dir):
    ref = stored(run_dir)
    bs = batches(run_dir, EXACT)
    assert len(bs) == N // 2
    b = bs[0]
    assert b["image"].shape == (2, 3, SIZE, SIZE) and b["alpha"].shape == (2, 1, SIZE, SIZE)
    assert b["image"].dtype == torch.float32 and b["seg"].dtype == torch.uint8
    for j, key in enumerate(b["key"]):
        p = ref[key].passes
        for name, pas in (("image", Pass.IMAGE), ("albedo", Pass.ALBEDO), ("shading", Pass.SHADING)):
            np.testing.assert_array_equal(b[name][j].permute(1, 2, 0).numpy(), p[pas])
        np.testing.assert_array_equal(b["alpha"][j, 0].numpy(), p[Pass.ALPHA])
        np.testing.assert_array_equal(b["mask"][j, 0].numpy(), (p[Pass.ALPHA] > 0.5).astype(np.float32))
        np.testing.assert_array_equal(b["seg"][j, 0].numpy(), p[Pass.SEGMENTATION])


def test_float16_batches_are_the_float32_batches_rounded(run_dir):
    cfg = replace(EXACT, size=24, crop_scale=(0.5, 1.0), hflip=True)
    wide, half = batches(run_dir, cfg), batches(run_dir, replace(cfg, batch_dtype="float16"))
    for w, h in zip(wide, half):
        assert h["key"] == w["key"] and h["seg"].dtype == torch.uint8
        for k in ("image", "albedo", "shading", "alpha", "mask"):
            assert h[k].dtype == torch.float16
            torch.testing.assert_close(h[k], w[k].half(), rtol=0, atol=0)


def test_resize_averages_linear_values_and_keeps_the_identity(run_dir):
    ref = stored(run_dir)
    b = batches(run_dir, replace(EXACT, size=SIZE // 2))[0]
    img = ref[b["key"][0]].passes[Pass.IMAGE]
    # area filter on linear values: output pixel (0, 0) is the mean of the top-left 2x2 block
    np.testing.assert_allclose(b["image"][0, :, 0, 0].numpy(), img[:2, :2].mean(axis=(0, 1)), rtol=1e-5)
    fg = b["albedo"] > 0
    prod = b["albedo"] * b["shading"]
    torch.testing.assert_close(prod[fg], b["image"][fg], rtol=1e-5, atol=1e-7)


def test_random_crops_and_flips_differ_by_sample_and_keep_the_identity(run_dir):
    cfg = replace(EXACT, size=24, crop_scale=(0.5, 1.0), hflip=True)
    b = torch.cat([x["image"] for x in batches(run_dir, cfg)])
    assert b.shape[-1] == 24 and not torch.equal(b[0], b[1])
    x = batches(run_dir, cfg)[1]
    fg = x["albedo"] > 0
    torch.testing.assert_close((x["albedo"] * x["shading"])[fg], x["image"][fg], rtol=1e-5, atol=1e-7)


def test_batches_do_not_depend_on_the_number_of_workers(run_dir):
    cfg = replace(EXACT, size=16, crop_scale=(0.5, 1.0), hflip=True)
    b0, b2 = batches(run_dir, cfg, workers=0), batches(run_dir, cfg, workers=2)
    assert [b["key"] for b in b0] == [b["key"] for b in b2]
    for x, y in zip(b0, b2):
        for k in ("image", "albedo", "shading", "alpha", "mask", "seg"):
            assert torch.equal(x[k], y[k]), k


def test_skipping_steps_gives_the_remaining_batches(run_dir):
    cfg = replace(EXACT, size=16, crop_scale=(0.5, 1.0))
    full = batches(run_dir, cfg)
    rest = batches(run_dir, cfg, skip=3, workers=2)
    assert [b["key"] for b in rest] == [b["key"] for b in full[3:]]
    assert torch.equal(rest[0]["image"], full[3]["image"])


def test_ranks_take_disjoint_parts_of_each_step_and_equal_counts(run_dir):
    whole = batches(run_dir, replace(EXACT, batch_size=4))      # 14 samples -> 3 steps of 4, 2 dropped
    r0 = batches(run_dir, EXACT, rank=0, world=2)
    r1 = batches(run_dir, EXACT, rank=1, world=2)
    assert len(r0) == len(r1) == len(whole) == 3
    for w, a, b in zip(whole, r0, r1):
        assert w["key"] == a["key"] + b["key"]
        assert torch.equal(w["image"], torch.cat([a["image"], b["image"]]))


def test_epochs_reshuffle_and_the_buffer_mixes_shards(run_dir):
    cfg = replace(EXACT, batch_size=1, shuffle_buffer=8)
    keys0 = [b["key"][0] for b in batches(run_dir, cfg, epoch=0)]
    keys1 = [b["key"][0] for b in batches(run_dir, cfg, epoch=1)]
    assert sorted(keys0) == sorted(keys1) and len(set(keys0)) == N and keys0 != keys1
    assert keys0 == [b["key"][0] for b in batches(run_dir, cfg, epoch=0)]   # (seed, epoch) fixes it
    shard_of = {k: i // 4 for i, k in enumerate(sorted(keys0))}            # write_run: 4 per shard
    changes = sum(shard_of[a] != shard_of[b] for a, b in zip(keys0, keys0[1:]))
    assert changes > 4   # reading shard after shard would change only 3 times


def test_streamed_urls_give_the_same_batches_as_local_files(run_dir):
    cfg = replace(EXACT, size=16, crop_scale=(0.5, 1.0), hflip=True)
    local = batches(run_dir, cfg)
    urls = [f"pipe:cat {p}" for p in shards.shard_paths(run_dir)]   # read through webdataset's gopen
    streamed = list(data.synthetic_loader(data.ShardStream(data.resolve_shards(urls), cfg, 3), 2))
    assert [b["key"] for b in streamed] == [b["key"] for b in local]
    assert all(torch.equal(a["image"], b["image"]) for a, b in zip(local, streamed))


def test_resolve_shards_forms_and_errors(run_dir, tmp_path):
    paths = [str(p) for p in shards.shard_paths(run_dir)]
    assert data.resolve_shards(run_dir) == paths
    assert data.resolve_shards(str(run_dir / "shards" / "*.tar")) == paths
    assert data.resolve_shards(str(run_dir / "shards" / "shard-{000000..000001}.tar")) == paths[:2]
    assert data.count_samples([run_dir]) == N and data.count_samples([paths[0]]) is None
    with pytest.raises(data.DataError, match="shard-000009.tar"):
        data.resolve_shards(str(run_dir / "shards" / "shard-000009.tar"))
    with pytest.raises(data.DataError, match="no shards"):
        data.resolve_shards(tmp_path)


def test_undecodable_member_names_the_sample(tmp_path):
    s = synthetic.sample("badkey", np.random.default_rng(0), 8)
    members = shards.encode_sample(s)
    members["badkey.albedo.exr"] = b"not an exr"
    shards.write_shard(tmp_path / "shard-000000.tar", [members])
    with pytest.raises(data.DataError, match=r"shard-000000\.tar: sample badkey: member badkey\.albedo\.exr"):
        batches(tmp_path, replace(EXACT, size=8, batch_size=1))


@pytest.mark.parametrize("arr", [np.linspace(0, 2, 36, dtype=np.float16).reshape(3, 4, 3),
                                 np.arange(12, dtype=np.uint8).reshape(3, 4),
                                 np.ones(5, np.float32), np.zeros((0, 2), np.float16),
                                 np.arange(6, dtype=">f4").reshape(2, 3),          # np.load fallback
                                 np.asfortranarray(np.arange(6.0).reshape(2, 3))])  # np.load fallback
def test_cache_members_decode_like_np_load(arr):
    import io

    buf = io.BytesIO()
    np.save(buf, arr)
    out = data.load_npy(buf.getvalue())
    assert out.dtype == arr.dtype and out.shape == arr.shape
    np.testing.assert_array_equal(out, arr)
