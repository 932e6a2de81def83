import numpy as np
import pytest
import trimesh

from cloth_render.garments.gates import GateThresholds, measure, weld


@pytest.fixture(scope="module")
def ball():
    s = trimesh.creation.icosphere(4, 0.3)
    return np.asarray(s.vertices), np.asarray(s.faces)


def grid(n=11, size=0.4, z=0.5):
    xs, ys = np.meshgrid(np.linspace(-size / 2, size / 2, n), np.linspace(-size / 2, size / 2, n))
    v = np.stack([xs.ravel(), ys.ravel(), np.full(n * n, z)], 1)
    i = np.arange(n * n).reshape(n, n)
    f = np.concatenate([np.stack([i[:-1, :-1], i[:-1, 1:], i[1:, 1:]], -1).reshape(-1, 3),
                        np.stack([i[:-1, :-1], i[1:, 1:], i[1:, :-1]], -1).reshape(-1, 3)])
    return v, f


def test_clean_cloth_passes(ball):
    v, f = grid()
    g = measure(v, f, v, np.zeros((0, 2), int), *ball, GateThresholds())
    assert g.passed and g.inside_fraction == 0 and g.max_seam_gap_m == 0
    assert g.stretch_p99 == pytest.approx(1.0)


def test_each_gate_measures_what_it_says(ball):
    v, f = grid()
    th = GateThresholds()
    # a uniformly 1.5x stretched cloth: every edge ratio is 1.5
    g = measure(v * [1.5, 1.5, 1.0], f, v, np.zeros((0, 2), int), *ball, th)
    assert g.stretch_p99 == pytest.approx(1.5) and not g.passed and "stretch p99 1.50" in g.reason
    # 2 of 121 vertices sunk to the sphere's centre: inside fraction 2/121
    sunk = v.copy()
    sunk[[3, 70]] = 0.0
    g = measure(sunk, f, v, np.zeros((0, 2), int), *ball, th)
    assert g.inside_fraction == pytest.approx(2 / 121) and "inside the body" in g.reason
    # a sewn pair one grid step (4 cm) apart
    g = measure(v, f, v, np.array([[0, 1]]), *ball, th)
    assert g.max_seam_gap_m == pytest.approx(0.04)  # grid spacing 4 cm
    assert "seam gap 4.0 cm" in g.reason
    bad = v.copy()
    bad[5] = np.nan
    assert not measure(bad, f, v, np.zeros((0, 2), int), *ball, th).finite
    far = v.copy()
    far[5] = [0, 0, 40.0]
    g = measure(far, f, v, np.zeros((0, 2), int), *ball, th)
    assert not g.passed and "explosion" in g.reason


def test_weld_merges_sewn_vertices_at_their_mean():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1.02, 0, 0], [2, 0, 0], [1, 1, 0]], float)
    f = np.array([[0, 1, 2], [3, 4, 5]])
    wv, wf, ids = weld(v, f, np.array([[1, 3]]))
    assert len(wv) == 5 and ids[1] == ids[3]
    np.testing.assert_allclose(wv[ids[1]], [1.01, 0, 0])
    assert wf[0, 1] == wf[1, 0]


def test_band_gate_measures_the_drop_down_the_body_and_follows_the_body(ball):
    """A band placed round the ball's equator: one garment's band sinks 12 cm relative to the
    ball (the gate's drop), the other stays; moving the whole ball with the cloth is no drop."""
    body, body_faces = ball
    v, f = grid(z=0.0)
    th = GateThresholds()
    band = np.zeros(len(v), int)
    band[:11], band[11:22] = 1, 2            # two garments' bands: the first two grid rows
    moved = v.copy()
    moved[:11, 2] -= 0.12
    g = measure(moved, f, v, np.zeros((0, 2), int), body, body_faces, GateThresholds(max_stretch_p99=10.0),
                band=band, start=v, rest_body=body)
    assert g.band_slide_m == pytest.approx(0.12) and "waistband slid 12.0 cm" in g.reason and not g.passed
    lifted = body + [0.0, 0.0, 0.3]          # the body rises (a pose) and the cloth goes with it
    g = measure(v + [0.0, 0.0, 0.3], f, v, np.zeros((0, 2), int), lifted, body_faces, th,
                band=band, start=v, rest_body=body)
    assert g.band_slide_m == pytest.approx(0.0, abs=1e-9) and "waistband" not in g.reason
