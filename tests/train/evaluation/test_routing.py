"""Gradient routing: each annotated edge pixel lands in exactly one cell, and the cells give back
the metric's own accuracies."""

import numpy as np
import pytest

from train.evaluation import metric, routing
from train.evaluation.annotations import EvalMasks


def masks(h=32, w=32):
    """A vertical E_R line at x = 10 and a vertical E_S line at x = 22."""
    e_r = np.zeros((h, w), bool)
    e_s = np.zeros((h, w), bool)
    e_r[4:28, 10] = True
    e_s[4:28, 22] = True
    return EvalMasks((), np.zeros((h, w), np.int32), e_r | e_s, e_r, e_s)


def step(at, h=32, w=32, lo=0.4, hi=0.8):
    x = np.full((h, w, 3), lo, np.float32)
    x[:, at:] = hi
    return x


FLAT = np.full((32, 32, 3), 0.5, np.float32)


def test_an_ideal_decomposition_routes_reflectance_edges_to_r_and_shading_edges_to_s():
    r = routing.route(step(10), step(22), masks())
    f = r.fractions()
    assert sum(r.es.values()) == sum(r.er.values()) == 24   # every edge pixel counted once
    assert f["E_R"]["R_only"] == 1.0 and f["E_S"]["S_only"] == 1.0


@pytest.mark.parametrize("pred_r, pred_s, cell_es, cell_er", [
    (FLAT, FLAT, "neither", "neither"),                     # a blurred-away prediction
    (step(10) * step(22), FLAT, "R_only", "R_only"),        # everything in R
    (step(10) * step(22), step(10) * step(22), "both", "both"),   # the photo copied into both
    (FLAT, step(10) * step(22), "S_only", "S_only"),        # the print copied into S
])
def test_each_kind_of_failure_has_its_own_cell(pred_r, pred_s, cell_es, cell_er):
    f = routing.route(pred_r, pred_s, masks()).fractions()
    assert f["E_S"][cell_es] == 1.0
    assert f["E_R"][cell_er] == 1.0


def test_cells_give_back_the_metrics_pooled_accuracies():
    m = masks()
    total, scores = routing.Routing(), []
    cfg = metric.MetricConfig(aggregate="pooled")
    photo = step(10) * step(22)
    for r, s in ((step(10), step(22)), (FLAT, photo), (photo, FLAT)):
        total.add(routing.route(r, s, m, cfg))
        scores.append(metric.score(r, s, r * s, m, cfg))
    row = metric.summarise(scores, cfg)
    acc = routing.pooled_accuracies(total)
    for k in ("Acc_R^ES", "Acc_R^ER", "Acc_S^ER", "Acc_S^ES"):
        assert acc[k] == pytest.approx(row[k])
    assert 0 < acc["Acc_S^ES"] < 1 and 0 < acc["Acc_R^ER"] < 1   # a mixed case, not all in one cell


def test_an_image_without_edges_gives_nan_fractions_not_zero():
    m = masks()
    empty = EvalMasks((), m.labels, np.zeros_like(m.e_r), np.zeros_like(m.e_r), np.zeros_like(m.e_r))
    f = routing.route(FLAT, FLAT, empty).fractions()
    assert all(np.isnan(v) for v in f["E_S"].values())


def test_the_markdown_table_has_one_row_per_method_and_size():
    r = routing.route(step(10), step(22), masks())
    text = routing.markdown_table([{"method": "a", "size": "256", "routing": r},
                                   {"method": "a", "size": "full", "routing": r}])
    lines = text.splitlines()
    assert len(lines) == 4 and lines[2].startswith("| a | 256 | 100.0 | 0.0 | 0.0 | 0.0 | 100.0 |")
