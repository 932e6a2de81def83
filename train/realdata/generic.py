"""Any human-parsing dataset as images + label PNGs + a label-map YAML.

    ROOT/images/<stem>.jpg|jpeg|png     the photos
    ROOT/labels/<stem>.png              single-channel index PNG (8/16-bit grey or palette)
    ROOT/label_map.yaml                 labels: {index: name}; optional groups: {name: group}

Names are mapped to the paper's groups by the built-in table (CCP, ATR, LIP and
CIHP spellings, train/realdata/groups.py); `groups:` adds or overrides names, with
values among the seven groups or "exclude". ATR, LIP and CIHP fit after renaming
their folders (e.g. LIP's TrainVal_images / TrainVal_parsing_annotations).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from PIL import Image, UnidentifiedImageError

from train.realdata.groups import check_group, group_of
from train.realdata.parsing import LabelMap, PairedSource, RealDataError, require

MAP_FILE = "label_map.yaml"


def read_label_map(path: Path) -> LabelMap:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise RealDataError(f"{path}: cannot read YAML ({e})") from None
    if not isinstance(data, dict) or not isinstance(data.get("labels"), dict) or not data["labels"]:
        raise RealDataError(f"{path}: key 'labels' must be a non-empty mapping index -> name")
    unknown_keys = set(data) - {"labels", "groups"}
    if unknown_keys:
        raise RealDataError(f"{path}: unknown key(s) {sorted(unknown_keys)} (allowed: labels, groups)")
    extra_raw = data.get("groups") or {}
    if not isinstance(extra_raw, dict):
        raise RealDataError(f"{path}: key 'groups' must be a mapping name -> group")
    extra: dict[str, str] = {}
    for name, group in extra_raw.items():
        try:
            extra[str(name).strip().lower()] = check_group(str(group), f"{path}: groups.{name}")
        except ValueError as e:
            raise RealDataError(str(e)) from None
    names: dict[int, str] = {}
    groups: dict[int, str] = {}
    for index, name in data["labels"].items():
        if not isinstance(index, int) or isinstance(index, bool) or index < 0:
            raise RealDataError(f"{path}: labels.{index}: index must be a non-negative integer")
        if not isinstance(name, str) or not name.strip():
            raise RealDataError(f"{path}: labels.{index}: name must be a non-empty string, got {name!r}")
        group = group_of(name, extra)
        if group is None:
            raise RealDataError(f"{path}: labels.{index} = {name!r} is not in the built-in group table; "
                                f"add it under 'groups:' (one of the paper's groups or 'exclude')")
        names[index], groups[index] = name, group
    return LabelMap(names, groups)


def read_label_png(path: Path) -> np.ndarray:
    try:
        with Image.open(path) as im:
            im.load()
            if im.mode not in ("L", "P", "I", "I;16", "I;16B", "I;16L"):
                raise RealDataError(f"{path}: label PNG must be single-channel indices (L, P or 16-bit), "
                                    f"got mode {im.mode}")
            return np.asarray(im).astype(np.int32)
    except (OSError, UnidentifiedImageError, SyntaxError) as e:
        raise RealDataError(f"{path}: cannot read label PNG ({e})") from None


class GenericSource(PairedSource):
    kind = "generic"

    def __init__(self, root: str | Path):
        self.root = Path(root)
        images_dir, labels_dir = self.root / "images", self.root / "labels"
        map_path = self.root / MAP_FILE
        require(self.root, (images_dir, labels_dir, map_path), "generic parsing",
                f"images/, labels/, {MAP_FILE}")
        super().__init__(images_dir, labels_dir, ".png", "label PNG", read_label_map(map_path))

    def read_labels(self, path: Path) -> np.ndarray:
        return read_label_png(path)
