"""Blender cloth behind its door (cloth_render/blender/cloth.py): a pinned strip hanging under gravity."""

import numpy as np
import pytest

pytest.importorskip("bpy")

from cloth_render.blender.cloth import ClothJob, simulate  # noqa: E402

pytestmark = pytest.mark.blender


def strip(n_x=5, n_y=9, h=0.05):
    xs, ys = np.meshgrid(np.arange(n_x) * h, np.arange(n_y) * h)
    v = np.stack([xs.ravel(), np.zeros(xs.size), 1.0 - ys.ravel()], 1)   # hangs from z = 1 down
    i = np.arange(n_x * n_y).reshape(n_y, n_x)
    f = np.concatenate([np.stack([i[:-1, :-1], i[1:, :-1], i[1:, 1:]], -1).reshape(-1, 3),
                        np.stack([i[:-1, :-1], i[1:, 1:], i[:-1, 1:]], -1).reshape(-1, 3)])
    return v, f, i


def hang(band_rows=None):
    """Stretch of the strip's top half after 30 frames pinned at its top row, soft and heavy."""
    v, f, i = strip()
    pin = np.zeros(len(v))
    pin[i[0]] = 1.0
    band = None
    if band_rows is not None:
        band = np.zeros(len(v))
        band[i[band_rows].ravel()] = 1.0
    far_body = np.array([[5.0, 5.0, 0.0], [5.1, 5.0, 0.0], [5.0, 5.1, 0.0]], np.float32)
    cloth = {"mass": 3.0, "tension_stiffness": 1.0, "compression_stiffness": 1.0, "shear_stiffness": 1.0,
             "quality": 5, "tension_stiffness_max": 40.0, "compression_stiffness_max": 40.0,
             "shear_stiffness_max": 40.0, "bending_stiffness_max": 0.5}
    job = ClothJob(start=v, rest=v, faces=f, sew_pairs=np.zeros((0, 2), np.int32),
                   body_faces=np.array([[0, 1, 2]]), body_frames=np.repeat(far_body[None], 30, 0),
                   cloth=cloth, pin=pin, band=band)
    x = simulate(job)[29]
    top, mid = x[i[0]], x[i[4]]
    return float(np.mean(top[:, 2] - mid[:, 2]) / 0.2)   # vertical length of the top 4 rows / rest


def test_a_band_takes_the_stiffer_max_settings_and_stretches_less():
    soft = hang()
    banded = hang(band_rows=slice(0, 5))
    assert soft > 1.08                           # the soft cloth stretches visibly under its weight
    assert banded - 1.0 < 0.2 * (soft - 1.0)     # 40x stiffer along the band (measured 1.154 vs 1.005)
