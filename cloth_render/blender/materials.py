"""Diffuse-only materials and the hemisphere world, built once and then only re-valued.

A variant swaps textures and colours by setting node inputs and the image
datablock; node trees are never rebuilt between renders of one drape.
"""

from __future__ import annotations

from pathlib import Path

import bpy

from cloth_render.scene.desc import Material

_IMAGE_CACHE: dict[tuple[str, str], bpy.types.Image] = {}


def _socket(sockets, name: str, kind: str):
    """The Mix node has one socket per data type under the same name; pick by type."""
    return next(s for s in sockets if s.name == name and s.type == kind)


def _clear(nt: bpy.types.NodeTree) -> None:
    for n in list(nt.nodes):
        nt.nodes.remove(n)


def new_material(name: str) -> bpy.types.Material:
    """Diffuse BSDF fed by an image sampled at affinely mapped UVs, or a flat colour."""
    mat = bpy.data.materials.new(name)
    nt = mat.node_tree
    _clear(nt)
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.name = "bsdf"
    uv = nt.nodes.new("ShaderNodeUVMap")
    # texture coordinate = M @ (u, v, 1): two dot products plus the translation column
    rows = []
    for i in range(2):
        dot = nt.nodes.new("ShaderNodeVectorMath")
        dot.operation = "DOT_PRODUCT"
        dot.name = f"row{i}"
        add = nt.nodes.new("ShaderNodeMath")
        add.operation = "ADD"
        add.name = f"offset{i}"
        nt.links.new(uv.outputs["UV"], dot.inputs[0])
        nt.links.new(dot.outputs["Value"], add.inputs[0])
        rows.append(add)
    combine = nt.nodes.new("ShaderNodeCombineXYZ")
    nt.links.new(rows[0].outputs[0], combine.inputs["X"])
    nt.links.new(rows[1].outputs[0], combine.inputs["Y"])
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.name = "texture"
    tex.interpolation = "Linear"
    tex.extension = "REPEAT"
    nt.links.new(combine.outputs["Vector"], tex.inputs["Vector"])
    nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    return mat


def _image(path: str, colour_space: str) -> bpy.types.Image:
    key = (str(Path(path).resolve()), colour_space)
    img = _IMAGE_CACHE.get(key)
    if img is None or img.name not in bpy.data.images:
        try:
            img = bpy.data.images.load(key[0], check_existing=True)
        except RuntimeError as exc:
            raise ValueError(f"{path}: texture cannot be loaded by Blender ({exc})") from None
        img.colorspace_settings.name = "sRGB" if colour_space.lower() == "srgb" else "Non-Color"
        _IMAGE_CACHE[key] = img
    return img


def apply(mat: bpy.types.Material, m: Material) -> None:
    nt = mat.node_tree
    bsdf, tex = nt.nodes["bsdf"], nt.nodes["texture"]
    bsdf.inputs["Roughness"].default_value = m.roughness
    for link in list(nt.links):
        if link.to_node == bsdf and link.to_socket.name == "Color":
            nt.links.remove(link)
    if m.texture is None:
        bsdf.inputs["Color"].default_value = (*m.albedo, 1.0)
        return
    tex.image = _image(m.texture, m.colour_space)
    for i in range(2):
        row = m.uv_transform[i]
        nt.nodes[f"row{i}"].inputs[1].default_value = (row[0], row[1], 0.0)
        nt.nodes[f"offset{i}"].inputs[1].default_value = row[2]
    nt.links.new(tex.outputs["Color"], bsdf.inputs["Color"])


def forget_images() -> None:
    """Drop textures no material uses any more (called when a drape's scene is torn down)."""
    for key, img in list(_IMAGE_CACHE.items()):
        if img.name in bpy.data.images and img.users == 0:
            bpy.data.images.remove(img)
        _IMAGE_CACHE.pop(key, None)


def hemisphere_world(scene: bpy.types.Scene) -> bpy.types.World:
    """World light: full strength from the upper hemisphere, `ground` fraction from below."""
    world = bpy.data.worlds.new("hemisphere")
    scene.world = world
    nt = world.node_tree
    _clear(nt)
    out = nt.nodes.new("ShaderNodeOutputWorld")
    bg = nt.nodes.new("ShaderNodeBackground")
    bg.name = "background"
    coords = nt.nodes.new("ShaderNodeTexCoord")
    sep = nt.nodes.new("ShaderNodeSeparateXYZ")
    # A narrow smooth step at the horizon instead of a hard edge keeps importance sampling tame.
    step = nt.nodes.new("ShaderNodeMapRange")
    step.name = "horizon"
    step.interpolation_type = "SMOOTHSTEP"
    step.inputs["From Min"].default_value = -0.02
    step.inputs["From Max"].default_value = 0.02
    scale = nt.nodes.new("ShaderNodeMath")
    scale.operation = "MULTIPLY"
    scale.name = "strength"
    body = nt.nodes.new("ShaderNodeBlackbody")
    body.name = "temperature"
    # temperature 0 means white light: mix factor 0 bypasses the blackbody colour
    tint = nt.nodes.new("ShaderNodeMix")
    tint.data_type = "RGBA"
    tint.name = "tint"
    _socket(tint.inputs, "A", "RGBA").default_value = (1.0, 1.0, 1.0, 1.0)
    nt.links.new(coords.outputs["Generated"], sep.inputs["Vector"])
    nt.links.new(sep.outputs["Z"], step.inputs["Value"])
    nt.links.new(step.outputs["Result"], scale.inputs[0])
    nt.links.new(scale.outputs[0], bg.inputs["Strength"])
    nt.links.new(body.outputs["Color"], _socket(tint.inputs, "B", "RGBA"))
    nt.links.new(_socket(tint.outputs, "Result", "RGBA"), bg.inputs["Color"])
    nt.links.new(bg.outputs["Background"], out.inputs["Surface"])
    return world


def set_world(world: bpy.types.World, strength: float, ground_fraction: float, temperature_k: float) -> None:
    nt = world.node_tree
    nt.nodes["horizon"].inputs["To Min"].default_value = ground_fraction
    nt.nodes["horizon"].inputs["To Max"].default_value = 1.0
    nt.nodes["strength"].inputs[1].default_value = strength
    nt.nodes["temperature"].inputs["Temperature"].default_value = max(temperature_k, 800.0)
    _socket(nt.nodes["tint"].inputs, "Factor", "VALUE").default_value = 1.0 if temperature_k > 0 else 0.0
