import numpy as np
import pytest

from cloth_render.avatars import (
    BodySpec,
    PoseLibrary,
    PoseSpec,
    default_body,
    get_model,
    load_pose_library,
)
from cloth_render.avatars.fit import (
    MIN_REPAIR_SCALE,
    chain_bones,
    draw_fitting_pose,
    limb_of,
    repair_pose,
)
from cloth_render.avatars.intersect import DEFAULT_MAX_AREA_CM2, get_checker
from cloth_render.avatars.poses import within_limits

HEAVY = BodySpec({"gender": 0.5, "age": 0.7, "muscle": 0.5, "weight": 1.0, "height": 0.5, "proportions": 0.3},
                 "mst-05", (0.54, 0.41, 0.24))


@pytest.fixture(scope="module")
def library():
    return load_pose_library()


def test_limb_chains():
    assert limb_of("forearm.L") == "arm.L" and limb_of("hand.R") == "arm.R"
    assert limb_of("thigh.R") == "leg.R" and limb_of("foot.L") == "leg.L"
    assert limb_of("torso") is None and limb_of("head") is None
    assert chain_bones("arm.R")[0] == "clavicle.R" and "lowerarm01.R" in chain_bones("arm.R")
    assert chain_bones("leg.L") == ["upperleg01.L", "upperleg02.L", "lowerleg01.L", "lowerleg02.L", "foot.L"]


def test_a_passing_pose_is_returned_unchanged(library):
    pose = library.get("stand_relaxed")
    fit = repair_pose(default_body(), pose, library)
    assert fit.pose == pose and fit.steps == 0 and fit.initial.passed()


def test_heavy_body_arms_are_repaired_not_dropped(library):
    pose = library.get("stand_relaxed")
    fit = repair_pose(HEAVY, pose, library)
    # As authored, the heavy body's arms pass through its torso ...
    assert not fit.initial.passed() and any("torso/upperarm" in k for k in fit.initial.pairs_cm2)
    # ... the repair scales just the arm chains towards rest until the check passes.
    assert fit.pose is not None and fit.report.passed() and fit.steps >= 1
    assert set(fit.pose.repair_scale) <= {"arm.L", "arm.R"}
    assert all(MIN_REPAIR_SCALE <= s < 1.0 for s in fit.pose.repair_scale.values())
    assert within_limits(fit.pose.rotations_deg, library.limits)
    s = fit.pose.repair_scale["arm.L"]
    np.testing.assert_allclose(fit.pose.rotations_deg["upperarm01.L"], np.multiply(pose.rotations_deg["upperarm01.L"], s))
    for b, d in fit.pose.perturbation_deg.items():
        np.testing.assert_allclose(np.add(pose.rotations_deg.get(b, (0, 0, 0)), d), fit.pose.rotations_deg[b])
    # The measured report is of the repaired mesh.
    again = get_checker().measure(get_model().posed(HEAVY, fit.pose))
    assert again.area_cm2 == pytest.approx(fit.report.area_cm2)


def test_torso_head_intersection_cannot_be_repaired():
    wide = ((-90.0, -90.0, -90.0), (90.0, 90.0, 90.0))
    chin = PoseSpec("chin_in_chest", {"neck01": (25.0, 0, 0), "neck02": (25.0, 0, 0), "neck03": (25.0, 0, 0),
                                      "head": (30.0, 0, 0)})
    lib = PoseLibrary((chin,), {b: wide for b in chin.rotations_deg}, {}, "test")
    fit = repair_pose(default_body(), chin, lib)
    assert fit.pose is None and "head/torso" in fit.report.pairs_cm2 and fit.steps == 0


def test_draw_fitting_pose_is_deterministic(library):
    a, tries_a = draw_fitting_pose(np.random.default_rng(5), HEAVY, library)
    b, tries_b = draw_fitting_pose(np.random.default_rng(5), HEAVY, library)
    assert a == b and len(tries_a) == len(tries_b)
    assert get_checker().measure(get_model().posed(HEAVY, a)).passed(DEFAULT_MAX_AREA_CM2)
