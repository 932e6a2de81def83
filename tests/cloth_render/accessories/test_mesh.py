import numpy as np
import pytest

from cloth_render.accessories.mesh import (
    ClothSurface,
    ItemMesh,
    TriangleSurface,
    assemble,
    grid,
    prism,
    push_out,
    rigid_frame,
)
from cloth_render.garments.body import BodySurface


def _sphere(r=0.2, n=24):
    az = np.linspace(0, 2 * np.pi, n, endpoint=False)
    el = np.linspace(np.pi / 2, -np.pi / 2, n)
    p = r * np.stack([np.cos(az)[:, None] * np.cos(el), np.sin(az)[:, None] * np.cos(el),
                      np.broadcast_to(np.sin(el), (n, n))], axis=-1)
    from cloth_render.accessories.mesh import outward
    return outward(grid(p, wrap=True, pole=True, pole_end=True))


def test_grid_uvs_are_metres_per_corner():
    u, v = np.meshgrid(np.linspace(0, 2.0, 5), np.linspace(0, 0.5, 3), indexing="ij")
    verts, faces, uv = grid(np.stack([u, v, 0 * u], axis=-1))
    assert faces.shape == (2 * 4 * 2, 3) and uv.shape == (len(faces), 3, 2)
    # on a flat sheet the UV of each corner is its position, in metres
    np.testing.assert_allclose(uv, verts[faces][..., :2], atol=1e-6)


def test_wrapped_grid_carries_its_seam_in_the_uvs():
    ang = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    ring = np.stack([np.cos(ang), np.sin(ang)], axis=1)
    p = np.stack([np.c_[ring, np.full(16, z)] for z in (0.0, 1.0)], axis=1)     # (16, 2, 3)
    verts, faces, uv = grid(p, wrap=True)
    assert len(verts) == 32 and len(faces) == 32          # no duplicated seam vertices
    circumference = 16 * 2 * np.sin(np.pi / 16)
    assert uv[..., 0].max() == pytest.approx(circumference, rel=1e-6)   # u runs to the seam


def test_prism_is_closed_and_outward():
    top = np.array([[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    bottom = top - [0, 0, 1]
    v, f, _ = prism(top, bottom, 3)
    e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    assert set(np.unique(e, axis=0, return_counts=True)[1]) == {2}
    t = v[f]
    assert np.einsum("fc,fc->", t[:, 0], np.cross(t[:, 1], t[:, 2])) / 6 == pytest.approx(1.0)


def test_triangle_surface_is_exact_on_big_faces():
    # a cube of 12 big triangles: BodySurface (nearest vertex) is centimetres off mid-face
    v, f, _ = prism(np.array([[-.1, -.1, .1], [.1, -.1, .1], [.1, .1, .1], [-.1, .1, .1]]),
                    np.array([[-.1, -.1, -.1], [.1, -.1, -.1], [.1, .1, -.1], [-.1, .1, -.1]]), 2)
    pts = np.array([[0.0, 0.0, 0.104], [0.0, 0.0, 0.09], [0.104, 0.0, 0.0], [0.0, 0.0, 0.0]])
    sd, _ = TriangleSurface(v, f).signed_distance(pts)
    np.testing.assert_allclose(sd, [0.004, -0.01, 0.004, -0.1], atol=1e-9)


def test_push_out_reaches_only_near_points():
    v, f, _ = _sphere(0.2)
    surf = BodySurface(v, f)
    pts = np.array([[0.19, 0, 0], [0, 0.195, 0], [0.02, 0, 0]])     # two under the surface, one deep
    item = ItemMesh("hair", "t", pts, np.zeros((0, 3), np.int32), np.zeros((0, 3, 2)), np.zeros(0, np.int16), ("hair",))
    out = push_out(item, surf, 0.005, reach_m=0.05).vertices
    r = np.linalg.norm(out, axis=1)
    assert (r[:2] > 0.2).all() and r[2] == pytest.approx(0.02)   # the far point is not the surface's


def test_rigid_frame_recovers_a_motion():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(50, 3))
    th = 0.7
    r = np.array([[np.cos(th), -np.sin(th), 0], [np.sin(th), np.cos(th), 0], [0, 0, 1]])
    b = a @ r.T + [0.1, -0.2, 0.3]
    rot, t = rigid_frame(a, b)
    np.testing.assert_allclose(rot, r, atol=1e-9)
    np.testing.assert_allclose(t, [0.1, -0.2, 0.3], atol=1e-9)


def test_assemble_labels_parts_and_drops_unused_vertices():
    piece = grid(np.random.default_rng(1).normal(size=(3, 3, 3)))
    v, f, uv = piece
    m = assemble("bag", "x", [("body", (v, f[:2], uv[:2])), ("strap", (v, f[2:], uv[2:])), ("body", piece)])
    assert m.parts == ("body", "strap") and len(m.part_faces("strap")) == len(f) - 2
    assert len(m.vertices) == len(np.unique(f[:2])) + len(np.unique(f[2:])) + len(v)


def test_cloth_surface_has_an_inside_only_behind_its_faces():
    # a 1 m sheet in z = 0 facing +z, two triangles: open on all four sides like a garment's hem
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    pts = np.array([[0.5, 0.5, -0.01],     # squarely behind: inside
                    [0.5, 0.5, 0.01],      # in front
                    [0.3, 0.6, -0.2],      # far behind, still over the sheet
                    [1.05, 0.5, -0.01],    # beyond the right edge, a little below its plane
                    [-0.02, -0.02, -0.001]])  # beyond a corner
    sd, _ = ClothSurface(v, f).signed_distance(pts)
    np.testing.assert_allclose(sd, [-0.01, 0.01, -0.2, np.hypot(0.05, 0.01), np.sqrt(0.02**2 * 2 + 0.001**2)],
                               atol=1e-9)
    # the closed-surface view calls the last two inside: what dropped hair above every neckline
    sd_closed, _ = TriangleSurface(v, f).signed_distance(pts)
    assert (sd_closed[3:] < 0).all()


def test_cloth_surface_interior_edge_is_not_a_border():
    # the diagonal shared by the two faces is interior: a point behind it is inside
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    sd, _ = ClothSurface(v, f).signed_distance(np.array([[0.5, 0.5, -0.003], [0.25, 0.25, -0.003]]))
    np.testing.assert_allclose(sd, [-0.003, -0.003], atol=1e-9)


def test_behind_a_turned_over_cloth_face_is_outside_given_the_body():
    # the body: a big box below z = 0 (its top face at z = 0, facing +z); the cloth: a sheet at
    # z = 0.02 whose normal was turned to face the body (a fold turned over)
    bv, bf, _ = prism(np.array([[-2, -2, 0], [2, -2, 0], [2, 2, 0], [-2, 2, 0]], float),
                      np.array([[-2, -2, -1], [2, -2, -1], [2, 2, -1], [-2, 2, -1]], float), 2)
    body = TriangleSurface(bv, bf)
    v = np.array([[0, 0, 0.02], [1, 0, 0.02], [1, 1, 0.02], [0, 1, 0.02]], float)
    f = np.array([[0, 2, 1], [0, 3, 2]])                      # normal -z: towards the body
    far_out = np.array([[0.5, 0.5, 0.06]])                    # 4 cm outside the cloth
    assert ClothSurface(v, f).signed_distance(far_out)[0][0] == pytest.approx(-0.04)
    assert ClothSurface(v, f, body=body).signed_distance(far_out)[0][0] == pytest.approx(0.04)
    # a point truly between this cloth and the body stays inside whatever the face's normal
    between = np.array([[0.5, 0.5, 0.01]])
    v_up, f_up = v, f[:, ::-1]
    assert ClothSurface(v_up, f_up, body=body).signed_distance(between)[0][0] == pytest.approx(-0.01)
