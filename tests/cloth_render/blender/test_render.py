"""Tiny renders with analytic answers (Kubric style)."""

import math

import numpy as np
import pytest

bpy = pytest.importorskip("bpy")

from cloth_render.blender.scene import BlenderScene  # noqa: E402
from cloth_render.config import RenderSection  # noqa: E402
from cloth_render.dataset import denoise, intrinsics  # noqa: E402
from cloth_render.dataset.passes import DEFAULT_PASSES, Pass  # noqa: E402
from cloth_render.sample import camera as cam  # noqa: E402
from cloth_render.scene.desc import (  # noqa: E402  # noqa: E402
    CameraDesc,
    LightingSpec,
    Material,
    MeshDesc,
    PointLight,
    SceneDesc,
    Stitch,
    Variant,
)

pytestmark = pytest.mark.blender
RES = 64


def plane(name="plane", size=4.0, z=0.0, up=True, label=2):
    h = size / 2
    v = np.array([[-h, -h, z], [h, -h, z], [h, h, z], [-h, h, z]], np.float32)
    f = np.array([[0, 1, 2], [0, 2, 3]] if up else [[0, 2, 1], [0, 3, 2]], np.int32)
    uv = v[f][..., :2].copy()
    return MeshDesc(name, v, f, label, uv=uv, smooth=False)


def sphere(centre, radius, label=3, n=48):
    import trimesh

    s = trimesh.creation.uv_sphere(radius=radius, count=[n, n])
    return MeshDesc("sphere", (s.vertices + centre).astype(np.float32), s.faces.astype(np.int32), label)


def top_down(scale=4.0):
    return CameraDesc((0.0, 0.0, 5.0), tuple(map(tuple, np.eye(3))), ortho_scale=scale)


def render(meshes, lighting, camera, mats=None, samples=16, passes=DEFAULT_PASSES, seed=0):
    cfg = RenderSection(resolution=RES, samples=samples, max_bounces=2, diffuse_bounces=2)
    scene = BlenderScene(SceneDesc(meshes), cfg, passes)
    mats = mats or {m.name: (Material("grey", (0.5, 0.5, 0.5)),) for m in meshes}
    scene.apply(Variant(mats, lighting, (0.0, 0.0, 0.0), camera, seed))
    out = scene.render()
    scene.close()
    return out


def pixel_grid(scale=4.0):
    xs = (np.arange(RES) + 0.5) / RES * scale - scale / 2
    return np.meshgrid(xs, -xs)  # row 0 at the top = +y


LIGHT, POWER = (0.3, -0.2, 1.0), 100.0


def assert_analytic_point_light_shading(shading, channel=0):
    x, y = pixel_grid()
    r2 = (x - LIGHT[0]) ** 2 + (y - LIGHT[1]) ** 2 + LIGHT[2] ** 2
    expected = POWER / (4 * math.pi ** 2) * (LIGHT[2] / np.sqrt(r2)) / r2
    ratio = shading[..., channel] / expected
    # Interior pixels: the pixel filter averages a smooth function, so a ~1 % spread is expected.
    inner = ratio[4:-4, 4:-4]
    assert abs(np.median(inner) - 1.0) < 0.01
    assert np.abs(inner - 1.0).max() < 0.03


def test_lambertian_plane_under_one_point_light():
    lighting = LightingSpec(0.0, 0.0, 0.0, (PointLight(LIGHT, POWER, 0.0, 0.0),))
    out = render([plane()], lighting, top_down())
    assert_analytic_point_light_shading(out.passes[Pass.SHADING])
    np.testing.assert_allclose(out.passes[Pass.SHADING][..., 0], out.passes[Pass.SHADING][..., 2], rtol=1e-5)
    np.testing.assert_allclose(out.passes[Pass.ALBEDO][4:-4, 4:-4], 0.5, rtol=1e-5)


def denoised_and_stored(out):
    """render.denoise: shading as the worker does it: denoise, then round for storage."""
    d = denoise.apply(out.passes).passes
    np.testing.assert_array_equal(d[Pass.IMAGE], d[Pass.ALBEDO] * d[Pass.SHADING])  # exact before rounding
    stored = intrinsics.for_storage(d[Pass.IMAGE], d[Pass.ALBEDO], d[Pass.SHADING], "half")
    rep = intrinsics.check(*stored, d[Pass.ALPHA])
    assert rep.ok and rep.n_foreground == RES * RES, rep.reason()
    for arr in stored:
        assert np.isfinite(arr).all()
    assert (stored[2] > 0).all()
    return d, stored


def test_denoised_plane_under_one_point_light_keeps_its_analytic_shading():
    pytest.importorskip("pyoidn")
    lighting = LightingSpec(0.0, 0.0, 0.0, (PointLight(LIGHT, POWER, 0.0, 0.0),))
    out = render([plane()], lighting, top_down(), samples=4)
    d, (img, alb, shd) = denoised_and_stored(out)
    # The identity above holds for any shading (the stored one is image / albedo): what was stored
    # must be the analytic light itself. OIDN does not keep a grey input exactly grey (~1 % chroma
    # inside): every channel must match it on its own.
    for c in range(3):
        assert_analytic_point_light_shading(d[Pass.SHADING], c)
        assert_analytic_point_light_shading(shd.astype(np.float32), c)
        assert_analytic_point_light_shading(img.astype(np.float32) / 0.5, c)     # the grey plane's albedo
    np.testing.assert_allclose(alb.astype(np.float32)[4:-4, 4:-4], 0.5, rtol=1e-3)


def test_denoised_shading_has_no_step_at_a_sharp_albedo_edge():
    pytest.importorskip("pyoidn")
    # Two half planes meeting at x = 0 (a pixel boundary): dark on the left, bright on the right,
    # under a soft point light and a sky; the true shading is smooth across the seam.
    halves = [MeshDesc(n, np.array([[x0, -2, 0], [x1, -2, 0], [x1, 2, 0], [x0, 2, 0]], np.float32),
                       np.array([[0, 1, 2], [0, 2, 3]], np.int32), 2, smooth=False)
              for n, x0, x1 in (("left", -2.0, 0.0), ("right", 0.0, 2.0))]
    mats = {"left": (Material("dark", (0.04, 0.04, 0.04)),), "right": (Material("bright", (0.8, 0.7, 0.6)),)}
    lighting = LightingSpec(0.4, 0.1, 0.0, (PointLight((0.0, 0.5, 1.5), 80.0, 0.5, 0.0),))
    out = render(halves, lighting, top_down(), mats, samples=4)
    d, stored = denoised_and_stored(out)
    shd = stored[2].astype(np.float32)[8:-8, :, 1]
    left, right = shd[:, RES // 2 - 3:RES // 2].mean(), shd[:, RES // 2:RES // 2 + 3].mean()
    assert abs(right / left - 1.0) < 0.02, (left, right)
    # ...and the albedo edge itself is kept, sharp (2 px of pixel filter), in the stored albedo
    alb = stored[1].astype(np.float32)[8:-8, :, 1]
    assert alb[:, 8:RES // 2 - 2].max() < 0.05 and alb[:, RES // 2 + 2:-8].min() > 0.65


def test_hemisphere_light_lights_up_facing_plane_fully_and_down_facing_by_ground_fraction():
    lighting = LightingSpec(0.8, 0.25, 0.0, ())
    up = render([plane()], lighting, top_down(), samples=64)
    assert abs(float(up.passes[Pass.SHADING][8:-8, 8:-8].mean()) - 0.8) < 0.8 * 0.03
    below = CameraDesc((0.0, 0.0, -5.0), tuple(map(tuple, np.diag([1.0, -1.0, -1.0]))), ortho_scale=4.0)
    down = render([plane(up=False)], lighting, below, samples=64)
    assert abs(float(down.passes[Pass.SHADING][8:-8, 8:-8].mean()) - 0.2) < 0.2 * 0.05


def test_depth_normals_segmentation_and_projection_of_a_sphere():
    centre = np.array([0.3, 0.0, 0.2])
    radius = 0.4
    spec = cam.CameraSpec(azimuth_deg=20.0, elevation_deg=10.0, focal_mm=50.0, fill=0.5, framing="body")
    eye, rot = cam.place(spec, np.zeros(3), 1.0)
    camera = CameraDesc(tuple(eye), tuple(map(tuple, rot)), spec.focal_mm)
    lighting = LightingSpec(0.5, 0.0, 0.0, ())
    out = render([sphere(centre, radius)], lighting, camera, samples=4)
    seg, depth, alpha = out.passes[Pass.SEGMENTATION], out.passes[Pass.DEPTH], out.passes[Pass.ALPHA]
    assert seg.dtype == np.uint8 and set(np.unique(seg)) == {0, 3}
    assert (depth[alpha == 0] == 0).all()
    # the sphere's centre projects where the silhouette's centroid is
    xy, _ = cam.project(centre[None], eye, rot, spec.focal_mm, RES)
    px, py = xy[0]
    rows, cols = np.nonzero(seg == 3)
    assert abs(cols.mean() + 0.5 - px) < 1.0 and abs(rows.mean() + 0.5 - py) < 1.0
    # planar depth of the front surface at the centre pixel, from a ray-sphere intersection
    r, c = int(py), int(px)
    f_px = spec.focal_mm / cam.SENSOR_MM * RES
    d_cam = np.array([(c + 0.5 - RES / 2) / f_px, -(r + 0.5 - RES / 2) / f_px, -1.0])
    d = rot @ (d_cam / np.linalg.norm(d_cam))
    oc = eye - centre
    t = -(oc @ d) - math.sqrt((oc @ d) ** 2 - (oc @ oc - radius ** 2))
    hit = eye + t * d
    planar = -((hit - eye) @ rot)[2]
    assert abs(depth[r, c] - planar) < 2e-3
    n = out.passes[Pass.NORMAL][r, c]
    np.testing.assert_allclose(n, (hit - centre) / radius, atol=0.03)


def test_identity_holds_with_texture_many_lights_and_bounces(tmp_path):
    from PIL import Image

    rng = np.random.default_rng(0)
    tex = (rng.uniform(0.1, 0.9, (16, 16, 3)) * 255).astype(np.uint8)
    Image.fromarray(tex).save(tmp_path / "t.png")
    lights = tuple(PointLight(tuple(rng.uniform(-1, 1, 2)) + (float(rng.uniform(0.5, 2)),),
                              50.0, 0.1, 5000.0) for _ in range(5))
    lighting = LightingSpec(0.3, 0.1, 6500.0, lights)
    mats = {"plane": (Material("t", texture=str(tmp_path / "t.png"),
                               uv_transform=((2.0, 0.0, 0.1), (0.0, 2.0, 0.0), (0, 0, 1))),),
            "sphere": (Material("red", (0.7, 0.1, 0.1), roughness=0.6),)}
    out = render([plane(), sphere(np.array([0, 0, 0.5]), 0.4)], lighting, top_down(), mats, samples=8)
    p = out.passes
    for k in (Pass.IMAGE, Pass.ALBEDO, Pass.SHADING, Pass.NORMAL):
        assert p[k].shape == (RES, RES, 3) and p[k].dtype == np.float32
    assert p[Pass.ALPHA].shape == (RES, RES) and p[Pass.DEPTH].dtype == np.float32
    rep = intrinsics.check(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], p[Pass.ALPHA], rtol=1e-4)
    assert rep.ok and rep.n_foreground == RES * RES, rep.reason()
    # the sphere bounces red light onto the plane: shading is tinted, so it must stay RGB
    s = p[Pass.SHADING]
    assert (s[..., 0] / np.maximum(s[..., 2], 1e-6)).max() > 1.05


def test_same_seed_same_pixels_new_seed_new_noise():
    lighting = LightingSpec(0.5, 0.1, 0.0, (PointLight((0.5, 0.5, 1.0), 80.0, 0.3, 0.0),))
    scene = [plane(), sphere(np.array([0, 0, 0.5]), 0.4)]
    a = render(scene, lighting, top_down(), samples=4, seed=1).passes[Pass.IMAGE]
    b = render(scene, lighting, top_down(), samples=4, seed=1).passes[Pass.IMAGE]
    c = render(scene, lighting, top_down(), samples=4, seed=2).passes[Pass.IMAGE]
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - c).max() > 0


def test_gpu_device_without_a_gpu_is_one_clear_error():
    from cloth_render.blender.render import RenderError

    cfg = RenderSection(resolution=RES, samples=1, device="CUDA")
    try:
        import subprocess
        has_gpu = subprocess.run(["nvidia-smi"], capture_output=True).returncode == 0
    except FileNotFoundError:
        has_gpu = False
    if has_gpu:
        pytest.skip("this machine has a GPU: the error path cannot be reached")
    with pytest.raises(RenderError, match="render.device: CUDA selected but no CUDA device found"):
        BlenderScene(SceneDesc([plane()]), cfg, DEFAULT_PASSES)


def test_cloth_thickness_shows_edge_on_and_keeps_the_identity():
    from cloth_render.scene.shell import thicken

    # A vertical sheet in the plane y = 0 seen from straight above: edge-on it covers no pixels;
    # thickened to 0.5 m (exaggerated: pixels are 6.25 cm) its rim is a 2 m x 0.5 m band, 256 px.
    v = np.array([[-1, 0, -1], [1, 0, -1], [1, 0, 1], [-1, 0, 1]], np.float32)
    f = np.array([[0, 1, 2], [0, 2, 3]], np.int32)
    uv = v[f][..., [0, 2]].copy()
    lighting = LightingSpec(0.5, 0.2, 0.0, (PointLight((0.3, 0.4, 3.0), 200.0, 0.0, 0.0),))
    mats = {"sheet": (Material("grey", (0.6, 0.4, 0.3)),)}
    sheet = render([MeshDesc("sheet", v, f, 2, uv=uv, smooth=False)], lighting, top_down(), mats, samples=8)
    tv, tf, tuv, tmi = thicken(v, f, uv, np.zeros(len(f), np.int32), 0.5)
    thick = render([MeshDesc("sheet", tv, tf, 2, uv=tuv, material_index=tmi, smooth=False)], lighting,
                   top_down(), mats, samples=8)
    assert sheet.passes[Pass.ALPHA].sum() < 20
    covered = thick.passes[Pass.ALPHA].sum()
    assert 0.85 * 256 < covered < 1.15 * 256
    p = thick.passes
    assert intrinsics.check(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], p[Pass.ALPHA]).ok
    lit = p[Pass.ALPHA].reshape(RES, RES) > 0.99
    assert np.allclose(p[Pass.ALBEDO][lit], (0.6, 0.4, 0.3), atol=1e-3)   # the rim carries the cloth's albedo


def test_thread_is_drawn_beside_the_seam_and_in_from_the_hems_in_the_albedo_only():
    from cloth_render.scene.desc import STITCH_ATTRIBUTES
    from cloth_render.scene.stitching import distances

    # A 4 m sheet of two panels welded at x = 0 (the right panel's flat shifted in u), seen from
    # above at 6.25 cm a pixel; thread exaggerated to be resolved: 25 cm wide, 50 cm beside the
    # seam, 75 cm in from the open edges.
    n = 9
    xs = np.linspace(-2.0, 2.0, n)
    x, y = np.meshgrid(xs, xs)
    v = np.stack([x.ravel(), y.ravel(), np.zeros(x.size)], 1).astype(np.float32)
    f = np.array([[i * n + j, i * n + j + 1, (i + 1) * n + j + 1] for i in range(n - 1) for j in range(n - 1)]
                 + [[i * n + j, (i + 1) * n + j + 1, (i + 1) * n + j] for i in range(n - 1) for j in range(n - 1)],
                 np.int32)
    uv = v[f][..., :2].copy()
    uv[v[f][:, :, 0].mean(1) > 0, :, 0] += 10.0
    d = distances(f, uv)
    attrs = {name: d[..., k] for k, name in enumerate(STITCH_ATTRIBUTES)}
    sheet = MeshDesc("sheet", v, f, 2, uv=uv, smooth=False, corner_attributes=attrs)
    lighting = LightingSpec(0.5, 0.2, 0.0, (PointLight((0.3, 0.4, 3.0), 200.0, 0.0, 0.0),))
    base = (0.6, 0.4, 0.3)
    for stitch, thread in ((Stitch(0.25, 0.5, 0.75, colour=(0.1, 0.8, 0.1)), (0.1, 0.8, 0.1)),
                           (Stitch(0.25, 0.5, 0.75, tone=0.5), (0.3, 0.2, 0.15))):
        out = render([sheet], lighting, top_down(), {"sheet": (Material("cloth", base, stitch=stitch),)}, samples=8)
        p = out.passes
        assert intrinsics.check(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], p[Pass.ALPHA]).ok
        a = p[Pass.ALBEDO]
        px = (np.arange(RES) + 0.5) / RES * 4.0 - 2.0          # pixel centres, x of a column / -y of a row
        rows = np.abs(px) < 0.9                                 # clear of the hem bands top and bottom
        for col in np.flatnonzero(np.abs(np.abs(px) - 0.5) < 0.04):       # beside the seam, both sides
            np.testing.assert_allclose(a[rows, col], np.broadcast_to(thread, (rows.sum(), 3)), atol=2e-3)
        for col in np.flatnonzero(np.abs(np.abs(px) - 1.25) < 0.04):      # the hem stitch, left and right
            np.testing.assert_allclose(a[rows, col], np.broadcast_to(thread, (rows.sum(), 3)), atol=2e-3)
        for col in np.flatnonzero((np.abs(px) < 0.3) | (np.abs(np.abs(px) - 0.9) < 0.1)):  # on the seam, between
            np.testing.assert_allclose(a[rows, col], np.broadcast_to(base, (rows.sum(), 3)), atol=2e-3)
        # the shading does not see the thread: the same sheet without it has the same light wherever
        # a pixel is all thread or all cloth (at a band's edge Cycles' light pass is the light
        # weighted by the albedo it saw, so it moves a little there; the identity still holds)
        plain = render([sheet], lighting, top_down(), {"sheet": (Material("cloth", base),)}, samples=8)
        pure = (np.abs(a - base).max(-1) < 2e-3) | (np.abs(a - thread).max(-1) < 2e-3)
        assert pure.mean() > 0.7
        diff = np.abs(plain.passes[Pass.SHADING] - p[Pass.SHADING]).max(-1)
        assert np.median(diff[pure]) < 1e-5 and np.percentile(diff[pure], 99) < 0.02
