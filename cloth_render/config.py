"""RunConfig: the typed, validated form of a pipeline YAML plus CLI overrides."""

from __future__ import annotations

import copy
import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal, Optional

from cloth_render.configio import (
    ConfigError,
    apply_overrides,
    bounded,
    from_dict,
    load_yaml,
    range_field,
    to_dict,
)
from cloth_render.dataset.passes import DEFAULT_PASSES, Pass

PROJECT_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_CONFIG = PROJECT_ROOT / "pipelines" / "clointrinsics.yaml"


@dataclass(frozen=True)
class SplitSection:
    """Shares of drapes in each split (docs/training.md "Splits"); every render of one drape
    gets its drape's split (cloth_render/sample/spec.py draw_split), so no drape is on two sides."""
    train: float = bounded(0.9, 0.0, 1.0)
    val: float = bounded(0.05, 0.0, 1.0)
    test: float = bounded(0.05, 0.0, 1.0)

    def __post_init__(self):
        total = self.train + self.val + self.test
        if abs(total - 1.0) > 1e-6:
            raise ValueError(f"train + val + test must be 1, got {total:g}")


@dataclass(frozen=True)
class RunSection:
    seed: int = bounded(0, 0)
    # Bodies, poses and outfits are drawn from this seed instead of `seed` (None: `seed`). A
    # second dataset with the first one's drape_seed, drape settings and renders_per_drape
    # draws the same drapes and reads them from drape.cache_dir instead of simulating; its
    # textures, lights and cameras still come from its own `seed`.
    drape_seed: Optional[int] = None
    n: int = bounded(8, 1, 10_000_000)
    shard_size: int = bounded(8, 1, 100_000)
    # Renders that share one simulated drape (different textures, lights, cameras).
    renders_per_drape: int = bounded(4, 1, 10_000)
    # Tries per sample index before it is reported as rejected (new drape / render seed each time).
    max_attempts: int = bounded(3, 1, 100)
    workers: int = bounded(1, 1, 256)
    executor: Literal["local", "ray"] = "local"
    # Worker processes are recycled after this many samples to keep memory flat (0 = never).
    recycle_after: int = bounded(0, 0)
    # Seconds a shard may take before its worker counts as hung (0 = no limit).
    shard_timeout_s: float = bounded(0.0, 0.0)
    shard_retries: int = bounded(2, 0, 20)
    # Simulate the next drape in a side process while the current one renders.
    overlap_sim: bool = True
    # The train/val/test split of each drape: in every sample's JSON and index.json as "split".
    split: SplitSection = field(default_factory=SplitSection)


@dataclass(frozen=True)
class RenderSection:
    resolution: int = bounded(128, 16, 8192)
    samples: int = bounded(8, 1, 1_000_000)
    device: Literal["CPU", "CUDA", "OPTIX", "HIP", "METAL", "ONEAPI"] = "CPU"
    threads: int = bounded(0, 0, 1024)  # 0 = Blender's choice (all cores)
    precision: Literal["half", "float"] = "half"
    compression: Literal["zip", "zips", "piz", "rle", "none"] = "zip"
    max_bounces: int = bounded(4, 0, 128)
    diffuse_bounces: int = bounded(4, 0, 128)
    pixel_filter_width: float = bounded(1.5, 0.01, 10.0)
    passes: tuple[str, ...] = tuple(p.value for p in DEFAULT_PASSES)
    # Adaptive sampling changes the noise per pixel but keeps the identity; off keeps runs comparable.
    adaptive_sampling: bool = False
    # none: store Cycles' passes (exact, noisy at low spp). shading: denoise the light (OIDN guided
    # by albedo and normals), store shading = denoised and image = albedo x shading
    # (cloth_render/dataset/denoise.py; docs/generator.md "Denoised shading labels"). Add image_noisy / shading_noisy to
    # `passes` to keep Cycles' own passes beside them.
    denoise: Literal["none", "shading"] = "none"

    def __post_init__(self):
        for name in self.passes:
            try:
                Pass(name)
            except ValueError:
                raise ValueError(f"passes: unknown pass {name!r} (known: {[p.value for p in Pass]})") from None
        missing = {"image", "albedo", "shading", "alpha"} - set(self.passes)
        if missing:
            raise ValueError(f"passes: must include {sorted(missing)}")
        if self.denoise == "shading" and "normal" not in self.passes:
            raise ValueError("passes: denoise: shading needs 'normal' (the denoiser's guide)")
        noisy = sorted({"image_noisy", "shading_noisy"} & set(self.passes))
        if noisy and self.denoise == "none":
            raise ValueError(f"passes: {noisy} only exist with denoise: shading "
                             f"(without denoising they would equal image / shading)")


@dataclass(frozen=True)
class LightingSection:
    n_point_lights: tuple[int, int] = range_field((10, 20), 0, 256)
    point_power_w: tuple[float, float] = range_field((20.0, 300.0), 0.0)
    point_distance_m: tuple[float, float] = range_field((2.5, 6.0), 0.1)
    point_radius_m: tuple[float, float] = range_field((0.02, 0.25), 0.0)
    # Lights sit on the upper hemisphere: elevation above the horizon of the subject's centre.
    point_elevation_deg: tuple[float, float] = range_field((5.0, 85.0), 0.0, 90.0)
    hemisphere_strength: tuple[float, float] = range_field((0.1, 1.0), 0.0)
    # Fraction of the sky radiance coming from below the horizon (ground bounce); 0 = pure hemisphere.
    ground_fraction: tuple[float, float] = range_field((0.0, 0.15), 0.0, 1.0)
    # Colour temperature of every light, Kelvin (6500 ~ white).
    temperature_k: tuple[float, float] = range_field((4500.0, 7500.0), 1000.0, 40000.0)


@dataclass(frozen=True)
class CameraSection:
    azimuth_deg: tuple[float, float] = range_field((-60.0, 60.0), -180.0, 180.0)
    elevation_deg: tuple[float, float] = range_field((-5.0, 25.0), -89.0, 89.0)
    focal_mm: tuple[float, float] = range_field((35.0, 85.0), 5.0, 500.0)
    # How much of the frame the subject (garments, or body when framing='body') fills.
    fill: tuple[float, float] = range_field((0.75, 0.95), 0.05, 1.0)
    framing: Literal["garments", "body"] = "garments"


@dataclass(frozen=True)
class AvatarSection:
    bodies: Path = Path("assets_manifest/bodies.yaml")
    poses: Path = Path("assets_manifest/poses.yaml")
    skin_tones: Path = Path("assets_manifest/skin_tones.yaml")


@dataclass(frozen=True)
class GarmentSection:
    manifest: Path = Path("assets_manifest/garments.yaml")
    fabrics: Path = Path("assets_manifest/fabrics.yaml")
    # Restrict to these garment types (empty = all in the manifest).
    types: tuple[str, ...] = ()
    # Render each garment as a shell of its fabric's thickness (fabrics.yaml thickness_mm,
    # scene/shell.py); false = the zero-thickness sheets the cloth simulation produces.
    thickness: bool = True


@dataclass(frozen=True)
class TextureSection:
    manifest: Path = Path("textures/manifest.yaml")
    # Fraction of garments given a single-colour texture (the synthetic analogue of S_real).
    single_colour_fraction: float = bounded(0.2, 0.0, 1.0)
    scale: tuple[float, float] = range_field((0.7, 1.4), 0.01)
    rotation_deg: tuple[float, float] = range_field((-15.0, 15.0), -180.0, 180.0)


@dataclass(frozen=True)
class StitchingSection:
    """Thread along seams and hems in the albedo (scene/stitching.py, sample/stitching.py)."""
    # Fraction of garments whose thread shows; 0 (the default of a config that says nothing)
    # renders seams in the shading only, as before stitching existed.
    probability: float = bounded(0.0, 0.0, 1.0)
    # Of those, the fraction sewn in a contrasting colour (else tone-on-tone: the cloth x tone).
    contrast_fraction: float = bounded(0.25, 0.0, 1.0)
    tone: tuple[float, float] = range_field((0.5, 0.85), 0.0, 1.0)
    width_mm: tuple[float, float] = range_field((0.8, 1.5), 0.1, 10.0)
    # topstitching beside a seam, and the hem stitch in from an open edge (hems, cuffs, fronts)
    seam_offset_mm: tuple[float, float] = range_field((2.0, 7.0), 0.0, 50.0)
    hem_offset_mm: tuple[float, float] = range_field((8.0, 25.0), 0.0, 100.0)


@dataclass(frozen=True)
class DrapeSection:
    """Cloth simulation and its gates: the one definition (cloth_render/garments/drape.py reads it)."""

    sew_frames: int = bounded(24, 3, 2000)        # sewing springs pull the seams shut (a third: warm-up)
    settle_frames: int = bounded(30, 1, 2000)     # welded garment, rest pose, gravity
    transition_frames: int = bounded(20, 1, 2000)  # rest pose -> target pose (the body's frames)
    hold_frames: int = bounded(5, 0, 2000)        # after the transition, target pose
    quality_steps: int = bounded(5, 1, 100)       # solver steps per frame
    collision_quality: int = bounded(5, 1, 20)    # 5 keeps skin from poking through during pose changes
    self_collision: bool = True                   # used when the outfit has more than one garment
    resolution_m: float = bounded(0.025, 0.002, 0.5)  # target edge length of the cloth triangles
    clearance_m: float = bounded(0.02, 0.0, 0.5)  # start distance from the skin (innermost layer)
    layer_gap_m: float = bounded(0.012, 0.0, 0.5)  # extra start distance per layer
    collision_distance_m: float = bounded(0.005, 0.0, 0.1)
    self_distance_m: float = bounded(0.004, 0.0, 0.1)
    sewing_force_max: float = bounded(0.0, 0.0)   # 0 = Blender's uncapped sewing force
    body_thickness_m: float = bounded(0.003, 0.0, 0.1)  # body's outer collision thickness
    sew_inset_m: float = bounded(0.012, 0.0, 0.1)  # sewing happens on the rest body shrunk by this much
    sew_gravity: float = bounded(0.3, 0.0, 1.0)   # share of gravity while sewing: settles onto shoulders/hips
    rest_relax_iterations: int = bounded(60, 0, 10000)  # welded rest shape relaxed towards flat lengths
    start_relax_rounds: int = bounded(8, 0, 1000)  # welded start: push out of the body + relax, rounds
    cleanup_rounds: int = bounded(8, 0, 1000)     # after the pose: shorten long edges + push out of skin
    jitter_m: float = bounded(0.002, 0.0, 0.1)    # seed-driven start perturbation (the retry changes it)
    retries: int = bounded(2, 0, 20)              # re-simulations after failed gates (drape.py says how each differs)
    max_inside_fraction: float = bounded(0.005, 0.0, 1.0)
    max_seam_gap_m: float = bounded(0.01, 0.0, 1.0)
    max_stretch_p99: float = bounded(1.3, 1.0, 10.0)
    max_band_slide_m: float = bounded(0.05, 0.0, 1.0)  # a waistband sunk further has slid off the waist
    # stiffened bands (Panel.bands: waistbands) are this many times the fabric's stiffness:
    # doubled, interfaced cloth that keeps a skirt's waist from stretching over the hips
    band_stiffness: float = bounded(10.0, 1.0, 1000.0)
    # Drape cache (shared across runs; relative = the project root). None: no cache.
    cache_dir: Optional[Path] = Path(".cache/drapes")

    @property
    def skin_offset_m(self) -> float:
        """How far off the skin the simulated cloth rests (Blender keeps 8/9 of it)."""
        return self.collision_distance_m + self.body_thickness_m

    @property
    def layer_spacing_m(self) -> float:
        """How far apart the simulation keeps two layers of an outfit: Blender's cloth-cloth
        distance is twice self_distance, and a quarter more covers edges dipping on convex cloth."""
        return 2.5 * self.self_distance_m


@dataclass(frozen=True)
class AccessorySection:
    """Hair, shoes, bags, hats, scarves: drawn per drape (cloth_render/sample/accessories.py),
    fitted after the drape (cloth_render/accessories/place.py), rendered diffuse."""
    hair: bool = True
    shoes: bool = True
    bags: bool = True
    hats: bool = True
    # A scarf is cloth: drawn, it joins the outfit as its outermost layer and is simulated with
    # it (garments/templates/scarf.py; docs/accessories.md "Scarves")
    scarves: bool = True
    # None: the odds measured on CCP training photos (odds file); else this chance per drape
    bag_odds: Optional[float] = bounded(None, 0.0, 1.0)
    hat_odds: Optional[float] = bounded(None, 0.0, 1.0)
    scarf_odds: Optional[float] = bounded(None, 0.0, 1.0)
    odds: Path = Path("cloth_render/accessories/odds.yaml")


@dataclass(frozen=True)
class RunConfig:
    run: RunSection = field(default_factory=RunSection)
    render: RenderSection = field(default_factory=RenderSection)
    lighting: LightingSection = field(default_factory=LightingSection)
    camera: CameraSection = field(default_factory=CameraSection)
    avatar: AvatarSection = field(default_factory=AvatarSection)
    garments: GarmentSection = field(default_factory=GarmentSection)
    textures: TextureSection = field(default_factory=TextureSection)
    stitching: StitchingSection = field(default_factory=StitchingSection)
    drape: DrapeSection = field(default_factory=DrapeSection)
    accessories: AccessorySection = field(default_factory=AccessorySection)

    def to_dict(self) -> dict:
        return to_dict(self)

    def content_hash(self) -> str:
        """Hash of everything that changes pixels: run size/parallelism excluded.

        run.split is excluded too: it labels samples, it changes no pixel, and leaving it out
        keeps the run id (and so the sample keys) of every run made before splits existed;
        a run directory keeps one split through its config.yaml (pipeline/run_dir.py)."""
        d = self.to_dict()
        for k in ("n", "workers", "executor", "recycle_after", "shard_timeout_s", "shard_retries", "overlap_sim",
                  "split"):
            d["run"].pop(k, None)
        d["render"].pop("threads", None)
        d["drape"].pop("cache_dir", None)
        return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]

    def resolve(self, path: Path) -> Path:
        """Asset paths in configs are relative to the project root unless absolute."""
        return path if path.is_absolute() else PROJECT_ROOT / path


def load(path: str | Path | None = None, overrides: dict | list[str] | None = None) -> RunConfig:
    """Load a pipeline YAML, apply overrides ({"render.samples": 4} or ["render.samples=4"]), validate."""
    path = Path(path) if path else DEFAULT_CONFIG
    data = load_yaml(path) or {}
    if not isinstance(data, dict):
        raise ConfigError(path, "", "top level must be a mapping of sections")
    data = copy.deepcopy(data)
    applied = apply_overrides(data, overrides or {})
    source = f"{path} (with command-line overrides)" if applied else str(path)
    return from_dict(RunConfig, data, source)
