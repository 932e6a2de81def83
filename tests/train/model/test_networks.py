import pytest
import torch
import torch.nn as nn

from train.config import ModelConfig
from train.model.networks import Discriminator, ResBlock, UNet, n_params

TINY = ModelConfig(width=8, depth=3, max_width=32)


@pytest.mark.parametrize("h,w", [(64, 64), (37, 50), (8, 8)])
def test_unet_any_size_and_output_ranges(h, w):
    torch.manual_seed(0)
    r, s = UNet(TINY)(torch.rand(2, 3, h, w))
    assert r.shape == (2, 3, h, w) and s.shape == (2, 3, h, w)
    assert (r > 0).all() and (r < 1).all() and (s > 0).all()


def test_shading_channels_and_width_depth_change_the_network():
    one = UNet(ModelConfig(width=8, depth=3, shading_channels=1))
    assert one(torch.rand(1, 3, 16, 16))[1].shape == (1, 1, 16, 16)
    base = n_params(UNet(TINY))
    assert n_params(UNet(ModelConfig(width=16, depth=3, max_width=64))) > 3 * base
    deeper = UNet(ModelConfig(width=8, depth=4, max_width=32))
    assert len(deeper.down) == 4 and n_params(deeper) > base


def test_paper_config_size():
    # the config used by pipelines/train/*.yaml: 32..384 channels over 4 levels
    assert 7.5e6 < n_params(UNet(ModelConfig(width=32, depth=4, max_width=384))) < 9e6


def test_resblock_shortcut_is_an_identity_when_the_body_is_silent():
    torch.manual_seed(0)
    block = ResBlock(8, 8, "group")
    nn.init.zeros_(block.body[-1].weight)   # last GroupNorm scale 0 -> body outputs 0
    x = torch.randn(2, 8, 5, 5)
    torch.testing.assert_close(block(x), torch.relu(x))
    widen = ResBlock(4, 8, "none")
    assert isinstance(widen.skip, nn.Conv2d) and widen(torch.randn(1, 4, 5, 5)).shape == (1, 8, 5, 5)


def test_group_norm_generator_is_batch_independent():
    torch.manual_seed(0)
    g = UNet(TINY)
    x = torch.rand(3, 3, 32, 32)
    r_all, s_all = g(x)
    r_one, s_one = g(x[1:2])
    torch.testing.assert_close(r_one, r_all[1:2], rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(s_one, s_all[1:2], rtol=1e-5, atol=1e-6)


def test_discriminator_has_three_intermediate_bn_leaky_layers():
    d = Discriminator(1, 8)
    convs = [m for m in d.net if isinstance(m, nn.Conv2d)]
    bns = [m for m in d.net if isinstance(m, nn.BatchNorm2d)]
    leaky = [m for m in d.net if isinstance(m, nn.LeakyReLU)]
    assert len(convs) == 5 and len(bns) == 3 and len(leaky) == 4   # in, 3 intermediate, out
    # every BatchNorm is directly followed by a LeakyReLU
    layers = list(d.net)
    assert all(isinstance(layers[layers.index(b) + 1], nn.LeakyReLU) for b in bns)
    assert d(torch.rand(4, 1, 64, 64)).shape == (4,)
