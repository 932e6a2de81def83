import numpy as np
import pytest

from cloth_render.avatars import PoseSpec, default_body, get_model, load_pose_library
from cloth_render.avatars.intersect import (
    DEFAULT_MAX_AREA_CM2,
    coarse_part,
    get_checker,
)


@pytest.fixture(scope="module")
def checker():
    return get_checker()


def test_coarse_parts():
    assert coarse_part("finger2-3.L") == "hand.L"
    assert coarse_part("lowerarm02.R") == "forearm.R"
    assert coarse_part("spine03") == "torso" and coarse_part("neck02") == "head"
    assert coarse_part("toe1-1.R") == "foot.R" and coarse_part("upperleg01.L") == "thigh.L"


def test_rest_pose_has_no_self_intersection(checker):
    r = checker.measure(get_model().rest(default_body()))
    assert r.area_cm2 == 0.0 and r.n_faces == 0 and r.passed()


def test_arm_through_torso_is_measured_and_named(checker):
    m = get_model()
    # Swinging the left arm 80 deg forward-across drives it through the chest.
    v = m.posed(default_body(), PoseSpec("bad", {"upperarm01.L": (0.0, 40.0, -80.0)}))
    r = checker.measure(v)
    assert not r.passed()
    worst = max(r.pairs_cm2, key=r.pairs_cm2.get)
    assert "torso" in worst and (".L" in worst)


def test_crossed_legs_are_measured(checker):
    m = get_model()
    v = m.posed(default_body(), PoseSpec("bad", {"upperleg01.L": (0.0, 15.0, 0.0), "upperleg01.R": (0.0, -15.0, 0.0)}))
    r = checker.measure(v)
    assert not r.passed() and any("thigh.L" in k and "thigh.R" in k for k in r.pairs_cm2)


def test_every_intersecting_face_is_counted_once_in_a_pair(checker):
    m = get_model()
    v = m.posed(default_body(), PoseSpec("bad", {"upperarm01.L": (0.0, 40.0, -80.0)}))
    r = checker.measure(v)
    assert r.n_faces > 10
    assert r.area_cm2 == pytest.approx(sum(r.pairs_cm2.values()), rel=1e-9)
    # A typical Anny face is ~0.1-1 cm^2: the area is in cm^2, not m^2.
    assert 0.05 < r.area_cm2 / r.n_faces < 2.0


def test_every_library_pose_builds_a_finite_intersection_free_mesh(checker):
    m = get_model()
    lib = load_pose_library()
    assert len(lib.poses) >= 20
    for pose in lib.poses:
        v = m.posed(default_body(), pose)
        assert v.shape == (m.n_vertices, 3) and np.all(np.isfinite(v)), pose.name
        assert v[:, 2].min() == pytest.approx(0.0, abs=1e-6), pose.name
        r = checker.measure(v)
        assert r.passed(DEFAULT_MAX_AREA_CM2), f"{pose.name}: {r.worst()}"


def test_every_library_pose_fits_drawn_bodies_after_repair():
    from cloth_render.avatars.fit import repair_pose
    from cloth_render.avatars.preview import preview_bodies
    lib = load_pose_library()
    for body in preview_bodies(seed=1, n=2):
        for pose in lib.poses:
            fit = repair_pose(body, pose, lib)
            assert fit.pose is not None and fit.report.passed(), f"{pose.name} on {body.phenotype}: {fit.report.worst()}"
