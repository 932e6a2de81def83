import json
import os

import pytest

from cloth_render import config
from cloth_render.dataset import shards
from cloth_render.pipeline.run_dir import RunDir, RunDirError
from cloth_render.sample.seeding import sample_key


def cfg(**over):
    return config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"run.shard_size": 3, **over})


def members(run, i):
    s = shards.Sample(sample_key(run.run_id, i), {}, {"i": i})
    return shards.encode_sample(s)


def test_stage_reject_pack_publish(tmp_path):
    run = RunDir(tmp_path / "out", cfg())
    assert run.open() is False
    for i in (0, 2):
        run.stage(i, members(run, i))
    run.reject(1, "drape failed")
    assert all(run.is_done(i) for i in range(3)) and not run.is_done(3)
    entry = run.pack(0, 5)
    assert entry["n"] == 2 and [r["index"] for r in entry["rejected"]] == [1]
    run.publish(entry)
    run.clear_staging(0, 5)
    assert not any((tmp_path / "out/staging").iterdir())
    keys = [s.key for s in shards.read_shard(run.shard_path(0))]
    assert keys == [sample_key(run.run_id, 0), sample_key(run.run_id, 2)]
    assert run.published_shards(5) == {0}
    # a larger n keeps shard 0 (same indices); the last shard is shorter
    assert run.shard_indices(1, 5) == range(3, 5)


def test_missing_index_entry_is_recovered_from_the_shard(tmp_path):
    run = RunDir(tmp_path / "out", cfg())
    run.open()
    for i in range(3):
        run.stage(i, members(run, i))
    run.pack(0, 3)                      # shard renamed, coordinator "died" before publish
    assert run.published_shards(3) == {0}
    index = json.loads((tmp_path / "out/index.json").read_text())
    assert index["n_samples"] == 3


def test_reopen_same_run_resumes_and_other_run_is_refused(tmp_path):
    out = tmp_path / "out"
    RunDir(out, cfg()).open()
    (out / "keep.txt").write_text("precious")
    assert RunDir(out, cfg(**{"run.n": 50})).open() is True      # n does not change the run
    with pytest.raises(RunDirError, match="holds run"):
        RunDir(out, cfg(**{"render.samples": 2})).open()
    assert (out / "keep.txt").read_text() == "precious"
    RunDir(out, cfg(**{"render.samples": 2})).open(replace=True)
    aside = [p for p in tmp_path.iterdir() if p.name.startswith("out.old-")]
    assert len(aside) == 1 and (aside[0] / "keep.txt").read_text() == "precious"


def test_foreign_directory_is_refused(tmp_path):
    (tmp_path / "mine.txt").write_text("x")
    with pytest.raises(RunDirError, match="not a cloth_render run"):
        RunDir(tmp_path, cfg()).open()


def test_pack_refuses_incomplete_shard(tmp_path):
    run = RunDir(tmp_path / "out", cfg())
    run.open()
    run.stage(0, members(run, 0))
    with pytest.raises(RunDirError, match="neither staged nor rejected"):
        run.pack(0, 3)
    assert not run.shard_path(0).exists()


def test_open_holds_the_directory_and_replace_takes_the_lock_along(tmp_path):
    from cloth_render.dataset import runlock

    out = tmp_path / "out"
    first = RunDir(out, cfg())
    first.open(n=6)
    assert runlock.holder(out).n == 6
    with pytest.raises(runlock.RunLockedError, match=f"pid {os.getpid()}"):
        RunDir(out, cfg()).open()                 # a second coordinator, even in this process
    first.close()
    other = RunDir(out, cfg(**{"render.samples": 2}))
    other.open(replace=True)
    aside = [p for p in tmp_path.iterdir() if p.name.startswith("out.old-")]
    assert len(aside) == 1 and not (aside[0] / "run.lock").exists() and (aside[0] / "run.json").exists()
    assert runlock.holder(out).pid == os.getpid() and runlock.holder(aside[0]) is None
    other.close()
    assert runlock.holder(out) is None
