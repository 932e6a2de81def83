"""One generate run per output directory: an advisory lock that dies with its holder.

The coordinator holds `DIR/run.lock` with flock(LOCK_EX) for as long as it runs and writes
who it is into the file (host, pid, start time, what it plans). The kernel drops the lock
when the process ends however it ends (exit, crash, kill -9, OOM), so a lock is never stale
in the kernel's eyes; what a dead holder leaves is only its description in the file, which
the next coordinator reports as taken over. A second coordinator on the same directory
fails at once with one line naming the holder.

flock is per open file description: worker processes never inherit it (Python opens files
close-on-exec, and multiprocessing's spawn and Ray start their processes with exec). On
Linux NFS clients flock is forwarded to the server as a whole-file POSIX lock, so two
coordinators on different hosts that share the directory over NFS exclude each other too.

Readers (validate, preview, train.fit) call `holder()` to learn whether a run is writing:
it takes a shared lock for an instant, which is why `acquire` retries for a moment before
it reports the directory busy.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import socket
import time
from dataclasses import asdict, dataclass
from pathlib import Path

LOCK_NAME = "run.lock"
BUSY_RETRY_S = 1.0      # a reader's probe holds a shared lock for microseconds; ride over it


class RunLockedError(RuntimeError):
    """Another live process holds the directory."""


@dataclass(frozen=True)
class Holder:
    host: str
    pid: int
    started: str           # local time, ISO 8601
    n: int | None = None   # samples the holder's run plans (readers say how many are missing)

    def __str__(self) -> str:
        return f"host {self.host}, pid {self.pid}, started {self.started}"

    @classmethod
    def me(cls, n: int | None = None) -> "Holder":
        return cls(socket.gethostname(), os.getpid(), time.strftime("%Y-%m-%dT%H:%M:%S%z"), n)

    @classmethod
    def parse(cls, text: str) -> "Holder | None":
        try:
            d = json.loads(text)
            return cls(str(d["host"]), int(d["pid"]), str(d["started"]), d.get("n"))
        except (ValueError, KeyError, TypeError):
            return None   # empty (released cleanly) or not ours


def busy(root: Path, who: Holder | None) -> str:
    """The one line a second coordinator exits with."""
    return (f"{root}: in use by another generate run ({who or 'holder unknown'}); "
            f"wait for it to finish or stop it, then run this command again")


def refuse_if_held(root: Path) -> None:
    """Fail at once when a live run holds `root` (before seconds of start-up; acquire() decides)."""
    who = holder(root)
    if who is not None:
        raise RunLockedError(busy(Path(root), who))


def _busy(exc: OSError) -> bool:
    return exc.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES)


class RunLock:
    """The coordinator's hold on a directory. The lock lives as long as the open file: released by
    release(), by the process ending, or when this object is garbage collected."""

    def __init__(self, root: Path):
        self.path = Path(root) / LOCK_NAME
        self.file = None

    def acquire(self, me: Holder) -> Holder | None:
        """Take the lock or raise RunLockedError naming the holder; returns the description a
        dead holder left behind (the lock it held died with it), or None."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        f = open(self.path, "a+b")      # never truncates: a live holder's description stays readable
        deadline = time.monotonic() + BUSY_RETRY_S
        while True:
            try:
                fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except OSError as exc:
                if not _busy(exc) or time.monotonic() > deadline:
                    f.close()
                    if not _busy(exc):
                        raise
                    raise RunLockedError(busy(self.path.parent, Holder.parse(self.path.read_text(errors="replace"))))
                time.sleep(0.05)
        f.seek(0)
        previous = Holder.parse(f.read().decode(errors="replace"))
        f.truncate(0)
        f.write(json.dumps(asdict(me)).encode())   # "a" mode: appended to the now empty file
        f.flush()
        os.fsync(f.fileno())
        self.file = f
        return previous

    def release(self) -> None:
        """Clean release: empty the description (so nobody reports it stale), then unlock."""
        if self.file is None:
            return
        try:
            self.file.truncate(0)
            self.file.flush()
        except OSError:
            pass   # a full or vanished disk: the kernel lock still goes with close()
        self.file.close()
        self.file = None


def holder(root: Path) -> Holder | None:
    """The live process holding `root`, or None when no run is writing it (readers' probe)."""
    path = Path(root) / LOCK_NAME
    try:
        fd = os.open(path, os.O_RDONLY | os.O_CLOEXEC)
    except OSError:
        return None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except OSError as exc:
            if not _busy(exc):
                return None
            return Holder.parse(os.pread(fd, 65536, 0).decode(errors="replace")) or Holder("?", 0, "?")
        fcntl.flock(fd, fcntl.LOCK_UN)
        return None
    finally:
        os.close(fd)
