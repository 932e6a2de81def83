import pytest

from cloth_render.configio import ConfigError
from train import config


def test_shipped_configs_load_and_clothinnet_has_the_paper_defaults():
    c = config.load("clothinnet")
    assert (c.loss.lambda_r, c.loss.lambda_s, c.loss.lambda_ad, c.loss.lambda_grad) == (1.0, 1.0, 0.1, 0.1)
    assert (c.data.size, c.data.batch_size, c.optim.epochs, c.optim.lr) == (256, 8, 80, 3e-4)
    base, ad = config.load("unet-clo"), config.load("unet-clo-ad")
    assert (base.loss.lambda_ad, base.loss.lambda_grad) == (0.0, 0.0) and not base.adversarial
    assert (ad.loss.lambda_ad, ad.loss.lambda_grad) == (0.1, 0.0)
    assert base.model == ad.model == c.model              # the ablation changes only the losses
    s = config.load("smoke")
    assert s.data.size == 64 and s.optim.max_steps is not None and s.run.channels_last is False


def test_unknown_key_and_wrong_type_name_file_and_key(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("loss:\n  lambda_ad: 0.1\n  lamda_grad: 0.1\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml: loss\.lamda_grad: unknown key"):
        config.load(p)
    p.write_text("data:\n  batch_size: eight\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml: data\.batch_size: expected int"):
        config.load(p)
    p.write_text("data:\n  crop_scale: [1.0, 0.5]\n")
    with pytest.raises(ConfigError, match=r"data\.crop_scale"):
        config.load(p)


def test_overrides_are_validated_like_the_file():
    assert config.load("smoke", ["data.batch_size=2", "loss.lambda_ad=0"]).data.batch_size == 2
    with pytest.raises(ConfigError, match=r"data\.batch_size: expected int"):
        config.load("smoke", ["data.batch_size=two"])
    with pytest.raises(ConfigError, match="section.key=value"):
        config.load("smoke", ["data.batch_size"])


def test_adversarial_paper_setting_needs_real_shading(tmp_path):
    c = config.load("clothinnet")
    with pytest.raises(ConfigError, match="data.real_shading"):
        config.with_data_paths(c, None, None)
    c2 = config.with_data_paths(c, str(tmp_path / "I"), str(tmp_path / "S"))
    assert c2.data.real_shading == str(tmp_path / "S") and c2.data.real_images == str(tmp_path / "I")
    assert config.with_data_paths(config.load("unet-clo"), None, None).data.real_shading is None


def test_round_trip_through_a_checkpoint_dict():
    c = config.load("clothinnet")
    assert config.from_plain(config.to_plain(c)) == c
