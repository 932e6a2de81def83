"""Cloth thickness (scene/shell.py): a sheet becomes a closed shell of the right volume."""

import numpy as np
import pytest

from cloth_render.scene.shell import boundary_edges, thicken


def grid(n=6, bump=0.0):
    xs = np.linspace(0.0, 1.0, n)
    x, y = np.meshgrid(xs, xs)
    z = bump * np.sin(np.pi * x) * np.sin(np.pi * y)
    v = np.stack([x.ravel(), y.ravel(), z.ravel()], 1)
    f = []
    for i in range(n - 1):
        for j in range(n - 1):
            a, b, c, d = i * n + j, i * n + j + 1, (i + 1) * n + j + 1, (i + 1) * n + j
            f += [[a, b, c], [a, c, d]]
    f = np.array(f)
    uv = v[f][..., :2]
    return v, f, uv, np.arange(len(f)) % 2


def signed_volume(v, f):
    p = v[f].astype(np.float64)
    return np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6.0


def test_a_flat_sheet_becomes_a_closed_slab_of_its_thickness():
    v, f, uv, mi = grid()
    V, F, UV, MI = thicken(v, f, uv, mi, 0.01)
    assert signed_volume(V, F) == pytest.approx(0.01, rel=1e-4)   # area 1 m² x 1 cm, faces outward
    assert np.ptp(V[:, 2]) == pytest.approx(0.01, rel=1e-4)
    n_open = len(boundary_edges(f)[0])
    assert n_open == 20 and len(F) == 2 * len(f) + 2 * n_open
    # every side keeps its texture coordinates and panel group; the rim takes its edge's
    assert np.allclose(UV[:len(f)], uv) and np.allclose(UV[len(f):2 * len(f)], uv[:, ::-1])
    assert np.array_equal(MI[:2 * len(f)], np.concatenate([mi, mi]))
    assert UV.shape == (len(F), 3, 2) and MI.shape == (len(F),)


def test_a_curved_sheet_keeps_its_shape_and_zero_thickness_is_a_no_op():
    v, f, uv, mi = grid(12, bump=0.2)
    V, F, _, _ = thicken(v, f, uv, mi, 0.004)
    area = 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1).sum()
    assert signed_volume(V, F) == pytest.approx(area * 0.004, rel=0.02)
    same = thicken(v, f, uv, mi, 0.0)
    assert np.allclose(same[0], v) and np.array_equal(same[1], f)


def test_a_closed_mesh_gets_no_rim():
    trimesh = pytest.importorskip("trimesh")
    s = trimesh.creation.icosphere(subdivisions=2)
    f = np.asarray(s.faces)
    V, F, _, _ = thicken(s.vertices, f, np.zeros((len(f), 3, 2)), np.zeros(len(f), int), 0.02)
    assert len(boundary_edges(f)[0]) == 0 and len(F) == 2 * len(f)
    # outer sphere minus inner sphere (r 1 +- 0.01): the shell's volume
    assert signed_volume(V, F) == pytest.approx(signed_volume(s.vertices, f) * (1.01 ** 3 - 0.99 ** 3), rel=0.02)
