"""The pose library (assets_manifest/poses.yaml): loading, validation, perturbation.

A pose is a set of bone rotations in Anny's 'local-ref' parameterisation:
rotation vectors in degrees ((x, y, z) = angle * unit axis) in the rest pose's
world-aligned axes, about the bone's head, inherited by the bone's children
(docs/avatars.md has the sign of each joint). `symmetric:` entries name the avatar's left bone (`.L`, +X side)
and are mirrored onto `.R` by the reflection X -> -X, under which a rotation
vector (a pseudovector) (x, y, z) becomes (x, -y, -z). Joint limits and perturbation scales follow the
same rule, so the file only states one side.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from cloth_render.avatars.body import MANIFEST_DIR, read_manifest
from cloth_render.configio import ManifestError

POSES_YAML = MANIFEST_DIR / "poses.yaml"
AXES = ("x", "y", "z")
Angles = tuple[float, float, float]


@dataclass(frozen=True)
class PoseSpec:
    name: str
    rotations_deg: dict[str, Angles]          # library pose + perturbation, ready to apply
    perturbation_deg: dict[str, Angles] = field(default_factory=dict)
    # Limb chain -> factor its rotations were scaled by to clear a
    # self-intersection (avatars/fit.py); empty when the pose needed no repair.
    # perturbation_deg already includes the repair: rotations = library + perturbation.
    repair_scale: dict[str, float] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name,
                "rotations_deg": {b: list(a) for b, a in self.rotations_deg.items()},
                "perturbation_deg": {b: list(a) for b, a in self.perturbation_deg.items()},
                "repair_scale": dict(self.repair_scale)}

    @staticmethod
    def from_dict(d: dict[str, Any]) -> "PoseSpec":
        def angles(m):
            return {str(b): tuple(float(v) for v in a) for b, a in m.items()}
        return PoseSpec(str(d["name"]), angles(d["rotations_deg"]), angles(d.get("perturbation_deg", {})),
                        {str(k): float(v) for k, v in d.get("repair_scale", {}).items()})


@dataclass(frozen=True)
class PoseLibrary:
    poses: tuple[PoseSpec, ...]                       # unperturbed library poses
    limits: dict[str, tuple[Angles, Angles]]          # bone -> (min xyz, max xyz) degrees
    sigma: dict[str, Angles]                          # bone -> perturbation std dev, degrees
    path: str = ""

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.poses]

    def get(self, name: str) -> PoseSpec:
        for p in self.poses:
            if p.name == name:
                return p
        raise KeyError(f"{self.path}: no pose named {name!r}; have {self.names}")


def mirror_bone(bone: str) -> str | None:
    if bone.endswith(".L"):
        return bone[:-2] + ".R"
    if bone.endswith(".R"):
        return bone[:-2] + ".L"
    return None


def mirror_angles(a: Sequence[float]) -> Angles:
    return (float(a[0]), -float(a[1]), -float(a[2]))


def mirror_range(lo: Sequence[float], hi: Sequence[float]) -> tuple[Angles, Angles]:
    """Mirrored box: negating an axis swaps its min and max."""
    return ((float(lo[0]), -float(hi[1]), -float(hi[2])), (float(hi[0]), -float(lo[1]), -float(lo[2])))


class _Checker:
    """Validation helpers whose errors all name the file, the pose and the field."""

    def __init__(self, path):
        self.path = path

    def fail(self, where: str, why: str):
        raise ManifestError(self.path, where, why)

    def mapping(self, where: str, v, allow_none=False) -> dict:
        if v is None and allow_none:
            return {}
        if not isinstance(v, dict):
            self.fail(where, f"expected a mapping, got {type(v).__name__}")
        return v

    def triple(self, where: str, v, lo=-180.0, hi=180.0) -> Angles:
        if not isinstance(v, (list, tuple)) or len(v) != 3:
            self.fail(where, f"expected [x, y, z] degrees, got {v!r}")
        out = []
        for axis, c in zip(AXES, v):
            if isinstance(c, bool) or not isinstance(c, (int, float)) or not np.isfinite(c):
                self.fail(f"{where}.{axis}", f"expected a finite angle in degrees, got {c!r}")
            if not lo <= c <= hi:
                self.fail(f"{where}.{axis}", f"{c} is outside [{lo}, {hi}] degrees")
            out.append(float(c))
        return tuple(out)

    def bone(self, where: str, bone, bones: set[str], left_only=False) -> str:
        if not isinstance(bone, str) or bone not in bones:
            self.fail(where, f"unknown bone {bone!r} (not in Anny's rig)")
        if left_only and not bone.endswith(".L"):
            self.fail(where, f"symmetric entries name the left bone (*.L), got {bone!r}")
        return bone


def _sided(ck: _Checker, section: str, raw: dict, bones: set[str], left_only: bool) -> dict[str, Any]:
    """Bone -> raw value, with `.L` entries of a symmetric section mirrored onto `.R`."""
    out = {}
    for bone, v in raw.items():
        ck.bone(f"{section}.{bone}", bone, bones, left_only)
        out[bone] = v
    return out


def _limits(ck: _Checker, raw, bones) -> dict[str, tuple[Angles, Angles]]:
    out = {}
    for bone, v in _sided(ck, "joint_limits", ck.mapping("joint_limits", raw), bones, False).items():
        v = ck.mapping(f"joint_limits.{bone}", v)
        for k in ("min", "max"):
            if k not in v:
                ck.fail(f"joint_limits.{bone}.{k}", "missing")
        lo, hi = ck.triple(f"joint_limits.{bone}.min", v["min"]), ck.triple(f"joint_limits.{bone}.max", v["max"])
        if any(a > b for a, b in zip(lo, hi)):
            ck.fail(f"joint_limits.{bone}", f"min {list(lo)} exceeds max {list(hi)}")
        out[bone] = (lo, hi)
        m = mirror_bone(bone)
        if m is not None and m not in raw:
            out[m] = mirror_range(lo, hi)
    return out


def _sigma(ck: _Checker, raw, limits) -> dict[str, Angles]:
    out = {}
    for bone, v in ck.mapping("perturbation_deg", raw, allow_none=True).items():
        if bone not in limits:
            ck.fail(f"perturbation_deg.{bone}", "bone has no joint_limits entry")
        s = ck.triple(f"perturbation_deg.{bone}", v, 0.0, 45.0)
        out[bone] = s
        m = mirror_bone(bone)
        if m is not None and m not in raw:
            out[m] = s
    return out


def _pose(ck: _Checker, i: int, raw, bones, limits) -> PoseSpec:
    raw = ck.mapping(f"poses[{i}]", raw)
    name = raw.get("name")
    if not isinstance(name, str) or not name:
        ck.fail(f"poses[{i}].name", f"missing or not a string: {name!r}")
    where = f"pose {name!r}"
    unknown = set(raw) - {"name", "description", "rotations", "symmetric"}
    if unknown:
        ck.fail(f"{where}.{sorted(unknown)[0]}", "unknown field (allowed: name, description, rotations, symmetric)")
    if not isinstance(raw.get("description"), str) or not raw["description"].strip():
        ck.fail(f"{where}.description", "missing: say what the pose is and what was checked")
    rot: dict[str, Angles] = {}
    for section, left_only in (("rotations", False), ("symmetric", True)):
        sec = ck.mapping(f"{where}.{section}", raw.get(section), allow_none=True)
        for bone, v in sec.items():
            ck.bone(f"{where}.{section}.{bone}", bone, bones, left_only)
            a = ck.triple(f"{where}.{section}.{bone}", v)
            pairs = [(bone, a)] + ([(mirror_bone(bone), mirror_angles(a))] if left_only else [])
            for b, ang in pairs:
                if b in rot:
                    ck.fail(f"{where}.{section}.{bone}", f"bone {b} is given twice")
                if b not in limits:
                    ck.fail(f"{where}.{section}.{bone}", f"bone {b} has no joint_limits entry")
                lo, hi = limits[b]
                for axis, c, l, h in zip(AXES, ang, lo, hi):
                    if not l <= c <= h:
                        ck.fail(f"{where}.{section}.{bone}.{axis}",
                                f"{b} {axis} = {c} deg is outside its joint limit [{l}, {h}]")
                rot[b] = ang
    return PoseSpec(name, rot, {})


def load_pose_library(path: Path = POSES_YAML, bone_labels: Sequence[str] | None = None) -> PoseLibrary:
    """Parse and validate; `bone_labels` defaults to the loaded Anny rig's bones."""
    path = Path(path)
    ck = _Checker(path)
    data = read_manifest(path)
    if bone_labels is None:
        from cloth_render.avatars.model import get_model
        bone_labels = get_model().bone_labels
    bones = set(bone_labels)
    for key in ("joint_limits", "poses"):
        if key not in data:
            ck.fail(key, "missing")
    limits = _limits(ck, data["joint_limits"], bones)
    sigma = _sigma(ck, data.get("perturbation_deg"), limits)
    raw_poses = data["poses"]
    if not isinstance(raw_poses, list) or not raw_poses:
        ck.fail("poses", "the pose library is empty (expected a non-empty list)")
    poses = [_pose(ck, i, p, bones, limits) for i, p in enumerate(raw_poses)]
    names = [p.name for p in poses]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        ck.fail(f"pose {dup[0]!r}.name", "duplicate pose name")
    return PoseLibrary(tuple(poses), limits, sigma, str(path))


def within_limits(rotations: dict[str, Angles], limits: dict[str, tuple[Angles, Angles]], tol: float = 1e-9) -> bool:
    for b, a in rotations.items():
        if b not in limits:
            return False
        lo, hi = limits[b]
        if any(c < l - tol or c > h + tol for c, l, h in zip(a, lo, hi)):
            return False
    return True


def perturb(rng: np.random.Generator, base: PoseSpec, library: PoseLibrary, scale: float = 1.0) -> PoseSpec:
    """Gaussian noise (std `sigma` * scale) on every bone with a perturbation
    scale, clipped to the joint limits; the stored perturbation is what was
    actually applied after clipping, so rotations = library pose + perturbation."""
    rot = dict(base.rotations_deg)
    applied = {}
    for bone in sorted(library.sigma):       # sorted: draw order must not depend on YAML order
        s = np.asarray(library.sigma[bone]) * scale
        a0 = np.asarray(rot.get(bone, (0.0, 0.0, 0.0)))
        lo, hi = (np.asarray(v) for v in library.limits[bone])
        a = np.clip(a0 + rng.normal(0.0, 1.0, 3) * s, lo, hi)
        if np.any(a != a0):
            rot[bone] = tuple(float(v) for v in a)
            applied[bone] = tuple(float(v) for v in a - a0)
    return PoseSpec(base.name, rot, applied)


def draw_pose(rng: np.random.Generator, library: PoseLibrary, scale: float = 1.0) -> PoseSpec:
    """A library pose chosen uniformly, then perturbed inside the joint limits."""
    base = library.poses[int(rng.integers(len(library.poses)))]
    return perturb(rng, base, library, scale)
