"""A decomposition and the two edits on a loaded subject, with their figures and files.

`train/apply.py` (the CLI) and `train/editing/docs_figures.py` both go through here, so the
files a user gets and the pictures in docs/apply.md come from the same code.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from train.data import imageio
from train.editing import figures as fig
from train.editing import recolouring as rc
from train.editing import relighting as rl
from train.editing import sh
from train.editing.inputs import EditError, Subject
from train.evaluation.evaluate import ORACLE, Method
from train.evaluation.evaluate import predict as run_predictor


@dataclass
class Decomposition:
    method: str
    R: np.ndarray
    S: np.ndarray
    seconds: float


@dataclass
class Outputs:
    """Arrays to write (linear results as EXR + PNG, figures as PNG) and numbers to print."""
    linear: dict[str, np.ndarray] = field(default_factory=dict)
    pictures: dict[str, np.ndarray] = field(default_factory=dict)
    light: np.ndarray | None = None
    info: dict = field(default_factory=dict)


def decompose(subject: Subject, method: Method, mask: np.ndarray) -> Decomposition:
    """(R̂, Ŝ) of the subject; predictors see the whole figure when it is known, else the mask."""
    t0 = time.perf_counter()
    if method.predictor is None:
        if not subject.rendered:
            raise EditError(f"--method {ORACLE}: {subject.where} is a photo; the ground truth needs a "
                            "rendered sample")
        return Decomposition(method.name, subject.albedo, subject.shading, 0.0)
    region = subject.figure if subject.figure is not None else np.asarray(mask) > 0.5
    r, s = run_predictor(method, subject.image, region)
    return Decomposition(method.name, r, s, time.perf_counter() - t0)


def _tiles(subject: Subject, d: Decomposition) -> list[tuple[str, np.ndarray]]:
    return [("input", fig.display(subject.image)), (f"R ({d.method})", fig.display(d.R, None)),
            (f"S ({d.method})", fig.display(d.S, None))]


def recolour_subject(subject: Subject, d: Decomposition, mask: np.ndarray, *, colour=None,
                     palette=None, brightness: str = "absolute", label: str = "") -> Outputs:
    """Flat `colour` (linear RGB) or a `palette` (k, 3) mapped by R̂'s structure; one of the two."""
    t0 = time.perf_counter()
    if colour is not None:
        result = rc.recolour(subject.image, d.R, d.S, mask, colour, brightness)
    else:
        new_r = rc.palette_reflectance(d.R, mask, palette)
        result = rc.recolour_with(subject.image, new_r, d.S, mask, brightness)
    out = Outputs(info={"method": d.method, "brightness": brightness, "decompose_s": round(d.seconds, 3),
                        "recolour_s": round(time.perf_counter() - t0, 3)})
    out.linear["recolour"] = result
    tiles = _tiles(subject, d) + [(f"recoloured {label}".strip(), fig.display(result))]
    out.pictures["recolour-figure"] = fig.strip(tiles)
    return out


def relight_subject(subject: Subject, d: Decomposition, mask: np.ndarray, lights: dict[str, object],
                    normals: str = "estimated") -> Outputs:
    """Every light of `lights` (name -> preset name or (3, 9) SH) on the estimated (or true) normals."""
    t0 = time.perf_counter()
    if normals == "ground-truth":
        if subject.normals is None:
            raise EditError(f"--normals ground-truth: {subject.where} is a photo; it has no normals")
        est = rl.estimate(d.S, mask, normals=subject.normals)
    else:
        est = rl.estimate(d.S, mask, shape_mask=subject.figure)
    t_est = time.perf_counter() - t0
    out = Outputs(light=est.light, info={"method": d.method, "normals": normals,
                                         "decompose_s": round(d.seconds, 3), "estimate_s": round(t_est, 3),
                                         "sh_fit_relative_error": round(est.fit_error, 4)})
    tiles = _tiles(subject, d) + [(f"normals ({normals})", fig.display_normals(est.normals, mask))]
    for name, light in lights.items():
        relit = rl.relight(subject.image, d.R, d.S, mask, light, est)
        out.linear[f"relight-{name}"] = relit.image
        tiles.append((f"relit: {name}", fig.display(relit.image)))
    out.pictures["relight-figure"] = fig.strip(tiles)
    out.pictures["normals"] = fig.display_normals(est.normals, mask)
    return out


def write(outputs: Outputs, out_dir: Path, stem: str) -> list[Path]:
    """Every output as <stem>.<name>.{exr,png}; the fitted light as <stem>.sh.json."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, lin in outputs.linear.items():
        imageio.write_exr_rgb(out_dir / f"{stem}.{name}.exr", lin)
        written += [out_dir / f"{stem}.{name}.exr",
                    fig.save_png(out_dir / f"{stem}.{name}.png", fig.display(lin))]
    for name, pic in outputs.pictures.items():
        written.append(fig.save_png(out_dir / f"{stem}.{name}.png", pic))
    if outputs.light is not None:
        sh.save_json(out_dir / f"{stem}.sh.json", outputs.light)
        written.append(out_dir / f"{stem}.sh.json")
    return written
