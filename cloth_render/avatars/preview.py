"""Contact sheet of every library pose on a few bodies, for checking poses by eye.

Each cell is one pose: the bodies side by side from the front, then the first
body from its left side. Each body wears the pose as the generator would: the
drawn pose, limb-repaired where it self-intersects (avatars/fit.py). The label
gives the pose name, the worst self-intersection as authored, and the repairs;
it is red when some body could not be repaired. Skin is drawn in its tone's
hue at a fixed brightness, so dark tones still show the pose.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw
from tqdm import tqdm

from cloth_render.avatars.body import BodySpec, draw_body, load_body_ranges
from cloth_render.avatars.fit import repair_pose
from cloth_render.avatars.intersect import DEFAULT_MAX_AREA_CM2
from cloth_render.avatars.model import get_model
from cloth_render.avatars.poses import POSES_YAML, load_pose_library
from cloth_render.avatars.raster import render

TILE = (300, 170)       # (height, width) of one body view
HEADER = 16


@dataclass(frozen=True)
class SheetRow:
    pose: str
    worst_area_cm2: float      # as authored, before any repair
    worst_pair: str
    repaired: int              # bodies that needed a limb repair
    rejected: int              # bodies no repair could fit


def preview_bodies(seed: int, n: int) -> list[BodySpec]:
    """`n` bodies drawn from the shipped ranges: the population the generator uses."""
    rng = np.random.default_rng(seed)
    ranges = load_body_ranges()
    return [draw_body(rng, ranges) for _ in range(n)]


def _display_colour(albedo) -> np.ndarray:
    a = np.asarray(albedo, dtype=np.float64)
    return 0.75 * a / max(a.max(), 1e-6)


def _cell(model, bodies, pose, library, max_area) -> tuple[Image.Image, SheetRow]:
    fits = [repair_pose(b, pose, library, max_area) for b in bodies]
    verts = [model.posed(b, f.pose if f.pose is not None else pose) for b, f in zip(bodies, fits)]
    h = max(float(v[:, 2].max()) for v in verts) + 0.05
    half = max(float(np.abs(v[:, 0]).max()) for v in verts) + 0.03
    half = max(half, 0.5 * h * TILE[1] / TILE[0])
    bounds = (-half, half, -0.02, h)
    views = [render(v, model.faces, "front", TILE, bounds=bounds, colour=_display_colour(b.skin_albedo))
             for v, b in zip(verts, bodies)]
    views.append(render(verts[0], model.faces, "side", TILE, bounds=bounds, colour=_display_colour(bodies[0].skin_albedo)))
    worst = max(fits, key=lambda f: f.initial.area_cm2).initial
    row = SheetRow(pose.name, worst.area_cm2, worst.worst(),
                   sum(f.steps > 0 and f.pose is not None for f in fits), sum(f.pose is None for f in fits))
    strip = np.concatenate(views, axis=1)
    img = Image.new("RGB", (strip.shape[1], strip.shape[0] + HEADER), "white")
    img.paste(Image.fromarray(strip), (0, HEADER))
    label = f"{pose.name}  worst {row.worst_pair}  repaired {row.repaired} rejected {row.rejected}"
    ImageDraw.Draw(img).text((4, 2), label, fill=(200, 0, 0) if row.rejected else (0, 0, 0))
    return img, row


def contact_sheet(out: Path, poses_path: Path = POSES_YAML, n_bodies: int = 3, seed: int = 0,
                  columns: int = 3, max_area_cm2: float = DEFAULT_MAX_AREA_CM2) -> list[SheetRow]:
    model = get_model()
    library = load_pose_library(poses_path, model.bone_labels)
    bodies = preview_bodies(seed, n_bodies)
    cells, rows = [], []
    for pose in tqdm(library.poses, desc="poses", unit="pose"):
        img, row = _cell(model, bodies, pose, library, max_area_cm2)
        cells.append(img)
        rows.append(row)
    w, h = cells[0].size
    n_rows = (len(cells) + columns - 1) // columns
    sheet = Image.new("RGB", (w * columns, h * n_rows), "white")
    for i, c in enumerate(cells):
        sheet.paste(c, ((i % columns) * w, (i // columns) * h))
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    sheet.save(out)
    return rows
