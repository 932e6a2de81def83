import numpy as np
import pytest

from cloth_render.dataset import intrinsics, shards
from cloth_render.dataset.passes import Pass


def _sample(key, seed=0, h=8, w=10):
    rng = np.random.default_rng(seed)
    alb = rng.uniform(0.05, 0.9, (h, w, 3)).astype(np.float32)
    shd = rng.uniform(0.0, 3.0, (h, w, 3)).astype(np.float32)
    alpha = np.ones((h, w), np.float32)
    img, alb, shd = intrinsics.for_storage(alb * shd, alb, shd, "half")
    seg = np.full((h, w), 2, np.uint8)
    return shards.Sample(key, {Pass.IMAGE: img, Pass.ALBEDO: alb, Pass.SHADING: shd,
                               Pass.ALPHA: alpha, Pass.SEGMENTATION: seg,
                               Pass.DEPTH: np.full((h, w), 2.5, np.float32)}, {"seed": seed})


def test_shard_round_trip_keeps_identity(tmp_path):
    samples = [_sample(f"k{i:03d}", i) for i in range(3)]
    enc = [shards.encode_sample(s) for s in samples]
    digest = shards.write_shard(tmp_path / "shard-000000.tar", enc)
    assert digest == shards.sha256((tmp_path / "shard-000000.tar").read_bytes())
    back = list(shards.read_shard(tmp_path / "shard-000000.tar"))
    assert [s.key for s in back] == ["k000", "k001", "k002"]
    for s, b in zip(samples, back):
        assert b.meta == s.meta
        np.testing.assert_array_equal(b.passes[Pass.SEGMENTATION], s.passes[Pass.SEGMENTATION])
        np.testing.assert_array_equal(b.passes[Pass.ALBEDO], s.passes[Pass.ALBEDO].astype(np.float32))
        rep = intrinsics.check(b.passes[Pass.IMAGE], b.passes[Pass.ALBEDO], b.passes[Pass.SHADING],
                               b.passes[Pass.ALPHA])
        assert rep.ok, rep.reason()


def test_naive_half_storage_breaks_identity_but_for_storage_keeps_it():
    rng = np.random.default_rng(3)
    alb = rng.uniform(0.05, 0.9, (64, 64, 3)).astype(np.float32)
    shd = rng.uniform(0.01, 3.0, (64, 64, 3)).astype(np.float32)
    img = alb * shd
    alpha = np.ones((64, 64), np.float32)
    naive = intrinsics.check(img.astype(np.float16), alb.astype(np.float16), shd.astype(np.float16), alpha)
    assert not naive.ok
    kept = intrinsics.check(*intrinsics.for_storage(img, alb, shd, "half"), alpha)
    assert kept.ok and kept.max_rel_error < 1e-3


def test_identity_check_reports_nan_and_mismatch():
    img = np.ones((4, 4, 3), np.float32)
    alpha = np.ones((4, 4), np.float32)
    rep = intrinsics.check(img, img, img * 1.01, alpha)
    assert not rep.ok and rep.n_bad == 16
    img2 = img.copy()
    img2[0, 0, 0] = np.nan
    assert intrinsics.check(img2, img, img, alpha).n_nonfinite == 1
    # background pixels are not judged
    assert intrinsics.check(img, img, img * 5, np.zeros((4, 4), np.float32)).ok


def test_rebuild_index_and_truncated_shard(tmp_path):
    (tmp_path / "shards").mkdir()
    enc = [shards.encode_sample(_sample(f"k{i}", i)) for i in range(2)]
    shards.write_shard(tmp_path / "shards" / "shard-000000.tar", enc)
    index = shards.rebuild_index(tmp_path)
    assert index["n_samples"] == 2 and shards.load_index(tmp_path)["n_shards"] == 1
    p = tmp_path / "shards" / "shard-000000.tar"
    p.write_bytes(p.read_bytes()[:700])
    with pytest.raises(shards.ShardError, match="shard-000000.tar"):
        list(shards.read_shard(p))


def test_lossy_codec_refused_for_albedo():
    with pytest.raises(shards.ShardError, match="lossless"):
        shards.encode_sample(_sample("k"), compression="dwaa")
