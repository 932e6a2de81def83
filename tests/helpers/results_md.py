"""Reading docs/results.md's tables back, and what each cell must say given the eval JSON.

The expected cells are computed here from the JSON alone (4 decimals, "–" for a missing or NaN
value, bold for the best non-oracle value of a marked column), so a report that drops, blanks or
swaps numbers fails however its headings look.
"""

from __future__ import annotations

import math
from pathlib import Path

MODEL_LABELS = {"unet-clo": "UNet-CLO", "unet-clo-ad": "+ Ad supervision", "clothinnet": "+ Grad constraint (ClothInNet)"}
BASELINE_LABELS = {"retinex": "Retinex (grey)", "retinex-color": "Retinex (colour)", "image-as-R": "image as R",
                   "grey-as-S": "grey as S", "zhao": "Zhao et al. 2012", "ground-truth": "ground truth"}
TABLE1 = ("Acc_R^ES", "Acc_R^ER", "Acc_S^ER", "Acc_S^ES", "F_R", "F_S", "RegionError_R", "RegionError_S",
          "s_per_image")
TABLE1_BEST = {"Acc_R^ES": max, "Acc_R^ER": max, "Acc_S^ER": max, "Acc_S^ES": max, "F_R": max, "F_S": max,
               "RegionError_R": min, "RegionError_S": min}
MIT = ("LMSE_R", "LMSE_S", "LMSE", "s_per_image")
MIT_BEST = {"LMSE_R": min, "LMSE_S": min, "LMSE": min}


def tables(md: str) -> dict[str, list[list[str]]]:
    """{section heading: the rows of its first table, header and |---| rule excluded, cells stripped}."""
    out: dict[str, list[list[str]]] = {}
    section, done = None, set()
    for line in md.splitlines():
        if line.startswith("## "):
            section = line[3:].strip()
        elif section and section not in done and line.startswith("|"):
            out.setdefault(section, []).append([c.strip() for c in line.strip().strip("|").split("|")])
        elif section in out:
            done.add(section)                       # the first table has ended
    return {k: v[2:] for k, v in out.items()}


def label(spec: str, out: Path) -> str:
    for model, text in MODEL_LABELS.items():
        if spec == f"clothinnet:{out / 'models' / model / 'ckpt-last.pt'}":
            return text
    return BASELINE_LABELS.get(spec, spec)


def _finite(v) -> bool:
    return v is not None and isinstance(v, (int, float)) and math.isfinite(v)


def expected_rows(result: dict, columns: tuple, best: dict, out: Path) -> list[list[str]]:
    methods = result["methods"]
    marks = {}
    for c, pick in best.items():
        vals = [(m["summary"].get(c), m["method"]) for m in methods if m["method"] != "ground-truth"]
        vals = [(v, name) for v, name in vals if _finite(v)]
        if vals:
            marks[c] = pick(vals)[1]
    rows = []
    for m in methods:
        cells = []
        for c in columns:
            v = m["summary"].get(c)
            text = f"{v:.4f}" if _finite(v) else "–"
            cells.append(f"**{text}**" if marks.get(c) == m["method"] else text)
        rows.append([label(m["method"], out)] + cells)
    return rows
