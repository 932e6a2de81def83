import numpy as np
import pytest
import trimesh

from cloth_render.garments.external import ExternalGarmentError, load_external


def tube_mesh(scale=1.0, uv_scale=1.0, with_uv=True):
    """An open cylinder (r 15 cm, 40 cm tall) standing at z 0.8..1.2, UVs = its unrolled surface."""
    n, rows, r = 24, 9, 0.15
    ang = np.linspace(0, 2 * np.pi, n + 1)  # the seam column is duplicated, as exporters do
    z = np.linspace(0.8, 1.2, rows)
    A, Z = np.meshgrid(ang, z)
    v = np.stack([r * np.cos(A), r * np.sin(A), Z], -1).reshape(-1, 3) * scale
    uv = np.stack([A * r, Z - 0.8], -1).reshape(-1, 2) * uv_scale
    idx = np.arange(rows * (n + 1)).reshape(rows, n + 1)
    f = np.concatenate([np.stack([idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:]], -1).reshape(-1, 3),
                        np.stack([idx[:-1, :-1], idx[1:, 1:], idx[1:, :-1]], -1).reshape(-1, 3)])
    visual = trimesh.visual.TextureVisuals(uv=uv) if with_uv else None
    return trimesh.Trimesh(v, f, visual=visual, process=False)


def test_good_obj_is_welded_and_uvs_become_metres(tmp_path):
    path = tmp_path / "tube.obj"
    tube_mesh(uv_scale=1 / 0.9425).export(path)  # UVs normalised to 0..1 around the tube
    g = load_external(path, name="tube")
    assert len(g.vertices) == 9 * 24  # the duplicated seam column is welded
    assert g.uv_scale == pytest.approx(0.9425, rel=0.02)
    # the welded tube is one closed ring of faces: every vertex used, UV edges at physical scale
    uv = g.mesh.uv
    e3 = np.linalg.norm(g.vertices[g.mesh.faces[:, 1]] - g.vertices[g.mesh.faces[:, 0]], axis=1)
    euv = np.linalg.norm(uv[:, 1] - uv[:, 0], axis=1)
    np.testing.assert_allclose(euv, e3, rtol=0.05)


@pytest.mark.parametrize("make, why", [
    (lambda p: tube_mesh(with_uv=False).export(p), "no UV coordinates"),
    (lambda p: tube_mesh(scale=1000).export(p), "is it in metres"),
    (lambda p: p.write_text("v 0 0 0\nv 1 0 0\n"), "no triangle faces"),
    (lambda p: p.write_text("this is not an obj file\x00\x01"), "no triangle faces|cannot read"),
])
def test_broken_meshes_are_rejected_with_their_name(tmp_path, make, why):
    path = tmp_path / "broken.obj"
    make(path)
    with pytest.raises(ExternalGarmentError, match=rf"external garment 'coat-7' \(.*broken.obj\): .*({why})"):
        load_external(path, name="coat-7")


def test_missing_file_and_wrong_type(tmp_path):
    with pytest.raises(ExternalGarmentError, match="'gone'.*file not found"):
        load_external(tmp_path / "gone.obj", name="gone")
    (tmp_path / "x.fbx").write_text("")
    with pytest.raises(ExternalGarmentError, match="unsupported file type '.fbx'"):
        load_external(tmp_path / "x.fbx", name="x")
