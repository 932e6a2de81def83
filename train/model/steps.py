"""One ClothInNet training step: generator forward, discriminator update, generator update.

    R^, S^ = G(I_syn ++ I_real)                       one forward (one DDP reducer pass)
    L_D    = BCE(D([S_real ; S^.detach() ; grey(I_textured)]), [1 ; 0 ; 0]) -> update D only
    L_G    = L_direct(syn) + lambda_ad BCE(D(S^), 1) + lambda_grad L_grad (+ L_reconstruct on I_real)
                                                      -> update G only

S^ judged by D is the prediction for {I_real} when real images are configured,
else the synthetic prediction. In the generator update D runs functionally with
detached parameters and cloned BatchNorm buffers: gradients reach G through
D's input but nothing of D changes (tests/test_fit.py checks both directions).
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass

import torch
import torch.nn as nn
from torch.func import functional_call

from train.config import TrainConfig
from train.model import losses


@dataclass
class Nets:
    g: nn.Module            # maybe DDP-wrapped
    d: nn.Module
    opt_g: torch.optim.Optimizer
    opt_d: torch.optim.Optimizer


def unwrap(m: nn.Module) -> nn.Module:
    return m.module if hasattr(m, "module") else m


def weights(cfg: TrainConfig) -> losses.Weights:
    return losses.Weights(cfg.loss.lambda_r, cfg.loss.lambda_s, cfg.loss.lambda_ad, cfg.loss.lambda_grad)


def d_frozen(d: nn.Module, x: torch.Tensor) -> torch.Tensor:
    """D(x) with D's parameters detached and its BatchNorm running stats left alone."""
    d = unwrap(d)
    state = {k: v.detach() for k, v in d.named_parameters()}
    state.update({k: v.clone() for k, v in d.named_buffers()})
    return functional_call(d, state, (x,))


def d_update(nets: Nets, pos: torch.Tensor, neg: torch.Tensor, autocast) -> torch.Tensor:
    """One discriminator step on positives and (already detached) negatives; touches only D."""
    with autocast():
        logits = nets.d(torch.cat([pos, neg])).float()
    loss = losses.discriminator_loss(logits[: len(pos)], logits[len(pos):])
    nets.opt_d.zero_grad(set_to_none=True)
    loss.backward()
    nets.opt_d.step()
    return loss.detach()


def g_update(nets: Nets, loss: torch.Tensor) -> None:
    nets.opt_g.zero_grad(set_to_none=True)
    loss.backward()
    nets.opt_g.step()


def train_step(nets: Nets, cfg: TrainConfig, syn: dict, real: dict | None = None,
               real_shading: dict | None = None, textured: dict | None = None,
               autocast=contextlib.nullcontext, memory_format=torch.contiguous_format) -> dict:
    """Runs one step; returns the loss terms (floats) and the synthetic predictions."""
    w = weights(cfg)
    n_syn = syn["image"].shape[0]
    x = syn["image"] if real is None else torch.cat([syn["image"], real["image"]])
    with autocast():
        r_all, s_all = nets.g(x.contiguous(memory_format=memory_format))
    r_all, s_all = r_all.float(), s_all.float()
    r, s = r_all[:n_syn], s_all[:n_syn]
    terms = losses.direct(syn["image"], syn["albedo"], syn["shading"], r, s, syn["mask"], w)
    total = terms["L_direct"]
    mask_all = syn["mask"] if real is None else torch.cat([syn["mask"], real["mask"]])

    if real is not None and cfg.loss.lambda_real_reconstruct > 0:
        terms["L_reconstruct_real"] = losses.reconstruct(real["image"], r_all[n_syn:], s_all[n_syn:], real["mask"])
        total = total + cfg.loss.lambda_real_reconstruct * terms["L_reconstruct_real"]

    l_grad = None
    if cfg.loss.lambda_grad > 0:
        l_grad = terms["L_grad"] = losses.exclusive_gradient(r_all, s_all, mask_all)

    l_ad = None
    if cfg.adversarial:
        if real is not None:
            fake = losses.shading_for_d(s_all[n_syn:], real["mask"])
        else:
            fake = losses.shading_for_d(s, syn["mask"])
        if cfg.loss.ad_positives == "real_shading":
            pos = losses.shading_for_d(real_shading["image"], real_shading["mask"])
        else:
            pos = losses.shading_for_d(syn["shading"], syn["mask"])
        grey_src = textured if textured is not None else syn
        grey_neg = losses.shading_for_d(grey_src["image"], grey_src["mask"])
        neg = torch.cat([fake.detach(), grey_neg])
        terms["L_D"] = d_update(nets, pos, neg, autocast)
        with autocast():
            fake_logits = d_frozen(nets.d, fake).float()
        l_ad = terms["L_ad"] = losses.adversarial(fake_logits)

    terms["L_G"] = losses.generator(total, l_ad, l_grad, w)
    g_update(nets, terms["L_G"])
    out = {k: float(v.detach()) for k, v in terms.items()}
    out["pred"] = (r.detach(), s.detach())
    return out
