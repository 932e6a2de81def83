import numpy as np
import pytest

from cloth_render.garments.flat import (
    Edge,
    GarmentFlat,
    Panel,
    Placement,
    Seam,
    curve,
    polygon_area,
)
from cloth_render.garments.triangulate import triangulate, unique_edges

PL = Placement("torso", 0.0, 0.0, 0.0, "waist_z")


def test_rectangle_mesh_covers_the_panel_with_near_uniform_edges_and_metre_uvs():
    p = Panel("a", (Edge("bottom", ((0, 0), (50, 0))), Edge("right", ((50, 0), (50, 30))),
                    Edge("top", ((50, 30), (0, 30))), Edge("left", ((0, 30), (0, 0)))), PL)
    m = triangulate(GarmentFlat("g", "t", (p,), ()), h_cm=2.0)
    uv = m.uv
    assert uv.shape == (len(m.faces), 3, 2) and uv.dtype == np.float32
    # UVs are the flat in metres: a 50 x 30 cm panel spans 0.5 x 0.3 in UV
    np.testing.assert_allclose(uv.reshape(-1, 2).min(0), [0, 0], atol=1e-6)
    np.testing.assert_allclose(uv.reshape(-1, 2).max(0), [0.5, 0.3], atol=1e-6)
    # triangles tile the panel exactly (signed areas, all counter-clockwise)
    d1, d2 = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    area = 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    assert (area > 0).all()
    assert area.sum() == pytest.approx(0.15, rel=1e-6)
    _, lengths = m.edge_lengths_flat_m()
    assert np.median(lengths) == pytest.approx(0.02, rel=0.1)
    assert lengths.max() < 0.02 * 2.0 and lengths.min() > 0.02 * 0.4
    # boundary: 2 * (25 + 15) segments of 2 cm, every one a mesh edge
    e = unique_edges(m.faces)
    counts = np.zeros(len(e), int)
    for f in m.faces:
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            counts[np.searchsorted(e[:, 0] * 10**6 + e[:, 1], min(a, b) * 10**6 + max(a, b))] += 1
    assert (counts == 1).sum() == 80


def test_seam_sides_get_the_same_vertex_count_and_pair_in_order():
    a = Panel("a", (Edge("bottom", ((0, 0), (20, 0))), Edge("right", ((20, 0), (20, 40))),
                    Edge("top", ((20, 40), (0, 40))), Edge("left", ((0, 40), (0, 0)))), PL)
    # b's left edge is a curve 1 cm longer: the same number of segments anyway
    left = curve([(0, 40), (-1.5, 20), (0, 0)], 16)
    b = Panel("b", (Edge("bottom", ((0, 0), (20, 0))), Edge("right", ((20, 0), (20, 40))),
                    Edge("top", ((20, 40), (0, 40))), Edge("left", left)), PL)
    m = triangulate(GarmentFlat("g", "t", (a, b), (Seam("s", ("a", "right"), ("b", "left")),)), h_cm=2.5)
    pa, pb = m.seam_pairs[:, 0], m.seam_pairs[:, 1]
    assert len(m.seam_pairs) == 17  # 16 segments, 17 vertex pairs
    assert (m.vertex_panel[pa] == 0).all() and (m.vertex_panel[pb] == 1).all()
    # a.right runs upwards, b.left downwards: reversed pairing matches heights
    np.testing.assert_allclose(m.flat_cm[pa, 1], m.flat_cm[pb, 1], atol=1.0)
    assert polygon_area(b.outline()) > polygon_area(a.outline())
