"""The experiment's plan (train/experiments/stages.py), built without running anything."""

import json
from pathlib import Path

from train.experiments import config, stages

ROOT = Path(__file__).resolve().parents[3]


def plan(tmp_path, *overrides):
    return stages.build_plan(config.load("shading", overrides=list(overrides)), tmp_path, ROOT)


def test_curves_stage_scores_kept_checkpoints_at_the_chosen_size(tmp_path, monkeypatch):
    p = plan(tmp_path, "train.keep_every=50")
    names = [s.name for s in p.stages]
    assert names.index("train:clothinnet") < names.index("select:max_side") < names.index("curves")
    assert "run.keep_every=50" in stages.fit_command(p, "clothinnet")
    (tmp_path / "eval").mkdir()
    (tmp_path / "eval" / "select.json").write_text(json.dumps({"max_side": 384}))
    seen = []
    monkeypatch.setattr(stages, "run_cmd", lambda stage, cmd, root: seen.append((stage, cmd)))
    next(s for s in p.stages if s.name == "curves").run()
    stage, cmd = seen[0]
    assert stage == "curves" and cmd[cmd.index("-m") + 1] == "train.experiments.curves"
    assert [str(stages.model_dir(tmp_path, m)) for m in p.cfg.train.models] == cmd[cmd.index("train.experiments.curves") + 1:][:3]
    assert cmd[cmd.index("--max-side") + 1] == "384"
    assert cmd[cmd.index("--data") + 1].endswith("real/val/annotated")   # validation photos, never test


def test_no_curves_without_kept_checkpoints(tmp_path):
    p = plan(tmp_path, "train.keep_every=0")
    assert "curves" not in [s.name for s in p.stages]
    assert not any("keep_every" in a for a in stages.fit_command(p, "clothinnet"))


def test_real_photo_tables_carry_the_tau_sensitivity(tmp_path, monkeypatch):
    p = plan(tmp_path, "evaluate.max_side=256")
    seen = {}
    monkeypatch.setattr(stages, "run_cmd", lambda stage, cmd, root: seen.setdefault(stage, cmd))
    for s in p.stages:
        if s.name in ("evaluate:real-test", "evaluate:synthetic-test"):
            s.run()
    assert "--tau-sensitivity" in seen["evaluate:real-test"]
    assert "--tau-sensitivity" not in seen["evaluate:synthetic-test"]   # renders: annotations made at one τ


def test_variants_train_like_their_base_with_their_settings_and_are_scored_on_validation(tmp_path, monkeypatch):
    p = plan(tmp_path, "train.variants={dark: {model: clothinnet, set: [data.real_shading_min_luminance=0.03]}}",
             "evaluate.max_side=384")
    names = [s.name for s in p.stages]
    # after the main models are trained and scored; scored last, beside the model it starts from
    assert names.index("evaluate:real-test") < names.index("train:dark") < names.index("select:variants")
    seen = {}
    monkeypatch.setattr(stages, "run_cmd", lambda stage, cmd, root: seen.setdefault(stage, cmd))
    (tmp_path / "models" / "dark").mkdir(parents=True)
    for s in p.stages:
        if s.name in ("train:dark", "select:variants"):
            s.run()
    base, fit = stages.fit_command(p, "clothinnet"), seen["train:dark"]
    assert fit[fit.index("--config") + 1] == "clothinnet" and fit[fit.index("--out") + 1] == str(tmp_path / "models" / "dark")
    # the base's command, its output folder and one more setting after train.set
    assert [a for a in fit if a not in base] == [str(tmp_path / "models" / "dark"), "data.real_shading_min_luminance=0.03"]
    assert fit.index("data.real_shading_min_luminance=0.03") > max(fit.index(x) for x in p.cfg.train.set)
    ev = seen["select:variants"]
    assert ev[ev.index("--data") + 1].endswith("real/val/annotated") and ev[ev.index("--max-side") + 1] == "384"
    methods = [ev[i + 1] for i, a in enumerate(ev) if a == "--method"]
    assert methods == [f"clothinnet:{tmp_path / 'models' / m / 'ckpt-last.pt'}" for m in ("clothinnet", "dark")]
    assert "--bootstrap" not in ev   # a table with intervals, not a bare choice


def test_a_variant_must_start_from_a_trained_model_and_not_reuse_its_name(tmp_path):
    import pytest

    from cloth_render.configio import ConfigError

    with pytest.raises(ConfigError, match="train.variants.x.model"):
        plan(tmp_path, "train.variants={x: {model: nope}}")
    with pytest.raises(ConfigError, match="train.variants.clothinnet"):
        plan(tmp_path, "train.variants={clothinnet: {model: clothinnet}}")
