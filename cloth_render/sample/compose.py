"""Spec + drape + body -> the declarative scene and its per-render variant (pure)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from cloth_render.dataset.passes import SEG_ACCESSORIES, SEG_SKIN, garment_label, seg_names
from cloth_render.sample import camera as cam
from cloth_render.sample.spec import DrapeSpec, VariantSpec
from cloth_render.scene.desc import (
    STITCH_ATTRIBUTES,
    CameraDesc,
    Material,
    MeshDesc,
    SceneDesc,
    Variant,
)
from cloth_render.scene.shell import thicken
from cloth_render.scene.stitching import distances
from cloth_render.textures import TextureLibrary, uv_transform

BODY = "body"
# Skin and cloth are matte; Oren-Nayar roughness keeps them diffuse-only (the identity holds).
SKIN_ROUGHNESS = 0.5
CLOTH_ROUGHNESS = 0.8
HAIR_ROUGHNESS = 0.5       # hair is diffuse too: strands come from its geometry and albedo


def garment_name(i: int) -> str:
    return f"garment{i}"


@dataclass
class DrapedScene:
    """The geometry of one drape, ready to build once and render many times."""
    desc: SceneDesc
    centre_garments: np.ndarray
    radius_garments: float
    centre_body: np.ndarray
    radius_body: float
    item_parts: dict[str, tuple[str, ...]] = field(default_factory=dict)   # accessory kind -> part names
    labels: dict[int, str] = field(default_factory=dict)   # segmentation value -> what it is (the JSON's "labels")


def bounding_sphere(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre of the axis-aligned box and the radius enclosing every point (cheap, tight enough)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    return centre, float(np.linalg.norm(points - centre, axis=1).max())


def thickness_of(outfit, enabled: bool = True) -> list[float]:
    """Each garment's rendered cloth thickness (m) from its fabric (fabrics.yaml thickness_mm);
    zeros when disabled (the config's garments.thickness: false)."""
    return [float(g.fabric_params.get("thickness_mm", 0.0)) / 1000.0 if enabled else 0.0 for g in outfit.garments]


def build_scene(body_vertices: np.ndarray, body_faces: np.ndarray, body_uv: np.ndarray,
                garments: list, thickness_m: Sequence[float] = (), items: Sequence = ()) -> DrapedScene:
    """body_uv: (M, 3, 2) per corner; garments: DrapedGarment objects (docs/CONTRACTS.md);
    thickness_m: each garment's cloth thickness (scene/shell.py; missing or 0 = a sheet);
    items: placed accessories (accessories/place.PlacedItem), one mesh and label per kind."""
    meshes = [MeshDesc(BODY, np.asarray(body_vertices, np.float32), np.asarray(body_faces, np.int32),
                       SEG_SKIN, uv=np.asarray(body_uv, np.float32))]
    for i, g in enumerate(garments):
        t = float(thickness_m[i]) if i < len(thickness_m) else 0.0
        # thread distances ride with the UVs through the shell (both are per-corner flat data)
        corner = np.concatenate([np.asarray(g.uv, np.float32),
                                 distances(g.faces, g.uv, getattr(g, "face_panel", None),
                                           getattr(g, "details", None))], axis=2)
        v, f, corner, mi = thicken(g.vertices, g.faces, corner, g.panel_group, t)
        attrs = {name: corner[..., 2 + k] for k, name in enumerate(STITCH_ATTRIBUTES)}
        meshes.append(MeshDesc(garment_name(i), v, f, garment_label(i, g.garment_type), uv=corner[..., :2],
                               material_index=mi, corner_attributes=attrs))
    cloth = np.concatenate([m.vertices for m in meshes[1:]]) if garments else meshes[0].vertices
    cg, rg = bounding_sphere(cloth)
    cb, rb = bounding_sphere(meshes[0].vertices)
    parts = {}
    for it in items:     # after the framing: the camera frames the garments (or body) as before
        m = it.mesh
        meshes.append(MeshDesc(it.kind, np.asarray(m.vertices, np.float32), np.asarray(m.faces, np.int32),
                               SEG_ACCESSORIES[it.kind], uv=np.asarray(m.uv, np.float32),
                               material_index=np.asarray(m.part, np.int32)))
        parts[it.kind] = tuple(m.parts)
    scarves = sum(g.garment_type == "scarf" for g in garments)
    labels = seg_names(len(garments) - scarves, tuple(parts) + (("scarf",) if scarves else ()))
    return DrapedScene(SceneDesc(meshes), cg, rg, cb, rb, parts, labels)


def texture_material(c, textures: TextureLibrary, roughness: float, stitch=None) -> Material:
    """A texture choice as a diffuse material (UVs in metres, as on the flats)."""
    entry = textures.by_id(c.texture_id)
    m = np.asarray(uv_transform(c, entry), float)
    return Material(f"{c.texture_id}", texture=str(entry.path), colour_space=entry.colour_space,
                    uv_transform=tuple(tuple(float(x) for x in row) for row in m),
                    roughness=roughness, stitch=stitch)


def item_materials(drape: DrapeSpec, v: VariantSpec, scene: DrapedScene, textures: TextureLibrary) -> dict:
    """Each placed accessory's materials by part: hair takes the drape's hair albedo, every
    other part its variant's texture."""
    mats = {}
    choices = dict(v.accessory_textures)
    for kind, parts in scene.item_parts.items():
        if kind not in choices or len(choices[kind]) != len(parts):
            got = len(choices[kind]) if kind in choices else "no"
            raise ValueError(f"{kind}: {len(parts)} parts but {got} texture choices in the variant "
                             "(draw_variant(..., items=scene.item_parts.items()) draws them)")
        hair = tuple(drape.accessories.hair_albedo) if drape.accessories is not None else (0.1, 0.07, 0.05)
        mats[kind] = tuple(Material("hair", hair, roughness=HAIR_ROUGHNESS) if part == "hair"
                           else texture_material(c, textures, CLOTH_ROUGHNESS)
                           for part, c in zip(parts, choices[kind]))
    return mats


def variant(drape: DrapeSpec, v: VariantSpec, scene: DrapedScene, textures: TextureLibrary,
            resolution: int) -> tuple[Variant, dict]:
    """The Variant for Blender plus the realised values (camera pose) for the sample JSON."""
    mats: dict[str, tuple[Material, ...]] = {
        BODY: (Material("skin", tuple(drape.body.skin_albedo), roughness=SKIN_ROUGHNESS),)}
    for gi, choices in enumerate(v.textures):
        name = garment_name(gi)
        mesh = next(m for m in scene.desc.meshes if m.name == name)
        n_groups = int(mesh.material_index.max()) + 1 if len(mesh.faces) else 1
        if len(choices) < n_groups:
            raise ValueError(f"{name}: {n_groups} panel groups but only {len(choices)} texture choices")
        stitch = v.stitches[gi] if gi < len(v.stitches) else None
        mats[name] = tuple(texture_material(choices[k], textures, CLOTH_ROUGHNESS, stitch) for k in range(n_groups))
    mats.update(item_materials(drape, v, scene, textures))
    if v.camera.framing == "body":
        centre, radius = scene.centre_body, scene.radius_body
    else:
        centre, radius = scene.centre_garments, scene.radius_garments
    eye, rot = cam.place(v.camera, centre, radius)
    camera = CameraDesc(tuple(float(x) for x in eye), tuple(tuple(float(x) for x in r) for r in rot),
                        v.camera.focal_mm)
    realised = {"camera_location": list(camera.location), "camera_rotation": [list(r) for r in camera.rotation],
                "subject_centre": [float(x) for x in centre], "subject_radius": radius,
                "resolution": resolution}
    return Variant(mats, v.lighting, tuple(float(x) for x in centre), camera, v.render_seed), realised
