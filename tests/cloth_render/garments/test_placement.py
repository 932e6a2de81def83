"""Start placement (placement.py) on an Anny body, no Blender."""

import numpy as np
import pytest

from cloth_render.garments.body import BodySurface
from cloth_render.garments.measure import Slicer, measure_body
from cloth_render.garments.placement import place
from cloth_render.garments.templates import TEMPLATES
from cloth_render.garments.triangulate import triangulate


@pytest.fixture(scope="module")
def body():
    from cloth_render.avatars import default_body, get_model

    mdl = get_model()
    v = mdl.rest(default_body())
    return v, mdl.faces, measure_body(v, mdl.faces), Slicer(v, mdl.faces), BodySurface(v, mdl.faces)


def hem_end_gap(body, garment_type: str, seam: str, close_limbs: bool) -> tuple[float, float]:
    """Start gap (m) of the seam's pair at the hem (flat y = 0), and the body's signed distance
    (m) of the closest start vertex of the garment."""
    v, f, m, sl, surf = body
    t = TEMPLATES[garment_type]
    params = {k: lo for k, (lo, hi) in t.PARAM_RANGES.items()}   # the tightest cuff / hem
    flat = t.build(f"{garment_type}-test", params, m)
    mesh = triangulate(flat, 2.0)
    x = place(mesh, flat, m, sl, surf, close_limbs=close_limbs)
    ids = [i for i, n in enumerate(mesh.seam_names) if n == seam]
    pairs = mesh.seam_pairs[np.isin(mesh.seam_id, ids)]
    a, b = pairs[np.argmin(mesh.flat_cm[pairs[:, 0], 1])]
    return float(np.linalg.norm(x[a] - x[b])), float(surf.signed_distance(x)[0].min())


@pytest.mark.parametrize("garment_type", ["long_dress", "shirt", "sweater"])
def test_close_limbs_starts_a_narrow_cuff_wrapped_closed_round_the_arm_and_outside_it(body, garment_type):
    """A cuff narrower than the tube round the forearm starts with its corners 6-11 cm apart
    (the sewing springs then close the underarm seam from the top down, its cuff end last);
    with close_limbs (the drape's last retry) it starts at most half as open, still
    outside the arm."""
    closed, clearance = hem_end_gap(body, garment_type, "underarm_left", close_limbs=True)
    before, _ = hem_end_gap(body, garment_type, "underarm_left", close_limbs=False)
    assert before > 0.05 and closed < 0.5 * before
    assert clearance > 0.0
