"""Under CI=true a skip for a missing declared dependency (bpy, pyoidn, ray, playwright, chromium)
fails naming it; GPU-only, tmpfs and undeclared-module skips stay skips; without CI all skip.

The dependencies are installed here, so each test hides its own (None in sys.modules makes the
import fail, as an absent package does); pytest runs in a subprocess on the planted tests."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from tests.helpers import ci_skips

ROOT = Path(__file__).resolve().parents[1]

PLANTED = '''
import sys
import pytest


@pytest.fixture
def blender():
    sys.modules["bpy"] = None
    try:
        return pytest.importorskip("bpy")
    finally:
        del sys.modules["bpy"]


def test_ray_missing(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)
    pytest.importorskip("ray")


def test_bpy_missing_in_a_fixture(blender):
    pass


def test_playwright_missing(monkeypatch):
    monkeypatch.setitem(sys.modules, "playwright", None)
    pytest.importorskip("playwright.sync_api")


def test_chromium_missing(monkeypatch):
    from tests.helpers.browser import launch
    monkeypatch.setenv("CHROMIUM", "/nonexistent/chromium")
    launch(None)


def test_gpu_only():
    pytest.skip("this machine has a GPU: the error path cannot be reached")


def test_tmpfs():
    pytest.skip("cannot mount a tmpfs here (mount: permission denied); needs root")


def test_undeclared_module():
    pytest.importorskip("no_such_module_anywhere")
'''
MODULE_LEVEL = '''
import sys
import pytest

sys.modules["pyoidn"] = None
pytest.importorskip("pyoidn")


def test_denoise():
    pass
'''
EXPECTED_CI = {"test_ray_missing": "ray", "test_bpy_missing_in_a_fixture": "bpy",
               "test_playwright_missing": "playwright", "test_chromium_missing": "chromium"}
STAY_SKIPPED = {"test_gpu_only", "test_tmpfs", "test_undeclared_module"}


def run_planted(tmp_path: Path, ci: str | None) -> tuple[dict, subprocess.CompletedProcess]:
    (tmp_path / "test_planted.py").write_text(PLANTED)
    (tmp_path / "test_module_skip.py").write_text(MODULE_LEVEL)
    env = {k: v for k, v in os.environ.items() if k not in ("CI", "CHROMIUM")}
    env["PYTHONPATH"] = str(ROOT)
    if ci is not None:
        env["CI"] = ci
    xml = tmp_path / "junit.xml"
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider", "-p",
                        "tests.helpers.ci_skips", "--rootdir", str(tmp_path), "-c", os.devnull,
                        "--continue-on-collection-errors", f"--junitxml={xml}", str(tmp_path)],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=120)
    results = {}
    for case in ET.parse(xml).getroot().iter("testcase"):
        kids = {c.tag: c for c in case}
        outcome = next((t for t in ("failure", "error", "skipped") if t in kids), "passed")
        results[case.get("name") or case.get("classname")] = (outcome, (kids.get(outcome, case).get("message") or ""))
    return results, r


def test_under_ci_a_missing_declared_dependency_fails_naming_it(tmp_path):
    results, r = run_planted(tmp_path, "true")
    assert r.returncode == 1, r.stdout + r.stderr
    for name, piece in EXPECTED_CI.items():
        outcome, message = results[name]
        assert outcome in ("failure", "error"), (name, outcome, message)
        assert f"a declared dependency is missing: {piece} " in message, message
    for name in STAY_SKIPPED:
        assert results[name][0] == "skipped", (name, results[name])
    assert "a declared dependency is missing: pyoidn (pyproject.toml: 'pyoidn>=2.5')" in r.stdout
    assert "error" in r.stdout.splitlines()[-1]                     # the module-level skip: a collection error
    assert len(results) == len(EXPECTED_CI) + len(STAY_SKIPPED) + 1, results


@pytest.mark.parametrize("ci", [None, "", "false"])
def test_without_ci_every_one_of_them_skips(tmp_path, ci):
    results, r = run_planted(tmp_path, ci)
    assert r.returncode == 0, r.stdout + r.stderr
    assert set(results) >= set(EXPECTED_CI) | STAY_SKIPPED
    assert {k: v[0] for k, v in results.items()} == {k: "skipped" for k in results}
    assert "1 skipped" not in r.stdout and f"{len(EXPECTED_CI) + len(STAY_SKIPPED) + 1} skipped" in r.stdout


def test_declared_names_come_from_pyproject():
    names = ci_skips.declared()
    assert {"bpy", "pyoidn", "ray", "playwright", "torch", "cv2", "PIL", "yaml", "importlinter"} <= set(names)
    assert ci_skips.missing_piece("could not import 'bpy': No module named 'bpy'").startswith("bpy ")
    assert ci_skips.missing_piece("could not import 'playwright.sync_api': x").startswith("playwright ")
    assert ci_skips.missing_piece("this machine has a GPU") is None


def test_ci_run_sets_ci_true():
    text = (ROOT / ".ci/run").read_text()
    assert "export CI=true" in text
    assert text.index("export CI=true") < text.index("scripts/test.sh")
