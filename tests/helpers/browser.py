"""Headless Chromium (Debian's /usr/bin/chromium, installed by scripts/setup.sh) driven by Playwright.

Playwright's own browser download cannot be used here (no internet beyond package registries), so
the system Chromium is launched; as root it needs --no-sandbox. Without it the browser tests are
skipped on a developer's machine and fail in CI (CI=true, tests/helpers/ci_skips.py), where setup.sh
must have installed it. CHROMIUM, when set, is the only place looked at (as in setup.sh).
"""

from __future__ import annotations

import os
import shutil

import pytest

CHROMIUM_ARGS = ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]


def chromium_path() -> str | None:
    if os.environ.get("CHROMIUM"):
        return os.environ["CHROMIUM"] if os.path.exists(os.environ["CHROMIUM"]) else None
    for p in ("/usr/bin/chromium", shutil.which("chromium"), shutil.which("chromium-browser")):
        if p and os.path.exists(p):
            return p
    return None


def launch(playwright):
    path = chromium_path()
    if path is None:
        where = f"CHROMIUM={os.environ['CHROMIUM']} does not exist" if os.environ.get("CHROMIUM") else "none found"
        pytest.skip(f"no chromium ({where}; scripts/setup.sh installs Debian's package, or set "
                    "CHROMIUM=/path/to/chromium)")
    return playwright.chromium.launch(executable_path=path, args=CHROMIUM_ARGS)
