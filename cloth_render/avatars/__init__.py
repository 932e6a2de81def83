"""Avatars: Anny bodies, skin albedos, the pose library and the rest -> pose transition.

Contract in docs/CONTRACTS.md ("Avatars"); details in docs/avatars.md.
"""

from cloth_render.avatars.body import (
    BodyRanges,
    BodySpec,
    ManifestError,
    default_body,
    draw_body,
    load_body_ranges,
)
from cloth_render.avatars.model import AvatarModel, get_model
from cloth_render.avatars.poses import (
    PoseLibrary,
    PoseSpec,
    draw_pose,
    load_pose_library,
    perturb,
)

__all__ = [
    "AvatarModel", "BodyRanges", "BodySpec", "ManifestError", "PoseLibrary", "PoseSpec",
    "default_body", "draw_body", "draw_pose", "get_model", "load_body_ranges",
    "load_pose_library", "perturb",
]
