"""A real process holding a run directory's lock, as a coordinator would."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from tests.helpers.generate_helpers import ROOT

HOLD = ("import sys; from cloth_render.dataset import runlock; lock = runlock.RunLock(sys.argv[1]); "
        "lock.acquire(runlock.Holder.me(int(sys.argv[2]))); print('held', flush=True); sys.stdin.read()")


def hold(out: Path, n: int = 8) -> subprocess.Popen:
    """Start the holder and return once it holds `out`; it holds until its stdin closes or it is killed."""
    p = subprocess.Popen([sys.executable, "-c", HOLD, str(out), str(n)], cwd=ROOT, stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, text=True, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert p.stdout.readline().strip() == "held"
    return p


def stop(p: subprocess.Popen) -> None:
    if p.poll() is None:
        p.kill()
    p.wait()
    p.stdout.close()
    if p.stdin:
        p.stdin.close()
