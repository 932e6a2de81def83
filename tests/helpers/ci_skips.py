"""Under CI (CI=true, set by .ci/run) a skip caused by a missing declared dependency is a failure.

The project declares bpy, pyoidn, ray, playwright, torch, ... in pyproject.toml and scripts/setup.sh
installs Debian's chromium, so in CI a missing one is a broken install, not a reason to skip: the
test fails with a message naming the missing piece. Every other skip (a GPU present where a test
needs none, no tmpfs without root, ...) stays a skip. On a developer's machine nothing changes.

Loaded from tests/conftest.py (`pytest_plugins`); the hooks rewrite the skipped reports of the
setup, call and collection phases (a module-level importorskip skips at collection).
"""

from __future__ import annotations

import os
import re
import tomllib
from functools import lru_cache
from pathlib import Path

import pytest

PYPROJECT = Path(__file__).resolve().parents[2] / "pyproject.toml"
# distribution name -> the module a test imports, where they differ
IMPORT_NAMES = {"opencv-python-headless": "cv2", "pillow": "PIL", "pyyaml": "yaml", "import-linter": "importlinter",
                "pytest-timeout": "pytest_timeout"}
# Declared outside pyproject: installed by scripts/setup.sh. Matched in the skip reason.
SYSTEM = {"chromium": re.compile(r"\bno chromium\b", re.I)}
IMPORT_SKIP = re.compile(r"could not import '([\w.]+)'")


def in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")


@lru_cache(maxsize=1)
def declared() -> dict[str, str]:
    """{import name: the requirement as pyproject declares it} over dependencies and every extra."""
    project = tomllib.loads(PYPROJECT.read_text())["project"]
    reqs = list(project.get("dependencies", []))
    for extra in project.get("optional-dependencies", {}).values():
        reqs += extra
    out = {}
    for req in reqs:
        dist = re.split(r"[\s<>=!~;\[]", req, maxsplit=1)[0]
        out[IMPORT_NAMES.get(dist.lower(), dist.replace("-", "_"))] = req
    return out


def missing_piece(reason: str) -> str | None:
    """What a skip reason says is missing, if the project declares it; None for any other skip."""
    m = IMPORT_SKIP.search(reason)
    if m:
        root = m.group(1).split(".")[0]
        req = declared().get(root)
        return f"{root} (pyproject.toml: {req!r})" if req else None
    for name, pattern in SYSTEM.items():
        if pattern.search(reason):
            return f"{name} (installed by scripts/setup.sh)"
    return None


def _reason(longrepr) -> str:
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2])
    return str(longrepr)


def _fail_if_declared(rep) -> None:
    if not (rep.skipped and in_ci()) or hasattr(rep, "wasxfail"):
        return
    reason = _reason(rep.longrepr)
    piece = missing_piece(reason)
    if piece:
        rep.outcome = "failed"
        rep.longrepr = (f"CI=true: a declared dependency is missing: {piece}; the test would have been "
                        f"skipped ({reason.removeprefix('Skipped: ')})")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    _fail_if_declared(outcome.get_result())


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    _fail_if_declared(outcome.get_result())
