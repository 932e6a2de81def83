"""Declarative scene objects (meshes, materials, camera, lights): pure data that the sampler
builds (cloth_render/sample/compose.py) and the renderer reads (cloth_render/blender/scene.py)."""
