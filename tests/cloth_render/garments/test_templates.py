"""Every template, at the ends and the middle of its ranges, on an Anny body (no Blender)."""

import numpy as np
import pytest

from cloth_render.garments.body import BodySurface
from cloth_render.garments.catalogue import ROLES
from cloth_render.garments.flat import polygon_area, validate
from cloth_render.garments.measure import Slicer, measure_body
from cloth_render.garments.placement import place
from cloth_render.garments.templates import TEMPLATES
from cloth_render.garments.triangulate import triangulate, unique_edges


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
    assert flat.garment_type == gtype and t.ROLE in ROLES
    # facings (lapels, collar) are narrow bands; every other panel is a real piece of cloth
    assert all(polygon_area(p.outline()) > (40 if p.facing else 100) for p in flat.panels)
    mesh = triangulate(flat, 2.5)
    smallest = 60 if t.ROLE == "scarf" else 300   # a snood (a scarf without ends) is ~100 vertices
    assert len(mesh.seam_pairs) > 0 and smallest < len(mesh.flat_cm) < 6000
    x = place(mesh, flat, m, sl, surf)
    sd, _ = surf.signed_distance(x)
    # pushed out towards half the 2 cm clearance: nothing starts inside (a snood's top edge starts
    # against the chin, pushed out to 4.9 mm, and drops from there)
    assert sd.min() > (0.004 if gtype == "scarf" else 0.005)
    # the start is the flat wrapped round the body, not torn: before the torso tube kept the
    # legs below the knee, the hems of ankle-length skirts started 10-27x stretched (p99 9-12)
    e = unique_edges(mesh.faces)
    ratio = np.linalg.norm(x[e[:, 0]] - x[e[:, 1]], axis=1) / (
        np.linalg.norm(mesh.flat_cm[e[:, 0]] - mesh.flat_cm[e[:, 1]], axis=1) / 100.0)
    assert np.percentile(ratio, 99) < 2.0
    # made to measure: the garment goes round the body with ease where it must
    names = {p.name for p in flat.panels}
    if {"front", "back"} <= names and t.ROLE not in ("bottom", "scarf"):
        chest_y = {p.name: p for p in flat.panels}["front"].edge("side_r").points[-1][1] - 2.0
        assert width_at(flat, {"front", "back"}, chest_y) > m.chest_cm
    if gtype in ("trousers", "shorts"):
        top = max(p.outline()[:, 1].max() for p in flat.panels)
        assert width_at(flat, names, top - 8.0) > m.waist_cm


def test_a_scarf_wraps_the_neck_loosely_and_its_ends_start_on_the_chest(body):
    from cloth_render.garments.templates import scarf

    v, f, m, sl, surf = body
    p = {"ease_cm": 30.0, "wrap_cm": 8.0, "width_cm": 15.0, "ends_cm": 40.0}
    flat = scarf.build("scarf-test", p, m)
    assert [q.name for q in flat.panels] == ["front", "back", "end_l", "end_r"]
    mesh = triangulate(flat, 2.5)
    x = place(mesh, flat, m, sl, surf, clearance=0.02)
    names = np.array(mesh.panel_names)[mesh.vertex_panel]
    wrap, ends = x[np.isin(names, ["front", "back"])], x[np.isin(names, ["end_l", "end_r"])]
    # the wrap: round the neck, from just above its base up by its height, nothing on the
    # shoulders (there its side seams started 14-22 cm open; an upright loop wider than the
    # shoulders stood on them as a chimney)
    assert m.neck_z < wrap[:, 2].min() and wrap[:, 2].max() < m.neck_z + (scarf.LIFT_CM + p["wrap_cm"] + 1) / 100
    seams = mesh.seam_pairs[np.isin(names[mesh.seam_pairs[:, 0]], ["front", "back"])
                            & np.isin(names[mesh.seam_pairs[:, 1]], ["front", "back"])]
    assert np.linalg.norm(x[seams[:, 0]] - x[seams[:, 1]], axis=1).max() < 0.02   # the sides start closed
    neck = v[np.abs(v[:, 2] - m.neck_z) < 0.01]
    centre = neck[:, :2].mean(axis=0)
    # above the neck's base it is a loop of its own length (neck girth + ease) round the neck
    r = np.hypot(*(wrap[:, :2] - centre).T)
    loop_r = (m.neck_cm + p["ease_cm"]) / 100 / (2 * np.pi)
    assert loop_r - 0.02 < np.median(r[wrap[:, 2] > m.neck_z + 0.02]) < loop_r + 0.02
    # the ends hang from the wrap's front edge down the chest, side by side in front
    assert ends[:, 2].max() < wrap[:, 2].min() + 0.01 and ends[:, 2].min() < m.neck_z - 0.3
    assert (ends[:, 1] < centre[1]).all() and np.abs(ends[:, 0]).max() < m.shoulder_half_width
    snood = scarf.build("snood-test", {**p, "ends_cm": scarf.MIN_END_CM - 1.0}, m)
    assert [q.name for q in snood.panels] == ["front", "back"]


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


@pytest.mark.parametrize("gtype", ["skirt", "maxi_skirt", "trousers", "jeans", "leggings", "shorts"])
def test_bottoms_have_a_waistband_under_the_waist_edge_and_nowhere_else(body, gtype):
    """Panel.bands: every mesh vertex within the band width of the waist edge, and no other,
    is on the stiffened band (weight 1); every panel has one, so the band runs all round."""
    from cloth_render.garments.triangulate import band_weights

    v, f, m, sl, surf = body
    t = TEMPLATES[gtype]
    flat = t.build("band-test", {k: 0.5 * (lo + hi) for k, (lo, hi) in t.PARAM_RANGES.items()}, m)
    mesh = triangulate(flat, 2.0)
    for pi, p in enumerate(flat.panels):
        assert p.bands and p.bands[0][0] == "waist"
        width = p.bands[0][1]
        pts, w = mesh.flat_cm[mesh.vertex_panel == pi], mesh.band[mesh.vertex_panel == pi]
        e = p.edge("waist").array()
        # distance of each point to the straight waist edge (a segment on every bottom)
        t = np.clip((pts - e[0]) @ (e[1] - e[0]) / np.sum((e[1] - e[0]) ** 2), 0.0, 1.0)
        d = np.linalg.norm(pts - (e[0] + t[:, None] * (e[1] - e[0])), axis=1)
        assert (w[d <= width - 0.01] == 1).all() and (w[d > width + 0.01] == 0).all()
        assert 0 < w.sum() < 0.5 * len(w)
        np.testing.assert_array_equal(w, band_weights(p, pts, "test"))


def test_long_dress_starts_high_enough_that_its_shoulders_are_not_sewn_through_the_body(monkeypatch):
    """On a deep torso the unlifted front and back start with their shoulder edges ~19 cm apart
    (the first sewing frame then pulls them through the shoulders); lifted, closer. A slim body
    (74 cm chest) is not lifted: its shoulders start close, and a lift would sew its sleeves
    higher up the arms."""
    from cloth_render.avatars import default_body, get_model
    from cloth_render.avatars.body import BodySpec
    from cloth_render.garments.templates import long_dress

    mdl = get_model()
    b = default_body()
    heavy = BodySpec({**b.phenotype, "weight": 0.8, "muscle": 0.8, "height": 0.9, "gender": 0.0},
                     b.skin_tone, b.skin_albedo)
    slim = BodySpec({**b.phenotype, "weight": 0.3, "muscle": 0.3, "height": 0.4, "gender": 1.0},
                    b.skin_tone, b.skin_albedo)
    params = {k: 0.5 * (lo + hi) for k, (lo, hi) in long_dress.PARAM_RANGES.items()}

    def shoulder_start_gap(body) -> float:
        v, f = mdl.rest(body), mdl.faces
        m, sl, surf = measure_body(v, f), Slicer(v, f), BodySurface(v, f)
        flat = long_dress.build("long_dress-test", params, m)
        mesh = triangulate(flat, 2.0)  # the paper config's cloth
        x = place(mesh, flat, m, sl, surf)
        ids = [i for i, n in enumerate(mesh.seam_names) if n.startswith("shoulder")]
        p = mesh.seam_pairs[np.isin(mesh.seam_id, ids)]
        return float(np.linalg.norm(x[p[:, 0]] - x[p[:, 1]], axis=1).max())

    lifted, slim_gap = shoulder_start_gap(heavy), shoulder_start_gap(slim)
    monkeypatch.setattr(long_dress, "LIFT_PER_CHEST_CM", 0.0)
    unlifted, slim_unlifted = shoulder_start_gap(heavy), shoulder_start_gap(slim)
    assert unlifted > 0.16 and lifted < unlifted - 0.03
    assert slim_gap == slim_unlifted
