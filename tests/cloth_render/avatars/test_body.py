import numpy as np
import pytest

from cloth_render.avatars import BodySpec, ManifestError, draw_body, load_body_ranges
from cloth_render.avatars.body import PHENOTYPES, load_phenotype_ranges, load_skin_tones


def test_shipped_manifests_load_and_are_adult_by_default():
    r = load_body_ranges()
    assert set(r.phenotype) == set(PHENOTYPES)
    assert r.phenotype["age"][0] >= 0.5              # 0.5 ~ 18 years in Anny's age anchors
    assert len(r.skin_tones) == 10 and 0 < r.skin_jitter < 0.2


def test_skin_albedo_is_the_linear_swatch_times_0_8():
    import yaml

    from cloth_render.avatars.body import SKIN_TONES_YAML
    for t in yaml.safe_load(SKIN_TONES_YAML.read_text())["tones"]:
        srgb = np.array([int(t["srgb_swatch"][i:i + 2], 16) for i in (1, 3, 5)]) / 255.0
        lin = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
        np.testing.assert_allclose(t["albedo"], 0.8 * lin, atol=1e-4)


def test_draw_body_is_deterministic_and_inside_the_ranges():
    r = load_body_ranges()
    a = [draw_body(np.random.default_rng(7), r) for _ in range(2)]
    assert a[0] == a[1]
    rng = np.random.default_rng(1)
    bodies = [draw_body(rng, r) for _ in range(300)]
    assert bodies[0] != bodies[1]
    for k, (lo, hi) in r.phenotype.items():
        vals = np.array([b.phenotype[k] for b in bodies])
        assert vals.min() >= lo and vals.max() <= hi
        assert vals.max() - vals.min() > 0.8 * (hi - lo)          # the range is actually used
    tones = {t.id: np.array(t.albedo) for t in r.skin_tones}
    assert len({b.skin_tone for b in bodies}) == 10
    for b in bodies:
        ratio = np.array(b.skin_albedo) / tones[b.skin_tone]
        assert np.all(np.abs(ratio - 1) <= r.skin_jitter + 1e-9)


def test_body_spec_round_trips_through_json():
    import json
    b = draw_body(np.random.default_rng(3), load_body_ranges())
    assert BodySpec.from_dict(json.loads(json.dumps(b.to_dict()))) == b


@pytest.mark.parametrize("text, match", [
    ("phenotype: {gender: [0, 1]}", r"phenotype\.age: missing"),
    ("phenotype: {gender: [0, 1], age: [0.5, 0.9], muscle: [0, 1], weight: [0, 1], height: [0, 1], "
     "proportions: [0, 1], shoe: [0, 1]}", r"phenotype\.shoe: unknown phenotype"),
    ("phenotype: {gender: [0, 1.5], age: [0.5, 0.9], muscle: [0, 1], weight: [0, 1], height: [0, 1], "
     "proportions: [0, 1]}", r"phenotype\.gender\[1\]: 1.5 is outside"),
    ("phenotype: {gender: [0.8, 0.2], age: [0.5, 0.9], muscle: [0, 1], weight: [0, 1], height: [0, 1], "
     "proportions: [0, 1]}", r"phenotype\.gender: min 0.8 > max 0.2"),
    ("phenotype: [1, 2]", r": phenotype: expected a mapping"),
])
def test_bad_phenotype_ranges_name_the_file_and_key(tmp_path, text, match):
    p = tmp_path / "bodies.yaml"
    p.write_text(text)
    with pytest.raises(ManifestError, match=match) as e:
        load_phenotype_ranges(p)
    assert str(p) in str(e.value)


@pytest.mark.parametrize("text, match", [
    ("tones: []", r": tones: expected a non-empty list"),
    ("tones: [{id: a}]", r"tones\[0\]\.albedo: missing"),
    ("tones: [{id: a, albedo: [0.5, 0.4]}]", r"tones\[a\]\.albedo: expected \[r, g, b\]"),
    ("tones: [{id: a, albedo: [1.2, 0.4, 0.3]}]", r"tones\[a\]\.albedo: 1.2 is outside"),
    ("tones: [{id: a, albedo: [.5, .4, .3]}, {id: a, albedo: [.5, .4, .3]}]", r"tones\[1\]\.id: duplicate"),
    ("tones: [{id: a, albedo: [.5, .4, .3], weight: 0}]", r"all weights are zero"),
])
def test_bad_skin_palette_names_the_file_and_key(tmp_path, text, match):
    p = tmp_path / "skin.yaml"
    p.write_text(text)
    with pytest.raises(ManifestError, match=match):
        load_skin_tones(p)


def test_malformed_yaml_names_the_file_and_line(tmp_path):
    p = tmp_path / "bodies.yaml"
    p.write_text("phenotype:\n  gender: [0, 1\n")
    # A YAML syntax error is the config loader's ConfigError (ManifestError's base).
    from cloth_render.configio import ConfigError
    with pytest.raises(ConfigError, match=r"bodies\.yaml: malformed YAML: line \d+"):
        load_phenotype_ranges(p)
