import numpy as np
import pytest
import trimesh

from cloth_render.garments.measure import Slicer, girth_cm, limb_section, measure_body


def test_slicer_cuts_exact_contours_and_splits_parts():
    a = trimesh.creation.cylinder(radius=0.1, height=1.0, sections=64)
    b = a.copy()
    b.apply_translation([0.5, 0, 0])
    both = trimesh.util.concatenate([a, b])
    sl = Slicer(np.asarray(both.vertices), np.asarray(both.faces))
    parts = sl.parts(0.1)
    assert len(parts) == 2
    # a tape round a 64-gon of circumradius 10 cm
    assert girth_cm(sl.part_at(0.1, 0.0)) == pytest.approx(64 * 2 * 10 * np.sin(np.pi / 64), rel=1e-6)
    assert sl.part_at(0.1, 0.5)[:, 0].mean() == pytest.approx(0.5, abs=1e-6)
    assert len(sl.part_at(0.1, 0.3)) == 0  # between the two
    # a tilted cut through one cylinder is an ellipse with minor radius 10 cm
    _, plane = limb_section(sl, np.array([0.0, 0, 0]), np.array([0.0, 0.0, 1.0]))
    assert np.abs(plane).max() == pytest.approx(0.1, rel=1e-3)


@pytest.fixture(scope="module")
def anny_rest():
    from cloth_render.avatars import default_body, get_model

    m = get_model()
    return m.rest(default_body()), m.faces


def test_anny_measurements_are_anthropometrically_plausible(anny_rest):
    v, f = anny_rest
    m = measure_body(v, f)
    h = m.height
    assert 1.4 < h < 2.1
    # landmark order from the floor up
    assert 0 < m.ankle_z < m.knee_z < m.crotch_z < m.hip_z < m.waist_z < m.chest_z < m.armpit_z < m.shoulder_z
    assert 0.40 < m.crotch_z / h < 0.52 and 0.78 < m.shoulder_z / h < 0.88
    assert 60 < m.waist_cm < m.hip_cm < 130 and 70 < m.chest_cm < 130
    assert 30 < m.neck_cm < 50 and 20 < m.upper_arm_cm < 40 and 12 < m.wrist_cm < m.upper_arm_cm
    assert m.upper_arm_cm < m.arm_root_cm < 55  # the deltoid is the arm's widest part
    assert m.thigh_cm > m.knee_cm > m.ankle_cm
    # left arm on +X, mirrored on -X, pointing down and out in the A-pose
    for arm, sign in ((m.arm_l, 1), (m.arm_r, -1)):
        top, bot = np.array(arm.top), np.array(arm.bottom)
        assert sign * bot[0] > sign * top[0] > 0 and bot[2] < top[2]
        assert 0.4 < arm.length() / h * 1.7 < 0.75
    assert m.leg_l.top[0] > 0 > m.leg_r.top[0]
