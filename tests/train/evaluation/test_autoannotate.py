import numpy as np
import pytest

from cloth_render.dataset.passes import Pass
from tests.helpers.intrinsic_scene import DISC, STRIPE_A, STRIPE_B, scene
from train.evaluation import annotations as an
from train.evaluation import autoannotate as aa
from train.evaluation import metric as me


@pytest.fixture(scope="module")
def auto():
    image, albedo, shading, alpha = scene()
    return image, albedo, shading, alpha, aa.annotate(image, albedo, shading, alpha)


def test_annotation_is_valid_json_of_the_schema(auto, tmp_path):
    *_, res = auto
    an.save(res.annotation, tmp_path / "a.json")
    back = an.load(tmp_path / "a.json")
    assert back.source == "auto-synthetic" and back == res.annotation


def test_regions_are_constant_albedo_inside_the_interior(auto):
    image, albedo, shading, alpha, res = auto
    _, labels = an.region_labels(res.annotation)
    assert labels.max() >= 6       # 6 stripes (one cut by the transparent band) + the disc
    for i in range(1, labels.max() + 1):
        px = albedo[labels == i]
        assert np.ptp(px, axis=0).max() == 0.0
        assert any(np.allclose(px[0], c) for c in (STRIPE_A, STRIPE_B, DISC))
    assert not (labels > 0)[~res.interior].any()
    # The 3x3 neighbourhood of every region pixel has its albedo: no region touches an albedo edge.
    for y, x in np.argwhere(labels > 0):
        assert (albedo[y - 1:y + 2, x - 1:x + 2] == albedo[y, x]).all()


def test_edges_are_classified_by_what_changes(auto):
    image, albedo, shading, alpha, res = auto
    m = an.masks(res.annotation, an.linear_to_srgb8(image))
    yy, xx = np.nonzero(m.e_r)
    near_stripe = np.minimum(xx % 16, 16 - xx % 16) <= 2
    disc_r = np.hypot(yy - 0.7 * 96, xx - 0.3 * 96)
    assert (near_stripe | (np.abs(disc_r - 0.12 * 96) <= 2)).all()
    yy, xx = np.nonzero(m.e_s)
    assert (np.abs(xx + 0.5 * yy - 0.8 * 96) <= 3).all()       # on the fold
    assert m.e_r.sum() > 20 and m.e_s.sum() > 20


def test_shading_only_edges_survive_only_inside_regions(auto):
    image, albedo, shading, alpha, res = auto
    m = an.masks(res.annotation, an.linear_to_srgb8(image))
    assert not (m.e_s & ~m.region_union).any()
    assert not (m.e_r & m.region_union).any()


def test_ground_truth_scores_perfect_under_other_metric_settings():
    image, albedo, shading, alpha = scene()
    cfg = me.MetricConfig(tau=0.03, gradient="central", channels="grey")
    res = aa.annotate(image, albedo, shading, alpha, metric=cfg)
    m = an.masks(res.annotation, an.linear_to_srgb8(image))
    t = me.score(albedo, shading, image, m, cfg, res.valid).table(cfg)
    assert t["F_R"] == 1.0 and t["F_S"] == 1.0 and t["RegionError_R"] == 0.0


def test_min_region_size_and_count_are_respected():
    image, albedo, shading, alpha = scene()
    res = aa.annotate(image, albedo, shading, alpha, aa.AutoAnnotateConfig(max_regions=2, min_region_px=10))
    assert len(res.annotation.regions) == 2
    big = aa.annotate(image, albedo, shading, alpha, aa.AutoAnnotateConfig(min_region_px=10 ** 6))
    assert big.annotation.regions == ()


def test_annotate_sample_needs_the_ground_truth_passes():
    image, albedo, shading, alpha = scene()
    with pytest.raises(ValueError, match="shading"):
        aa.annotate_sample({Pass.IMAGE: image, Pass.ALBEDO: albedo, Pass.ALPHA: alpha})
    res = aa.annotate_sample({Pass.IMAGE: image, Pass.ALBEDO: albedo, Pass.SHADING: shading, Pass.ALPHA: alpha})
    assert res.valid.sum() == (alpha >= 0.999).sum()
