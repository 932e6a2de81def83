"""One coordinator per output directory, with real processes: a second one is refused in one
line naming the first; a lock whose holder was killed -9 is taken over; readers can tell."""

import os
import signal
import socket
import subprocess
import sys

import pytest

from cloth_render.dataset import runlock
from tests.helpers.generate_helpers import ROOT, TINY
from tests.helpers.lock_holder import hold, stop

@pytest.fixture
def holder_process(tmp_path):
    """A live process holding tmp_path/out, as a coordinator would."""
    out = tmp_path / "out"
    p = hold(out, n=8)
    yield out, p
    stop(p)


def test_readers_see_the_live_holder_and_nothing_once_it_is_gone(holder_process):
    out, p = holder_process
    who = runlock.holder(out)
    assert (who.host, who.pid, who.n) == (socket.gethostname(), p.pid, 8)
    p.stdin.close()       # the holder exits normally without releasing: the kernel drops the lock
    p.wait()
    assert runlock.holder(out) is None


def test_second_generate_on_the_same_directory_exits_at_once_naming_the_holder(holder_process):
    out, p = holder_process
    r = subprocess.run([sys.executable, "-m", "cloth_render.generate", "--out", str(out), "--n", "2", *TINY],
                       cwd=ROOT, capture_output=True, text=True, timeout=300,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)))
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1, r.stderr
    who = runlock.holder(out)
    assert lines[0] == (f"error: {out}: in use by another generate run ({who}); wait for it to finish or stop it, "
                        f"then run this command again")
    assert f"pid {p.pid}" in lines[0] and f"host {socket.gethostname()}" in lines[0] and "started 20" in lines[0]
    assert sorted(x.name for x in out.iterdir()) == ["run.lock"]      # nothing of a run was written


def test_a_lock_left_by_kill_minus_9_is_taken_over(holder_process):
    out, p = holder_process
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    assert runlock.holder(out) is None          # the kernel dropped the lock with the process
    lock = runlock.RunLock(out)
    previous = lock.acquire(runlock.Holder.me(4))
    assert previous is not None and previous.pid == p.pid and previous.n == 8
    assert runlock.holder(out).pid == os.getpid()
    lock.release()
    assert runlock.holder(out) is None and runlock.RunLock(out).acquire(runlock.Holder.me()) is None  # clean


def test_a_reader_probing_does_not_make_a_coordinator_think_the_directory_is_busy(tmp_path):
    out = tmp_path / "out"
    lock = runlock.RunLock(out)
    lock.acquire(runlock.Holder.me())
    lock.release()
    probes = subprocess.Popen([sys.executable, "-c", "import sys\nfrom cloth_render.dataset import runlock\n"
                               "print('probing', flush=True)\nwhile True: runlock.holder(sys.argv[1])", str(out)],
                              cwd=ROOT, stdout=subprocess.PIPE, text=True, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    try:
        assert probes.stdout.readline().strip() == "probing"
        for _ in range(50):
            lock = runlock.RunLock(out)
            assert lock.acquire(runlock.Holder.me()) is None
            lock.release()
    finally:
        probes.kill()
        probes.wait()
