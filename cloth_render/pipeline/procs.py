"""Process helpers shared by the pool's workers and the drape side process."""

import os
from pathlib import Path


def quiet(log_path: Path) -> None:
    """Send this process's C-level stdout/stderr (Blender, warp) to a log file, not the terminal."""
    log = open(log_path, "ab", buffering=0)
    os.dup2(log.fileno(), 1)
    os.dup2(log.fileno(), 2)
