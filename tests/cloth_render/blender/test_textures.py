"""A rendered albedo pass equals the texture (sRGB -> linear) sampled at the UV pass."""

import numpy as np
import pytest

pytest.importorskip("bpy")

from cloth_render.blender.scene import BlenderScene  # noqa: E402
from cloth_render.config import RenderSection  # noqa: E402
from cloth_render.dataset.passes import Pass  # noqa: E402
from cloth_render.sample.lighting import LightingSpec  # noqa: E402
from cloth_render.scene.desc import (  # noqa: E402
    CameraDesc,
    Material,
    MeshDesc,
    SceneDesc,
    Variant,
)
from cloth_render.textures import (  # noqa: E402
    TextureChoice,
    TextureLibrary,
    ensure_built,
    load_library,
    sample_linear,
    uv_transform,
)

pytestmark = pytest.mark.blender


@pytest.mark.parametrize("texture_id", ["plaid-000", "floral-000"])
def test_albedo_pass_is_the_texture_at_the_uv_pass(texture_id):
    lib = load_library()
    entry = lib.by_id(texture_id)
    ensure_built(TextureLibrary([entry], lib.manifest_path, lib.root), progress=False)
    choice = TextureChoice(texture_id, scale=0.8, rotation_deg=12.0, offset=(0.3, 0.1))
    m = uv_transform(choice, entry)
    h = 0.3  # a 60 cm square plane; its UVs are its coordinates in metres, like a garment flat
    v = np.array([[-h, -h, 0], [h, -h, 0], [h, h, 0], [-h, h, 0]], np.float32)
    f = np.array([[0, 1, 2], [0, 2, 3]], np.int32)
    mesh = MeshDesc("cloth", v, f, 2, uv=v[f][..., :2] + 1.0, smooth=False)
    res = 96
    cfg = RenderSection(resolution=res, samples=16, pixel_filter_width=0.01)
    scene = BlenderScene(SceneDesc([mesh]), cfg, (Pass.IMAGE, Pass.ALBEDO, Pass.SHADING, Pass.ALPHA, Pass.UV))
    mat = Material(texture_id, texture=str(entry.path), colour_space=entry.colour_space,
                   uv_transform=tuple(map(tuple, m)))
    cam = CameraDesc((0.0, 0.0, 2.0), tuple(map(tuple, np.eye(3))), ortho_scale=0.5)
    scene.apply(Variant({"cloth": (mat,)}, LightingSpec(1.0, 0.0, 0.0, ()), (0, 0, 0), cam, 0))
    out = scene.render().passes
    scene.close()
    uv = out[Pass.UV]
    tex = uv @ m[:2, :2].T + m[:2, 2]
    expected = sample_linear(entry, tex)
    albedo = out[Pass.ALBEDO]
    # A near-zero pixel filter makes each pixel one UV; jitter inside the pixel still blurs a little.
    err = np.abs(albedo - expected)
    assert np.median(err) < 1e-3 and np.percentile(err, 95) < 0.01, (np.median(err), err.max())
    assert albedo.std() > 0.02     # a real pattern, not a flat colour
