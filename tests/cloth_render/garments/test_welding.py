import numpy as np
import pytest

from cloth_render.garments.welding import flat_edge_lengths, relax_rest, weld_map


def two_panels():
    """Two unit squares (2 triangles each) side by side in the flat, sewn along x = 1.

    Left square: 0 (0,0) 1 (1,0) 2 (1,1) 3 (0,1); right square: 4 (1,0) 5 (2,0) 6 (2,1) 7 (1,1),
    but its seam edge 4-7 is 1.1 long in the flat (within a seam tolerance).
    """
    rest = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                     [1, -0.05, 3], [2, 0, 3], [2, 1, 3], [1, 1.05, 3]], float)
    faces = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    pairs = np.array([[1, 4], [2, 7]])
    return rest, faces, pairs


def test_weld_map_merges_pairs_and_keeps_first_seen_order():
    rest, faces, pairs = two_panels()
    wm = weld_map(len(rest), faces, pairs)
    assert wm.n_welded == 6
    np.testing.assert_array_equal(wm.new_id, [0, 1, 2, 3, 1, 4, 5, 2])
    np.testing.assert_array_equal(wm.faces, [[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]])
    x = np.arange(24, dtype=float).reshape(8, 3)
    merged = wm.merge(x)
    np.testing.assert_allclose(merged[1], (x[1] + x[4]) / 2)
    np.testing.assert_allclose(merged[2], (x[2] + x[7]) / 2)
    np.testing.assert_allclose(wm.split(merged)[[1, 4]], [merged[1], merged[1]])
    # a chain of pairs (a corner where three panels meet) is one vertex
    assert weld_map(4, np.array([[0, 1, 2], [1, 2, 3]]), np.array([[0, 1], [1, 3]])).n_welded == 2


def test_flat_edge_lengths_average_the_two_sides_of_a_seam():
    rest, faces, pairs = two_panels()
    wm = weld_map(len(rest), faces, pairs)
    edges, lengths = flat_edge_lengths(wm, faces, rest)
    table = {tuple(e): length for e, length in zip(edges.tolist(), lengths)}
    assert len(table) == 9  # 5 + 5 edges, the seam edge counted once
    assert table[(1, 2)] == pytest.approx((1.0 + 1.1) / 2)
    assert table[(0, 2)] == pytest.approx(np.sqrt(2))
    assert table[(1, 4)] == pytest.approx(np.hypot(1.0, 0.05))  # right panel 4-5, welded 1-4


def test_relax_rest_restores_flat_lengths():
    rest, faces, pairs = two_panels()
    wm = weld_map(len(rest), faces, pairs)
    edges, lengths = flat_edge_lengths(wm, faces, rest)
    # the welded strip, stretched 1.3x along x and lifted out of plane
    flat = np.array([[0, 0, 0], [1, 0, 0], [1, 1.05, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0]], float)
    start = flat * [1.3, 1.0, 1.0] + [0, 0, 0.1]
    out = relax_rest(start, edges, lengths, iterations=300)
    got = np.linalg.norm(out[edges[:, 0]] - out[edges[:, 1]], axis=1)
    np.testing.assert_allclose(got, lengths, rtol=0.03)
    before = np.linalg.norm(start[edges[:, 0]] - start[edges[:, 1]], axis=1)
    assert np.abs(before / lengths - 1).max() > 0.25


def test_stretch_only_relaxation_shortens_long_edges_and_keeps_short_ones():
    # a chain of three edges of rest length 1: one stretched to 1.6, one folded to 0.5
    x = np.array([[0, 0, 0], [1.6, 0, 0], [2.1, 0, 0], [3.1, 0, 0]], float)
    edges = np.array([[0, 1], [1, 2], [2, 3]])
    out = relax_rest(x, edges, np.ones(3), iterations=200, stretch_only=True)
    got = np.linalg.norm(out[edges[:, 1]] - out[edges[:, 0]], axis=1)
    assert got[0] == pytest.approx(1.0, abs=0.02)
    np.testing.assert_allclose(out[2:], x[2:])  # the folded edge pushes nothing apart
    assert got[1] < 1.0
    both = relax_rest(x, edges, np.ones(3), iterations=200)
    np.testing.assert_allclose(np.linalg.norm(both[edges[:, 1]] - both[edges[:, 0]], axis=1), 1.0, atol=0.02)
