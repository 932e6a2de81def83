"""Diffuse-only materials and the hemisphere world, built once and then only re-valued.

A variant swaps textures and colours by setting node inputs and the image
datablock; node trees are never rebuilt between renders of one drape.
"""

from __future__ import annotations

from pathlib import Path

import bpy

from cloth_render.scene.desc import STITCH_ATTRIBUTES, Material, Stitch

_IMAGE_CACHE: dict[tuple[str, str], bpy.types.Image] = {}


def _socket(sockets, name: str, kind: str):
    """The Mix node has one socket per data type under the same name; pick by type."""
    return next(s for s in sockets if s.name == name and s.type == kind)


def _clear(nt: bpy.types.NodeTree) -> None:
    for n in list(nt.nodes):
        nt.nodes.remove(n)


def new_material(name: str) -> bpy.types.Material:
    """Diffuse BSDF fed by an image sampled at affinely mapped UVs, or a flat colour, with
    thread drawn over it along seams and hems (off unless the Material has a Stitch)."""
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
    flat = nt.nodes.new("ShaderNodeRGB")
    flat.name = "flat"
    base = nt.nodes.new("NodeReroute")   # the fabric colour: texture or flat, chosen in apply()
    base.name = "base"
    _stitch_nodes(nt, base)
    nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
    return mat


def _math(nt, op: str, name: str | None = None, value: float | None = None):
    node = nt.nodes.new("ShaderNodeMath")
    node.operation = op
    if name:
        node.name = name
    if value is not None:
        node.inputs[1].default_value = value
    return node


def _stitch_nodes(nt: bpy.types.NodeTree, base) -> None:
    """colour = mix(base, thread, on * [|seam_distance - seam offset| < w/2 or the same for hems]),
    thread = mix(base * tone, contrast colour, contrast); distances interpolate per corner."""
    masks = []
    for attr_name, key in zip(STITCH_ATTRIBUTES, ("seam", "hem")):
        attr = nt.nodes.new("ShaderNodeAttribute")
        attr.attribute_type = "GEOMETRY"
        attr.attribute_name = attr_name
        sub = _math(nt, "SUBTRACT", f"{key}_offset")
        absolute = _math(nt, "ABSOLUTE")
        near = _math(nt, "LESS_THAN", f"{key}_halfwidth")
        nt.links.new(attr.outputs["Fac"], sub.inputs[0])
        nt.links.new(sub.outputs[0], absolute.inputs[0])
        nt.links.new(absolute.outputs[0], near.inputs[0])
        masks.append(near)
    either = _math(nt, "MAXIMUM")
    nt.links.new(masks[0].outputs[0], either.inputs[0])
    nt.links.new(masks[1].outputs[0], either.inputs[1])
    on = _math(nt, "MULTIPLY", "stitch_on", 0.0)
    nt.links.new(either.outputs[0], on.inputs[0])
    toned = nt.nodes.new("ShaderNodeVectorMath")
    toned.operation = "SCALE"
    toned.name = "tone"
    nt.links.new(base.outputs[0], toned.inputs[0])
    thread = nt.nodes.new("ShaderNodeMix")
    thread.data_type = "RGBA"
    thread.name = "thread"
    nt.links.new(toned.outputs["Vector"], _socket(thread.inputs, "A", "RGBA"))
    cloth = nt.nodes.new("ShaderNodeMix")
    cloth.data_type = "RGBA"
    cloth.name = "cloth"
    nt.links.new(on.outputs[0], _socket(cloth.inputs, "Factor", "VALUE"))
    nt.links.new(base.outputs[0], _socket(cloth.inputs, "A", "RGBA"))
    nt.links.new(_socket(thread.outputs, "Result", "RGBA"), _socket(cloth.inputs, "B", "RGBA"))
    nt.links.new(_socket(cloth.outputs, "Result", "RGBA"), nt.nodes["bsdf"].inputs["Color"])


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
    bsdf, tex, base = nt.nodes["bsdf"], nt.nodes["texture"], nt.nodes["base"]
    bsdf.inputs["Roughness"].default_value = m.roughness
    for link in list(nt.links):
        if link.to_node == base:
            nt.links.remove(link)
    if m.texture is None:
        nt.nodes["flat"].outputs[0].default_value = (*m.albedo, 1.0)
        nt.links.new(nt.nodes["flat"].outputs[0], base.inputs[0])
    else:
        tex.image = _image(m.texture, m.colour_space)
        for i in range(2):
            row = m.uv_transform[i]
            nt.nodes[f"row{i}"].inputs[1].default_value = (row[0], row[1], 0.0)
            nt.nodes[f"offset{i}"].inputs[1].default_value = row[2]
        nt.links.new(tex.outputs["Color"], base.inputs[0])
    _apply_stitch(nt, m.stitch)


def _apply_stitch(nt: bpy.types.NodeTree, st: Stitch | None) -> None:
    nt.nodes["stitch_on"].inputs[1].default_value = 0.0 if st is None else 1.0
    if st is None:
        return
    nt.nodes["seam_offset"].inputs[1].default_value = st.seam_offset_m
    nt.nodes["hem_offset"].inputs[1].default_value = st.hem_offset_m
    nt.nodes["seam_halfwidth"].inputs[1].default_value = 0.5 * st.width_m
    nt.nodes["hem_halfwidth"].inputs[1].default_value = 0.5 * st.width_m
    nt.nodes["tone"].inputs["Scale"].default_value = st.tone
    thread = nt.nodes["thread"]
    _socket(thread.inputs, "Factor", "VALUE").default_value = 0.0 if st.colour is None else 1.0
    _socket(thread.inputs, "B", "RGBA").default_value = (*(st.colour or (0.0, 0.0, 0.0)), 1.0)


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
