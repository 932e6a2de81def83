"""Checks of command-line path arguments: a path of the wrong kind is one clear line, not a traceback.

Every CLI of the project (generate, validate, preview, train.prepare, train.fit, train.evaluate,
train.predict, train.realdata) checks its path arguments here before it reads or writes anything,
so the same mistake reads the same everywhere (docs/errors.md lists what was tried):

    --out data/x: is a file, expected a directory
    --config pipelines: is a directory, expected a file
    --labels labels.csv: cannot be read (Permission denied)
    --out /mnt/ro/run: cannot be written (Read-only file system)

The checks really open / create (and at once remove) an anonymous temporary file instead of
asking os.access, so ACLs, read-only mounts and root all answer truthfully. Nothing is left behind.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


class PathError(ValueError):
    """A path argument that cannot be used: `<flag> <path>: <what is wrong>`."""

    def __init__(self, flag: str, path: str | Path, message: str):
        self.flag, self.path = flag, Path(path)
        # "--out x: ...", or "--method clothinnet:x: ..." for a flag whose value carries a prefix
        sep = "" if not flag or flag.endswith(":") else " "
        super().__init__(f"{flag}{sep}{path}: {message}")


def _why(exc: OSError) -> str:
    return exc.strerror or type(exc).__name__


def existing_file(path: str | Path, flag: str = "") -> Path:
    """A file that exists and can be read."""
    path = Path(path)
    if not path.exists():
        raise PathError(flag, path, "does not exist")
    if path.is_dir():
        raise PathError(flag, path, "is a directory, expected a file")
    try:
        with open(path, "rb") as f:
            f.read(1)
    except OSError as exc:
        raise PathError(flag, path, f"cannot be read ({_why(exc)})") from None
    return path


def existing_dir(path: str | Path, flag: str = "") -> Path:
    """A directory that exists and whose entries can be listed and opened."""
    path = Path(path)
    if not path.exists():
        raise PathError(flag, path, "does not exist")
    if not path.is_dir():
        raise PathError(flag, path, "is a file, expected a directory")
    try:
        with os.scandir(path) as it:
            next(it, None)
    except OSError as exc:
        raise PathError(flag, path, f"cannot be read ({_why(exc)})") from None
    if not os.access(path, os.X_OK):   # listing works without x, opening the entries does not
        raise PathError(flag, path, "cannot be read (Permission denied)")
    return path


def existing(path: str | Path, flag: str = "") -> Path:
    """A file or a directory (e.g. a shard tar or a run directory) that can be read."""
    path = Path(path)
    return existing_dir(path, flag) if path.is_dir() else existing_file(path, flag)


def _nearest_existing(path: Path) -> Path:
    p = path.absolute()
    while not p.exists() and p != p.parent:
        p = p.parent
    return p


def _writable_dir(d: Path, flag: str, path: Path) -> None:
    try:
        with tempfile.TemporaryFile(dir=d):
            pass
    except OSError as exc:
        where = "" if d == path.absolute() else f" (in {d})"
        raise PathError(flag, path, f"cannot be written{where} ({_why(exc)})") from None


def output_dir(path: str | Path, flag: str = "") -> Path:
    """A directory to write into: an existing writable one, or one that can be created.

    Nothing is created here: a bad argument must leave the disk as it was."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise PathError(flag, path, "is a file, expected a directory")
    base = _nearest_existing(path)
    if not base.is_dir():
        raise PathError(flag, path, f"{base} is a file, so no directory can be made there")
    _writable_dir(base, flag, path)
    return path


def output_file(path: str | Path, flag: str = "") -> Path:
    """A file to write: not a directory, and its (possibly not yet existing) folder is writable."""
    path = Path(path)
    if path.is_dir():
        raise PathError(flag, path, "is a directory, expected a file")
    if path.exists():
        try:
            with open(path, "ab"):
                pass
        except OSError as exc:
            raise PathError(flag, path, f"cannot be written ({_why(exc)})") from None
        return path
    base = _nearest_existing(path.parent)
    if not base.is_dir():
        raise PathError(flag, path, f"{base} is a file, so no directory can be made there")
    _writable_dir(base, flag, path)
    return path
