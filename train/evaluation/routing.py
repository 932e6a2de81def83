"""Where the photo's edges end up: the diagnosis behind F_S (docs/results.md, "Gradient routing").

At every annotated shading-edge pixel (E_S) and reflectance-edge pixel (E_R), the metric asks
whether R̂ and Ŝ change there (‖∇X̃‖ > τ, the same normalised gradient and τ as
train.evaluation.metric). Each pixel falls in one of four cells:

    R only   the edge went to the reflectance       (right for E_R, wrong for E_S)
    S only   the edge went to the shading           (right for E_S, wrong for E_R)
    both     it was copied into both                 (costs Acc_R^(E_S) or Acc_S^(E_R))
    neither  it vanished from both (e.g. blurred away by upsampling a low-resolution prediction)

The four fractions of E_S and of E_R give back the metric's accuracies exactly
(Acc_S^(E_S) = S only + both, Acc_S^(E_R) = R only + neither, and so on), so the table tells
*why* an F is low: a fold lost (neither) is a resolution problem, a print copied (both / S only at
E_R) is a disentangling problem.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from train.evaluation import metric
from train.evaluation.annotations import EvalMasks

CELLS = ("R_only", "S_only", "both", "neither")


@dataclass
class Routing:
    """Pixel counts per cell at E_S and at E_R (summed over images when added)."""
    es: dict = field(default_factory=lambda: dict.fromkeys(CELLS, 0))
    er: dict = field(default_factory=lambda: dict.fromkeys(CELLS, 0))

    def add(self, other: "Routing") -> None:
        for mine, theirs in ((self.es, other.es), (self.er, other.er)):
            for c in CELLS:
                mine[c] += theirs[c]

    def fractions(self) -> dict:
        """{'E_S': {cell: share}, 'E_R': {...}}; NaN where an edge set is empty."""
        out = {}
        for name, counts in (("E_S", self.es), ("E_R", self.er)):
            n = sum(counts.values())
            out[name] = {c: (counts[c] / n if n else math.nan) for c in CELLS}
        return out


def _cells(g_r: np.ndarray, g_s: np.ndarray, tau: float) -> dict:
    in_r, in_s = g_r > tau, g_s > tau
    return {"R_only": int((in_r & ~in_s).sum()), "S_only": int((~in_r & in_s).sum()),
            "both": int((in_r & in_s).sum()), "neither": int((~in_r & ~in_s).sum())}


def route(pred_r: np.ndarray, pred_s: np.ndarray, m: EvalMasks, cfg: metric.MetricConfig = metric.MetricConfig(),
          valid: np.ndarray | None = None) -> Routing:
    """The four cells of one image's E_S and E_R pixels."""
    out = Routing()
    es, er = np.flatnonzero(m.e_s), np.flatnonzero(m.e_r)
    for pix, dest in ((es, out.es), (er, out.er)):
        if pix.size:
            g_r = metric.normalised_gradient(pred_r, cfg, valid, at=pix)
            g_s = metric.normalised_gradient(pred_s, cfg, valid, at=pix)
            dest.update(_cells(g_r, g_s, cfg.tau))
    return out


def pooled_accuracies(r: Routing) -> dict:
    """The metric's four accuracies from pooled cells (the "pooled" aggregate of metric.summarise)."""
    f = r.fractions()
    es, er = f["E_S"], f["E_R"]
    return {"Acc_R^ES": es["S_only"] + es["neither"], "Acc_R^ER": er["R_only"] + er["both"],
            "Acc_S^ER": er["R_only"] + er["neither"], "Acc_S^ES": es["S_only"] + es["both"]}


def markdown_table(rows: list[dict]) -> str:
    """rows: {'method', 'size', 'routing': Routing} -> a markdown table of percentages."""
    head = ("| method | input size | E_S → S only | E_S → both | E_S → R only | E_S → neither "
            "| E_R → R only | E_R → both | E_R → S only | E_R → neither |")
    lines = [head, "|" + " --- |" * 10]
    for row in rows:
        f = row["routing"].fractions()
        es, er = f["E_S"], f["E_R"]
        cells = [es["S_only"], es["both"], es["R_only"], es["neither"],
                 er["R_only"], er["both"], er["S_only"], er["neither"]]
        lines.append(f"| {row['method']} | {row['size']} | " + " | ".join(f"{100 * c:.1f}" for c in cells) + " |")
    return "\n".join(lines)
