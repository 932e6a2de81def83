"""Each garment type added for the real photos' wardrobe drapes and passes its gates (Blender).

Mid-range models on the default body taking a step, at the smoke pipeline's drape settings:
the unrelaxed gates (nothing inside the body, seams closed, stretch p99 <= 1.3) must hold,
and the drape records the garment's measured fit. Rates over random bodies, poses and
models at the paper config are `garments rates` (docs/garments.md).
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("bpy")

from cloth_render import config  # noqa: E402
from cloth_render.garments.drape import drape  # noqa: E402
from cloth_render.garments.fabrics import load_fabrics  # noqa: E402
from cloth_render.garments.spec import GarmentSpec, OutfitSpec  # noqa: E402
from cloth_render.garments.templates import TEMPLATES  # noqa: E402

pytestmark = [pytest.mark.blender, pytest.mark.slow]
ROOT = Path(__file__).resolve().parents[3]
NEW_TYPES = ("tank", "blazer", "coat", "cardigan", "long_dress", "maxi_skirt", "jeans", "leggings", "hoodie")


@pytest.fixture(scope="module")
def body():
    from cloth_render.avatars import default_body, get_model

    m = get_model()
    return m.transition(default_body(), {"upperleg01.L": (-20.0, 0.0, 0.0)}, 4), m.faces


@pytest.mark.parametrize("gtype", NEW_TYPES)
def test_new_type_drapes_through_its_gates_at_smoke_settings(body, gtype, tmp_path):
    frames, faces = body
    t = TEMPLATES[gtype]
    params = {k: 0.5 * (lo + hi) for k, (lo, hi) in t.PARAM_RANGES.items()}
    fabric = load_fabrics()[t.FABRICS[0]]
    spec = GarmentSpec(f"{gtype}-mid", gtype, params, fabric.name, 0, 1,
                       {k: v for k, v in fabric.to_dict().items() if k != "name"})
    s = replace(config.load(ROOT / "pipelines/smoke.yaml").drape, cache_dir=tmp_path)
    r = drape(OutfitSpec((spec,)), frames, faces, s, seed=1)
    assert r.gates.passed, r.gates.reason
    g = r.garments[0]
    assert np.isfinite(g.vertices).all() and g.fit["class"] in ("fitted", "regular", "loose")
    assert g.fit["at"] == ("hip" if t.ROLE == "bottom" else "chest")
