"""Every figure and number of docs/apply.md, from one command (`python -m train.apply figures`).

- reference.png + the "reference" block of results.json: the rendered reference scene
  (train/editing/reference_scene.py) recoloured and relit against its re-renders (needs bpy);
- ccp_recolour.png, ccp_relight.png: real CCP photos edited with the chosen method (person crops).
Rerun it with `--method clothinnet:models/….pt` when the trained weights are there.
"""

from __future__ import annotations

import json
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from cloth_render.dataset.passes import Pass
from train.editing import accuracy, edits, inputs
from train.editing import figures as fig
from train.editing.recolouring import texture_palette
from train.evaluation.evaluate import ORACLE, Method

# photo id : garment label (CCP photos 0012, 0033, 0047, 0061: a white blouse, a grey t-shirt,
# a tan dress, dotted shorts; picked by eye for a spread of colours and one printed garment).
PHOTOS = ("0047:dress", "0061:shorts", "0033:t-shirt", "0012:blouse")
COLOUR = "#c03040"
TEXTURE = "gingham-000"
RENDER_RESOLUTION = 128
RENDER_SAMPLES = 48


def crop(subject: inputs.Subject, margin: int = 12) -> inputs.Subject:
    """The subject cut to its figure's bounding box (street photos are mostly street)."""
    rows, cols = np.nonzero(subject.figure)
    h, w = subject.figure.shape
    box = (slice(max(rows.min() - margin, 0), min(rows.max() + margin + 1, h)),
           slice(max(cols.min() - margin, 0), min(cols.max() + margin + 1, w)))
    return replace(subject, image=subject.image[box], figure=subject.figure[box], labels=subject.labels[box])


def reference(method: Method, resolution: int, samples: int = RENDER_SAMPLES) -> tuple[dict, np.ndarray]:
    """Numbers and the figure of the rendered reference scene (ground truth vs `method`)."""
    from train.editing import reference_scene

    with tempfile.TemporaryDirectory() as tmp:
        r = reference_scene.render_all(Path(tmp), resolution, samples)
    g, _ = accuracy.garment_masks(r)
    extra = {}
    if method.name != ORACLE:
        d = edits.decompose(inputs.Subject("reference", r.photo[Pass.IMAGE], r.photo[Pass.ALPHA] > 0), method, g)
        extra[method.name] = (d.R, d.S)
    t0 = time.perf_counter()
    rec_numbers, rec_images = accuracy.recolour_results(r, extra)
    t1 = time.perf_counter()
    rel_numbers, rel_images = accuracy.relight_results(r)
    t2 = time.perf_counter()
    photo = r.photo[Pass.IMAGE]
    row1 = [("photo (light A)", fig.display(photo)), ("true albedo", fig.display(r.photo[Pass.ALBEDO])),
            ("true shading", fig.display(r.photo[Pass.SHADING], None))]
    row1 += [(f"recolour: {k}", fig.display(v)) for k, v in rec_images.items()]
    row1.append(("re-render (truth)", fig.display(r.recoloured[Pass.IMAGE])))
    row2 = [("true normals", fig.display_normals(rel_images["true"][0], g)),
            ("normals from S", fig.display_normals(rel_images["estimated"][0], g)),
            ("B on true normals", fig.display(rel_images["true"][1])),
            ("B on normals from S", fig.display(rel_images["estimated"][1])),
            ("render under B (truth)", fig.display(r.relit[Pass.IMAGE]))]
    numbers = {"resolution": resolution, "samples": samples, "render_s": round(r.seconds, 1),
               "recolour": rec_numbers, "recolour_s": round(t1 - t0, 2),
               "relight": rel_numbers, "relight_s": round(t2 - t1, 2)}
    return numbers, fig.stack([fig.strip(row1, 160), fig.strip(row2, 160)])


def ccp(method: Method, root: Path, photos: list[str]) -> tuple[dict, np.ndarray, np.ndarray]:
    """Recolour (flat colour, texture palette) and relight (every preset) CCP photos."""
    palette = texture_palette(inputs.texture_texels(TEXTURE), 2)
    rec_rows, rel_rows, numbers = [], [], {}
    for item in photos:
        pid, _, label = item.partition(":")
        if not label:
            raise inputs.EditError(f"--photos {item!r}: expected PHOTO_ID:LABEL, e.g. 0047:dress")
        found = sorted((root / "photos").glob(f"{pid}.*"))
        if not found:
            raise inputs.EditError(f"--photos {item!r}: no photo {pid}.* in {root / 'photos'}")
        subject = crop(inputs.load_subject(found[0], parsing=f"ccp:{root}"))
        garment = inputs.select_mask(subject, label=label)
        person = inputs.select_mask(subject, label=inputs.PERSON)
        d = edits.decompose(subject, method, person)
        flat = edits.recolour_subject(subject, d, garment, colour=inputs.parse_colour(COLOUR),
                                      brightness="median", label=COLOUR)
        pal = edits.recolour_subject(subject, d, garment, palette=palette, brightness="median", label=TEXTURE)
        rel = edits.relight_subject(subject, d, person, {k: k for k in ("left", "right", "top", "front")})
        tiles = [("input", fig.display(subject.image)), ("R", fig.display(d.R, None)), ("S", fig.display(d.S, None)),
                 (f"{label} -> {COLOUR}", fig.display(flat.linear["recolour"])),
                 (f"{label} -> {TEXTURE} palette", fig.display(pal.linear["recolour"]))]
        rec_rows.append(fig.strip(tiles, 240))
        rel_tiles = [("input", fig.display(subject.image)), ("normals from S", rel.pictures["normals"])]
        rel_tiles += [(f"light: {k[8:]}", fig.display(v)) for k, v in rel.linear.items()]
        rel_rows.append(fig.strip(rel_tiles, 240))
        numbers[pid] = {"label": label, "size": list(subject.image.shape[:2]), **flat.info,
                        "relight_estimate_s": rel.info["estimate_s"],
                        "sh_fit_relative_error": rel.info["sh_fit_relative_error"]}
    return numbers, fig.stack(rec_rows), fig.stack(rel_rows)


def make_all(method: Method, ccp_root: Path, photos: list[str], out: Path,
             resolution: int = RENDER_RESOLUTION, samples: int = RENDER_SAMPLES) -> dict:
    """Write reference.png, ccp_recolour.png, ccp_relight.png and results.json into `out`."""
    if not (Path(ccp_root) / "photos").is_dir():
        raise inputs.EditError(f"--ccp {ccp_root}: not a CCP folder (no photos/)")
    ref_numbers, ref_png = reference(method, resolution, samples)
    ccp_numbers, rec_png, rel_png = ccp(method, Path(ccp_root), photos)
    written = [fig.save_png(out / "reference.png", ref_png), fig.save_png(out / "ccp_recolour.png", rec_png),
               fig.save_png(out / "ccp_relight.png", rel_png)]
    results = {"method": method.name, "reference": ref_numbers, "ccp": ccp_numbers}
    (out / "results.json").write_text(json.dumps(results, indent=1))
    return {**results, "written": [str(p) for p in written + [out / "results.json"]]}
