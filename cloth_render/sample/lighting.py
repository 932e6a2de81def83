"""The paper's lights as pure data: a hemisphere (world) light plus 10-20 point
lights on the upper hemisphere around the subject, with random intensity."""

from __future__ import annotations

import math

import numpy as np

from cloth_render.config import LightingSection
from cloth_render.sample.seeding import integer, uniform
from cloth_render.scene.desc import LightingSpec, PointLight


def upper_hemisphere_direction(g: np.random.Generator, elevation_deg: tuple[float, float]) -> np.ndarray:
    """Uniform by solid angle over the band of elevations (uniform in sin(elevation))."""
    lo, hi = (math.sin(math.radians(e)) for e in elevation_deg)
    z = uniform(g, (lo, hi))
    azimuth = g.uniform(0.0, 2 * math.pi)
    r = math.sqrt(max(0.0, 1.0 - z * z))
    return np.array([r * math.cos(azimuth), r * math.sin(azimuth), z])


def draw_lighting(g: np.random.Generator, cfg: LightingSection) -> LightingSpec:
    n = integer(g, cfg.n_point_lights)
    points = []
    for _ in range(n):
        d = upper_hemisphere_direction(g, cfg.point_elevation_deg) * uniform(g, cfg.point_distance_m)
        points.append(PointLight(
            offset=tuple(float(x) for x in d),
            power_w=uniform(g, cfg.point_power_w),
            radius_m=uniform(g, cfg.point_radius_m),
            temperature_k=uniform(g, cfg.temperature_k),
        ))
    return LightingSpec(
        sky_strength=uniform(g, cfg.hemisphere_strength),
        ground_fraction=uniform(g, cfg.ground_fraction),
        sky_temperature_k=uniform(g, cfg.temperature_k),
        points=tuple(points),
    )
