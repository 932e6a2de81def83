"""Odds of bags, hats, scarves and shoe kinds, counted on CCP training photos.

    python -m cloth_render.accessories.odds --ccp ../shared/data/ccp --photos 1-450 \
        --out cloth_render/accessories/odds.yaml

A photo shows an item when its pixel-level annotation (annotations/pixel-level/NNNN.mat,
variable `groundtruth`; names in label_list.mat) has at least --min-pixels pixels of one of
the item's labels. The default (100 px, a 10 x 10 patch of a 550 px wide photo) drops stray
annotation specks; on photos 1-450 the bag, hat, scarf and shoe counts are the same from 1
to 400 px and hair loses 7 of 433 photos at 400 px (the file keeps the counts at several
thresholds to show it). The committed odds.yaml is what the generator
reads (load_odds); the photos are only needed to remake it. Only CCP training photos
(0001-0450) may be counted: the rest are the project's test photos.
"""

from __future__ import annotations

import argparse
import functools
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cloth_render.configio import ManifestError, load_mapping

ODDS_YAML = Path(__file__).with_name("odds.yaml")
MIN_PIXELS = 100
THRESHOLDS = (1, 100, 400, 1000, 2000)
# item -> the CCP labels that show it (label_list.mat names)
ITEMS: dict[str, tuple[str, ...]] = {
    "bag": ("bag", "purse", "wallet"),
    "hat": ("hat",),
    "scarf": ("scarf",),
    "hair": ("hair",),
    "shoes": ("boots", "clogs", "flats", "heels", "loafers", "pumps", "sandals", "shoes", "sneakers", "wedges"),
}
# CCP's footwear labels -> the generator's shoe types. "shoes" (most photos) names no kind;
# sandals and clogs have no type here. boots covers boots and ankle_boots (CCP does not tell
# them apart; the generator splits that count evenly, a choice).
SHOE_KINDS: dict[str, tuple[str, ...]] = {
    "sneakers": ("sneakers",), "boots": ("boots",), "heels": ("heels", "pumps", "wedges"),
    "flats": ("flats",), "loafers": ("loafers",),
}
TRAINING_PHOTOS = (1, 450)


def read_mat(path: Path, variable: str) -> np.ndarray:
    import scipy.io

    try:
        data = scipy.io.loadmat(str(path))
    except Exception as e:  # noqa: BLE001  (scipy raises many kinds on a damaged file)
        raise ManifestError(path, "", f"cannot read MATLAB file ({e})") from None
    if variable not in data:
        raise ManifestError(path, variable, "no such variable")
    return data[variable]


def label_names(path: Path) -> list[str]:
    cells = read_mat(path, "label_list").ravel()
    out = []
    for i, c in enumerate(cells):
        flat = np.asarray(c).ravel()
        if flat.size != 1 or not isinstance(flat[0], str):
            raise ManifestError(path, f"label_list[{i}]", "is not a name string")
        out.append(str(flat[0]))
    return out


def photo_pixels(path: Path, n_labels: int) -> np.ndarray:
    """(n_labels,) pixel count per label of one annotation."""
    gt = read_mat(path, "groundtruth")
    if gt.ndim != 2 or not np.issubdtype(gt.dtype, np.integer):
        raise ManifestError(path, "groundtruth", f"must be a 2-D integer array, got {gt.dtype} {gt.shape}")
    if gt.size and int(gt.max()) >= n_labels:
        raise ManifestError(path, "groundtruth", f"label {int(gt.max())} is not in label_list.mat ({n_labels} names)")
    return np.bincount(gt.ravel().astype(np.int64), minlength=n_labels)


def count(ccp: Path, first: int, last: int, min_pixels: int = MIN_PIXELS) -> dict:
    """The odds file's contents: per item and shoe kind, photos showing it, at each threshold."""
    names = label_names(ccp / "label_list.mat")
    known = set(names)
    for group in list(ITEMS.values()) + list(SHOE_KINDS.values()):
        missing = sorted(set(group) - known)
        if missing:
            raise ManifestError(ccp / "label_list.mat", "label_list", f"no label {missing[0]!r}")
    pix = np.stack([photo_pixels(ccp / "annotations" / "pixel-level" / f"{i:04d}.mat", len(names))
                    for i in range(first, last + 1)])
    idx = {n: i for i, n in enumerate(names)}

    def shown(labels, th):   # photos where some label of the group has >= th pixels
        return int((pix[:, [idx[n] for n in labels]] >= th).any(axis=1).sum())

    return {
        "source": "CCP (Yang, Luo, Lin, CVPR 2014), annotations/pixel-level",
        "photos": [first, last], "n_photos": int(len(pix)), "min_pixels": int(min_pixels),
        "command": (f"python -m cloth_render.accessories.odds --ccp CCP --photos {first}-{last} "
                    f"--min-pixels {min_pixels} --out cloth_render/accessories/odds.yaml"),
        "items": {k: shown(v, min_pixels) for k, v in ITEMS.items()},
        "shoe_kinds": {k: shown(v, min_pixels) for k, v in SHOE_KINDS.items()},
        "labels": {n: shown((n,), min_pixels) for g in ITEMS.values() for n in g},
        "by_threshold": {int(th): {k: shown(v, th) for k, v in ITEMS.items()} for th in THRESHOLDS},
    }


@dataclass(frozen=True)
class Odds:
    """Per-drape chances read from odds.yaml: share of counted photos showing each item."""
    bag: float
    hat: float
    scarf: float
    shoe_kinds: dict[str, float]     # shoe type -> weight (sums to 1), over the generator's types
    n_photos: int
    path: str = ""


@functools.lru_cache(maxsize=8)
def load_odds(path: Path = ODDS_YAML) -> Odds:
    """The odds file at `path` (read once per process: every drape draw asks for it)."""
    data = load_mapping(path, "odds file")
    try:
        n = int(data["n_photos"])
        items = data["items"]
        kinds = data["shoe_kinds"]
        first, last = data["photos"]
    except (KeyError, TypeError, ValueError) as e:
        raise ManifestError(path, "", f"missing or malformed field ({e})") from None
    if n <= 0 or last - first + 1 != n:
        raise ManifestError(path, "n_photos", f"{n} does not match photos {first}-{last}")
    if first < TRAINING_PHOTOS[0] or last > TRAINING_PHOTOS[1]:
        raise ManifestError(path, "photos", f"{first}-{last} reach past the CCP training photos "
                            f"{TRAINING_PHOTOS[0]}-{TRAINING_PHOTOS[1]}")
    for k in ("bag", "hat", "scarf"):
        if not isinstance(items.get(k), int) or not 0 <= items[k] <= n:
            raise ManifestError(path, f"items.{k}", f"must be a count in [0, {n}], got {items.get(k)!r}")
    weights = {}
    for k, c in kinds.items():
        if not isinstance(c, int) or c < 0:
            raise ManifestError(path, f"shoe_kinds.{k}", f"must be a count, got {c!r}")
        if k == "boots":           # CCP's boots: half boots, half ankle boots (chosen)
            weights["boots"] = weights["ankle_boots"] = c / 2
        else:
            weights[k] = float(c)
    total = sum(weights.values())
    if total <= 0:
        raise ManifestError(path, "shoe_kinds", "all zero")
    return Odds(items["bag"] / n, items["hat"] / n, items["scarf"] / n,
                {k: w / total for k, w in weights.items()}, n, str(path))


def main(argv: list[str] | None = None) -> int:
    import yaml

    p = argparse.ArgumentParser(prog="python -m cloth_render.accessories.odds", description=__doc__.split("\n\n")[0])
    p.add_argument("--ccp", type=Path, required=True, help="CCP root (photos/, annotations/, label_list.mat)")
    p.add_argument("--photos", default="1-450", help="inclusive range of photo numbers (training: 1-450)")
    p.add_argument("--min-pixels", type=int, default=MIN_PIXELS)
    p.add_argument("--out", type=Path, default=ODDS_YAML)
    a = p.parse_args(argv)
    first, last = (int(x) for x in a.photos.split("-"))
    if first < TRAINING_PHOTOS[0] or last > TRAINING_PHOTOS[1] or first > last:
        p.error(f"--photos {a.photos}: only the CCP training photos {TRAINING_PHOTOS[0]}-{TRAINING_PHOTOS[1]} may be counted")
    data = count(a.ccp, first, last, a.min_pixels)
    a.out.write_text("# Written by the command below; edit by re-running it (cloth_render/accessories/odds.py).\n"
                     + yaml.safe_dump(data, sort_keys=False))
    print(yaml.safe_dump({"items": data["items"], "shoe_kinds": data["shoe_kinds"]}, sort_keys=False), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
