"""Second-order spherical-harmonic (SH) shading: basis, least-squares fit, lights, presets.

Shading is modelled as S_c(n) = Σ_k L_ck Y_k(n), k = 0..8, per colour channel c, with the real
SH basis of Ramamoorthi & Hanrahan (2001) in the order

    Y00, Y1-1 (y), Y10 (z), Y11 (x), Y2-2 (xy), Y2-1 (yz), Y20 (3z²-1), Y21 (xz), Y22 (x²-y²).

The coefficients are those of the *shading* (irradiance after the cosine convolution), so
evaluating them needs no further constants. Normals live in the camera frame: x to the image
right, y up, z towards the viewer (a pixel facing the camera has n = (0, 0, 1)).
A lighting JSON holds the coefficients as 3 lists of 9 numbers (R, G, B) in this order,
either as the whole document or under the key "sh".
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

N_COEFFS = 9
ORDER = ("Y00", "Y1-1", "Y10", "Y11", "Y2-2", "Y2-1", "Y20", "Y21", "Y22")
# Cosine-lobe convolution per band (A_0, A_1, A_2): the irradiance of radiance L_lm is A_l L_lm.
BAND_OF = np.array([0, 1, 1, 1, 2, 2, 2, 2, 2])
COSINE_LOBE = np.array([np.pi, 2 * np.pi / 3, np.pi / 4])[BAND_OF]

# Relighting presets: (direction the light comes from, camera frame; ambient share).
# A quarter of the energy is ambient so no side of the garment goes black.
PRESETS: dict[str, tuple[tuple[float, float, float], float]] = {
    "left": ((-0.8, 0.25, 0.55), 0.25),
    "right": ((0.8, 0.25, 0.55), 0.25),
    "top": ((0.0, 0.9, 0.45), 0.25),
    "front": ((0.0, 0.0, 1.0), 0.25),
}


class LightingError(ValueError):
    """A lighting JSON or preset that cannot be used; the message names the file and field."""


def basis(normals: np.ndarray) -> np.ndarray:
    """(..., 9) SH basis values at unit normals (..., 3)."""
    n = np.asarray(normals, np.float64)
    x, y, z = n[..., 0], n[..., 1], n[..., 2]
    return np.stack([
        np.full_like(x, 0.282095), 0.488603 * y, 0.488603 * z, 0.488603 * x,
        1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z,
        0.546274 * (x * x - y * y)], axis=-1)


def basis_gradient(normals: np.ndarray) -> np.ndarray:
    """(..., 9, 3) derivatives dY_k / dn of the basis (for Gauss-Newton on the normals)."""
    n = np.asarray(normals, np.float64)
    x, y, z = n[..., 0], n[..., 1], n[..., 2]
    zero, one = np.zeros_like(x), np.ones_like(x)
    rows = [
        (zero, zero, zero), (zero, 0.488603 * one, zero), (zero, zero, 0.488603 * one),
        (0.488603 * one, zero, zero), (1.092548 * y, 1.092548 * x, zero), (zero, 1.092548 * z, 1.092548 * y),
        (zero, zero, 0.315392 * 6 * z), (1.092548 * z, zero, 1.092548 * x),
        (0.546274 * 2 * x, -0.546274 * 2 * y, zero)]
    return np.stack([np.stack(r, axis=-1) for r in rows], axis=-2)


def shade(normals: np.ndarray, coeffs: np.ndarray) -> np.ndarray:
    """Shading (..., 3) of SH coefficients (3, 9) at normals (..., 3); (9,) gives (...,) grey."""
    c = np.asarray(coeffs, np.float64)
    return (basis(normals) @ c.T).astype(np.float32)


def fit_values(values: np.ndarray, normals: np.ndarray, ridge: float = 1e-4) -> np.ndarray:
    """Least-squares SH coefficients of shading values (k,) -> (9,) or (k, C) -> (C, 9) at normals (k, 3).

    A small ridge (relative to the normal matrix' trace) keeps the fit defined when the visible
    normals cover little of the sphere (a flat garment seen from the front): only the
    combinations the data cannot see are pulled to 0.
    """
    y = basis(normals)
    a = y.T @ y
    a += ridge * np.trace(a) / N_COEFFS * np.eye(N_COEFFS)
    return np.linalg.solve(a, y.T @ np.asarray(values, np.float64)).T


def fit_sh(shading: np.ndarray, normals: np.ndarray, mask: np.ndarray, ridge: float = 1e-4) -> np.ndarray:
    """SH coefficients (3, 9) of an RGB (or grey) shading image over `mask`, given normals (H, W, 3)."""
    mask = np.asarray(mask) > 0.5
    if not mask.any():
        raise ValueError("fit_sh: the mask is empty")
    s = np.asarray(shading, np.float64)
    s = s[mask] if s.ndim == 3 else np.repeat(s[mask][:, None], 3, axis=1)
    return fit_values(s, np.asarray(normals)[mask], ridge)


def directional(direction, ambient: float = 0.0) -> np.ndarray:
    """(9,) SH of the shading max(0, n·d) of a unit-irradiance distant light plus `ambient`."""
    d = np.asarray(direction, np.float64)
    d = d / np.linalg.norm(d)
    c = COSINE_LOBE * basis(d)   # radiance δ(ω − d) -> irradiance max(0, n·d), band-limited to order 2
    c[0] += ambient / 0.282095
    return c


def matched_to(target: np.ndarray, fitted: np.ndarray, normals: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Grey preset SH (9,) -> (3, 9) with the fitted light's colour and mean shading over the mask.

    A preset says where the light comes from, not how bright or what colour it is: keeping the
    photo's exposure and white balance makes the relit garment sit in the photo.
    """
    fitted = np.asarray(fitted, np.float64)
    tint = fitted[:, 0] / max(float(fitted[:, 0].mean()), 1e-12)
    n = np.asarray(normals)[np.asarray(mask, bool)]
    old = float(np.mean(shade(n, fitted)))
    new = float(np.mean(shade(n, target)))
    if new <= 1e-12:
        raise LightingError("the new light leaves the whole garment unlit")
    return np.outer(tint, np.asarray(target, np.float64)) * (old / new)


def preset(name: str) -> np.ndarray:
    if name not in PRESETS:
        raise LightingError(f"unknown light preset {name!r}; known: {', '.join(PRESETS)}")
    d, ambient = PRESETS[name]
    return directional(d, ambient)


def load_json(path: str | Path) -> np.ndarray:
    """(3, 9) coefficients from a lighting JSON (module docstring), or LightingError naming the field."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise LightingError(f"{path}: cannot read lighting JSON ({exc})") from None
    field = "sh" if isinstance(doc, dict) else "(document)"
    value = doc.get("sh") if isinstance(doc, dict) else doc
    try:
        arr = np.asarray(value, np.float64)
    except (TypeError, ValueError):
        arr = np.zeros(0)
    if arr.shape != (3, N_COEFFS) or not np.isfinite(arr).all():
        raise LightingError(f"{path}: field {field!r} must be 3 lists (R, G, B) of {N_COEFFS} finite numbers "
                            f"in the order {', '.join(ORDER)}")
    return arr


def save_json(path: str | Path, coeffs: np.ndarray) -> None:
    doc = {"sh": np.asarray(coeffs, float).round(6).tolist(), "order": list(ORDER),
           "frame": "camera: x right, y up, z towards the viewer"}
    Path(path).write_text(json.dumps(doc, indent=1))
