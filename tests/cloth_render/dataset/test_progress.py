"""Readers beside a running job read only published shards and say how many are missing
(stand-in data and a real lock-holding process; tests/train/test_on_renders.py does it beside
a real generate run)."""

import pytest

from cloth_render.dataset import progress, shards, validate
from cloth_render.dataset import preview as preview_cli
from tests.helpers.dataset_fixture import make_dataset
from tests.helpers.lock_holder import hold, stop
from train.data import loader


@pytest.fixture
def mid_run(tmp_path):
    """Shards 0, 1 published, shard 2 renamed into place but not yet listed, 4 planned."""
    root = tmp_path / "run"
    make_dataset(root, n_shards=3, per_shard=2)
    index = shards.load_index(root)
    del index["shards"]["shard-000002.tar"]
    index["planned"] = {"n": 8, "n_shards": 4}
    shards.save_index(root, index)
    return root


def test_beside_a_live_writer_only_listed_shards_count(mid_run, capsys):
    p = hold(mid_run, n=8)
    try:
        view = progress.progress(mid_run)
        assert [x.name for x in view.published] == ["shard-000000.tar", "shard-000001.tar"]
        assert view.unlisted == ("shard-000002.tar",) and view.missing == 2 and view.writer.pid == p.pid
        problems, stats = validate.validate(mid_run, progress=False)
        assert problems == [] and stats["samples"] == 4 and stats["shards"] == 2
        assert f"pid {p.pid}" in stats["note"] and "2 of 4 shards published, 2 still missing" in stats["note"]
        assert [u.rsplit("/", 1)[-1] for u in loader.resolve_shards([str(mid_run)])] == \
            ["shard-000000.tar", "shard-000001.tar"]
        assert validate.main([str(mid_run), "--fix", "--no-progress"]) == 2     # no second index writer
        assert "--fix and --rebuild-index must wait" in capsys.readouterr().err
        assert preview_cli.main([str(mid_run), "--count", "2"]) == 0
        assert "still missing" in capsys.readouterr().out
        assert "samples: **4** in 2 shards" in (mid_run / "README.md").read_text()
    finally:
        stop(p)


def test_without_a_writer_the_unlisted_shard_is_a_problem_and_the_run_incomplete(mid_run):
    problems, stats = validate.validate(mid_run, progress=False)
    assert [(pr.shard, pr.check) for pr in problems] == [("shard-000002.tar", "index")]
    assert "incomplete run: 2 of 4 shards published, 2 missing" in stats["note"]
