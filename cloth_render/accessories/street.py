"""Renders beside street photos: N rendered people next to N CCP training photos, one sheet.

    python -m cloth_render.accessories.street DATA --ccp ../shared/data/ccp --count 24 \
        --out docs/accessories_street.png

Left half: the image pass of `count` samples of the dataset DATA (picked as `preview` picks,
tone-mapped the same way, cropped to the person); right half: `count` CCP photos drawn from the
training photos 0001-0450 (the others are the project's test photos and are refused). Every
tile has the same height, so people are compared at the same size. This is the picture to look
at for "do the renders look like the people in real photos": hair edges at collars, shoes under
hems, bags across coats.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw

from cloth_render.accessories.odds import TRAINING_PHOTOS
from cloth_render.dataset.passes import Pass
from cloth_render.dataset.preview import pick, tone_map

TILE_H = 256
COLUMNS = 6          # per half


def person_tile(sample, height: int = TILE_H) -> Image.Image:
    """The rendered image, tone-mapped as the contact sheet does, cropped to the person."""
    a = sample.passes[Pass.ALPHA]
    rgb = tone_map(sample.passes[Pass.IMAGE], a, normalise=True)
    ys, xs = np.nonzero(a > 0.01)
    if len(ys):
        pad = 4
        rgb = rgb[max(ys.min() - pad, 0):ys.max() + pad + 1, max(xs.min() - pad, 0):xs.max() + pad + 1]
    img = Image.fromarray(rgb)
    return img.resize((max(1, round(img.width * height / img.height)), height), Image.LANCZOS)


def photo_tile(path: Path, height: int = TILE_H) -> Image.Image:
    img = Image.open(path).convert("RGB")
    return img.resize((max(1, round(img.width * height / img.height)), height), Image.LANCZOS)


def training_photos(ccp: Path, count: int, seed: int, first: int = 1, last: int = 450) -> list[Path]:
    if first < TRAINING_PHOTOS[0] or last > TRAINING_PHOTOS[1] or first > last:
        raise ValueError(f"photos {first}-{last}: only the CCP training photos "
                         f"{TRAINING_PHOTOS[0]}-{TRAINING_PHOTOS[1]} may be shown")
    paths = [ccp / "photos" / f"{i:04d}.jpg" for i in range(first, last + 1)]
    paths = [p for p in paths if p.is_file()]
    if not paths:
        raise FileNotFoundError(f"{ccp / 'photos'}: no NNNN.jpg photos in {first}-{last}")
    rng = np.random.default_rng(seed)
    return [paths[i] for i in sorted(rng.choice(len(paths), size=min(count, len(paths)), replace=False))]


def grid(tiles: list[Image.Image], columns: int, title: str) -> Image.Image:
    w = max(t.width for t in tiles)
    rows = (len(tiles) + columns - 1) // columns
    out = Image.new("RGB", (w * columns, TILE_H * rows + 24), "white")
    ImageDraw.Draw(out).text((6, 6), title, fill=(0, 0, 0))
    for i, t in enumerate(tiles):
        x = (i % columns) * w + (w - t.width) // 2
        out.paste(t, (x, 24 + (i // columns) * TILE_H))
    return out


def street_sheet(data: Path, ccp: Path, count: int, seed: int = 0) -> Image.Image:
    samples = pick(data, count, seed)
    if not samples:
        raise FileNotFoundError(f"{data}: no published samples (is it a generator run directory?)")
    left = grid([person_tile(s) for s in samples], COLUMNS, f"renders ({len(samples)}, {data.name})")
    right = grid([photo_tile(p) for p in training_photos(ccp, count, seed)], COLUMNS,
                 f"CCP training photos ({count} of 0001-0450)")
    out = Image.new("RGB", (left.width + right.width + 16, max(left.height, right.height)), "white")
    out.paste(left, (0, 0))
    out.paste(right, (left.width + 16, 0))
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m cloth_render.accessories.street", description=__doc__.split("\n\n")[0])
    p.add_argument("data", type=Path, help="a generator run directory")
    p.add_argument("--ccp", type=Path, required=True, help="CCP root (photos/NNNN.jpg)")
    p.add_argument("--count", type=int, default=24)
    p.add_argument("--seed", type=int, default=0, help="which samples and photos are picked")
    p.add_argument("--out", type=Path, default=Path("docs/accessories_street.png"))
    a = p.parse_args(argv)
    try:
        sheet = street_sheet(a.data, a.ccp, a.count, a.seed)
    except (FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    a.out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(a.out)
    print(f"wrote {a.out} ({sheet.width}x{sheet.height})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
