"""Blender cloth: sew, collide and pose garments in a throwaway scene, then purge it.

The only module of the garment area that imports bpy.  Everything goes in and out as numpy
arrays (a ClothJob in, per-frame vertex positions out), so the caller never sees Blender
data and the render scene is untouched: the simulation gets its own scene, meshes, objects
and point caches, all removed afterwards, plus a temporary PC2 file for the body motion.

How the pieces work together (measured with Blender 5.0, see docs/garments.md):
- seams are loose edges between panel boundary vertices; with `use_sewing_springs` Blender
  makes them zero-rest-length springs (capped by `sewing_force_max`) that pull them shut;
- the cloth's rest lengths (and flat bending angles) come from a "flat" shape key holding
  the pattern coordinates, so the wrapped start shape only sets where the cloth begins
  (Blender ignores the rest shape key unless a constructive modifier precedes the cloth:
  a no-op weld does);
- gravity is the cloth's effector weight, constant over a job (sewing runs with less);
- the body is animated by a Mesh Cache modifier reading the PC2 file, placed before its
  Collision modifier so collisions see the moving body.
"""

from __future__ import annotations

import os
import struct
import tempfile
import time
from dataclasses import dataclass, field

import numpy as np


@dataclass
class ClothJob:
    """One simulation: a cloth mesh (all garments of an outfit) and an animated body."""

    start: np.ndarray            # (N, 3) cloth start positions, m
    rest: np.ndarray             # (N, 3) rest shape (flat pattern, m); springs take lengths from it
    faces: np.ndarray            # (M, 3) int
    sew_pairs: np.ndarray        # (K, 2) int, loose edges pulled shut
    body_faces: np.ndarray       # (F, 3) int
    body_frames: np.ndarray      # (B, V, 3) body positions per simulated frame (already scheduled)
    cloth: dict = field(default_factory=dict)      # ClothSettings attribute -> value
    collision: dict = field(default_factory=dict)  # ClothCollisionSettings attribute -> value
    body_collision: dict = field(default_factory=dict)  # CollisionSettings attribute -> value
    gravity: float = 1.0         # share of the scene's gravity acting on the cloth
    record: tuple[int, ...] = ()  # frame indices (0-based) to return; () = last only
    pin: np.ndarray | None = None  # (N,) weights in [0, 1] of a pin group, optional
    # (N,) weights in [0, 1]: stiffness rises from the cloth's (0) to the *_stiffness_max
    # values of `cloth` (1) along it: stiffened bands (waistbands); optional
    band: np.ndarray | None = None


def write_pc2(path: str, frames: np.ndarray) -> None:
    """Point Cache 2 file: header + float32 xyz per vertex per frame."""
    frames = np.ascontiguousarray(frames, dtype="<f4")
    n_frames, n_verts = frames.shape[:2]
    with open(path, "wb") as f:
        f.write(struct.pack("<12siiffi", b"POINTCACHE2\0", 1, n_verts, 0.0, 1.0, n_frames))
        f.write(frames.tobytes())


def _mesh(bpy, name: str, verts: np.ndarray, faces: np.ndarray, loose: np.ndarray | None = None):
    me = bpy.data.meshes.new(name)
    edges = [] if loose is None else [tuple(map(int, e)) for e in loose]
    me.from_pydata(np.asarray(verts, np.float64).tolist(), edges, np.asarray(faces, np.int64).tolist())
    me.update(calc_edges=True)
    me.validate(clean_customdata=False)
    return me


def _set(obj, values: dict, what: str) -> None:
    for k, v in values.items():
        if not hasattr(obj, k):
            raise ValueError(f"cloth settings: {what} has no attribute {k!r}")
        setattr(obj, k, v)


def simulate(job: ClothJob, timings: dict | None = None) -> dict[int, np.ndarray]:
    """Run the job; -> {frame index: (N, 3) float32 cloth positions} for the recorded frames.

    `timings` (optional) gets the wall seconds of building the scene ("build_s"), of every
    frame ("frame_s", a list: the solver and collisions) and of the purge ("teardown_s"):
    what benchmarks/drape_profile.py splits a drape's time by."""
    import bpy

    clock = time.perf_counter
    t_start = clock()

    n_frames = len(job.body_frames)
    record = set(job.record or (n_frames - 1,))
    scene = bpy.data.scenes.new("cloth_sim")
    made_meshes, made_objects = [], []
    tmp = tempfile.mkdtemp(prefix="cloth_pc2_")
    pc2 = os.path.join(tmp, "body.pc2")
    try:
        scene.frame_start, scene.frame_end = 1, n_frames
        scene.render.fps = 24
        scene.use_gravity = True
        write_pc2(pc2, job.body_frames)

        body_me = _mesh(bpy, "sim_body", job.body_frames[0], job.body_faces)
        body = bpy.data.objects.new("sim_body", body_me)
        made_meshes.append(body_me)
        made_objects.append(body)
        scene.collection.objects.link(body)
        mc = body.modifiers.new("motion", "MESH_CACHE")
        mc.cache_format = "PC2"
        mc.filepath = pc2
        mc.frame_start = 1.0
        mc.forward_axis, mc.up_axis = "POS_Y", "POS_Z"  # PC2 holds Blender coordinates as-is
        body.modifiers.new("collision", "COLLISION")
        body.collision.use = True
        _set(body.collision, job.body_collision, "body collision")

        cloth_me = _mesh(bpy, "sim_cloth", job.start, job.faces, job.sew_pairs)
        if len(cloth_me.vertices) != len(job.start):
            raise RuntimeError("cloth mesh lost vertices while building (degenerate faces?)")
        cloth = bpy.data.objects.new("sim_cloth", cloth_me)
        made_meshes.append(cloth_me)
        made_objects.append(cloth)
        scene.collection.objects.link(cloth)
        cloth.shape_key_add(name="start", from_mix=False)
        flat = cloth.shape_key_add(name="flat", from_mix=False)
        flat.data.foreach_set("co", np.asarray(job.rest, np.float32).ravel())
        flat.value = 0.0
        for name, weights in (("pin", job.pin), ("band", job.band)):
            if weights is not None:
                vg = cloth.vertex_groups.new(name=name)
                for i in np.flatnonzero(np.asarray(weights) > 0):
                    vg.add([int(i)], float(weights[i]), "REPLACE")
        # Blender only hands the rest shape key to the cloth (CD_CLOTH_ORCO) when a constructive
        # modifier runs before it; a weld at distance 0 is one that changes nothing here.
        weld = cloth.modifiers.new("rest_shape_enabler", "WELD")
        weld.merge_threshold = 0.0
        weld.mode = "CONNECTED"
        md = cloth.modifiers.new("cloth", "CLOTH")
        s = md.settings
        s.use_sewing_springs = True
        s.rest_shape_key = flat
        if job.pin is not None:
            s.vertex_group_mass = "pin"
        if job.band is not None:  # weight 1 takes tension/compression/shear/bending *_max
            s.vertex_group_structural_stiffness = s.vertex_group_shear_stiffness = "band"
            s.vertex_group_bending = "band"
        _set(s, job.cloth, "cloth")
        _set(md.collision_settings, job.collision, "cloth collision")
        md.point_cache.frame_start, md.point_cache.frame_end = 1, n_frames
        s.effector_weights.gravity = float(job.gravity)

        out: dict[int, np.ndarray] = {}
        buf = np.empty(len(job.start) * 3, np.float32)
        layer = scene.view_layers[0]
        frame_s = []
        if timings is not None:
            timings["build_s"], timings["frame_s"] = clock() - t_start, frame_s
        with bpy.context.temp_override(scene=scene, view_layer=layer):
            for f in range(n_frames):
                t_frame = clock()
                scene.frame_set(f + 1)  # the cloth cache needs every frame, in order
                frame_s.append(clock() - t_frame)
                if f in record:
                    ev = cloth.evaluated_get(layer.depsgraph)
                    me = ev.to_mesh()
                    if len(me.vertices) != len(job.start):
                        raise RuntimeError(f"cloth has {len(me.vertices)} vertices after evaluation, "
                                           f"expected {len(job.start)} (coincident sewn vertices?)")
                    me.vertices.foreach_get("co", buf)
                    ev.to_mesh_clear()
                    out[f] = buf.reshape(-1, 3).copy()
        return out
    finally:
        t_end = clock()
        for o in made_objects:
            bpy.data.objects.remove(o, do_unlink=True)
        for me in made_meshes:
            bpy.data.meshes.remove(me)
        bpy.data.scenes.remove(scene)
        # shape keys, actions and point caches left without users go with the purge
        bpy.data.orphans_purge(do_local_ids=True, do_linked_ids=False, do_recursive=True)
        for path in (pc2, tmp):
            try:
                os.remove(path) if path == pc2 else os.rmdir(path)
            except OSError:
                pass
        if timings is not None:
            timings["teardown_s"] = clock() - t_end
