"""Faults really caused: worker crash / hang / kill -9, poisoned drapes and pixels, a full disk."""

import json
import os
import signal
import subprocess
import time

import numpy as np
import pytest

from cloth_render.dataset import shards
from cloth_render.dataset.passes import Pass
from tests.helpers.generate_helpers import dataset, exactly_once, generate, same_pixels

pytestmark = [pytest.mark.blender, pytest.mark.slow]


@pytest.fixture
def ref(reference_run):
    return reference_run


def events(out):
    return [json.loads(line) for line in (out / "log/events.jsonl").read_text().splitlines()]


def faults(*rules):
    return {"CLOTH_RENDER_FAULTS": json.dumps(list(rules))}


def test_crashing_worker_is_replaced_and_its_shard_retried(ref, tmp_path):
    out, cache = ref
    rule = {"at": "sample", "index": 3, "action": "crash", "once_file": str(tmp_path / "fired")}
    r = generate(tmp_path / "out", 4, cache=cache, env_extra=faults(rule))
    assert r.returncode == 0, r.stdout + r.stderr
    assert (tmp_path / "fired").exists()
    retries = [e for e in events(tmp_path / "out") if e["event"] == "shard_retry"]
    assert retries and "worker died" in retries[0]["reason"] and retries[0]["shard"] == 1
    assert exactly_once(tmp_path / "out") == 4          # every sample published, none rejected
    same_pixels(out, tmp_path / "out", n=4)


def test_hung_worker_is_killed_after_the_timeout(ref, tmp_path):
    out, cache = ref
    rule = {"at": "sample", "index": 0, "action": "hang", "once_file": str(tmp_path / "fired")}
    r = generate(tmp_path / "out", 4, "--set", "run.shard_timeout_s=25", cache=cache, env_extra=faults(rule))
    assert r.returncode == 0, r.stdout + r.stderr
    assert any(e["event"] == "shard_retry" and "hung" in e["reason"] for e in events(tmp_path / "out"))
    same_pixels(out, tmp_path / "out", n=4)


def test_shard_that_always_fails_is_reported_and_the_rest_published(ref, tmp_path):
    _, cache = ref
    rule = {"at": "sample", "index": 2, "action": "raise"}
    r = generate(tmp_path / "out", 4, "--set", "run.shard_retries=1", cache=cache, env_extra=faults(rule))
    assert r.returncode == 1
    assert "shard 1 FAILED" in r.stdout and "injected fault" in r.stdout
    assert [p.name for p in shards.shard_paths(tmp_path / "out")] == ["shard-000000.tar"]
    tries = [e for e in events(tmp_path / "out") if e["event"] in ("shard_retry", "shard_failed")]
    assert [e["event"] for e in tries] == ["shard_retry", "shard_failed"]


def test_kill_minus_9_of_one_worker_mid_run(ref, tmp_path):
    out, cache = ref
    p = generate(tmp_path / "out", 4, cache=cache, wait=False)
    staging = tmp_path / "out" / "staging"
    deadline = time.monotonic() + 600
    while time.monotonic() < deadline and not list(staging.glob("*.tar")) and p.poll() is None:
        time.sleep(0.1)
    children = subprocess.run(["pgrep", "-P", str(p.pid)], capture_output=True, text=True).stdout.split()
    workers = [c for c in children if "spawn_main" in open(f"/proc/{c}/cmdline").read()]
    assert workers, "no worker process found"
    for w in workers:
        os.kill(int(w), signal.SIGKILL)
    out_text, _ = p.communicate(timeout=600)
    assert p.returncode == 0, out_text
    retries = [e for e in events(tmp_path / "out") if e["event"] == "shard_retry"]
    assert len(retries) == 1 and "worker died (exit code -9)" in retries[0]["reason"], retries
    assert exactly_once(tmp_path / "out") == 4
    same_pixels(out, tmp_path / "out", n=4)


def test_exploded_drape_is_rejected_logged_and_replaced(ref, tmp_path):
    _, cache = ref
    rule = {"at": "drape_result", "group": 0, "attempt": 0, "action": "nan"}
    r = generate(tmp_path / "out", 2, "--set", "run.shard_size=2", cache=cache, env_extra=faults(rule))
    assert r.returncode == 0, r.stdout + r.stderr
    rejected = [e for e in events(tmp_path / "out") if e["event"] == "drape_rejected"]
    assert rejected and rejected[0]["attempt"] == 0 and "non-finite" in rejected[0]["reason"]
    data = dataset(tmp_path / "out")
    assert len(data) == 2, sorted(data)              # both samples of the group, on the replacement drape
    assert exactly_once(tmp_path / "out") == 2       # ...and none rejected
    for key, members in data.items():
        s = shards.decode_sample(key, members)
        assert s.meta["spec"]["drape"]["attempt"] >= 1
        assert all(np.isfinite(a).all() for a in s.passes.values())


def test_poisoned_pixels_are_rerendered_never_published(ref, tmp_path):
    _, cache = ref
    rule = {"at": "pixels", "index": 1, "attempt": 0, "action": "nan"}
    r = generate(tmp_path / "out", 2, cache=cache, env_extra=faults(rule))
    assert r.returncode == 0, r.stdout + r.stderr
    ev = [e for e in events(tmp_path / "out") if e["event"] == "render_rejected"]
    assert len(ev) == 1 and ev[0]["index"] == 1 and "non-finite" in ev[0]["reason"]
    s = dict(dataset(tmp_path / "out"))
    key = sorted(s)[1]
    sample = shards.decode_sample(key, s[key])
    assert sample.meta["spec"]["variant"]["attempt"] == 1
    assert np.isfinite(sample.passes[Pass.IMAGE]).all()


@pytest.fixture
def small_disk(tmp_path, ref):
    """A tmpfs with room for the first shard and its staging, not for the second shard."""
    out, _ = ref
    shard = (out / "shards/shard-000000.tar").stat().st_size
    mnt = tmp_path / "disk"
    mnt.mkdir()
    size = int(2.6 * shard) + 64 * 1024
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(mnt)], capture_output=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({r.stderr.decode().strip()}); needs root")
    yield mnt
    subprocess.run(["umount", "-l", str(mnt)])


def test_full_disk_stops_cleanly_and_resumes_after_space_is_freed(ref, small_disk):
    out, cache = ref
    r = generate(small_disk / "out", 4, cache=cache)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "No space left on device" in r.stderr and "resume" in r.stderr
    assert "Traceback" not in r.stderr
    published = shards.shard_paths(small_disk / "out")
    # the disk has room for one shard and its staging, not for two: one is published
    assert len(published) == 1, published
    checked = 0
    for path in published:          # what is visible is complete: the reference's very pixels
        got, want = dict(shards.iter_shard(path)), dict(shards.iter_shard(out / "shards" / path.name))
        assert sorted(got) == sorted(want)
        for key in want:
            assert {m: b for m, b in got[key].items() if not m.endswith(".json")} == \
                   {m: b for m, b in want[key].items() if not m.endswith(".json")}
            checked += 1
    assert checked == 2             # shard_size 2
    assert not list((small_disk / "out").rglob(".*.tmp-*"))
    before = {p.name: p.read_bytes() for p in published}
    assert len(before) == 1
    subprocess.run(["mount", "-o", "remount,size=8m", str(small_disk)], check=True)
    r = generate(small_disk / "out", 4, cache=cache)
    assert r.returncode == 0, r.stdout + r.stderr
    for name, data in before.items():
        assert (small_disk / "out/shards" / name).read_bytes() == data   # earlier shards untouched
    same_pixels(out, small_disk / "out", n=4)
