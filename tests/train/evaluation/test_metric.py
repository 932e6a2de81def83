import math

import numpy as np
import pytest

from tests.helpers.intrinsic_scene import scene
from train.evaluation import annotations as an
from train.evaluation import autoannotate as aa
from train.evaluation import metric as me

GREY = me.MetricConfig(channels="grey")


def _masks(labels, e_r=None, e_s=None):
    labels = np.asarray(labels, np.int32)
    z = np.zeros(labels.shape, bool)
    ids = tuple(range(1, int(labels.max()) + 1))
    return an.EvalMasks(ids, labels, z, z if e_r is None else e_r, z if e_s is None else e_s)


# ------------------------------------------------------------- region errors
def test_region_error_r_hand_case():
    # Region 1 holds R̂ = 1 and 3: normalised 0.5, 1.5, variance 0.25. Region 2 is constant.
    r = np.array([[1.0, 3.0, 5.0, 5.0]])
    labels = np.array([[1, 1, 2, 2]])
    assert me.region_error_r(r, labels, 2, GREY) == pytest.approx(0.125)


def test_region_error_r_rgb_normalises_each_channel():
    r = np.zeros((1, 2, 3))
    r[0, :, 0] = (1, 3)      # variance 0.25 after normalisation
    r[0, :, 1] = (7, 7)
    r[0, :, 2] = (2, 2)
    assert me.region_error_r(r, np.array([[1, 1]]), 1, me.MetricConfig()) == pytest.approx(0.25 / 3)


def test_region_error_r_of_all_zero_region_is_one_and_no_regions_is_nan():
    assert me.region_error_r(np.zeros((1, 2)), np.array([[1, 1]]), 1, GREY) == 1.0
    assert math.isnan(me.region_error_r(np.ones((1, 2)), np.zeros((1, 2), int), 0, GREY))


def test_region_error_s_hand_case_without_tolerance():
    # I = 2, 4 in one region: S_c = I / mean(I) = 2/3, 4/3. Ŝ = 1: α = 1, residuals ±1/3.
    cfg = me.MetricConfig(channels="grey", shading_tolerance=0.0)
    num, den = me.region_error_s_terms(np.ones((1, 2)), np.array([[2.0, 4.0]]), np.array([[1, 1]]), 1, cfg)
    assert num == pytest.approx(1 / 9)
    assert den == pytest.approx(10 / 9)


def test_region_error_s_hand_case_with_five_percent_dead_zone():
    num, den = me.region_error_s_terms(np.ones((1, 2)), np.array([[2.0, 4.0]]), np.array([[1, 1]]), 1, GREY)
    # |residual| - 0.05 * S_c = 1/3 - 1/30 and 1/3 - 1/15; the zero prediction keeps 0.95 * S_c.
    assert num == pytest.approx(((0.3 ** 2) + (4 / 15) ** 2) / 2)
    assert den == pytest.approx(0.95 ** 2 * 10 / 9)


def test_errors_within_five_percent_are_not_accumulated():
    # S_c = 1, 1; Ŝ = 1, 1.08: α = 2.08 / 2.1664, residuals -0.040 and +0.037, both inside ±5 %.
    num, _ = me.region_error_s_terms(np.array([[1.0, 1.08]]), np.array([[3.0, 3.0]]), np.array([[1, 1]]), 1, GREY)
    assert num == 0.0
    num, _ = me.region_error_s_terms(np.array([[1.0, 1.2]]), np.array([[3.0, 3.0]]), np.array([[1, 1]]), 1, GREY)
    assert num > 0


def test_region_error_s_sums_over_regions_before_dividing():
    labels = np.array([[1, 1, 2, 2]])
    cfg = me.MetricConfig(channels="grey", shading_tolerance=0.0)
    num, den = me.region_error_s_terms(np.array([[1.0, 1.0, 5.0, 5.0]]), np.array([[2.0, 4.0, 1.0, 1.0]]),
                                       labels, 2, cfg)
    assert num == pytest.approx(1 / 9)            # region 2 fits exactly
    assert den == pytest.approx(10 / 9 + 1.0)     # S_c = 1, 1 in region 2


def test_region_error_s_ground_truth_reference_uses_albedo():
    cfg = me.MetricConfig(channels="grey", shading_tolerance=0.0, shading_reference="ground-truth")
    img = np.array([[2.0, 4.0]])
    albedo = np.array([[2.0, 2.0]])                # S_c = 1, 2
    num, den = me.region_error_s_terms(np.array([[1.0, 2.0]]), img, np.array([[1, 1]]), 1, cfg, albedo)
    assert num == pytest.approx(0.0, abs=1e-12) and den == pytest.approx(2.5)
    with pytest.raises(ValueError, match="needs the albedo"):
        me.region_error_s_terms(np.ones((1, 2)), img, np.array([[1, 1]]), 1, cfg)


# ------------------------------------------------------------- gradients
@pytest.mark.parametrize("op", ["sobel", "central"])
def test_gradient_operators_measure_change_per_pixel(op):
    ramp = (1.0 + 0.2 * np.arange(8, dtype=np.float32))[None].repeat(8, 0)
    cfg = me.MetricConfig(channels="grey", gradient=op, edge_normalisation="global")
    g = me.normalised_gradient(ramp, cfg)
    assert g[4, 3] == pytest.approx(0.2 / ramp.mean(), rel=1e-5)


def test_local_normalisation_divides_by_the_local_mean():
    # A linear ramp's Gaussian mean (away from borders) is its own value.
    ramp = (1.0 + 0.01 * np.arange(64, dtype=np.float32))[None].repeat(64, 0)
    cfg = me.MetricConfig(channels="grey", local_sigma=4.0)
    g = me.normalised_gradient(ramp, cfg)
    assert g[32, 32] == pytest.approx(0.01 / 1.32, rel=1e-4)
    assert me.normalised_gradient(5 * ramp, cfg)[32, 32] == pytest.approx(g[32, 32], rel=1e-5)


def test_local_means_ignore_invalid_pixels():
    x = np.ones((32, 32), np.float32)
    x[:, 16:] = 0.0                       # "background"
    x[:, 10] = 1.5
    valid = np.zeros((32, 32), bool)
    valid[:, :16] = True
    cfg = me.MetricConfig(channels="grey", local_sigma=3.0)
    with_valid = me.normalised_gradient(x, cfg, valid)[16, 11]
    without = me.normalised_gradient(x, cfg)[16, 11]
    assert with_valid < without           # zeros of the background inflate the unmasked one


def test_accuracies_hand_case():
    # R̂ is a ramp (change 0.2 per px around mean 1.7: 0.118 > τ), Ŝ constant.
    r = (1.0 + 0.2 * np.arange(8, dtype=np.float32))[None].repeat(8, 0)
    e_r = np.zeros((8, 8), bool)
    e_s = np.zeros((8, 8), bool)
    e_r[3, 3] = True
    e_s[4, 4] = e_s[4, 5] = True
    m = _masks(np.zeros((8, 8)), e_r, e_s)
    cfg = me.MetricConfig(channels="grey", gradient="central", edge_normalisation="global")
    s = me.score(r, np.ones((8, 8)), np.ones((8, 8)), m, cfg)
    assert (s.n_er, s.n_es) == (1, 2)
    assert (s.acc_r_es, s.acc_r_er, s.acc_s_er, s.acc_s_es) == (0.0, 1.0, 1.0, 0.0)
    strict = me.MetricConfig(channels="grey", gradient="central", edge_normalisation="global", tau=0.2)
    s = me.score(r, np.ones((8, 8)), np.ones((8, 8)), m, strict)
    assert (s.acc_r_es, s.acc_r_er) == (1.0, 0.0)


# ------------------------------------------------------------- F and aggregation
def test_f_measure_reproduces_the_paper_retinex_row():
    cfg = me.MetricConfig()
    assert me.f_measure(0.3890, 0.9209, cfg) == pytest.approx(0.4546, abs=5e-5)
    assert me.f_measure(0.4488, 0.9346, cfg) == pytest.approx(0.5158, abs=1e-4)
    assert me.f_measure(0.0, 0.9, cfg) == 0.0
    assert math.isnan(me.f_measure(math.nan, 0.9, cfg))
    assert me.f_measure(1.0, 1.0, cfg) == 1.0


def test_empty_edge_sets_are_nan_and_left_out_of_the_mean():
    a = me.ImageScore(n_es=1, r_still_es=1, s_change_es=1)               # no E_R
    b = me.ImageScore(n_es=3, r_still_es=0, s_change_es=3, n_er=2, r_change_er=2, s_still_er=1)
    assert math.isnan(a.acc_r_er) and math.isnan(a.table(me.MetricConfig())["F_R"])
    row = me.summarise([a, b])
    assert row["Acc_R^ES"] == pytest.approx(0.5)          # mean of 1 and 0
    assert row["Acc_R^ER"] == 1.0 and row["Acc_S^ER"] == 0.5
    assert row["n_images_with_E_R"] == 1
    pooled = me.summarise([a, b], me.MetricConfig(aggregate="pooled"))
    assert pooled["Acc_R^ES"] == pytest.approx(0.25)      # 1 hit of 4 pixels
    assert math.isnan(me.summarise([a])["Acc_R^ER"])


def test_image_without_edges_or_regions_scores_nan_everywhere():
    s = me.score(np.ones((4, 4, 3)), np.ones((4, 4, 3)), np.ones((4, 4, 3)), _masks(np.zeros((4, 4))))
    assert all(math.isnan(v) for v in s.table(me.MetricConfig()).values())


def test_config_rejects_unknown_choices():
    with pytest.raises(ValueError, match="MetricConfig.gradient"):
        me.MetricConfig(gradient="laplace")
    with pytest.raises(ValueError, match="MetricConfig.tau"):
        me.MetricConfig(tau=0)


# ------------------------------------------------------------- whole images
@pytest.fixture(scope="module")
def annotated_scene():
    image, albedo, shading, alpha = scene()
    auto = aa.annotate(image, albedo, shading, alpha)
    m = an.masks(auto.annotation, an.linear_to_srgb8(image))
    assert m.e_r.sum() > 20 and m.e_s.sum() > 20 and len(m.region_ids) >= 4
    return image, albedo, shading, auto.valid, m


def test_ground_truth_scores_perfectly(annotated_scene):
    image, albedo, shading, valid, m = annotated_scene
    t = me.score(albedo, shading, image, m, me.MetricConfig(), valid).table(me.MetricConfig())
    for c in ("Acc_R^ES", "Acc_R^ER", "Acc_S^ER", "Acc_S^ES", "F_R", "F_S"):
        assert t[c] == 1.0
    assert t["RegionError_R"] == pytest.approx(0.0, abs=1e-12)
    assert t["RegionError_S"] == pytest.approx(0.0, abs=1e-12)


def test_swapping_r_and_s_scores_badly(annotated_scene):
    image, albedo, shading, valid, m = annotated_scene
    cfg = me.MetricConfig()
    t = me.score(shading, albedo, image, m, cfg, valid).table(cfg)
    assert t["F_R"] < 0.1 and t["F_S"] < 0.1
    assert t["RegionError_R"] > 0.01 and t["RegionError_S"] > 0.01


def test_scale_invariance(annotated_scene):
    image, albedo, shading, valid, m = annotated_scene
    rng = np.random.default_rng(1)
    r = albedo * (1 + 0.2 * rng.random(albedo.shape, np.float32)) + 0.3 * shading
    s = shading * (1 + 0.2 * rng.random(shading.shape, np.float32))
    cfg = me.MetricConfig()
    base = me.score(r, s, image, m, cfg, valid).table(cfg)
    scaled = me.score(7.0 * r, 0.01 * s, image, m, cfg, valid).table(cfg)
    for k in base:
        assert scaled[k] == pytest.approx(base[k], rel=1e-4, abs=1e-9), k


def test_non_finite_and_negative_predictions_count_as_zero(annotated_scene):
    image, albedo, shading, valid, m = annotated_scene
    cfg = me.MetricConfig()
    bad = albedo.copy()
    bad[10:12, 10:12] = np.nan
    bad[20, 20] = -3.0
    clean = albedo.copy()
    clean[10:12, 10:12] = 0.0
    clean[20, 20] = 0.0
    a = me.score(bad, shading, image, m, cfg, valid).table(cfg)
    b = me.score(clean, shading, image, m, cfg, valid).table(cfg)
    assert a == b and not any(math.isnan(v) for v in a.values())
