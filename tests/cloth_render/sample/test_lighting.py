import math

import numpy as np

from cloth_render.config import LightingSection
from cloth_render.sample.lighting import (
    LightingSpec,
    draw_lighting,
    upper_hemisphere_direction,
)


def test_paper_lights_10_to_20_points_on_the_upper_hemisphere_with_random_power():
    cfg = LightingSection()
    counts, powers = set(), []
    for seed in range(200):
        spec = draw_lighting(np.random.default_rng(seed), cfg)
        counts.add(len(spec.points))
        for p in spec.points:
            d = np.asarray(p.offset)
            r = np.linalg.norm(d)
            assert cfg.point_distance_m[0] <= r <= cfg.point_distance_m[1]
            elev = math.degrees(math.asin(d[2] / r))
            assert cfg.point_elevation_deg[0] - 1e-9 <= elev <= cfg.point_elevation_deg[1] + 1e-9
            powers.append(p.power_w)
        assert cfg.hemisphere_strength[0] <= spec.sky_strength <= cfg.hemisphere_strength[1]
    assert counts == set(range(10, 21))
    assert min(powers) >= 20 and max(powers) <= 300 and np.std(powers) > 50


def test_directions_are_uniform_by_solid_angle():
    g = np.random.default_rng(0)
    z = np.array([upper_hemisphere_direction(g, (0.0, 90.0))[2] for _ in range(20000)])
    # uniform on the hemisphere <=> z uniform on [0, 1]
    assert abs(z.mean() - 0.5) < 0.01 and abs((z < 0.25).mean() - 0.25) < 0.015


def test_round_trip_and_determinism():
    a = draw_lighting(np.random.default_rng(5), LightingSection())
    b = draw_lighting(np.random.default_rng(5), LightingSection())
    assert a == b and LightingSpec.from_dict(a.to_dict()) == a
