"""Texture database: procedural fabric families, user images, manifest, build, placement.

See docs/textures.md. The public API is re-exported here.
"""

from cloth_render.textures.builder import BuildError, build, ensure_built
from cloth_render.textures.choice import TextureChoice, draw_choice, uv_transform
from cloth_render.textures.colour import ALBEDO_MAX, ALBEDO_MIN
from cloth_render.textures.manifest import (
    ManifestError,
    TextureEntry,
    TextureLibrary,
    default_manifest,
    load_library,
)
from cloth_render.textures.sampling import sample_linear, texels
from cloth_render.textures.userfiles import UserImageError

__all__ = [
    "ALBEDO_MAX", "ALBEDO_MIN", "BuildError", "ManifestError", "TextureChoice", "TextureEntry",
    "TextureLibrary", "UserImageError", "build", "default_manifest", "draw_choice", "ensure_built",
    "load_library", "sample_linear", "texels", "uv_transform",
]
