"""Build a Blender scene from a SceneDesc once per drape; apply Variants per render."""

from __future__ import annotations

import bpy
import numpy as np

from cloth_render.blender import materials, render
from cloth_render.config import RenderSection
from cloth_render.dataset.passes import Pass, rendered
from cloth_render.scene.desc import CameraDesc, MeshDesc, SceneDesc, Variant

MAX_POINT_LIGHTS = 256


def reset() -> bpy.types.Scene:
    """An empty file: no default cube, light, camera or world."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def mesh_object(scene: bpy.types.Scene, m: MeshDesc) -> bpy.types.Object:
    m.validate()
    mesh = bpy.data.meshes.new(m.name)
    verts = np.ascontiguousarray(m.vertices, dtype=np.float32)
    faces = np.ascontiguousarray(m.faces, dtype=np.int32)
    mesh.vertices.add(len(verts))
    mesh.vertices.foreach_set("co", verts.ravel())
    mesh.loops.add(faces.size)
    mesh.loops.foreach_set("vertex_index", faces.ravel())
    mesh.polygons.add(len(faces))
    mesh.polygons.foreach_set("loop_start", np.arange(0, faces.size, 3, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(faces), 3, dtype=np.int32))
    if m.uv is not None:
        layer = mesh.uv_layers.new(name="UVMap")
        layer.data.foreach_set("uv", np.ascontiguousarray(m.uv, dtype=np.float32).ravel())
    for key, values in m.corner_attributes.items():
        attr = mesh.attributes.new(key, "FLOAT", "CORNER")
        attr.data.foreach_set("value", np.ascontiguousarray(values, dtype=np.float32).ravel())
    if m.material_index is not None:
        mesh.polygons.foreach_set("material_index", np.ascontiguousarray(m.material_index, dtype=np.int32))
    mesh.polygons.foreach_set("use_smooth", np.full(len(faces), m.smooth, dtype=bool))
    mesh.update(calc_edges=True)
    mesh.validate(verbose=False)
    obj = bpy.data.objects.new(m.name, mesh)
    obj.pass_index = int(m.seg_label)
    scene.collection.objects.link(obj)
    return obj


def set_camera(cam: bpy.types.Object, desc: CameraDesc) -> None:
    from mathutils import Matrix

    rot = Matrix([list(r) for r in desc.rotation])
    cam.matrix_world = Matrix.Translation(desc.location) @ rot.to_4x4()
    if desc.ortho_scale is not None:
        cam.data.type = "ORTHO"
        cam.data.ortho_scale = desc.ortho_scale
    else:
        cam.data.type = "PERSP"
        cam.data.lens = desc.focal_mm
        cam.data.sensor_fit = "AUTO"
    # Clip range wide enough for any framing; near clip small for close-ups.
    cam.data.clip_start = 0.01
    cam.data.clip_end = 1000.0


class BlenderScene:
    """One drape's geometry in Blender; variants change only values."""

    def __init__(self, desc: SceneDesc, render_cfg: RenderSection, passes: tuple[Pass, ...]):
        desc.validate()
        self.scene = reset()
        self.passes = rendered(passes)   # noisy copies are taken after the render, not by Cycles
        render.configure(self.scene, render_cfg, self.passes)
        self.world = materials.hemisphere_world(self.scene)
        self.objects: dict[str, bpy.types.Object] = {}
        self.slots: dict[str, list[bpy.types.Material]] = {}
        for m in desc.meshes:
            obj = mesh_object(self.scene, m)
            n_slots = int(m.material_index.max()) + 1 if m.material_index is not None and len(m.faces) else 1
            mats = [materials.new_material(f"{m.name}.{i}") for i in range(n_slots)]
            for mat in mats:
                obj.data.materials.append(mat)
            self.objects[m.name] = obj
            self.slots[m.name] = mats
        cam_data = bpy.data.cameras.new("camera")
        self.camera = bpy.data.objects.new("camera", cam_data)
        self.scene.collection.objects.link(self.camera)
        self.scene.camera = self.camera
        self.lights: list[bpy.types.Object] = []

    def _light(self, i: int) -> bpy.types.Object:
        while len(self.lights) <= i:
            data = bpy.data.lights.new(f"point{len(self.lights)}", "POINT")
            data.use_soft_falloff = False  # physically a sphere light: keeps cos/r^2 exact
            obj = bpy.data.objects.new(data.name, data)
            self.scene.collection.objects.link(obj)
            self.lights.append(obj)
        return self.lights[i]

    def apply(self, v: Variant) -> None:
        for name, mats in self.slots.items():
            given = v.materials.get(name)
            if given is None or len(given) != len(mats):
                raise ValueError(f"variant gives {0 if given is None else len(given)} materials for "
                                 f"mesh {name!r}, which has {len(mats)} slots")
            for slot, m in zip(mats, given):
                materials.apply(slot, m)
        lt = v.lighting
        materials.set_world(self.world, lt.sky_strength, lt.ground_fraction, lt.sky_temperature_k)
        if len(lt.points) > MAX_POINT_LIGHTS:
            raise ValueError(f"at most {MAX_POINT_LIGHTS} point lights, got {len(lt.points)}")
        centre = np.asarray(v.subject_centre, float)
        for i, p in enumerate(lt.points):
            obj = self._light(i)
            obj.hide_render = False
            obj.location = tuple(centre + np.asarray(p.offset))
            obj.data.energy = p.power_w
            obj.data.shadow_soft_size = p.radius_m
            obj.data.use_temperature = p.temperature_k > 0  # 0 = white
            if p.temperature_k > 0:
                obj.data.temperature = p.temperature_k
        for obj in self.lights[len(lt.points):]:
            obj.hide_render = True
        set_camera(self.camera, v.camera)
        self.seed = v.seed

    def render(self) -> render.RenderResult:
        return render.render(self.scene, self.passes, getattr(self, "seed", 0))

    def close(self) -> None:
        """Drop this drape's data so a long-lived worker's memory stays flat."""
        for obj in list(self.scene.collection.objects):
            bpy.data.objects.remove(obj, do_unlink=True)
        for coll in (bpy.data.meshes, bpy.data.materials, bpy.data.lights, bpy.data.cameras, bpy.data.worlds):
            for block in list(coll):
                if block.users == 0:
                    coll.remove(block)
        materials.forget_images()
        bpy.data.orphans_purge(do_recursive=True)

