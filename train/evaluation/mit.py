"""MIT Intrinsic Images (Grosse et al., ICCV 2009): loader, LMSE and si-MSE.

Layout, one folder per object: original.png reflectance.png shading.png mask.png
(diffuse.png and specular.png where present), 16-bit linear PNGs with maximum
65025 (= 255²); images are returned in [0, 1].

LMSE follows the reference code (intrinsic.py of the MIT release) exactly:
grayscale (reflectance averaged over its channels, shading as stored),
20×20 windows every 10 px over range(0, M − 20 + 1, 10), the estimate rescaled by
least squares inside each window (α = 0 when Σ mask·est² <= 1e-5), the summed
squared errors divided by the summed mask·truth² of the same windows;
score = ½ LMSE_R + ½ LMSE_S. The input the reference experiment feeds to every
algorithm is the diffuse image (specularities removed), averaged to grey by the
grayscale methods. Window sums use integral images instead of a double loop.

The one addition: the reference's 1e-5 floor is in its own units (images scaled
to [0, 255]) and would otherwise depend on the scale a method happens to output,
so the estimate is first fitted to the truth by one global least-squares scale
(which LMSE, being scale-invariant per window, ignores otherwise). Ground truth is
compared in the reference's [0, 255] units for the same reason.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

# The 16 objects the reference protocol scores and the 4 it leaves out.
SCORED = ("box", "cup1", "cup2", "dinosaur", "panther", "squirrel", "sun", "teabag2",
          "deer", "frog1", "frog2", "paper1", "paper2", "raccoon", "teabag1", "turtle")
EXTRA = ("apple", "pear", "phone", "potato")
REQUIRED = ("original", "reflectance", "shading", "mask")
PNG_MAX = 65025.0
REFERENCE_UNITS = 255.0   # the reference code divides 16-bit values by 255
MIN_ENERGY = 1e-5


class MitError(ValueError):
    pass


@dataclass
class MitObject:
    name: str
    image: np.ndarray        # HxWx3 linear, the input given to methods
    reflectance: np.ndarray  # HxWx3
    shading: np.ndarray      # HxW
    mask: np.ndarray         # HxW bool
    input_kind: str          # "diffuse" or "original"


def read_png(path: Path) -> np.ndarray:
    """16-bit (or 8-bit) PNG -> float32 RGB or grey in [0, 1] of PNG_MAX (65025)."""
    a = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if a is None:
        raise MitError(f"{path}: cannot read PNG")
    if a.ndim == 3:
        a = cv2.cvtColor(a[..., :3], cv2.COLOR_BGR2RGB)
    scale = PNG_MAX if a.dtype == np.uint16 else 255.0
    return a.astype(np.float32) / scale


def is_object_dir(path: Path) -> bool:
    return all((Path(path) / f"{n}.png").is_file() for n in REQUIRED)


def find_objects(root: Path) -> list[Path]:
    root = Path(root)
    if is_object_dir(root):
        return [root]
    return sorted(p for p in root.iterdir() if p.is_dir() and is_object_dir(p))


def load_object(path: Path, input_kind: str = "auto") -> MitObject:
    """input_kind: "diffuse" (reference protocol), "original", or "auto" (diffuse if present)."""
    path = Path(path)
    for n in REQUIRED:
        if not (path / f"{n}.png").is_file():
            raise MitError(f"{path}: missing {n}.png (an MIT object needs {', '.join(REQUIRED)})")
    if input_kind == "auto":
        input_kind = "diffuse" if (path / "diffuse.png").is_file() else "original"
    if input_kind not in ("diffuse", "original"):
        raise MitError(f"input kind must be diffuse, original or auto, got {input_kind!r}")
    image = read_png(path / f"{input_kind}.png")
    refl = read_png(path / "reflectance.png")
    shading = read_png(path / "shading.png")
    mask = read_png(path / "mask.png")
    shading = shading.mean(axis=-1) if shading.ndim == 3 else shading
    mask = (mask[..., 0] if mask.ndim == 3 else mask) > 0
    if image.ndim == 2:
        image = np.repeat(image[..., None], 3, axis=-1)
    if refl.ndim == 2:
        refl = np.repeat(refl[..., None], 3, axis=-1)
    shapes = {n: a.shape[:2] for n, a in (("image", image), ("reflectance", refl),
                                          ("shading", shading), ("mask", mask))}
    if len(set(shapes.values())) != 1:
        raise MitError(f"{path}: images differ in size {shapes}")
    return MitObject(path.name, image, refl, shading, mask, input_kind)


def grey(x: np.ndarray) -> np.ndarray:
    x = np.asarray(x, np.float64)
    return x.mean(axis=-1) if x.ndim == 3 else x


def _window_sums(a: np.ndarray, window: int, step: int) -> np.ndarray:
    """Sums of `a` over window x window blocks starting every `step` px (reference grid)."""
    m, n = a.shape
    ii = np.zeros((m + 1, n + 1))
    ii[1:, 1:] = a.cumsum(0).cumsum(1)
    r = np.arange(0, m - window + 1, step)
    c = np.arange(0, n - window + 1, step)
    return (ii[np.ix_(r + window, c + window)] - ii[np.ix_(r, c + window)]
            - ii[np.ix_(r + window, c)] + ii[np.ix_(r, c)])


def local_error(correct: np.ndarray, estimate: np.ndarray, mask: np.ndarray,
                window: int = 20, step: int = 10) -> float:
    """Σ_windows min_α Σ mask(correct − α·estimate)² / Σ_windows Σ mask·correct²."""
    c = grey(correct)
    e = grey(estimate)
    mk = np.asarray(mask, np.float64)
    cc = _window_sums(mk * c * c, window, step)
    ce = _window_sums(mk * c * e, window, step)
    ee = _window_sums(mk * e * e, window, step)
    fit = ee > MIN_ENERGY
    alpha = np.where(fit, ce / np.where(fit, ee, 1.0), 0.0)
    # Σ m (c − αe)² expanded; clipped because rounding can leave −1e-17 for a perfect fit.
    ssq = np.maximum(cc - 2 * alpha * ce + alpha * alpha * ee, 0.0)
    total = cc.sum()
    if total <= 0:
        raise MitError("LMSE undefined: the ground truth has no energy inside the mask")
    return float(ssq.sum() / total)


def fit_scale(correct: np.ndarray, estimate: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """estimate times the global least-squares scale onto correct over mask."""
    c, e, mk = grey(correct), grey(estimate), np.asarray(mask, bool)
    den = float((e[mk] ** 2).sum())
    return e * (float((c[mk] * e[mk]).sum()) / den) if den > 0 else e


def lmse(true_refl, true_shading, est_refl, est_shading, mask, window: int = 20) -> dict:
    """LMSE-R, LMSE-S and the reference score ½(LMSE-R + LMSE-S)."""
    out = {}
    for key, truth, est in (("LMSE_R", true_refl, est_refl), ("LMSE_S", true_shading, est_shading)):
        t = grey(truth) * REFERENCE_UNITS
        out[key] = local_error(t, fit_scale(t, est, mask), mask, window, window // 2)
    out["LMSE"] = 0.5 * out["LMSE_R"] + 0.5 * out["LMSE_S"]
    return out


def si_mse(estimate: np.ndarray, truth: np.ndarray, mask: np.ndarray | None = None) -> float:
    """Paper's si-MSE: mean over mask of ‖α·est − truth‖² with the least-squares α
    (one α for all channels; HxW or HxWx3)."""
    e = np.asarray(estimate, np.float32)
    t = np.asarray(truth, np.float32)
    if e.ndim != t.ndim:
        e, t = grey(e), grey(t)
    mk = np.ones(t.shape[:2], bool) if mask is None else np.asarray(mask, bool)
    n = int(mk.sum())
    if not n:
        return float("nan")
    ev, tv = e[mk].astype(np.float64).ravel(), t[mk].astype(np.float64).ravel()
    den = float(ev @ ev)
    alpha = float(ev @ tv) / den if den > 0 else 0.0
    r = alpha * ev - tv
    return float(r @ r) / n
