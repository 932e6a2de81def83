"""Paths the kernel refuses to read or write, and running a CLI against them.

Permission bits do not stop root: it has CAP_DAC_OVERRIDE. So when the tests run as root the
CLI runs in a child whose capability bounding set is emptied before exec (prctl
PR_CAPBSET_DROP), a root without privileges, for whom mode 000 / 555 bites like for anyone.
Either way the CLI meets a real EACCES from the kernel."""

from __future__ import annotations

import ctypes
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from tests.helpers.generate_helpers import ROOT

PR_CAPBSET_DROP = 24
LAST_CAP = 63          # prctl answers EINVAL past the kernel's last capability: ignored


@dataclass
class LockedDown:
    root: Path
    unreadable_file: Path     # mode 000
    unreadable_dir: Path      # mode 000, holds a shards/ folder
    readonly_dir: Path        # mode 555

    def close(self) -> None:   # so pytest can clean tmp_path up
        for p in (self.unreadable_dir, self.readonly_dir, self.unreadable_file):
            p.chmod(0o755)


def locked_down(root: Path) -> LockedDown:
    f = root / "secret.yaml"
    f.write_text("run: {n: 1}\n")
    d = root / "private"
    (d / "shards").mkdir(parents=True)
    ro = root / "readonly"
    ro.mkdir()
    f.chmod(0o000)
    d.chmod(0o000)
    ro.chmod(0o555)
    return LockedDown(root, f, d, ro)


def _drop_privileges() -> None:
    libc = ctypes.CDLL(None, use_errno=True)
    for cap in range(LAST_CAP + 1):
        libc.prctl(PR_CAPBSET_DROP, cap, 0, 0, 0)


def run_unprivileged(module: str, *args: str, timeout: float = 300) -> subprocess.CompletedProcess:
    """`python -m module args` in a process that file permissions apply to, root or not."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    pre = _drop_privileges if os.geteuid() == 0 else None
    return subprocess.run([sys.executable, "-m", module, *args], cwd=ROOT, env=env, capture_output=True,
                          text=True, timeout=timeout, preexec_fn=pre)
