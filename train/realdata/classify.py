"""Single-colour vs richly-textured garment items: two colour statistics and a logistic score.

The paper (Sec. 5.1) keeps an item for the real shading set only if its reflectance
is nearly constant, and cares about precision more than recall. An item's image is
reflectance x shading; shading changes lightness smoothly and leaves chroma nearly
alone, so two statistics inside the (eroded) mask separate the classes:

- chroma_outliers: fraction of pixels whose CIELAB (a*, b*) lies more than
  `chroma_radius` from the item's median (a*, b*): a second colour (print, trim,
  a hand or a bag inside the mask) shows up here whatever its size;
- fine_texture: median |L* - G_sigma * L*|, the lightness left after a small
  Gaussian blur: prints, stripes and checks are fine-scale, shading is not.

Both are measured after scaling the item to at most `max_area` pixels so a print
looks the same on a big coat and a small bag. The score is
    p = sigmoid(bias + w_chroma log(chroma_outliers + eps) + w_texture log(fine_texture + eps)),
fitted by logistic regression on the hand labels of photos 0001-0350 (the "dev"
split of train/realdata/labels/ccp_single_colour.csv; `python -m train.realdata
fit` reproduces the weights) and thresholded high (p >= 0.85) for precision.
Precision/recall on the held-out photos 0351-0700 are in docs/realdata.md.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np
import scipy.ndimage as ndi
from scipy.optimize import minimize

from train.realdata.items import Item

EPS = 0.01


@dataclass(frozen=True)
class ClassifierParams:
    max_area: int = 20000        # px; larger items are scaled down to this area first
    erode_px: int = 2            # keep colour bleeding at the mask border out of the statistics
    chroma_radius: float = 8.0   # CIELAB a*b* units
    blur_sigma: float = 1.5      # px, at the scaled size
    # Fitted on the dev split (photos 0001-0350, 120 hand labels); see module docstring.
    w_chroma: float = -0.7947
    w_texture: float = -1.2901
    bias: float = -1.0726
    # The smallest of 0.5, 0.6, ... 0.95 with dev precision >= 0.95 (dev: P 0.95, R 0.51).
    threshold: float = 0.85      # p >= threshold -> single-colour


@dataclass(frozen=True)
class Features:
    chroma_outliers: float
    fine_texture: float

    def vector(self) -> np.ndarray:
        return np.log(np.array([self.chroma_outliers, self.fine_texture]) + EPS)


def _scaled(crop: np.ndarray, mask: np.ndarray, max_area: int) -> tuple[np.ndarray, np.ndarray]:
    area = int(mask.sum())
    if area <= max_area:
        return crop, mask
    s = float(np.sqrt(max_area / area))
    size = (max(1, round(crop.shape[1] * s)), max(1, round(crop.shape[0] * s)))
    small = cv2.resize(crop, size, interpolation=cv2.INTER_AREA)
    small_mask = cv2.resize(mask.astype(np.float32), size, interpolation=cv2.INTER_AREA) > 0.5
    return small, small_mask


def features(crop: np.ndarray, mask: np.ndarray, params: ClassifierParams = ClassifierParams()) -> Features:
    """Statistics of the uint8 sRGB `crop` (H x W x 3) inside the bool `mask`."""
    crop, mask = _scaled(crop, mask, params.max_area)
    inner = ndi.binary_erosion(mask, iterations=params.erode_px) if params.erode_px else mask
    if inner.sum() < 50:   # thin items: the erosion would leave nothing to measure
        inner = mask
    if not inner.any():
        raise ValueError("empty mask")
    lab = cv2.cvtColor(crop.astype(np.float32) / 255.0, cv2.COLOR_RGB2Lab)
    ab = lab[..., 1:][inner]
    spread = np.linalg.norm(ab - np.median(ab, axis=0), axis=1)
    lightness = lab[..., 0]
    detail = np.abs(lightness - cv2.GaussianBlur(lightness, (0, 0), params.blur_sigma))[inner]
    return Features(float((spread > params.chroma_radius).mean()), float(np.median(detail)))


def item_features(item: Item, image: np.ndarray, params: ClassifierParams = ClassifierParams()) -> Features:
    return features(item.crop(image), item.mask, params)


def score(f: Features, params: ClassifierParams = ClassifierParams()) -> float:
    """Probability-like single-colour score in (0, 1)."""
    z = params.bias + np.dot([params.w_chroma, params.w_texture], f.vector())
    return float(1.0 / (1.0 + np.exp(-z)))


def is_single_colour(s: float, params: ClassifierParams = ClassifierParams()) -> bool:
    return s >= params.threshold


def fit(feats: Sequence[Features], labels: Sequence[bool], l2: float = 0.01) -> tuple[float, float, float]:
    """(w_chroma, w_texture, bias) of an L2-regularised logistic regression."""
    if len(feats) != len(labels) or not feats:
        raise ValueError(f"need equal, non-zero numbers of features and labels ({len(feats)}, {len(labels)})")
    x = np.c_[np.stack([f.vector() for f in feats]), np.ones(len(feats))]
    y = np.asarray(labels, float)

    def loss(w: np.ndarray) -> tuple[float, np.ndarray]:
        z = x @ w
        p = 1.0 / (1.0 + np.exp(-z))
        reg = np.r_[w[:-1], 0.0]
        return float(np.sum(np.logaddexp(0.0, z) - y * z) + l2 * reg @ reg), x.T @ (p - y) + 2 * l2 * reg

    w = minimize(loss, np.zeros(3), jac=True, method="L-BFGS-B").x
    return float(w[0]), float(w[1]), float(w[2])


@dataclass(frozen=True)
class Measurement:
    n: int
    true_pos: int
    false_pos: int
    false_neg: int

    @property
    def precision(self) -> float:
        return self.true_pos / (self.true_pos + self.false_pos) if self.true_pos + self.false_pos else float("nan")

    @property
    def recall(self) -> float:
        return self.true_pos / (self.true_pos + self.false_neg) if self.true_pos + self.false_neg else float("nan")

    def as_dict(self) -> dict:
        return {"n": self.n, "true_pos": self.true_pos, "false_pos": self.false_pos,
                "false_neg": self.false_neg, "precision": self.precision, "recall": self.recall}


def measure(predicted: Sequence[bool], truth: Sequence[bool]) -> Measurement:
    p, t = np.asarray(predicted, bool), np.asarray(truth, bool)
    return Measurement(len(p), int((p & t).sum()), int((p & ~t).sum()), int((~p & t).sum()))
