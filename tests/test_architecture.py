"""The architecture contracts (.importlinter, docs/CONTRACTS.md "Architecture") hold, and would
catch a violation; no module reaches into another's private names; package roots stay small."""

import ast
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("cloth_render", "train")
LINT = [sys.executable, "-c", "import sys; from importlinter.cli import lint_imports_command as c; "
        "sys.exit(c(sys.argv[1:]))", "--no-logo", "--no-cache"]


def lint(cwd: Path) -> subprocess.CompletedProcess:
    # The copy under test is found first: cwd leads sys.path for `python -c`.
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": str(cwd), "PYTHONSAFEPATH": ""}
    return subprocess.run(LINT, cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


def test_contracts_hold():
    r = lint(ROOT)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "6 kept, 0 broken" in r.stdout


@pytest.mark.parametrize("target, line, contract", [
    ("cloth_render/sample/camera.py", "import bpy", "bpy and mathutils are imported only inside cloth_render.blender"),
    ("cloth_render/sample/camera.py", "from cloth_render.blender import cloth",
     "the sampling layer imports no Blender code"),
    ("train/evaluation/metric.py", "import torch", "train.evaluation imports no torch"),
    ("cloth_render/dataset/exr.py", "import train.fit", "cloth_render never imports train"),
    ("cloth_render/dataset/passes.py", "from cloth_render.dataset import shards", "no import cycles"),
])
def test_a_planted_violation_breaks_its_contract(tmp_path, target, line, contract):
    for p in PACKAGES:
        shutil.copytree(ROOT / p, tmp_path / p, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / ".importlinter", tmp_path / ".importlinter")
    f = tmp_path / target
    f.write_text(f.read_text() + f"\n{line}  # planted by the test\n")
    r = lint(tmp_path)
    assert r.returncode == 1, r.stdout + r.stderr
    broken = r.stdout.split("Broken contracts")[-1]
    assert contract in broken, r.stdout


def _project_modules() -> dict[str, Path]:
    out = {}
    for p in PACKAGES:
        for f in (ROOT / p).rglob("*.py"):
            parts = list(f.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join(parts)] = f
    return out


def test_no_module_imports_another_modules_private_name():
    modules = _project_modules()
    files = list(modules.values()) + list((ROOT / "tests").rglob("*.py")) + list((ROOT / "benchmarks").glob("*.py"))
    offences = []
    for f in files:
        tree = ast.parse(f.read_text())
        aliases = {}   # local name -> project module, for `mod._name` attribute access
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] in PACKAGES:
                for a in node.names:
                    if a.name.startswith("_") and not a.name.startswith("__"):
                        offences.append(f"{f.relative_to(ROOT)}:{node.lineno}: from {node.module} import {a.name}")
                    if f"{node.module}.{a.name}" in modules:
                        aliases[a.asname or a.name] = f"{node.module}.{a.name}"
            elif isinstance(node, ast.Import):
                for a in node.names:
                    if a.name in modules and a.asname:
                        aliases[a.asname] = a.name
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
                    and node.attr.startswith("_") and not node.attr.startswith("__")):
                offences.append(f"{f.relative_to(ROOT)}:{node.lineno}: {node.value.id}.{node.attr}")
    assert not offences, "private names used across modules:\n" + "\n".join(offences)


@pytest.mark.parametrize("package", PACKAGES)
def test_package_root_holds_entry_points_and_little_else(package):
    modules = sorted(p.name for p in (ROOT / package).glob("*.py"))
    assert len(modules) <= 10, modules


def test_evaluation_imports_no_torch_at_run_time():
    names = [m for m in _project_modules() if m.startswith("train.evaluation")]
    code = ("import importlib, sys\n" + "".join(f"importlib.import_module({m!r})\n" for m in names)
            + "print('torch' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "False"
