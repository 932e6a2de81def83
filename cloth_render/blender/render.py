"""Cycles settings, one render call, and the typed passes read back as arrays."""

from __future__ import annotations

import os
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import bpy
import numpy as np

from cloth_render.config import RenderSection
from cloth_render.dataset import exr
from cloth_render.dataset.passes import PASSES, Pass

# Which view-layer switch produces each pass.
_LAYER_FLAGS = {
    Pass.ALBEDO: ("use_pass_diffuse_color",),
    Pass.SHADING: ("use_pass_diffuse_direct", "use_pass_diffuse_indirect", "use_pass_diffuse_color"),
    Pass.SEGMENTATION: ("use_pass_object_index",),
    Pass.NORMAL: ("use_pass_normal",),
    Pass.DEPTH: ("use_pass_z",),
    Pass.UV: ("use_pass_uv",),
}
_BLENDER_NAMES = {  # Blender 5 part names in a multilayer EXR
    "Combined": "Combined", "DiffCol": "Diffuse Color", "DiffDir": "Diffuse Direct",
    "DiffInd": "Diffuse Indirect", "IndexOB": "Object Index", "Normal": "Normal",
    "Depth": "Depth", "UV": "UV",
}


class RenderError(RuntimeError):
    pass


@dataclass
class RenderResult:
    passes: dict[Pass, np.ndarray]
    seconds_cycles: float      # inside bpy.ops.render.render (sync + path tracing + write)
    seconds_readback: float


FRAME_DIR_ENV = "CLOTH_RENDER_FRAME_DIR"


def _tmp_dir() -> Path:
    # /dev/shm keeps the per-frame EXR round trip off the disk where it exists. $CLOTH_RENDER_FRAME_DIR
    # moves it: a container's small /dev/shm (64 MB in Docker), or a soak that measures its own.
    base = os.environ.get(FRAME_DIR_ENV)
    if not base and os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK):
        base = "/dev/shm"
    return Path(tempfile.mkdtemp(prefix="cloth_render_", dir=base or None))


def enable_gpu(device: str) -> None:
    prefs = bpy.context.preferences.addons["cycles"].preferences
    try:
        prefs.compute_device_type = device
    except TypeError as exc:
        raise RenderError(f"render.device: Cycles has no {device} backend in this build ({exc})") from None
    prefs.get_devices()
    devices = [d for d in prefs.devices if d.type == device]
    if not devices:
        raise RenderError(f"render.device: {device} selected but no {device} device found; "
                          f"use render.device: CPU on this machine")
    for d in prefs.devices:
        d.use = d.type == device


def configure(scene: bpy.types.Scene, cfg: RenderSection, passes: tuple[Pass, ...]) -> None:
    """Cycles settings that keep image = albedo x shading exact: no denoiser, transparent film."""
    scene.render.engine = "CYCLES"
    if cfg.device == "CPU":
        scene.cycles.device = "CPU"
    else:
        enable_gpu(cfg.device)
        scene.cycles.device = "GPU"
    scene.cycles.samples = cfg.samples
    scene.cycles.use_adaptive_sampling = cfg.adaptive_sampling
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = cfg.max_bounces
    scene.cycles.diffuse_bounces = cfg.diffuse_bounces
    scene.cycles.glossy_bounces = 0
    scene.cycles.transmission_bounces = 0
    scene.cycles.transparent_max_bounces = 0
    scene.cycles.volume_bounces = 0
    scene.cycles.caustics_reflective = False
    scene.cycles.caustics_refractive = False
    # Clamping would cut bright indirect paths out of the image but not in the same way out of
    # the light passes' division; leave unclamped.
    scene.cycles.sample_clamp_direct = 0.0
    scene.cycles.sample_clamp_indirect = 0.0
    scene.cycles.filter_width = cfg.pixel_filter_width
    scene.render.film_transparent = True
    scene.render.resolution_x = scene.render.resolution_y = cfg.resolution
    scene.render.resolution_percentage = 100
    # Keep the BVH and images between renders of one drape: only lights, camera and
    # material values change between variants.
    scene.render.use_persistent_data = True
    if cfg.threads:
        scene.render.threads_mode = "FIXED"
        scene.render.threads = cfg.threads
    else:
        scene.render.threads_mode = "AUTO"
    scene.view_settings.view_transform = "Standard"  # linear values in EXR either way
    layer = scene.view_layers[0]
    for p in passes:
        for flag in _LAYER_FLAGS.get(p, ()):
            setattr(layer, flag, True)
    im = scene.render.image_settings
    im.media_type = "MULTI_LAYER_IMAGE"
    im.file_format = "OPEN_EXR_MULTILAYER"
    im.color_depth = "32"   # full float: the identity is checked before any rounding
    im.exr_codec = "NONE"   # written to tmpfs and read straight back; compression only costs time


def _extract(raw: dict[str, dict[str, np.ndarray]], passes: tuple[Pass, ...]) -> dict[Pass, np.ndarray]:
    def part(name: str) -> dict[str, np.ndarray]:
        key = _BLENDER_NAMES[name]
        if key not in raw:
            raise RenderError(f"render produced no {key!r} pass (got {sorted(raw)})")
        return raw[key]

    def stack(name: str, channels) -> np.ndarray:
        p = part(name)
        return np.stack([p[c] for c in channels], axis=-1)

    combined = stack("Combined", ("R", "G", "B", "A"))
    alpha = combined[..., 3]
    background = alpha <= 0.0
    out: dict[Pass, np.ndarray] = {}
    for p in passes:
        ps = PASSES[p]
        if p is Pass.IMAGE:
            out[p] = combined[..., :3]
        elif p is Pass.ALPHA:
            out[p] = alpha
        elif p is Pass.SHADING:
            out[p] = sum(stack(n, ps.channels) for n in ps.blender_passes)
        elif p is Pass.SEGMENTATION:
            idx = np.rint(part("IndexOB")["X"])
            idx[background] = 0
            out[p] = np.clip(idx, 0, 255).astype(np.uint8)
        elif p is Pass.DEPTH:
            z = part("Depth")["Z"].copy()
            z[background] = 0.0   # Cycles writes 1e10 for the sky
            out[p] = z
        else:
            out[p] = stack(ps.blender_passes[0], ps.channels)
    return out


def render(scene: bpy.types.Scene, passes: tuple[Pass, ...], seed: int = 0) -> RenderResult:
    """Render the scene once and return the requested passes as float32 arrays."""
    tmp = _tmp_dir()
    path = tmp / "frame.exr"
    scene.cycles.seed = seed % (2 ** 31)
    scene.render.filepath = str(path)
    try:
        t0 = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        t1 = time.perf_counter()
        if not path.exists():
            raise RenderError(f"Cycles wrote no image to {path}")
        raw = exr.read_multipart(path)
        result = _extract(raw, passes)
        t2 = time.perf_counter()
    finally:
        path.unlink(missing_ok=True)
        tmp.rmdir()
    return RenderResult(result, t1 - t0, t2 - t1)


def render_discard(scene: bpy.types.Scene, seed: int = 0) -> float:
    """Path-trace once and keep nothing (the throughput bound: Cycles alone, no I/O). Seconds."""
    scene.cycles.seed = seed % (2 ** 31)
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=False)
    return time.perf_counter() - t0
