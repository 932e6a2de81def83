"""Viewpoints as pure data, and the camera geometry the scene and tests share."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from cloth_render.config import CameraSection
from cloth_render.sample.seeding import uniform

SENSOR_MM = 36.0  # Blender's default sensor width, fitted to the larger image side


@dataclass(frozen=True)
class CameraSpec:
    azimuth_deg: float      # 0 = in front of the avatar (on -Y), positive towards +X
    elevation_deg: float
    focal_mm: float
    fill: float             # fraction of the frame the subject's bounding sphere spans
    framing: str

    def to_dict(self) -> dict:
        return asdict(self)

    @staticmethod
    def from_dict(d: dict) -> "CameraSpec":
        return CameraSpec(**d)


def draw_camera(g: np.random.Generator, cfg: CameraSection) -> CameraSpec:
    return CameraSpec(
        azimuth_deg=uniform(g, cfg.azimuth_deg),
        elevation_deg=uniform(g, cfg.elevation_deg),
        focal_mm=uniform(g, cfg.focal_mm),
        fill=uniform(g, cfg.fill),
        framing=cfg.framing,
    )


def half_fov(focal_mm: float) -> float:
    return math.atan(SENSOR_MM / 2 / focal_mm)


def view_direction(azimuth_deg: float, elevation_deg: float) -> np.ndarray:
    """Unit vector from the subject towards the camera."""
    a, e = math.radians(azimuth_deg), math.radians(elevation_deg)
    return np.array([math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e)])


def look_at(eye: np.ndarray, target: np.ndarray, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """3x3 camera-to-world rotation, Blender convention (camera looks down -Z, Y up)."""
    fwd = np.asarray(target, float) - np.asarray(eye, float)
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, up)
    if np.linalg.norm(right) < 1e-9:  # looking straight up/down
        right = np.cross(fwd, (0.0, 1.0, 0.0))
    right /= np.linalg.norm(right)
    cam_up = np.cross(right, fwd)
    return np.stack([right, cam_up, -fwd], axis=1)


def place(spec: CameraSpec, centre: np.ndarray, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Camera location and rotation framing a bounding sphere (centre, radius) at `fill`."""
    # The sphere's angular radius should be `fill` of the half field of view.
    target_angle = math.atan(math.tan(half_fov(spec.focal_mm)) * spec.fill)
    distance = radius / math.sin(target_angle)
    eye = np.asarray(centre, float) + view_direction(spec.azimuth_deg, spec.elevation_deg) * distance
    return eye, look_at(eye, centre)


def project(points: np.ndarray, eye: np.ndarray, rot: np.ndarray, focal_mm: float,
            resolution: int) -> tuple[np.ndarray, np.ndarray]:
    """World points -> (pixel x, y with row 0 at the top, planar depth) for a square image."""
    cam = (np.asarray(points, float) - eye) @ rot  # camera coordinates
    depth = -cam[:, 2]
    f_px = focal_mm / SENSOR_MM * resolution
    x = resolution / 2 + f_px * cam[:, 0] / depth
    y = resolution / 2 - f_px * cam[:, 1] / depth
    return np.stack([x, y], axis=1), depth
