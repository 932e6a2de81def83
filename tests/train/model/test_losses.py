import math

import pytest
import torch

from train.model import losses


def t(values, shape):
    return torch.tensor(values, dtype=torch.float64).reshape(shape)


def test_si_mse_hand_computed():
    # a = (1*2 + 2*3) / (1 + 4) = 1.6; residuals -0.4, 0.2; (0.16 + 0.04) / 2 pixels
    pred, target = t([1.0, 2.0], (1, 1, 1, 2)), t([2.0, 3.0], (1, 1, 1, 2))
    assert losses.si_mse(pred, target).item() == pytest.approx(0.1)
    # masking the second pixel leaves a = 2 and a perfect fit
    assert losses.si_mse(pred, target, t([1.0, 0.0], (1, 1, 1, 2))).item() == pytest.approx(0.0)


def test_si_mse_sums_channels_and_averages_pixels():
    # two pixels, two channels: pred (1,0),(0,1), target (1,1),(1,1): a = 1, squared norms 1 and 1
    pred = t([[1.0, 0.0], [0.0, 1.0]], (1, 2, 1, 2))
    target = torch.ones(1, 2, 1, 2, dtype=torch.float64)
    assert losses.si_mse(pred, target).item() == pytest.approx(1.0)


def test_si_mse_is_a_mean_of_per_image_values():
    pred = torch.stack([t([1.0, 2.0], (1, 1, 2)), t([1.0, 1.0], (1, 1, 2))])
    target = torch.stack([t([2.0, 3.0], (1, 1, 2)), t([1.0, 3.0], (1, 1, 2))])
    # image 2: a = 4/2 = 2, residuals 1, -1 -> 1.0; image 1: 0.1
    assert losses.si_mse(pred, target).item() == pytest.approx((0.1 + 1.0) / 2)


def test_si_mse_invariant_to_scaling_the_prediction():
    g = torch.Generator().manual_seed(0)
    pred, target = torch.rand(3, 3, 8, 8, generator=g), torch.rand(3, 3, 8, 8, generator=g)
    mask = (torch.rand(3, 1, 8, 8, generator=g) > 0.3).float()
    base = losses.si_mse(pred, target, mask)
    for k in (0.01, 3.7, 250.0):
        torch.testing.assert_close(losses.si_mse(k * pred, target, mask), base, rtol=1e-5, atol=1e-7)
    assert base.item() > 0.01   # and it is not trivially zero


def test_l_r_form_value_plus_gradient_terms():
    # row [0,1,3] vs [0,2,4]: values a = 14/10, residuals 0, -0.6, 0.2 -> 0.4/3;
    # x-differences [1,2] vs [2,2]: a = 6/5, residuals -0.8, 0.4 -> 0.8/2 (no y-differences: H = 1)
    pred, target = t([0.0, 1.0, 3.0], (1, 1, 1, 3)), t([0.0, 2.0, 4.0], (1, 1, 1, 3))
    assert losses.si_mse_with_gradient(pred, target).item() == pytest.approx(0.4 / 3 + 0.4)


def test_gradient_mask_needs_both_pixels():
    x = t([0.0, 1.0, 5.0], (1, 1, 1, 3))
    vals, m = losses.gradients(x, t([1.0, 1.0, 0.0], (1, 1, 1, 3)))
    assert vals.flatten().tolist() == [1.0, 4.0] and m.flatten().tolist() == [1.0, 0.0]


def test_reconstruct_hand_computed_and_masked():
    image = t([1.0, 2.0], (1, 1, 1, 2))
    r, s = t([0.5, 1.0], (1, 1, 1, 2)), torch.ones(1, 1, 1, 2, dtype=torch.float64)
    assert losses.reconstruct(image, r, s).item() == pytest.approx((0.25 + 1.0) / 2)
    assert losses.reconstruct(image, r, s, t([1.0, 0.0], (1, 1, 1, 2))).item() == pytest.approx(0.25)


def test_exclusive_gradient_hand_computed():
    r = t([[0.0, 1.0], [0.0, 1.0]], (1, 1, 2, 2))     # at (0,0): rx = 1, ry = 0
    s = t([[0.0, 2.0], [3.0, 0.0]], (1, 1, 2, 2))     # sx = 2, sy = 3 -> dot 2, squared 4
    assert losses.exclusive_gradient(r, s).item() == pytest.approx(4.0)
    s_vertical = t([[0.0, 0.0], [3.0, 0.0]], (1, 1, 2, 2))   # orthogonal gradients: dot 0
    assert losses.exclusive_gradient(r, s_vertical).item() == pytest.approx(0.0)


def test_exclusive_gradient_zero_when_edges_never_overlap():
    g = torch.Generator().manual_seed(1)
    r = torch.zeros(2, 3, 16, 16, dtype=torch.float64)
    s = torch.ones(2, 1, 16, 16, dtype=torch.float64)
    r[..., :8] = torch.rand(2, 3, 16, 8, generator=g, dtype=torch.float64)   # R varies only left
    s[..., 9:] += torch.rand(2, 1, 16, 7, generator=g, dtype=torch.float64)  # S only right of column 9
    assert losses.exclusive_gradient(r, s).item() == 0.0
    s[..., 7:] += 0.5 * torch.rand(2, 1, 16, 9, generator=g, dtype=torch.float64)  # now they overlap
    assert losses.exclusive_gradient(r, s).item() > 1e-4


def test_bce_terms_hand_computed():
    softplus = lambda x: math.log1p(math.exp(x))  # noqa: E731
    # L_D: positive logit 2 labelled 1 -> softplus(-2); negative logit -1 labelled 0 -> softplus(-1)
    l_d = losses.discriminator_loss(torch.tensor([2.0]), torch.tensor([-1.0]))
    assert l_d.item() == pytest.approx((softplus(-2.0) + softplus(-1.0)) / 2, rel=1e-6)
    # L_ad: logits 0 and 1, both labelled 1
    assert losses.adversarial(torch.tensor([0.0, 1.0])).item() == pytest.approx(
        (math.log(2.0) + softplus(-1.0)) / 2, rel=1e-6)
    # two positives and one negative: the mean is over all three judged images
    l3 = losses.discriminator_loss(torch.tensor([0.0, 0.0]), torch.tensor([0.0]))
    assert l3.item() == pytest.approx(math.log(2.0), rel=1e-6)


def test_direct_and_generator_combine_with_the_lambdas():
    g = torch.Generator().manual_seed(2)
    shape = (2, 3, 6, 6)
    image, alb, shd = (torch.rand(shape, generator=g, dtype=torch.float64) for _ in range(3))
    r, s = (torch.rand(shape, generator=g, dtype=torch.float64) for _ in range(2))
    mask = torch.ones(2, 1, 6, 6, dtype=torch.float64)
    w = losses.Weights(lambda_r=2.0, lambda_s=0.5, lambda_ad=0.1, lambda_grad=0.3)
    terms = losses.direct(image, alb, shd, r, s, mask, w)
    expect = (2.0 * losses.si_mse_with_gradient(r, alb, mask) + 0.5 * losses.si_mse_with_gradient(s, shd, mask)
              + losses.reconstruct(image, r, s, mask))
    torch.testing.assert_close(terms["L_direct"], expect)
    total = losses.generator(torch.tensor(1.0), torch.tensor(2.0), torch.tensor(3.0), w)
    assert total.item() == pytest.approx(1.0 + 0.1 * 2.0 + 0.3 * 3.0)
    assert losses.generator(torch.tensor(1.0), None, None, w).item() == 1.0


def test_shading_for_d_is_grey_mean_normalised_and_masked():
    s = torch.full((1, 3, 2, 2), 4.0)
    s[..., 0, 0] = 2.0
    mask = torch.tensor([[[[1.0, 1.0], [1.0, 0.0]]]])
    out = losses.shading_for_d(s, mask)
    # grey values 2, 4, 4 in the mask, mean 10/3
    expect = torch.tensor([[[[2 * 3 / 10, 4 * 3 / 10], [4 * 3 / 10, 0.0]]]])
    torch.testing.assert_close(out, expect, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(losses.shading_for_d(5 * s, mask), out, rtol=1e-5, atol=1e-6)
