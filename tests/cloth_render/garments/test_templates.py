"""Every template, at the ends and the middle of its ranges, on an Anny body (no Blender)."""

import numpy as np
import pytest

from cloth_render.garments.body import BodySurface
from cloth_render.garments.flat import polygon_area, validate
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


def width_at(flat, panel_names, y):
    """Sum over panels of the outline's width at flat row y (cm)."""
    total = 0.0
    for p in flat.panels:
        if p.name in panel_names:
            o = p.outline()
            near = o[np.abs(o[:, 1] - y) < 3.0]
            total += np.ptp(near[:, 0]) if len(near) else 0.0
    return total


@pytest.mark.parametrize("gtype", sorted(TEMPLATES))
@pytest.mark.parametrize("where", [0.0, 0.5, 1.0])
def test_template_builds_sews_meshes_and_starts_outside_the_body(body, gtype, where):
    v, f, m, sl, surf = body
    t = TEMPLATES[gtype]
    params = {k: lo + where * (hi - lo) for k, (lo, hi) in t.PARAM_RANGES.items()}
    flat = t.build(f"{gtype}-test", params, m)
    validate(flat)  # every seam pairs edges of matching length
    assert flat.garment_type == gtype and t.ROLE in ("top", "bottom", "dress", "outer")
    # facings (lapels, collar) are narrow bands; every other panel is a real piece of cloth
    assert all(polygon_area(p.outline()) > (40 if p.facing else 100) for p in flat.panels)
    mesh = triangulate(flat, 2.5)
    assert len(mesh.seam_pairs) > 0 and 300 < len(mesh.flat_cm) < 6000
    x = place(mesh, flat, m, sl, surf)
    sd, _ = surf.signed_distance(x)
    assert sd.min() > 0.005  # pushed out towards half the 2 cm clearance: nothing starts inside
    # made to measure: the garment goes round the body with ease where it must
    names = {p.name for p in flat.panels}
    if {"front", "back"} <= names and t.ROLE != "bottom":
        chest_y = {p.name: p for p in flat.panels}["front"].edge("side_r").points[-1][1] - 2.0
        assert width_at(flat, {"front", "back"}, chest_y) > m.chest_cm
    if gtype in ("trousers", "shorts"):
        top = max(p.outline()[:, 1].max() for p in flat.panels)
        assert width_at(flat, names, top - 8.0) > m.waist_cm


def test_seams_join_the_right_panels():
    from cloth_render.avatars import default_body, get_model

    mdl = get_model()
    v = mdl.rest(default_body())
    m = measure_body(v, mdl.faces)
    t = TEMPLATES["tshirt"]
    flat = t.build("t", {k: (lo + hi) / 2 for k, (lo, hi) in t.PARAM_RANGES.items()}, m)
    pairs = {s.name: (s.a[0], s.b[0]) for s in flat.seams}
    assert pairs["side_left"] == ("front", "back") and pairs["armhole_left_front"] == ("front", "sleeve_l")
    assert pairs["underarm_right"] == ("sleeve_r", "sleeve_r")
