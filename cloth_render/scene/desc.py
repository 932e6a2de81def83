"""A declarative scene: plain numpy + dataclasses that the Blender side consumes.

The worker turns a sample spec plus its drape into a SceneDesc; tests build one
by hand (a plane and one light) and check the render against an analytic answer.
Geometry changes per drape; `Variant` (materials, lights, camera) changes per
render and is cheap to apply.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np


@dataclass(frozen=True)
class PointLight:
    # Offset from the subject centre, metres (the scene adds the centre).
    offset: tuple[float, float, float]
    power_w: float
    radius_m: float
    temperature_k: float


@dataclass(frozen=True)
class LightingSpec:
    sky_strength: float        # radiance of the upper hemisphere (W/m^2/sr, Blender units)
    ground_fraction: float     # lower hemisphere radiance relative to the sky
    sky_temperature_k: float
    points: tuple[PointLight, ...]

    def to_dict(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_dict(d: dict) -> "LightingSpec":
        pts = tuple(PointLight(tuple(p["offset"]), p["power_w"], p["radius_m"], p["temperature_k"])
                    for p in d["points"])
        return LightingSpec(d["sky_strength"], d["ground_fraction"], d["sky_temperature_k"], pts)


@dataclass(frozen=True)
class Material:
    """Diffuse-only material (image = albedo x shading holds exactly for it)."""
    name: str
    albedo: tuple[float, float, float] = (0.5, 0.5, 0.5)   # linear, used when no texture
    texture: str | None = None          # image file path
    colour_space: str = "sRGB"
    # 3x3 affine map from mesh UV (metres on the flats) to texture coordinates (tiles).
    uv_transform: tuple[tuple[float, ...], ...] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    roughness: float = 0.0              # Oren-Nayar roughness; 0 = Lambert
    stitch: "Stitch | None" = None      # thread drawn along seams and hems (needs the mesh's stitch attributes)


@dataclass(frozen=True)
class Stitch:
    """Visible thread: a line `width_m` wide at `seam_offset_m` beside every seam and
    `hem_offset_m` in from every open edge, measured on the flats (scene/stitching.py).
    Its colour is `colour` (linear RGB) or, when None, the fabric's own times `tone`
    (tone-on-tone thread, a little darker or lighter than the cloth)."""
    width_m: float
    seam_offset_m: float
    hem_offset_m: float
    colour: tuple[float, float, float] | None = None
    tone: float = 1.0


# corner attributes the cloth shader reads: distance on the flat to the nearest seam / open edge (m)
STITCH_ATTRIBUTES = ("seam_distance", "hem_distance")


@dataclass
class MeshDesc:
    name: str
    vertices: np.ndarray                  # (N, 3) float32, world frame
    faces: np.ndarray                     # (M, 3) int32
    seg_label: int                        # value in the segmentation pass
    uv: np.ndarray | None = None          # (M, 3, 2) per-corner UV
    material_index: np.ndarray | None = None  # (M,) index into the variant's materials for this mesh
    smooth: bool = True
    # per-corner float attributes for the shaders, name -> (M, 3) (e.g. STITCH_ATTRIBUTES)
    corner_attributes: dict[str, np.ndarray] = field(default_factory=dict)

    def validate(self) -> None:
        v, f = np.asarray(self.vertices), np.asarray(self.faces)
        if v.ndim != 2 or v.shape[1] != 3 or not np.isfinite(v).all():
            raise ValueError(f"mesh {self.name!r}: vertices must be a finite (N, 3) array")
        if f.ndim != 2 or f.shape[1] != 3 or (f.size and (f.min() < 0 or f.max() >= len(v))):
            raise ValueError(f"mesh {self.name!r}: faces must be (M, 3) indices into {len(v)} vertices")
        if self.uv is not None and np.shape(self.uv) != (len(f), 3, 2):
            raise ValueError(f"mesh {self.name!r}: uv must be (M, 3, 2), got {np.shape(self.uv)}")
        if self.material_index is not None and np.shape(self.material_index) != (len(f),):
            raise ValueError(f"mesh {self.name!r}: material_index must have one entry per face")
        for key, a in self.corner_attributes.items():
            if np.shape(a) != (len(f), 3) or not np.isfinite(a).all():
                raise ValueError(f"mesh {self.name!r}: corner attribute {key!r} must be a finite (M, 3) array, "
                                 f"got shape {np.shape(a)}")


@dataclass(frozen=True)
class CameraDesc:
    location: tuple[float, float, float]
    rotation: tuple[tuple[float, float, float], ...]  # 3x3 camera-to-world (looks down -Z)
    focal_mm: float = 50.0
    ortho_scale: float | None = None   # set for an orthographic camera (tests)


@dataclass(frozen=True)
class Variant:
    materials: dict[str, tuple[Material, ...]]   # mesh name -> materials by material_index
    lighting: LightingSpec
    subject_centre: tuple[float, float, float]
    camera: CameraDesc
    seed: int = 0


@dataclass
class SceneDesc:
    meshes: list[MeshDesc] = field(default_factory=list)

    def validate(self) -> None:
        names = [m.name for m in self.meshes]
        if len(set(names)) != len(names):
            raise ValueError(f"mesh names must be unique, got {names}")
        for m in self.meshes:
            m.validate()
