"""One coordinator per output directory, with real processes: a second one is refused in one
line naming the first; a lock whose holder was killed -9 is taken over; readers can tell."""

import os
import signal
import socket
import subprocess
import sys
import time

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


# The real reader probe (runlock.holder), with the instant it holds its shared lock stretched to
# HOLD_S, as when the reader is descheduled between its two flock calls on a busy machine.
SLOW_PROBE = """import fcntl, sys, time
from cloth_render.dataset import runlock
real = fcntl.flock
def flock(fd, op):
    real(fd, op)
    if op & fcntl.LOCK_SH:
        print('holding', flush=True)
        time.sleep(float(sys.argv[2]))
fcntl.flock = flock
for _ in sys.stdin:
    print('free' if runlock.holder(sys.argv[1]) is None else 'held', flush=True)
"""
HOLD_S = 0.3


def test_a_coordinator_starting_while_a_reader_holds_the_probe_waits_it_out(tmp_path):
    out = tmp_path / "out"
    lock = runlock.RunLock(out)
    lock.acquire(runlock.Holder.me())
    lock.release()
    probe = subprocess.Popen([sys.executable, "-c", SLOW_PROBE, str(out), str(HOLD_S)], cwd=ROOT, text=True,
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    try:
        waited = []
        for _ in range(3):
            probe.stdin.write("probe\n")
            probe.stdin.flush()
            assert probe.stdout.readline().strip() == "holding"     # the reader holds LOCK_SH now
            t0 = time.monotonic()
            lock = runlock.RunLock(out)
            assert lock.acquire(runlock.Holder.me()) is None        # not "in use by another generate run"
            waited.append(time.monotonic() - t0)
            lock.release()
            assert probe.stdout.readline().strip() == "free"
        assert len(waited) == 3 and min(waited) > HOLD_S / 3, waited   # it really met the reader's lock
        assert max(waited) < runlock.BUSY_RETRY_S, waited
    finally:
        probe.kill()
        probe.wait()
