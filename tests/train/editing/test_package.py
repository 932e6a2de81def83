import subprocess
import sys
from pathlib import Path

import numpy as np

import train.editing as api
from cloth_render.dataset.passes import Pass
from tests.helpers.editing_fixture import LIGHT, passes, sphere

ROOT = Path(__file__).resolve().parents[3]


def test_editing_imports_no_torch_and_no_blender():
    mods = sorted(p.stem for p in (ROOT / "train" / "editing").glob("*.py") if p.stem != "__init__")
    code = ("import importlib, sys\n" + "".join(f"importlib.import_module('train.editing.{m}')\n" for m in mods)
            + "print('torch' in sys.modules, 'bpy' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=120,
                       check=False)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["False", "False"]


def test_the_documented_api_round_trip():
    p = passes()
    n, ball, _ = sphere()
    image, R, S = p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING]
    coeffs = api.fit_sh(S, n, ball)
    np.testing.assert_allclose(api.shade(n, coeffs)[ball], api.shade(n, LIGHT)[ball], atol=2e-3)
    est = api.Estimate(n, coeffs, 0.0)
    same = api.relight(image, R, S, ball, coeffs, est)
    np.testing.assert_allclose(same.image[ball], image[ball], atol=2e-3)
    left = api.relight(image, R, S, ball, "left", est)
    assert left.image[ball & (n[..., 0] < -0.5)].mean() > left.image[ball & (n[..., 0] > 0.5)].mean()
    red = api.recolour(image, R, S, ball, (0.5, 0.0, 0.0))
    np.testing.assert_allclose(red[ball][:, 1:], 0.0, atol=1e-7)
