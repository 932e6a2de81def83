"""Headless Chromium (Debian's /usr/bin/chromium, installed by scripts/setup.sh) driven by Playwright.

Playwright's own browser download cannot be used here (no internet beyond package registries), so
the system Chromium is launched; as root it needs --no-sandbox. Without it the browser tests are
skipped on a developer's machine and fail in CI (CI=true), where setup.sh must have installed it.
"""

from __future__ import annotations

import os
import shutil

import pytest

CHROMIUM_ARGS = ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]


def chromium_path() -> str | None:
    for p in (os.environ.get("CHROMIUM"), "/usr/bin/chromium", shutil.which("chromium"),
              shutil.which("chromium-browser")):
        if p and os.path.exists(p):
            return p
    return None


def launch(playwright):
    path = chromium_path()
    if path is None:
        msg = "no chromium (scripts/setup.sh installs Debian's package; or set CHROMIUM=/path/to/chromium)"
        if os.environ.get("CI"):
            pytest.fail(msg)
        pytest.skip(msg)
    return playwright.chromium.launch(executable_path=path, args=CHROMIUM_ARGS)
