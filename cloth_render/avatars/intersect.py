"""Measured self-intersection of a posed body.

Triangle-triangle intersection tests (separating axis theorem, on Anny's own
warp kernel, `anny.utils.collision`) between triangles that share no skinning
bone: two faces whose vertices are both weighted to some common bone are
neighbours on the skin and may touch; any other pair that intersects is skin
passing through skin (an arm through the torso, a thigh through the other
thigh, fingers through a hip). The measure is the total area of such faces;
a body fails when it exceeds a threshold (docs/avatars.md says how the
threshold was set).

Each colliding face is attributed to a coarse body part (by its dominant
skinning bone) so a report says *what* went through *what*.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np

# Total area of skin passing through non-neighbouring skin that a pose may have (docs/avatars.md).
DEFAULT_MAX_AREA_CM2 = 4.0


def coarse_part(bone: str) -> str:
    """Bone label -> a part name for reports ('arm.L', 'hand.R', 'torso', ...)."""
    side = bone[-2:] if bone[-2:] in (".L", ".R") else ""
    b = bone[:-2] if side else bone
    if b.startswith(("finger", "metacarpal", "wrist")):
        part = "hand"
    elif b.startswith("lowerarm"):
        part = "forearm"
    elif b.startswith(("upperarm", "shoulder")):
        part = "upperarm"
    elif b.startswith("upperleg"):
        part = "thigh"
    elif b.startswith("lowerleg"):
        part = "shin"
    elif b.startswith(("foot", "toe")):
        part = "foot"
    elif b.startswith(("neck", "head", "eye", "jaw", "tongue")):
        part, side = "head", ""
    else:               # root, pelvis, spine, clavicle
        part, side = "torso", ""
    return part + side


@dataclass(frozen=True)
class IntersectionReport:
    area_cm2: float                     # total area of faces that intersect a non-neighbour face
    n_faces: int
    pairs_cm2: dict[str, float] = field(default_factory=dict)   # "partA/partB" -> area

    def passed(self, max_area_cm2: float = DEFAULT_MAX_AREA_CM2) -> bool:
        return self.area_cm2 <= max_area_cm2

    def worst(self) -> str:
        if not self.pairs_cm2:
            return "none"
        k = max(self.pairs_cm2, key=self.pairs_cm2.get)
        return f"{k} {self.pairs_cm2[k]:.1f} cm^2"


class SelfIntersection:
    """Built once per model (compiles the warp kernel on first use, ~4 s, then cached on disk)."""

    def __init__(self, model) -> None:
        from anny.utils.collision import SelfInterpenetrationModule

        self._module = SelfInterpenetrationModule(model._anny)
        self.faces = model.faces
        dominant = model.skin_bone_indices[np.arange(model.n_vertices), np.argmax(model.skin_bone_weights, axis=1)]
        part_names = sorted({coarse_part(b) for b in model.bone_labels})
        part_of_bone = np.array([part_names.index(coarse_part(b)) for b in model.bone_labels])
        self.part_names = part_names
        self.face_part = part_of_bone[dominant[self.faces[:, 0]]]

    def measure(self, vertices: np.ndarray) -> IntersectionReport:
        import torch

        v = torch.as_tensor(np.ascontiguousarray(vertices, dtype=np.float32))
        other = self._module.detect_self_intersections(v).cpu().numpy()
        hit = np.nonzero(other >= 0)[0]
        if len(hit) == 0:
            return IntersectionReport(0.0, 0, {})
        tri = np.asarray(vertices, dtype=np.float64)[self.faces[hit]]
        area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1) * 1e4
        pairs: dict[str, float] = {}
        for a, b, s in zip(self.face_part[hit], self.face_part[other[hit]], area):
            key = "/".join(sorted((self.part_names[a], self.part_names[b])))
            pairs[key] = pairs.get(key, 0.0) + float(s)
        return IntersectionReport(float(area.sum()), int(len(hit)), dict(sorted(pairs.items())))


_CHECKER: SelfIntersection | None = None
_LOCK = threading.Lock()


def get_checker() -> SelfIntersection:
    global _CHECKER
    with _LOCK:
        if _CHECKER is None:
            from cloth_render.avatars.model import get_model
            _CHECKER = SelfIntersection(get_model())
        return _CHECKER


def check_pose(body, pose) -> IntersectionReport:
    """Measure the posed body; callers compare with `report.passed(max_area_cm2)`."""
    from cloth_render.avatars.model import get_model

    return get_checker().measure(get_model().posed(body, pose))
