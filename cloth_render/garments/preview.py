"""Contact sheet: for every garment type, its flat panels beside the draped result.

Flats are drawn to scale (a 10 cm grid) with each seam in its own colour on both edges it
joins, so a mis-paired seam shows as two colours that do not match; details (pockets,
plackets) as thin dark lines.  The drape is the real
simulation (cached in the drape cache), shown front and side over the body, with its gates.
"""

from __future__ import annotations

import colorsys

import numpy as np
from PIL import Image, ImageDraw

from cloth_render.avatars.raster import render
from cloth_render.garments.flat import GarmentFlat

TILE_H = 300
SKIN = (0.80, 0.65, 0.55)
CLOTH = (0.25, 0.45, 0.85)


def seam_colours(n: int) -> list[tuple[int, int, int]]:
    return [tuple(int(255 * c) for c in colorsys.hsv_to_rgb((i * 0.618) % 1.0, 0.85, 0.85)) for i in range(n)]


def draw_flats(flat: GarmentFlat, height: int = TILE_H, gap_cm: float = 6.0) -> Image.Image:
    """The panels side by side, to scale, seams coloured, 10 cm grid."""
    boxes, x0 = [], 0.0
    for p in flat.panels:
        o = p.outline()
        boxes.append(x0 - o[:, 0].min())
        x0 += np.ptp(o[:, 0]) + gap_cm
    all_pts = np.concatenate([p.outline() for p in flat.panels])
    ymin, ymax = float(all_pts[:, 1].min()), float(all_pts[:, 1].max())
    scale = (height - 30) / max(ymax - ymin, 1.0)
    width = int(max(x0 - gap_cm, 1.0) * scale) + 20
    img = Image.new("RGB", (width, height), (250, 250, 250))
    d = ImageDraw.Draw(img)

    def px(p, off):
        return [(10 + (x + off) * scale, height - 20 - (y - ymin) * scale) for x, y in p]

    for gx in np.arange(0, x0, 10.0):
        d.line([(10 + gx * scale, 0), (10 + gx * scale, height)], fill=(232, 232, 232))
    for gy in np.arange(0, ymax - ymin, 10.0):
        d.line([(0, height - 20 - gy * scale), (width, height - 20 - gy * scale)], fill=(232, 232, 232))
    colours = seam_colours(len(flat.seams))
    edge_colour = {}
    for s, c in zip(flat.seams, colours):
        edge_colour[s.a] = edge_colour[s.b] = c
    for p, off in zip(flat.panels, boxes):
        d.polygon(px(p.outline(), off), fill=(205, 220, 245))
        for e in p.edges:
            c = edge_colour.get((p.name, e.name), (60, 60, 60))
            d.line(px(e.points, off), fill=c, width=3 if c != (60, 60, 60) else 1)
        for line in p.details:   # pockets, plackets, yokes: stitched lines (garments/details.py)
            d.line(px(line, off), fill=(40, 40, 40), width=1)
        d.text((10 + (off + p.outline()[:, 0].min()) * scale, height - 16), p.name, fill=(0, 0, 0))
    return img


def draw_drape(body: np.ndarray, body_faces: np.ndarray, garments: list, size: int = TILE_H) -> Image.Image:
    """Front and side views of the body with the draped garments."""
    verts, faces, cols = [body], [body_faces], [np.tile(SKIN, (len(body_faces), 1))]
    n = len(body)
    for i, g in enumerate(garments):
        verts.append(g.vertices)
        faces.append(g.faces + n)
        shade = np.array(CLOTH) * (1.0 - 0.25 * i) + np.array([0.5, 0.1, -0.2]) * 0.3 * i
        cols.append(np.tile(np.clip(shade, 0, 1), (len(g.faces), 1)))
        n += len(g.vertices)
    v, f, c = np.vstack(verts), np.vstack(faces), np.vstack(cols)
    views = [render(v, f, view, (size, int(size * 0.6)), face_colours=c) for view in ("front", "side")]
    return Image.fromarray(np.hstack(views))


def row(label: str, flats: Image.Image, drape: Image.Image, gates_text: str) -> Image.Image:
    w = flats.width + drape.width + 20
    img = Image.new("RGB", (w, TILE_H + 22), (255, 255, 255))
    img.paste(flats, (0, 22))
    img.paste(drape, (flats.width + 20, 22))
    ImageDraw.Draw(img).text((6, 4), f"{label}   {gates_text}", fill=(0, 0, 0))
    return img


def stack(rows: list[Image.Image]) -> Image.Image:
    w = max(r.width for r in rows)
    out = Image.new("RGB", (w, sum(r.height for r in rows)), (255, 255, 255))
    y = 0
    for r in rows:
        out.paste(r, (0, y))
        y += r.height
    return out
