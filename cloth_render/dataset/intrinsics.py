"""The image = albedo x shading identity: how it is checked and kept through storage.

Cycles gives, per pixel and channel, Combined = DiffCol * (DiffDir + DiffInd)
for diffuse-only scenes with transparent film and no denoiser (light passes are
divided by the colour pass inside Cycles, so the identity holds at antialiased
edges and texture boundaries too). Specular, sheen, emission, opaque film and
denoising each break it; `check` is what notices.

Storing all three passes in half precision rounds each independently, which
alone can put the product 1.5e-3 away from the image. So the stored shading is
re-derived as image / half(albedo) in float32 before its own rounding; the
stored triple then satisfies the identity to within two half roundings
(< 1e-3 relative), and the shading differs from Cycles' own by rounding only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# Relative tolerance of the published identity, and an absolute floor for
# near-black pixels where half precision goes subnormal (below 6.1e-5).
RTOL = 1e-3
ATOL = 1e-5


@dataclass(frozen=True)
class IdentityReport:
    ok: bool
    max_rel_error: float
    n_foreground: int
    n_bad: int
    n_nonfinite: int

    def reason(self) -> str:
        if self.n_nonfinite:
            return f"{self.n_nonfinite} non-finite values"
        if not self.ok:
            return (f"image != albedo*shading on {self.n_bad}/{self.n_foreground} foreground pixels "
                    f"(max rel. error {self.max_rel_error:.2e} > {RTOL:g})")
        return "ok"


def check(image: np.ndarray, albedo: np.ndarray, shading: np.ndarray,
          alpha: np.ndarray, rtol: float = RTOL, atol: float = ATOL,
          min_alpha: float = 1e-3) -> IdentityReport:
    """Check image == albedo * shading on foreground pixels (alpha > min_alpha)."""
    image = np.asarray(image, np.float32)
    albedo = np.asarray(albedo, np.float32)
    shading = np.asarray(shading, np.float32)
    alpha = np.asarray(alpha, np.float32).reshape(image.shape[:2])
    nonfinite = int(sum((~np.isfinite(a)).sum() for a in (image, albedo, shading, alpha)))
    fg = alpha > min_alpha
    n_fg = int(fg.sum())
    if nonfinite:
        return IdentityReport(False, float("inf"), n_fg, n_fg, nonfinite)
    product = albedo * shading
    err = np.abs(image - product)
    tol = rtol * np.abs(image) + atol
    bad = (err > tol).any(axis=-1) & fg
    rel = (err / np.maximum(np.abs(image), atol / rtol)).max(axis=-1)
    max_rel = float(rel[fg].max()) if n_fg else 0.0
    return IdentityReport(not bad.any(), max_rel, n_fg, int(bad.sum()), 0)


def for_storage(image: np.ndarray, albedo: np.ndarray, shading: np.ndarray,
                precision: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return (image, albedo, shading) rounded to `precision` with the identity kept.

    Where albedo rounds to zero (never on our materials, which keep albedo away
    from black) Cycles' own shading is kept: image is zero there too.
    """
    dtype = np.float16 if precision == "half" else np.float32
    img_q = np.asarray(image, np.float32).astype(dtype)
    alb_q = np.asarray(albedo, np.float32).astype(dtype)
    alb32 = alb_q.astype(np.float32)
    shd = np.asarray(shading, np.float32).copy()
    nz = alb32 > 0
    shd[nz] = np.asarray(image, np.float32)[nz] / alb32[nz]
    with np.errstate(over="ignore"):
        shd_q = shd.astype(dtype)
    return img_q, alb_q, shd_q
