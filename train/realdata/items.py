"""Garment items of one parsed photo: connected components of a garment label.

An item is one 8-connected component of one label (a jacket and the shirt under
it are two items; a skirt split in two by a bag is two items). Components below
`min_area` pixels, and fragments much smaller than the label's largest component
in the same photo (stray annotation specks at garment borders), are dropped.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
import scipy.ndimage as ndi

from train.realdata.groups import EXCLUDE
from train.realdata.parsing import ParsedPhoto, present_labels

_EIGHT = np.ones((3, 3), bool)


@dataclass(frozen=True)
class ItemParams:
    min_area: int = 2000             # px; CCP photos are 550 wide, so about a 45 x 45 patch
    min_fraction_of_label: float = 0.1   # of the label's largest component in the photo
    margin: int = 4                  # px of context around the mask's bounding box


@dataclass(frozen=True)
class Item:
    item_id: str
    photo_id: str
    label_index: int
    label_name: str
    group: str
    component: int                   # rank of the component in raster order among all of its label's
    bbox: tuple[int, int, int, int]  # y0, x0, y1, x1 (exclusive) of the crop in the photo
    area: int
    mask: np.ndarray                 # bool, crop-sized

    def crop(self, image: np.ndarray) -> np.ndarray:
        """The crop of `image` (H x W x C or H x W) under this item's bounding box."""
        y0, x0, y1, x1 = self.bbox
        return image[y0:y1, x0:x1]


def _slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9-]+", "-", name.strip()).strip("-").lower() or "label"


def item_id(photo_id: str, label_name: str, component: int) -> str:
    return f"{photo_id}_{_slug(label_name)}_{component}"


def photo_of(item: str) -> str:
    """The photo id inside an item id (photo ids may hold "_", slugs and components do not)."""
    return item.rsplit("_", 2)[0]


@dataclass(frozen=True)
class Extraction:
    items: list[Item]
    n_small: int          # components dropped for area below min_area
    n_fragments: int      # dropped as a small fraction of their label's largest piece


def extract_items(photo: ParsedPhoto, params: ItemParams = ItemParams()) -> Extraction:
    h, w = photo.labels.shape
    items: list[Item] = []
    n_small = n_frag = 0
    for index in present_labels(photo.labels):
        index = int(index)
        group = photo.label_map.groups[index]
        if group == EXCLUDE:
            continue
        comp, n = ndi.label(photo.labels == index, structure=_EIGHT)
        areas = np.bincount(comp.ravel(), minlength=n + 1)[1:]
        boxes = ndi.find_objects(comp)
        largest = int(areas.max())
        for k in range(n):
            area = int(areas[k])
            if area < params.min_area:
                n_small += 1
                continue
            if area < params.min_fraction_of_label * largest:
                n_frag += 1
                continue
            sy, sx = boxes[k]
            y0, x0 = max(sy.start - params.margin, 0), max(sx.start - params.margin, 0)
            y1, x1 = min(sy.stop + params.margin, h), min(sx.stop + params.margin, w)
            name = photo.label_map.names[index]
            items.append(Item(item_id(photo.photo_id, name, k), photo.photo_id, index, name, group, k,
                              (y0, x0, y1, x1), area, comp[y0:y1, x0:x1] == k + 1))
    return Extraction(items, n_small, n_frag)


def masked_crop(item: Item, image: np.ndarray) -> np.ndarray:
    """The item's crop with everything outside its mask set to zero."""
    crop = item.crop(image).copy()
    crop[~item.mask] = 0
    return crop
