"""The collider keeps the body triangles the cloth can reach during the motion, and only those."""

import numpy as np

from cloth_render.garments.collider import near_cloth


def blob(centre, n=40, r=0.05, seed=0):
    """A small point cloud 'body part' and a fan of triangles over it."""
    rng = np.random.default_rng(seed)
    v = np.asarray(centre) + rng.normal(0, r, (n, 3))
    faces = np.stack([np.zeros(n - 2, int), np.arange(1, n - 1), np.arange(2, n)], axis=1)
    return v, faces


def body_of(parts):
    vs, fs, off = [], [], 0
    for v, f in parts:
        vs.append(v)
        fs.append(f + off)
        off += len(v)
    return np.concatenate(vs), np.concatenate(fs)


def test_parts_far_from_the_cloth_are_dropped_and_faces_stay_valid():
    torso, head = blob([0, 0, 1.0]), blob([0, 0, 1.8], seed=1)
    verts, faces = body_of([torso, head])
    cloth = torso[0][:10] + [0.02, 0, 0]
    frames, kept = near_cloth(np.stack([verts, verts]), faces, cloth, 0.1)
    assert frames.shape == (2, 40, 3)                       # the torso's 40 vertices, none of the head's
    assert len(kept) == 38 and kept.max() < 40 and kept.min() >= 0
    assert np.allclose(frames[0][kept], verts[:40][faces[:38]])


def test_a_hand_that_swings_onto_the_cloth_is_kept():
    torso, hand = blob([0, 0, 1.0]), blob([0.6, 0, 1.0], seed=2)
    verts, faces = body_of([torso, hand])
    moved = verts.copy()
    moved[40:] += [-0.55, 0, 0]                              # the hand arrives on the torso's cloth
    cloth = torso[0] + [0.03, 0, 0]
    assert len(near_cloth(verts[None], faces, cloth, 0.1)[1]) == 38             # still: hand dropped
    assert len(near_cloth(np.stack([verts, moved]), faces, cloth, 0.1)[1]) == 76  # moving: kept


def test_a_sleeve_rides_with_its_arm_so_the_head_it_ends_beside_is_kept():
    arm, head = blob([0.5, 0, 1.2]), blob([0, 0, 1.8], seed=3)
    verts, faces = body_of([arm, head])
    raised = verts.copy()
    raised[:40] += [-0.4, 0, 0.55]                           # the arm goes up beside the head
    sleeve = arm[0][:15] + [0, 0.03, 0]
    assert len(near_cloth(verts[None], faces, sleeve, 0.1)[1]) == 38     # at rest the head is far
    assert len(near_cloth(np.stack([verts, raised]), faces, sleeve, 0.1)[1]) > 38 + 25   # most of the head


def test_margin_zero_is_the_whole_body():
    verts, faces = blob([0, 0, 0])
    frames, kept = near_cloth(verts[None], faces, verts[:1] + 5.0, 0.0)
    assert frames.shape == (1, 40, 3) and np.array_equal(kept, faces)
