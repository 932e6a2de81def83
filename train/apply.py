"""Edit photos and rendered samples through an intrinsic decomposition (paper §6.4, docs/apply.md).

    python -m train.apply recolour PHOTO --mask MASK.png --colour '#c03040' --method retinex-color --out DIR
    python -m train.apply recolour PHOTO --parsing ccp:ROOT --label dress --texture plaid-003 --out DIR
    python -m train.apply relight PHOTO --parsing ccp:ROOT --label person --method clothinnet:CKPT --out DIR
    python -m train.apply relight data/smoke --sample KEY --seg all --method ground-truth --out DIR
    python -m train.apply figures --method retinex-color --ccp ../shared/data/ccp --out docs/apply

PHOTO is a PNG/JPEG (sRGB) or EXR (linear) image, or a generator run directory / shard tar
(then --sample KEY, default its first sample). The garment: --mask FILE, --label NAME (with
--parsing ccp:ROOT or generic:ROOT; a label name, a group such as upper-clothes, or person) or
--seg ID (rendered samples: 1 skin, 2.. garments, all). Methods: any of python -m train.evaluate
(retinex[:T], retinex-color[:TG,TC], zhao[:T], image-as-R, grey-as-S, clothinnet:CKPT or a .pt path, and
ground-truth for rendered samples).
recolour writes <name>.recolour.{exr,png} and <name>.recolour-figure.png (input, R, S, result);
relight writes <name>.relight-<light>.{exr,png} per light (default: every preset), <name>.normals.png,
the fitted light <name>.sh.json and <name>.relight-figure.png. A bad input is one error and no file.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

from cloth_render import logs
from train.editing import docs_figures, edits, inputs, sh
from train.editing.inputs import EditError
from train.editing.recolouring import BRIGHTNESS, texture_palette
from train.evaluate import load_predictor
from train.evaluation.evaluate import EvaluateError, make_method

log = logging.getLogger(__name__)

DEFAULT_METHOD = "retinex-color"


def method_of(spec: str):
    """An evaluator method; a bare path to a .pt file (models/…) is a ClothInNet checkpoint."""
    if spec.endswith(".pt") and not spec.startswith("clothinnet:"):
        spec = f"clothinnet:{spec}"
    try:
        return make_method(spec, load_predictor)
    except EvaluateError as exc:
        raise EditError(str(exc)) from None


def lights_of(names: list[str] | None) -> dict[str, object]:
    """--light values -> {name: preset name or (3, 9) SH}; a value ending in .json is a file."""
    out: dict[str, object] = {}
    for v in names or list(sh.PRESETS):
        try:
            if v.endswith(".json"):
                out[Path(v).stem] = sh.load_json(v)
            else:
                sh.preset(v)
                out[v] = v
        except sh.LightingError as exc:
            raise EditError(f"--light {v}: {exc}") from None
    return out


def _subject_and_mask(a):
    subject = inputs.load_subject(a.photo, a.sample, a.parsing)
    return subject, inputs.select_mask(subject, a.mask, a.label, a.seg)


def cmd_recolour(a) -> dict:
    if (a.colour is None) == (a.texture is None):
        raise EditError("recolour: give exactly one of --colour and --texture")
    subject, mask = _subject_and_mask(a)
    if a.colour is not None:
        colour, palette, label = inputs.parse_colour(a.colour), None, a.colour
    else:
        if a.palette_size < 1:
            raise EditError(f"--palette-size {a.palette_size}: must be at least 1")
        colour, label = None, a.texture
        palette = texture_palette(inputs.texture_texels(a.texture, a.textures), a.palette_size)
    method = method_of(a.method)
    brightness = a.brightness if a.brightness != "auto" else "absolute" if method.predictor is None else "median"
    d = edits.decompose(subject, method, mask)
    out = edits.recolour_subject(subject, d, mask, colour=colour, palette=palette,
                                 brightness=brightness, label=label)
    return {**out.info, "written": [str(p) for p in edits.write(out, a.out, subject.name)]}


def cmd_relight(a) -> dict:
    subject, mask = _subject_and_mask(a)
    lights = lights_of(a.light)
    method = method_of(a.method)
    d = edits.decompose(subject, method, mask)
    out = edits.relight_subject(subject, d, mask, lights, a.normals)
    return {**out.info, "written": [str(p) for p in edits.write(out, a.out, subject.name)]}


def cmd_figures(a) -> dict:
    return docs_figures.make_all(method_of(a.method), a.ccp, a.photos.split(","), a.out, a.resolution, a.samples)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("photo", type=Path, help="image (PNG/JPEG sRGB, EXR linear), run directory or shard tar")
    p.add_argument("--sample", help="sample key in a run directory / shard (default: the first)")
    p.add_argument("--parsing", help="ccp:ROOT or generic:ROOT: the photo's human parsing, found by file stem")
    g = p.add_argument_group("the garment (exactly one)")
    g.add_argument("--mask", type=Path, help="mask image of the photo's size (first channel, or alpha)")
    g.add_argument("--label", help="parsing label name, group (upper-clothes, dress, ...) or 'person'")
    g.add_argument("--seg", help="segmentation id of a rendered sample (1 skin, 2.. garments, "
                                 "10+ accessories: 'labels' in its JSON) or 'all'")
    p.add_argument("--method", default=DEFAULT_METHOD,
                   help=f"decomposition (default {DEFAULT_METHOD}): retinex[:T], retinex-color[:TG,TC], "
                        "zhao[:T], image-as-R, grey-as-S, ground-truth, clothinnet:CKPT or a .pt path")
    p.add_argument("--out", type=Path, required=True, help="output folder")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m train.apply", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("recolour", help="new garment colour or texture palette, shading kept")
    _common(r)
    r.add_argument("--colour", help="target colour '#rrggbb' or 'R,G,B' (sRGB 0..255)")
    r.add_argument("--texture", help="texture id of the database: its palette, mapped by R's structure")
    r.add_argument("--palette-size", type=int, default=2, help="colours taken from --texture (default 2)")
    r.add_argument("--textures", type=Path, default=None, help="texture manifest (default textures/manifest.yaml)")
    r.add_argument("--brightness", choices=("auto",) + BRIGHTNESS, default="auto",
                   help="absolute: R is albedo; median: the garment's median pixel shows the colour; "
                        "auto (default): absolute for ground-truth, median for predictors (their scale is arbitrary)")
    r.set_defaults(func=cmd_recolour)
    lt = sub.add_parser("relight", help="normals + SH light from S, re-shaded under new lights")
    _common(lt)
    lt.add_argument("--light", action="append",
                    help=f"preset ({', '.join(sh.PRESETS)}) or SH JSON file (repeatable; default every preset)")
    lt.add_argument("--normals", choices=("estimated", "ground-truth"), default="estimated",
                    help="normals from shading, or a rendered sample's own")
    lt.set_defaults(func=cmd_relight)
    f = sub.add_parser("figures", help="regenerate the figures of docs/apply.md")
    f.add_argument("--method", default=DEFAULT_METHOD, help="decomposition for the real photos")
    f.add_argument("--ccp", type=Path, required=True, help="Clothing Co-Parsing root (photos/, annotations/)")
    f.add_argument("--photos", default=",".join(docs_figures.PHOTOS), help="CCP photo ids, comma-separated")
    f.add_argument("--resolution", type=int, default=docs_figures.RENDER_RESOLUTION,
                   help="render size of the ground-truth scene (px, default %(default)s)")
    f.add_argument("--samples", type=int, default=docs_figures.RENDER_SAMPLES,
                   help="Cycles samples per pixel of the ground-truth scene (default %(default)s)")
    f.add_argument("--out", type=Path, required=True, help="folder for the PNGs and results.json")
    f.set_defaults(func=cmd_figures)
    return p


def main(argv: list[str] | None = None) -> int:
    a = build_parser().parse_args(argv)
    logs.inherit()          # $CLOTH_LOG_LEVEL (default INFO); docs/logging.md
    try:
        summary = a.func(a)
    except (EditError, ValueError) as exc:
        log.error("%s", exc)
        return 2
    print(json.dumps(summary, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
