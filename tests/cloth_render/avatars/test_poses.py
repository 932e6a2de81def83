import json

import numpy as np
import pytest

from cloth_render.avatars import (
    ManifestError,
    PoseSpec,
    draw_pose,
    get_model,
    load_pose_library,
    perturb,
)
from cloth_render.avatars.poses import (
    POSES_YAML,
    mirror_angles,
    mirror_range,
    within_limits,
)


@pytest.fixture(scope="module")
def bones():
    return get_model().bone_labels


@pytest.fixture(scope="module")
def library(bones):
    return load_pose_library(POSES_YAML, bones)


MINI = """
joint_limits:
  spine02: {min: [-10, -10, -20], max: [20, 10, 20]}
  upperarm01.L: {min: [-90, -60, -30], max: [30, 45, 30]}
perturbation_deg:
  upperarm01.L: [5, 5, 5]
poses:
  - name: arms_down
    description: test pose
    symmetric:
      upperarm01.L: [0, 30, 10]
    rotations:
      spine02: [0, 0, 5]
"""


def _write(tmp_path, text):
    p = tmp_path / "poses.yaml"
    p.write_text(text)
    return p


def test_symmetric_entries_are_mirrored(tmp_path, bones):
    lib = load_pose_library(_write(tmp_path, MINI), bones)
    p = lib.get("arms_down")
    assert p.rotations_deg == {"upperarm01.L": (0.0, 30.0, 10.0), "upperarm01.R": (0.0, -30.0, -10.0),
                               "spine02": (0.0, 0.0, 5.0)}
    assert lib.limits["upperarm01.R"] == ((-90.0, -45.0, -30.0), (30.0, 60.0, 30.0))
    assert lib.sigma["upperarm01.R"] == (5.0, 5.0, 5.0)


def test_mirroring_a_rotation_vector_matches_the_reflected_body(bones):
    # Rotating the left arm by r and the right arm by mirror(r) gives mirror-image bodies.
    m = get_model()
    from cloth_render.avatars import default_body
    r = (-20.0, 25.0, 15.0)
    left = m.posed(default_body(), {"upperarm01.L": r})
    right = m.posed(default_body(), {"upperarm01.R": mirror_angles(r)})
    hand_l, hand_r = np.argmax(m.rest(default_body())[:, 0]), np.argmin(m.rest(default_body())[:, 0])
    np.testing.assert_allclose(left[hand_l] * [-1, 1, 1], right[hand_r], atol=2e-3)
    assert mirror_range((-1, -2, -3), (4, 5, 6)) == ((-1, -5, -6), (4, 2, 3))


@pytest.mark.parametrize("edit, match", [
    (("upperarm01.L: [0, 30, 10]", "upperarm01.L: [0, 30]"), r"pose 'arms_down'\.symmetric\.upperarm01\.L: expected \[x, y, z\]"),
    (("upperarm01.L: [0, 30, 10]", "upperarm01.L: [0, 50, 10]"), r"pose 'arms_down'\.symmetric\.upperarm01\.L\.y: upperarm01\.L y = 50\.0 deg is outside its joint limit \[-60\.0, 45\.0\]"),
    (("upperarm01.L: [0, 30, 10]", "upperarm01.L: [0, .nan, 10]"), r"upperarm01\.L\.y: expected a finite angle"),
    (("upperarm01.L: [0, 30, 10]", "upperarm01.L: [0, '30', 10]"), r"upperarm01\.L\.y: expected a finite angle"),
    (("upperarm01.L: [0, 30, 10]", "elbow.L: [0, 30, 10]"), r"pose 'arms_down'\.symmetric\.elbow\.L: unknown bone 'elbow\.L'"),
    (("upperarm01.L: [0, 30, 10]", "upperarm01.R: [0, 30, 10]"), r"symmetric entries name the left bone"),
    (("spine02: [0, 0, 5]", "spine03: [0, 0, 5]"), r"pose 'arms_down'\.rotations\.spine03: bone spine03 has no joint_limits entry"),
    (("    description: test pose\n", ""), r"pose 'arms_down'\.description: missing"),
    (("  - name: arms_down\n", "  - nom: arms_down\n"), r"poses\[0\]\.name: missing"),
    (("    rotations:", "    rotation:"), r"pose 'arms_down'\.rotation: unknown field"),
    (("upperarm01.L: {min: [-90, -60, -30]", "upperarm01.L: {min: [-90, 60, -30]"), r"joint_limits\.upperarm01\.L: min .* exceeds max"),
    (("upperarm01.L: [5, 5, 5]", "spine01: [5, 5, 5]"), r"perturbation_deg\.spine01: bone has no joint_limits entry"),
])
def test_validator_names_pose_and_field(tmp_path, bones, edit, match):
    old, new = edit
    assert old in MINI
    p = _write(tmp_path, MINI.replace(old, new, 1))
    with pytest.raises(ManifestError, match=match) as e:
        load_pose_library(p, bones)
    assert str(p) in str(e.value)


def test_validator_rejects_an_empty_library_and_duplicates(tmp_path, bones):
    head = MINI.split("poses:")[0]
    with pytest.raises(ManifestError, match=r"poses: the pose library is empty"):
        load_pose_library(_write(tmp_path, head + "poses: []\n"), bones)
    with pytest.raises(ManifestError, match=r"'joint_limits': missing|joint_limits: missing"):
        load_pose_library(_write(tmp_path, "poses: []\n"), bones)
    pose = MINI.split("poses:")[1]
    with pytest.raises(ManifestError, match=r"pose 'arms_down'\.name: duplicate"):
        load_pose_library(_write(tmp_path, MINI + pose.split("\n", 1)[1]), bones)


def test_shipped_library_is_large_and_valid(library):
    assert len(library.poses) >= 20
    assert len(set(library.names)) == len(library.names)
    for p in library.poses:
        assert within_limits(p.rotations_deg, library.limits), p.name


def test_perturbations_stay_inside_joint_limits(library):
    rng = np.random.default_rng(0)
    hit_limit = 0
    for _ in range(300):
        # Triple the noise so that clipping at the limits is exercised.
        p = draw_pose(rng, library, scale=3.0)
        assert within_limits(p.rotations_deg, library.limits), p.name
        base = library.get(p.name).rotations_deg
        for b, d in p.perturbation_deg.items():
            a0 = np.asarray(base.get(b, (0, 0, 0)))
            np.testing.assert_allclose(a0 + d, p.rotations_deg[b], atol=1e-9)
            lo, hi = library.limits[b]
            hit_limit += int(np.any(np.isclose(p.rotations_deg[b], lo) | np.isclose(p.rotations_deg[b], hi)))
        assert set(p.perturbation_deg) <= set(library.sigma)
    assert hit_limit > 0


def test_draw_pose_is_deterministic_and_round_trips(library):
    a = draw_pose(np.random.default_rng(11), library)
    b = draw_pose(np.random.default_rng(11), library)
    assert a == b
    assert PoseSpec.from_dict(json.loads(json.dumps(a.to_dict()))) == a
    names = {draw_pose(np.random.default_rng(s), library).name for s in range(200)}
    assert len(names) > 0.8 * len(library.poses)


def test_zero_scale_perturbation_is_the_library_pose(library):
    base = library.poses[1]
    p = perturb(np.random.default_rng(0), base, library, scale=0.0)
    assert p.rotations_deg == base.rotations_deg and p.perturbation_deg == {}
