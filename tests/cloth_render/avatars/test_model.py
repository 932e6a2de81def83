import numpy as np
import pytest

from cloth_render.avatars import BodySpec, PoseSpec, default_body, get_model


@pytest.fixture(scope="module")
def model():
    return get_model()


def test_model_is_built_once(model):
    assert get_model() is model


def test_topology_and_uv_tables(model):
    assert model.faces.dtype == np.int32 and model.faces.shape[1] == 3
    assert model.faces.min() == 0 and model.faces.max() == model.n_vertices - 1
    assert model.uv.dtype == np.float32 and model.uv.shape[1] == 2
    assert model.face_uv.shape == model.faces.shape and model.face_uv.dtype == np.int32
    assert model.face_uv.min() == 0 and model.face_uv.max() < len(model.uv)


def test_rest_pose_is_in_the_world_frame(model):
    v = model.rest(default_body())
    assert v.dtype == np.float32 and v.shape == (model.n_vertices, 3)
    assert v[:, 2].min() == pytest.approx(0.0, abs=1e-6)          # feet on the floor
    root = model.bone_heads(default_body())[0]
    assert root[:2] == pytest.approx([0.0, 0.0], abs=1e-6)        # pelvis on the z axis
    # Anny's mean body is about 1.63 m tall and left/right symmetric (left = +X).
    assert 1.5 < v[:, 2].max() < 1.75
    assert v[:, 0].max() == pytest.approx(-v[:, 0].min(), abs=2e-3)
    # Faces -Y: the toes are in front (-Y) of the heels.
    feet = v[v[:, 2] < 0.03]
    assert feet[:, 1].min() < -0.12 and feet[:, 1].max() < 0.1


def test_rotating_the_left_shoulder_moves_only_the_left_arm(model):
    body = default_body()
    rest = model.rest(body)
    posed = model.posed(body, PoseSpec("t", {"upperarm01.L": (0.0, -46.0, 0.0)}))
    moved = np.linalg.norm(posed - rest, axis=1) > 1e-4
    # Nothing on the right side moves (the chest skin up to the midline follows the shoulder).
    assert rest[moved, 0].min() > -1e-3 and (rest[moved, 0] > 0.1).mean() > 0.8
    hand = np.argmax(rest[:, 0])
    # -46 deg about +Y raises the left arm from 48 deg below horizontal to ~2 deg below.
    sh = model.bone_heads(body)[model.bone_index["upperarm01.L"]]
    d = posed[hand] - sh
    assert np.degrees(np.arctan2(-d[2], d[0])) == pytest.approx(0.0, abs=12.0)


def test_transition_ends_at_rest_and_target(model):
    body = default_body()
    pose = PoseSpec("p", {"upperarm01.L": (0.0, 30.0, 0.0), "lowerleg01.R": (20.0, 0.0, 0.0),
                          "spine02": (0.0, 0.0, 10.0)})
    frames = model.transition(body, pose, 7)
    assert frames.shape == (7, model.n_vertices, 3) and frames.dtype == np.float32
    np.testing.assert_allclose(frames[0], model.rest(body), atol=1e-6)
    np.testing.assert_allclose(frames[-1], model.posed(body, pose), atol=1e-6)
    # Bones move monotonically and smoothly: per-frame step sizes of the hand
    # are symmetric under smoothstep easing and largest mid-way.
    hand = np.argmax(frames[0][:, 0])
    steps = np.linalg.norm(np.diff(frames[:, hand], axis=0), axis=1)
    assert steps[0] < steps[2] and steps[-1] < steps[-3]
    np.testing.assert_allclose(steps, steps[::-1], rtol=0.05)


def test_transition_is_slerp_not_vertex_lerp(model):
    # Half-way through a 90-degree swing, a rotation-interpolated hand stays on
    # the circle around the shoulder; a vertex lerp would cut the chord.
    body = default_body()
    pose = PoseSpec("p", {"upperarm01.L": (-90.0, 0.0, 0.0)})
    frames = model.transition(body, pose, 3, ease=False)
    sh = model.bone_heads(body)[model.bone_index["upperarm01.L"]]
    hand = np.argmax(frames[0][:, 0])
    r = [np.linalg.norm(f[hand] - sh) for f in frames]
    # Grounding shifts z per frame by at most the foot motion (none here).
    assert r[1] == pytest.approx(r[0], rel=1e-3) and r[2] == pytest.approx(r[0], rel=1e-3)


def test_phenotype_changes_the_body(model):
    short = BodySpec({"height": 0.0}, "mst-01", (0.7, 0.6, 0.5))
    tall = BodySpec({"height": 1.0}, "mst-01", (0.7, 0.6, 0.5))
    assert model.rest(tall)[:, 2].max() - model.rest(short)[:, 2].max() > 0.15


def test_unknown_bone_or_phenotype_is_named(model):
    with pytest.raises(KeyError, match="elbow.L"):
        model.posed(default_body(), PoseSpec("p", {"elbow.L": (0, 0, 10)}))
    with pytest.raises(KeyError, match="shoe_size"):
        model.rest(BodySpec({"shoe_size": 0.5}, "mst-01", (0.5, 0.5, 0.5)))
