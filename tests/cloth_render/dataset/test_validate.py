import shutil

import numpy as np

from cloth_render.dataset import exr, shards, validate
from tests.helpers.dataset_fixture import make_dataset


def rewrite(path, fn):
    """Rewrite a shard with fn(key, members) -> members (tampering as a user's disk might)."""
    samples = [fn(k, m) for k, m in shards.iter_shard(path)]
    shards.write_shard(path, samples)


def test_clean_dataset_passes(tmp_path):
    make_dataset(tmp_path)
    problems, stats = validate.validate(tmp_path, progress=False)
    assert problems == [] and stats["samples"] == 6 and stats["shards"] == 2
    assert validate.main([str(tmp_path), "--no-progress"]) == 0


def test_three_corruptions_give_exactly_three_problems_and_fix_quarantines(tmp_path):
    keys = make_dataset(tmp_path)
    s0, s1 = tmp_path / "shards/shard-000000.tar", tmp_path / "shards/shard-000001.tar"

    # 1. one flipped byte inside an EXR member, in place in the tar on disk
    data = bytearray(s0.read_bytes())
    member = next(m for k, m in shards.iter_shard(s0) if k == keys[1])[f"{keys[1]}.albedo.exr"]
    at = bytes(data).index(member) + len(member) // 2
    data[at] ^= 0xFF
    s0.write_bytes(bytes(data))

    # 2. one removed member; 3. one NaN pixel written back as a valid EXR
    def tamper(key, members):
        members = dict(members)
        if key == keys[3]:
            members.pop(f"{key}.shading.exr")
        if key == keys[5]:
            img = exr.decode(members[f"{key}.image.exr"], ("R", "G", "B"))
            img[5, 5, 1] = np.nan
            members[f"{key}.image.exr"] = exr.encode(img, ("R", "G", "B"), "half")
        return members

    rewrite(s1, tamper)
    problems, _ = validate.validate(tmp_path, progress=False)
    assert sorted(p.key for p in problems) == [keys[1], keys[3], keys[5]], [str(p) for p in problems]
    by_key = {p.key: p for p in problems}
    assert by_key[keys[3]].check == "missing member" and "shading" in by_key[keys[3]].detail
    assert by_key[keys[5]].check == "non-finite"
    assert validate.main([str(tmp_path), "--no-progress"]) == 1

    backup = tmp_path.parent / "backup"
    shutil.copytree(tmp_path, backup)
    assert validate.main([str(tmp_path), "--no-progress", "--fix"]) == 1
    qdir = tmp_path / "quarantine"
    assert sorted(p.name for p in qdir.rglob("*.tar")) == sorted(f"{k}.tar" for k in (keys[1], keys[3], keys[5]))
    problems, stats = validate.validate(tmp_path, progress=False)
    assert problems == [] and stats["samples"] == 3
    # the quarantined members are the original bytes (nothing lost)
    orig = dict(next((k, m) for k, m in shards.iter_shard(backup / "shards/shard-000001.tar") if k == keys[5])[1])
    moved = dict(next(shards.iter_shard(qdir / "shard-000001" / f"{keys[5]}.tar"))[1])
    assert moved == orig


def test_truncated_shard_and_index_mismatch(tmp_path):
    make_dataset(tmp_path)
    p = tmp_path / "shards/shard-000001.tar"
    p.write_bytes(p.read_bytes()[:5000])
    (tmp_path / "shards/shard-000002.tar").write_bytes(b"")
    problems, _ = validate.validate(tmp_path, progress=False)
    checks = {(pr.shard, pr.check) for pr in problems}
    assert ("shard-000002.tar", "index") in checks
    assert any(pr.shard == "shard-000001.tar" for pr in problems)


def test_accessory_labels_are_no_garment(tmp_path):
    """A sample whose only labels past the skin are hair and shoes has no garment in it."""
    from cloth_render.dataset.passes import SEG_ACCESSORIES, SEG_FIRST_GARMENT, Pass, seg_names

    keys = make_dataset(tmp_path, n_shards=1)

    def relabel(key, members):
        if key != keys[0]:
            return members
        s = shards.decode_sample(key, members)
        seg = s.passes[Pass.SEGMENTATION].copy()
        seg[seg >= SEG_FIRST_GARMENT] = SEG_ACCESSORIES["hair"]
        return shards.encode_sample(shards.Sample(key, {**s.passes, Pass.SEGMENTATION: seg}, s.meta))

    rewrite(tmp_path / "shards/shard-000000.tar", relabel)
    problems, _ = validate.validate(tmp_path, progress=False)
    assert [(p.key, p.check) for p in problems] == [(keys[0], "coverage")]
    assert "no garment" in problems[0].detail
    assert seg_names(2, ("hair", "shoes")) == {0: "background", 1: "skin", 2: "garment0", 3: "garment1",
                                               10: "hair", 11: "shoes"}
