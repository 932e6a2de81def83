"""The paper's losses (Section 5), on (B, C, H, W) tensors with (B, 1, H, W) masks.

Conventions, where the paper writes 1/N sum_i ||.||^2: i runs over the masked
pixels of ONE image, ||.||^2 sums over channels (and over the x/y components of a
gradient), and the per-image values are averaged over the batch. Per-image
means keep a batch split over DDP ranks equal to the whole batch.

si-MSE(X^, X) = 1/N sum_i ||a X^_i - X_i||^2 with the closed-form least-squares
a = sum_i <X^_i, X_i> / sum_i ||X^_i||^2 (one scale per image, shared by its
channels). The gradient operator is the forward difference; a difference counts
only where both of its pixels are in the mask.
BCE is the usual negative log-likelihood on logits (the paper's formula drops the sign).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F

EPS = 1e-8


def _ones_like_mask(x: torch.Tensor) -> torch.Tensor:
    return torch.ones_like(x[:, :1])


def masked_mean(sq: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Per-image sum_i m_i * sum_c sq[c, i] / sum_i m_i, averaged over the batch."""
    b = sq.shape[0]
    num = (sq * mask).reshape(b, -1).sum(1)
    den = mask.expand(b, 1, *sq.shape[2:]).reshape(b, -1).sum(1)
    return (num / den.clamp_min(EPS)).mean()


def si_scale(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Least-squares a per image, shape (B, 1, 1, ...)."""
    b = pred.shape[0]
    num = (pred * target * mask).reshape(b, -1).sum(1)
    den = (pred * pred * mask).reshape(b, -1).sum(1)
    return (num / den.clamp_min(EPS)).reshape(b, *([1] * (pred.dim() - 1)))


def si_mse(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor | None = None) -> torch.Tensor:
    mask = _ones_like_mask(pred) if mask is None else mask
    a = si_scale(pred, target, mask)
    return masked_mean((a * pred - target) ** 2, mask)


def gradients(x: torch.Tensor, mask: torch.Tensor | None = None):
    """Forward differences, flattened side by side: (B, C, Nx + Ny) values and (B, 1, Nx + Ny) mask."""
    mask = _ones_like_mask(x) if mask is None else mask
    dx = x[..., :, 1:] - x[..., :, :-1]
    dy = x[..., 1:, :] - x[..., :-1, :]
    mx = mask[..., :, 1:] * mask[..., :, :-1]
    my = mask[..., 1:, :] * mask[..., :-1, :]
    b, c = x.shape[:2]
    vals = torch.cat([dx.reshape(b, c, -1), dy.reshape(b, c, -1)], dim=2)
    return vals, torch.cat([mx.reshape(b, 1, -1), my.reshape(b, 1, -1)], dim=2)


def si_mse_with_gradient(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor | None = None):
    """si-MSE(X^, X) + si-MSE(grad X^, grad X): the form of L_R and L_S."""
    gp, gm = gradients(pred, mask)
    gt, _ = gradients(target, mask)
    return si_mse(pred, target, mask) + si_mse(gp, gt, gm)


def reconstruct(image: torch.Tensor, r: torch.Tensor, s: torch.Tensor, mask: torch.Tensor | None = None):
    """L_reconstruct = 1/N sum_i ||I_i - R^_i * S^_i||^2 (S^ may be 1-channel)."""
    mask = _ones_like_mask(image) if mask is None else mask
    return masked_mean((image - r * s) ** 2, mask)


def exclusive_gradient(r: torch.Tensor, s: torch.Tensor, mask: torch.Tensor | None = None):
    """L_grad = 1/N sum_i ||grad R^_i . grad S^_i||^2, the dot product per channel over (x, y).

    Both gradients are taken at the same pixel (forward differences on the
    (H-1) x (W-1) grid); a pixel counts where it and its right and lower
    neighbours are all in the mask.
    """
    mask = _ones_like_mask(r) if mask is None else mask

    def d(x):
        return x[..., :-1, 1:] - x[..., :-1, :-1], x[..., 1:, :-1] - x[..., :-1, :-1]

    rx, ry = d(r)
    sx, sy = d(s)
    m = mask[..., :-1, :-1] * mask[..., :-1, 1:] * mask[..., 1:, :-1]
    return masked_mean((rx * sx + ry * sy) ** 2, m)


def bce(logits: torch.Tensor, labels: torch.Tensor | float) -> torch.Tensor:
    labels = torch.as_tensor(labels, dtype=logits.dtype, device=logits.device).expand_as(logits)
    return F.binary_cross_entropy_with_logits(logits, labels)


def discriminator_loss(pos_logits: torch.Tensor, neg_logits: torch.Tensor) -> torch.Tensor:
    """L_D = BCE(D(S), 1[S in S_real]) averaged over every judged image, positives and negatives."""
    logits = torch.cat([pos_logits, neg_logits])
    labels = torch.cat([torch.ones_like(pos_logits), torch.zeros_like(neg_logits)])
    return bce(logits, labels)


def adversarial(fake_logits: torch.Tensor) -> torch.Tensor:
    """L_ad = BCE(D(S^), 1)."""
    return bce(fake_logits, 1.0)


def shading_for_d(s: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """What D sees: grey shading / its masked mean, zero outside the mask.

    The generator's scale is free (si-MSE), and {S_real} are grey images of an
    arbitrary exposure, so D judges the pattern of shading, not its level.
    """
    g = s if s.shape[1] == 1 else (s * s.new_tensor([0.2126, 0.7152, 0.0722]).view(1, 3, 1, 1)).sum(1, True)
    b = g.shape[0]
    mean = (g * mask).reshape(b, -1).sum(1) / mask.reshape(b, -1).sum(1).clamp_min(1.0)
    return g / mean.clamp_min(1e-4).view(b, 1, 1, 1) * mask


@dataclass(frozen=True)
class Weights:
    lambda_r: float = 1.0
    lambda_s: float = 1.0
    lambda_ad: float = 0.1
    lambda_grad: float = 0.1


def direct(image, albedo, shading, r, s, mask, w: Weights) -> dict[str, torch.Tensor]:
    """L_direct = lambda_R L_R + lambda_S L_S + L_reconstruct, with its parts."""
    terms = {"L_R": si_mse_with_gradient(r, albedo, mask),
             "L_S": si_mse_with_gradient(s, shading if s.shape[1] == shading.shape[1]
                                         else shading.mean(1, keepdim=True), mask),
             "L_reconstruct": reconstruct(image, r, s, mask)}
    terms["L_direct"] = w.lambda_r * terms["L_R"] + w.lambda_s * terms["L_S"] + terms["L_reconstruct"]
    return terms


def generator(l_direct: torch.Tensor, l_ad: torch.Tensor | None, l_grad: torch.Tensor | None,
              w: Weights) -> torch.Tensor:
    """L_G = L_direct + lambda_ad L_ad + lambda_grad L_grad (missing terms count as 0)."""
    total = l_direct
    if l_ad is not None:
        total = total + w.lambda_ad * l_ad
    if l_grad is not None:
        total = total + w.lambda_grad * l_grad
    return total
