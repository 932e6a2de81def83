import pytest

from cloth_render import config
from cloth_render.configio import ConfigError


def write(tmp_path, text):
    p = tmp_path / "c.yaml"
    p.write_text(text)
    return p


def test_bundled_configs_load():
    smoke = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml")
    assert smoke.render.resolution <= 128 and smoke.render.samples <= 8
    paper = config.load()
    assert paper.run.n == 5000 and paper.render.resolution == 1024
    assert paper.lighting.n_point_lights == (10, 20)
    # the main job renders 64 spp and denoises the light (benchmarks/render_quality.py's winner)
    assert paper.render.denoise == "shading" and paper.render.samples == 64


@pytest.mark.parametrize("text, key, what", [
    ("render:\n  samplez: 4\n", "render.samplez", "unknown key"),
    ("render:\n  samples: many\n", "render.samples", "expected int"),
    ("render:\n  samples: 0\n", "render.samples", "below the minimum"),
    ("lighting:\n  n_point_lights: [20, 10]\n", "lighting.n_point_lights", "min > max"),
    ("render:\n  device: TPU\n", "render.device", "must be one of"),
    ("render:\n  passes: [image, albedo, shading, alpha, glow]\n", "render", "unknown pass 'glow'"),
    ("bogus: {}\n", "bogus", "unknown key"),
    ("render:\n  denoise: image\n", "render.denoise", "must be one of ['none', 'shading']"),
    ("render:\n  passes: [image, albedo, shading, alpha, shading_noisy]\n", "render",
     "only exist with denoise: shading"),
    ("render:\n  denoise: shading\n  passes: [image, albedo, shading, alpha]\n", "render",
     "needs 'normal'"),
])
def test_bad_values_name_file_and_key(tmp_path, text, key, what):
    p = write(tmp_path, text)
    with pytest.raises(ConfigError) as err:
        config.load(p)
    msg = str(err.value)
    assert str(p) in msg and key in msg and what in msg


def test_malformed_yaml_names_line(tmp_path):
    p = write(tmp_path, "render:\n  samples: [1, 2\n")
    with pytest.raises(ConfigError, match=r"c.yaml: malformed YAML: line \d+"):
        config.load(p)


def test_overrides_apply_and_validate(tmp_path):
    p = write(tmp_path, "render:\n  samples: 4\n")
    cfg = config.load(p, {"render.samples": 16, "run.n": 3})
    assert cfg.render.samples == 16 and cfg.run.n == 3
    with pytest.raises(ConfigError, match="render.resolution: expected int"):
        config.load(p, {"render.resolution": "big"})


def test_content_hash_ignores_run_size_but_not_pixels():
    a = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml")
    b = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"run.n": 99, "run.workers": 2})
    c = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"render.samples": 2})
    assert a.content_hash() == b.content_hash() != c.content_hash()
