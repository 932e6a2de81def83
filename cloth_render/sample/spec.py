"""SampleSpec: every random choice of one sample, as plain data, from (config, seed, index).

Sample i belongs to drape group i // renders_per_drape. The group's drape
(body, pose, outfit) is drawn from hash(drape seed, "drape", group, attempt) and its
train/val/test split from hash(drape seed, "split", group), where the drape seed is
run.drape_seed or else run.seed (its accessories, sample/accessories.py, from the drape's
own seed; heeled shoes raise the pose's heels); the sample's variant (textures, thread, lights,
camera, render seed) from hash(run seed, "variant", i, attempt). Nothing here
touches Blender, so specs can be drawn, diffed and tested anywhere; the worker
only realises them.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, replace
from typing import Any

from cloth_render.avatars.body import BodyRanges, BodySpec, draw_body, load_body_ranges
from cloth_render.avatars.poses import PoseLibrary, PoseSpec, load_pose_library
from cloth_render.config import RunConfig
from cloth_render.garments.catalogue import Catalogue, draw_outfit, load_catalogue, with_scarf
from cloth_render.garments.spec import OutfitSpec
from cloth_render.sample import seeding
from cloth_render.accessories.odds import load_odds
from cloth_render.sample.accessories import AccessorySpec, draw_accessories
from cloth_render.sample.camera import CameraSpec, draw_camera
from cloth_render.sample.lighting import LightingSpec, draw_lighting
from cloth_render.sample.seeding import sample_key
from cloth_render.sample.stitching import draw_stitch, stitch_from_dict, stitch_to_dict
from cloth_render.scene.desc import Stitch
from cloth_render.textures import (
    TextureChoice,
    TextureLibrary,
    draw_choice,
    load_library,
)


@dataclass(frozen=True)
class Libraries:
    """Everything specs are drawn from; loaded once per process."""
    bodies: BodyRanges
    poses: PoseLibrary
    garments: Catalogue
    textures: TextureLibrary

    @staticmethod
    def load(cfg: RunConfig) -> "Libraries":
        r = cfg.resolve
        return Libraries(
            bodies=load_body_ranges(r(cfg.avatar.bodies), r(cfg.avatar.skin_tones)),
            poses=load_pose_library(r(cfg.avatar.poses)),
            garments=load_catalogue(r(cfg.garments.manifest), r(cfg.garments.fabrics), cfg.garments.types),
            textures=load_library(r(cfg.textures.manifest)),
        )


@dataclass(frozen=True)
class DrapeSpec:
    group: int
    attempt: int
    seed: int
    body: BodySpec
    pose: PoseSpec
    outfit: OutfitSpec
    accessories: AccessorySpec | None = None     # None: samples made before accessories existed

    def to_dict(self) -> dict[str, Any]:
        d = {"group": self.group, "attempt": self.attempt, "seed": self.seed,
             "body": self.body.to_dict(), "pose": self.pose.to_dict(), "outfit": self.outfit.to_dict()}
        if self.accessories is not None:
            d["accessories"] = self.accessories.to_dict()
        return d

    @staticmethod
    def from_dict(d: dict) -> "DrapeSpec":
        acc = d.get("accessories")
        return DrapeSpec(d["group"], d["attempt"], d["seed"], BodySpec.from_dict(d["body"]),
                         PoseSpec.from_dict(d["pose"]), OutfitSpec.from_dict(d["outfit"]),
                         AccessorySpec.from_dict(acc) if acc is not None else None)


@dataclass(frozen=True)
class VariantSpec:
    index: int
    attempt: int
    seed: int
    # textures[g][k]: garment g of the outfit, panel group k of that garment
    textures: tuple[tuple[TextureChoice, ...], ...]
    lighting: LightingSpec
    camera: CameraSpec
    render_seed: int
    # stitches[g]: garment g's visible thread, None where none shows (sample/stitching.py)
    stitches: tuple[Stitch | None, ...] = ()
    # (item kind, one texture per part of it) for each accessory placed on the drape
    accessory_textures: tuple[tuple[str, tuple[TextureChoice, ...]], ...] = ()

    def to_dict(self) -> dict[str, Any]:
        d = {"index": self.index, "attempt": self.attempt, "seed": self.seed,
             "textures": [[c.to_dict() for c in g] for g in self.textures],
             "lighting": self.lighting.to_dict(), "camera": self.camera.to_dict(),
             "render_seed": self.render_seed, "stitches": [stitch_to_dict(x) for x in self.stitches]}
        if self.accessory_textures:
            d["accessory_textures"] = {k: [c.to_dict() for c in cs] for k, cs in self.accessory_textures}
        return d

    @staticmethod
    def from_dict(d: dict) -> "VariantSpec":
        tex = tuple(tuple(TextureChoice.from_dict(c) for c in g) for g in d["textures"])
        acc = tuple((k, tuple(TextureChoice.from_dict(c) for c in cs)) for k, cs in d.get("accessory_textures", {}).items())
        return VariantSpec(d["index"], d["attempt"], d["seed"], tex, LightingSpec.from_dict(d["lighting"]),
                           CameraSpec.from_dict(d["camera"]), d["render_seed"],
                           tuple(stitch_from_dict(x) for x in d.get("stitches", [])), acc)


@dataclass(frozen=True)
class SampleSpec:
    key: str
    run_id: str
    drape: DrapeSpec
    variant: VariantSpec
    render: dict            # the render settings that made the pixels

    def to_dict(self) -> dict[str, Any]:
        return {"key": self.key, "run_id": self.run_id, "drape": self.drape.to_dict(),
                "variant": self.variant.to_dict(), "render": self.render}

    @staticmethod
    def from_dict(d: dict) -> "SampleSpec":
        return SampleSpec(d["key"], d["run_id"], DrapeSpec.from_dict(d["drape"]),
                          VariantSpec.from_dict(d["variant"]), d["render"])


def group_of(cfg: RunConfig, index: int) -> int:
    return index // cfg.run.renders_per_drape


def drape_base_seed(cfg: RunConfig) -> int:
    """The seed drapes are drawn from: runs that share it (and renders_per_drape) share drapes."""
    return cfg.run.seed if cfg.run.drape_seed is None else cfg.run.drape_seed


def draw_split(cfg: RunConfig, group: int) -> str:
    """The split ("train", "val" or "test") of drape group `group`, so of each of its renders.

    Drawn from the drape seed and the group alone: not the render index (a drape's renders
    must not straddle splits), not the drape attempt (a retried drape stays where it was), not
    run.n or the shard (a resumed or extended run agrees), and two runs sharing a drape_seed
    put a shared drape in the same split (so their union leaks no drape either).
    One uniform number u per group is cut as [test | val | train): the test drapes depend on
    run.split.test alone, and moving share between val and train leaves them where they are."""
    u = seeding.derive_seed(drape_base_seed(cfg), "split", group) / 2.0 ** 64
    r = cfg.run.split
    if u < r.test:
        return "test"
    return "val" if u < r.test + r.val else "train"


def split_of(cfg: RunConfig, index: int) -> str:
    """The split of sample `index`: its drape group's."""
    return draw_split(cfg, group_of(cfg, index))


def draw_drape(cfg: RunConfig, libs: Libraries, group: int, attempt: int = 0) -> DrapeSpec:
    seed = seeding.derive_seed(drape_base_seed(cfg), "drape", group, attempt)
    body = draw_body(seeding.rng(seed, "body"), libs.bodies)
    # Self-intersecting poses are repaired (limb eased towards rest) or redrawn, deterministically.
    from cloth_render.avatars.fit import (
        draw_fitting_pose,  # needs Anny + warp: loaded by workers only
    )

    pose, _ = draw_fitting_pose(seeding.rng(seed, "pose"), body, libs.poses)
    outfit = draw_outfit(seeding.rng(seed, "outfit"), libs.garments)
    accessories = draw_accessories(seed, load_odds(cfg.resolve(cfg.accessories.odds)), cfg.accessories)
    if accessories.scarf:
        # a scarf is cloth: it joins the outfit as its outermost layer and is simulated with it
        outfit = with_scarf(outfit, seeding.rng(seed, "scarf_model"), libs.garments)
        if outfit.garments[-1].garment_type != "scarf":     # no scarf model in this catalogue
            accessories = replace(accessories, scarf=False)
    if accessories.shoes is not None:
        # heeled shoes stand the foot heel-up: the drape is simulated on that pose
        from cloth_render.accessories.place import with_heels  # needs Anny: workers only

        pose = with_heels(pose, body, accessories.shoes)
    return DrapeSpec(group, attempt, seed, body, pose, outfit, accessories)


# accessory parts that take a single colour (a sole, a strap); the others any texture
SOLID_PARTS = frozenset({"sole", "heel", "strap", "band", "tie"})


def draw_variant(cfg: RunConfig, libs: Libraries, index: int, drape: DrapeSpec,
                 panel_groups: tuple[int, ...], attempt: int = 0,
                 items: tuple[tuple[str, tuple[str, ...]], ...] = ()) -> VariantSpec:
    """panel_groups[g]: texture groups of garment g (from its flats; known once draped);
    items: (kind, part names) of each accessory placed on the drape (accessories/place.py)."""
    if len(panel_groups) != len(drape.outfit.garments):
        raise ValueError(f"{len(panel_groups)} panel-group counts for {len(drape.outfit.garments)} garments")
    seed = seeding.derive_seed(cfg.run.seed, "variant", index, attempt)
    tcfg = cfg.textures
    g = seeding.rng(seed, "textures")
    textures = []
    for n_groups in panel_groups:
        single = bool(g.random() < tcfg.single_colour_fraction)
        textures.append(tuple(
            draw_choice(g, libs.textures, single_colour=single, scale_range=tcfg.scale,
                        rotation_range=tcfg.rotation_deg)
            for _ in range(n_groups)))
    sg = seeding.rng(seed, "stitching")   # own stream: thread settings never shift the other draws
    ga = seeding.rng(seed, "accessory_textures")   # own stream too: a dropped item shifts nothing else
    acc = tuple((kind, tuple(draw_choice(ga, libs.textures, single_colour=True if part in SOLID_PARTS else None,
                                         scale_range=tcfg.scale, rotation_range=tcfg.rotation_deg)
                             for part in parts)) for kind, parts in items)
    return VariantSpec(
        index=index, attempt=attempt, seed=seed, textures=tuple(textures),
        lighting=draw_lighting(seeding.rng(seed, "lighting"), cfg.lighting),
        camera=draw_camera(seeding.rng(seed, "camera"), cfg.camera),
        render_seed=seeding.derive_seed(seed, "cycles") % (2 ** 31),
        stitches=tuple(draw_stitch(sg, cfg.stitching) for _ in panel_groups),
        accessory_textures=acc,
    )


def render_settings(cfg: RunConfig) -> dict:
    r = cfg.render
    return {"resolution": r.resolution, "samples": r.samples, "device": r.device,
            "max_bounces": r.max_bounces, "diffuse_bounces": r.diffuse_bounces,
            "pixel_filter_width": r.pixel_filter_width, "precision": r.precision,
            "compression": r.compression, "adaptive_sampling": r.adaptive_sampling,
            "denoise": r.denoise}


def draw_sample(cfg: RunConfig, libs: Libraries, run_id: str, index: int, panel_groups: tuple[int, ...],
                drape_attempt: int = 0, variant_attempt: int = 0) -> SampleSpec:
    drape = draw_drape(cfg, libs, group_of(cfg, index), drape_attempt)
    variant = draw_variant(cfg, libs, index, drape, panel_groups, variant_attempt)
    return SampleSpec(sample_key(run_id, index), run_id, drape, variant, render_settings(cfg))


def spec_hash(d: dict) -> str:
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()
