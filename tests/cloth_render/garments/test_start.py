import numpy as np
import trimesh

from cloth_render.garments.body import BodySurface
from cloth_render.garments.start import push_out_of_layers, welded_start
from cloth_render.garments.triangulate import unique_edges


def shell(radius, subdiv=3):
    s = trimesh.creation.icosphere(subdiv, radius)
    return np.asarray(s.vertices), np.asarray(s.faces)


def test_outer_layer_is_pushed_outside_the_inner_one_only_where_they_meet():
    vi, fi = shell(0.20)
    vo, fo = shell(0.195)  # the outer garment starts 5 mm inside the inner one
    vo[:, 2] += np.where(vo[:, 2] > 0.15, 0.1, 0.0)  # its top is lifted 10 cm clear of it
    x = np.vstack([vi, vo])
    faces = np.vstack([fi, fo + len(vi)])
    layer = np.r_[np.zeros(len(vi), int), np.ones(len(vo), int)]
    out = push_out_of_layers(x, faces, layer, gap=0.01)
    r = np.linalg.norm(out[len(vi):], axis=1)
    near = vo[:, 2] <= 0.15
    # where the layers meet: 1 cm outside the inner shell (its vertex normals are radial)
    assert r[near].min() > 0.2 + 0.0095
    np.testing.assert_allclose(out[:len(vi)], vi)      # the inner layer does not move
    np.testing.assert_allclose(out[len(vi):][~near], vo[~near])  # far from it: untouched


def test_welded_start_clears_the_body_and_keeps_lengths():
    vb, fb = shell(0.2, 4)
    body = BodySurface(vb, fb)
    # a cloth shell whose flat lengths fit a 0.21 m sphere, starting shrunk into the body
    vc, fc = shell(0.21)
    e = unique_edges(fc)
    lengths = np.linalg.norm(vc[e[:, 0]] - vc[e[:, 1]], axis=1)
    start = welded_start(vc * 0.9, fc, e, lengths, body, np.zeros(len(vc), int), 0.008, 0.01)
    sd, _ = body.signed_distance(start)
    assert sd.min() > 0.0075
    ratio = np.linalg.norm(start[e[:, 0]] - start[e[:, 1]], axis=1) / lengths
    assert np.abs(ratio - 1).max() < 0.03


def test_clean_up_leaves_no_cloth_under_the_skin_where_layers_are_squeezed_against_an_arm():
    # a torso (sphere r 0.2) with an arm (r 0.06) hanging against its side, 1 cm off it
    vt, ft = shell(0.2, 4)
    va, fa = shell(0.06, 3)
    va[:, 0] += 0.27
    body = BodySurface(np.vstack([vt, va]), np.vstack([ft, fa + len(vt)]))
    # an inner garment 5 mm off the torso and an outer one just outside it, both under the arm
    vi, fi = shell(0.205)
    vo, fo = shell(0.207)
    x = np.vstack([vi, vo])
    faces = np.vstack([fi, fo + len(vi)])
    layer = np.r_[np.zeros(len(vi), int), np.ones(len(vo), int)]
    e = unique_edges(faces)
    lengths = np.linalg.norm(x[e[:, 0]] - x[e[:, 1]], axis=1)
    args = (x, faces, e, lengths, body, layer, 0.004, 0.008)
    from cloth_render.garments.start import clean_up, resolve

    squeezed = np.r_[np.zeros(len(vi), bool), vo[:, 0] > 0.19]   # outer-layer cloth under the arm
    before, _ = body.signed_distance(resolve(*args, rounds=4, stretch_only=True)[squeezed])
    after, _ = body.signed_distance(clean_up(*args, rounds=4)[squeezed])
    assert before.min() < -0.002          # the layer push had the last word: into the arm
    assert after.min() > 0.0035           # the skin has it: outside the arm and the torso
