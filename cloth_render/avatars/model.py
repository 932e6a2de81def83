"""The Anny body model, wrapped once per process, in the project's world frame.

World frame (docs/CONTRACTS.md): Z-up, metres, the body faces -Y, centred on
x = y = 0 at the pelvis, feet on z = 0. Anny is already Z-up, metres, faces -Y
and puts the root bone's head (the pelvis) at the origin; every mesh is only
lifted so that the lowest vertex of *that frame* touches z = 0 (a bent knee
or a raised heel would otherwise float or sink the body; the per-frame offset
is a continuous function of the pose, so the transition stays smooth).

Poses are Anny 'local-ref' deltas: one rotation per bone about its head, in
the rest pose's world-aligned axes, composed down the kinematic chain (a child
inherits its parent's rotation). Each rotation is a rotation vector in degrees,
(x, y, z) = angle * unit axis: a hinge bends by `angle * axis`, small
perturbations add, and slerp from identity is a plain scaling of the vector.
docs/avatars.md gives the sign of each joint.
"""

from __future__ import annotations

import os
import threading
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import torch

from cloth_render.avatars.body import BodySpec

if TYPE_CHECKING:  # poses.py reads the rig's bone names from this module at run time
    from cloth_render.avatars.poses import PoseSpec

# Anny builds its cache on first construction; a user's clone keeps it in the
# project's cache dir instead of the home directory.
DEFAULT_CACHE_DIR = Path(__file__).resolve().parents[2] / ".cache" / "anny"

_MODEL: "AvatarModel | None" = None
_LOCK = threading.Lock()


class AvatarModel:
    """Anny (default rig and topology) with numpy-in, numpy-out calls."""

    def __init__(self, anny_model) -> None:
        self._anny = anny_model
        self.bone_labels: list[str] = list(anny_model.bone_labels)
        self.bone_index = {b: i for i, b in enumerate(self.bone_labels)}
        self.bone_parents = np.asarray(anny_model.bone_parents, dtype=np.int64)
        self.faces = anny_model.faces.detach().cpu().numpy().astype(np.int32)
        if self.faces.shape[1] != 3:
            raise ValueError(f"expected a triangle topology, got faces {self.faces.shape}")
        self.uv = anny_model.texture_coordinates.detach().cpu().numpy().astype(np.float32)
        self.face_uv = anny_model.face_texture_coordinate_indices.detach().cpu().numpy().astype(np.int32)
        self.skin_bone_indices = anny_model.vertex_bone_indices.detach().cpu().numpy().astype(np.int64)
        self.skin_bone_weights = anny_model.vertex_bone_weights.detach().cpu().numpy()
        self.n_vertices = int(self.skin_bone_indices.shape[0])

    # -- pose parameters -------------------------------------------------
    def deltas(self, rotations_deg: dict[str, tuple[float, float, float]], scale: np.ndarray | None = None) -> torch.Tensor:
        """(B, J, 4, 4) Anny delta transforms; scale (B,) in [0, 1] walks each
        rotation from identity along its arc: slerp(I, R, s) = exp(s log R)."""
        import roma

        scale = np.ones(1) if scale is None else np.asarray(scale, dtype=np.float64)
        n = len(scale)
        out = torch.eye(4, dtype=torch.float64).repeat(n, len(self.bone_labels), 1, 1)
        if not rotations_deg:
            return out
        names = list(rotations_deg)
        unknown = [b for b in names if b not in self.bone_index]
        if unknown:
            raise KeyError(f"unknown Anny bone(s) {unknown}")
        rotvec = torch.as_tensor(np.deg2rad(np.array([rotations_deg[b] for b in names], dtype=np.float64)))
        s = torch.as_tensor(scale)[:, None, None]
        frames = roma.rotvec_to_rotmat(s * rotvec[None])  # (B, K, 3, 3)
        idx = [self.bone_index[b] for b in names]
        out[:, idx, :3, :3] = frames
        return out

    def _phenotype(self, body: BodySpec) -> dict[str, float]:
        unknown = set(body.phenotype) - set(self._anny.phenotype_labels)
        if unknown:
            raise KeyError(f"unknown phenotype(s) {sorted(unknown)}; Anny has {self._anny.phenotype_labels}")
        return {k: float(v) for k, v in body.phenotype.items()}

    def _forward(self, body: BodySpec, deltas: torch.Tensor) -> tuple[np.ndarray, np.ndarray]:
        """World-frame vertices (B, V, 3) float32 and bone poses (B, J, 4, 4) float64."""
        with torch.no_grad():
            out = self._anny(pose_parameters=deltas, phenotype_kwargs=self._phenotype(body))
        verts = out["vertices"].cpu().numpy()
        # In 'local-ref' the root's delta is its world pose, so with our
        # rotation-only deltas the root bone's head (the pelvis) sits at the
        # origin: x, y are already centred; only z needs grounding.
        offset = np.zeros((verts.shape[0], 1, 3))
        offset[..., 2] = -verts[..., 2].min(axis=1, keepdims=True)
        bones = out["bone_poses"].cpu().numpy().copy()
        bones[..., :3, 3] += offset
        return (verts + offset).astype(np.float32), bones

    # -- the contract ----------------------------------------------------
    def rest(self, body: BodySpec) -> np.ndarray:
        return self._forward(body, self.deltas({}))[0][0]

    def posed(self, body: BodySpec, pose: PoseSpec | dict) -> np.ndarray:
        rot = getattr(pose, "rotations_deg", pose)
        return self._forward(body, self.deltas(rot))[0][0]

    def transition(self, body: BodySpec, pose: PoseSpec | dict, n_frames: int, ease: bool = True) -> np.ndarray:
        """(n_frames, V, 3): frame 0 = rest, last = target. Each bone's rotation
        is slerped from identity; `ease` applies smoothstep to the time so the
        body starts and stops at rest velocity (the cloth solver then sees no
        sudden jerk at either end)."""
        if n_frames < 2:
            raise ValueError(f"transition needs n_frames >= 2, got {n_frames}")
        t = np.linspace(0.0, 1.0, n_frames)
        if ease:
            t = t * t * (3.0 - 2.0 * t)
        rot = getattr(pose, "rotations_deg", pose)
        return self._forward(body, self.deltas(rot, t))[0]

    def bone_heads(self, body: BodySpec, pose: PoseSpec | dict | None = None) -> np.ndarray:
        """(J, 3) posed bone heads in the world frame (for checks and previews)."""
        rot = {} if pose is None else (getattr(pose, "rotations_deg", pose))
        _, bones = self._forward(body, self.deltas(rot))
        return bones[0, :, :3, 3]


def get_model() -> AvatarModel:
    """The process-wide model (built on first call; Anny's cache in ANNY_CACHE_DIR)."""
    global _MODEL
    with _LOCK:
        if _MODEL is None:
            os.environ.setdefault("ANNY_CACHE_DIR", str(DEFAULT_CACHE_DIR))
            import anny

            _MODEL = AvatarModel(anny.Anny())
        return _MODEL
