"""Where thread goes (scene/stitching.py): distances on the flats to seams and open edges."""

import numpy as np

from cloth_render.scene.stitching import FAR, classify, distances


def two_panels(n=9, size=4.0, shift_right=10.0):
    """A size x size sheet welded at x = 0 from two panels; the right panel's UVs are shifted
    by shift_right in u (0 = both flats meet with equal coordinates, like mirrored legs)."""
    xs = np.linspace(-size / 2, size / 2, n)
    x, y = np.meshgrid(xs, xs)
    v = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], 1)
    f = []
    for i in range(n - 1):
        for j in range(n - 1):
            a, b, c, d = i * n + j, i * n + j + 1, (i + 1) * n + j + 1, (i + 1) * n + j
            f += [[a, b, c], [a, c, d]]
    f = np.array(f)
    uv = v[f][..., :2].copy()
    right = v[f][:, :, 0].mean(1) > 0
    uv[right, :, 0] += shift_right
    return v, f, uv, right.astype(np.int32)


def test_a_sheet_of_two_panels_has_its_seam_down_the_middle_and_hems_round_the_outside():
    v, f, uv, panel = two_panels()
    open_edge, seam, found = classify(f, uv)
    assert len(np.unique(found)) == 2 and (found == panel).all() or (found == 1 - panel).all()
    assert open_edge.sum() == 4 * 8 and seam.sum() == 2 * 8      # 8 edges a side; a seam has two sides
    d = distances(f, uv)
    corner = v[f]                                                  # (M, 3, 3) positions of every corner
    np.testing.assert_allclose(d[..., 0], np.abs(corner[..., 0]), atol=1e-6)
    np.testing.assert_allclose(d[..., 1], 2.0 - np.abs(corner[..., :2]).max(-1), atol=1e-6)


def test_panels_whose_flats_touch_with_equal_coordinates_need_the_face_panels():
    v, f, uv, panel = two_panels(shift_right=0.0)
    assert (distances(f, uv)[..., 0] == FAR).all()                 # one seamless chart: no seam seen
    d = distances(f, uv, panel)
    np.testing.assert_allclose(d[..., 0], np.abs(v[f][..., 0]), atol=1e-6)


def test_a_welded_tshirt_has_thread_distance_zero_on_every_sewn_and_every_open_vertex():
    from cloth_render.avatars import default_body, get_model
    from cloth_render.garments.measure import measure_body
    from cloth_render.garments.templates import TEMPLATES
    from cloth_render.garments.triangulate import triangulate
    from cloth_render.garments.welding import weld_map
    from cloth_render.scene.shell import boundary_edges

    mdl = get_model()
    m = measure_body(mdl.rest(default_body()), mdl.faces)
    t = TEMPLATES["tshirt"]
    flat = t.build("tshirt-test", {k: (lo + hi) / 2 for k, (lo, hi) in t.PARAM_RANGES.items()}, m)
    mesh = triangulate(flat, 2.0)
    wm = weld_map(len(mesh.flat_cm), mesh.faces, mesh.seam_pairs)
    d = distances(wm.faces, mesh.uv, mesh.face_panel)
    sewn = np.unique(wm.new_id[mesh.seam_pairs.ravel()])
    at_sewn = np.isin(wm.faces, sewn)
    assert at_sewn.sum() > 100 and d[..., 0][at_sewn].max() < 1e-6
    edges, _ = boundary_edges(wm.faces)
    at_open = np.isin(wm.faces, np.unique(edges))
    assert at_open.sum() > 100 and d[..., 1][at_open].max() < 1e-6
    # elsewhere the distances are positive and no farther than half a panel's width
    inner = ~at_sewn & ~at_open
    assert d[..., 0][inner].min() > 0.005 and d[..., 0].max() < 0.4


def test_detail_lines_are_stitched_like_seams_on_their_own_panel_only():
    v, f, uv, panel = two_panels()
    # a vertical line at x = -1 on the left panel (panel 0): its flat coordinates are its own
    details = np.array([[0, -1.0, -2.0, -1.0, 2.0]], np.float32)
    d = distances(f, uv, panel, details)
    x = v[f][..., 0]
    left = panel == 0
    np.testing.assert_allclose(d[left][..., 0], np.minimum(np.abs(x[left]), np.abs(x[left] + 1.0)), atol=1e-6)
    np.testing.assert_allclose(d[~left][..., 0], np.abs(x[~left]), atol=1e-6)
