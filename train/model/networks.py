"""ClothInNet's networks: a residual UNet generator and a small shading discriminator.

Paper, Section 6: "The architecture of CNN generator is UNet with residual
connections. The CNN discriminator contains three intermediate convolutional
layers, with batch normalization and LeakyReLU in each layer." Widths, depth
and the generator's normalisation are not given; they are config keys
(ModelConfig). GroupNorm is the generator default: its output then does not
depend on the other images in the batch, so inference, DDP shards and a
single-process batch all compute the same thing.
"""

from __future__ import annotations

import torch
import torch.nn as nn
import torch.nn.functional as F

from train.config import ModelConfig


def _norm(kind: str, ch: int) -> nn.Module:
    if kind == "group":
        return nn.GroupNorm(next(g for g in (8, 4, 2, 1) if ch % g == 0), ch)
    if kind == "batch":
        return nn.BatchNorm2d(ch)
    return nn.Identity()


class ResBlock(nn.Module):
    """conv-norm-ReLU-conv-norm plus a (1x1 when the width changes) shortcut, then ReLU."""

    def __init__(self, cin: int, cout: int, norm: str):
        super().__init__()
        self.body = nn.Sequential(
            nn.Conv2d(cin, cout, 3, padding=1, bias=norm == "none"), _norm(norm, cout), nn.ReLU(inplace=True),
            nn.Conv2d(cout, cout, 3, padding=1, bias=norm == "none"), _norm(norm, cout))
        self.skip = nn.Identity() if cin == cout else nn.Conv2d(cin, cout, 1, bias=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.relu(self.body(x) + self.skip(x))


def _stage(cin: int, cout: int, blocks: int, norm: str) -> nn.Sequential:
    return nn.Sequential(*[ResBlock(cin if i == 0 else cout, cout, norm) for i in range(blocks)])


class UNet(nn.Module):
    """Image (B, 3, H, W) linear -> reflectance (B, 3, H, W) in (0, 1), shading (B, C_s, H, W) > 0.

    Any H, W: inputs are reflect-padded to a multiple of 2**depth and the outputs cropped back.
    """

    def __init__(self, cfg: ModelConfig = ModelConfig()):
        super().__init__()
        self.cfg = cfg
        widths = [min(cfg.width * 2 ** i, cfg.max_width) for i in range(cfg.depth + 1)]
        self.stem = nn.Conv2d(3, widths[0], 3, padding=1)
        self.enc = nn.ModuleList(_stage(widths[i], widths[i], cfg.blocks, cfg.norm) for i in range(cfg.depth))
        self.down = nn.ModuleList(nn.Conv2d(widths[i], widths[i + 1], 3, stride=2, padding=1)
                                  for i in range(cfg.depth))
        self.mid = _stage(widths[-1], widths[-1], cfg.blocks, cfg.norm)
        self.up = nn.ModuleList(nn.Conv2d(widths[i + 1], widths[i], 1) for i in range(cfg.depth))
        self.dec = nn.ModuleList(_stage(2 * widths[i], widths[i], cfg.blocks, cfg.norm) for i in range(cfg.depth))
        self.head_r = nn.Conv2d(widths[0], 3, 1)
        self.head_s = nn.Conv2d(widths[0], cfg.shading_channels, 1)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        h, w = x.shape[-2:]
        m = 2 ** self.cfg.depth
        ph, pw = (-h) % m, (-w) % m
        if ph or pw:
            x = F.pad(x, (0, pw, 0, ph), mode="reflect" if min(h, w) > max(ph, pw) else "replicate")
        y = self.stem(x)
        skips = []
        for enc, down in zip(self.enc, self.down):
            y = enc(y)
            skips.append(y)
            y = down(y)
        y = self.mid(y)
        for i in reversed(range(self.cfg.depth)):
            y = self.up[i](F.interpolate(y, scale_factor=2.0, mode="bilinear", align_corners=False))
            y = self.dec[i](torch.cat([y, skips[i]], dim=1))
        r = torch.sigmoid(self.head_r(y))
        s = F.softplus(self.head_s(y))
        return r[..., :h, :w], s[..., :h, :w]


class Discriminator(nn.Module):
    """Shading (B, 1, H, W) -> one logit per image (B,).

    Input conv + LeakyReLU, three intermediate stride-2 conv + BatchNorm +
    LeakyReLU layers (the paper's), a 1-channel conv, averaged over space.
    """

    def __init__(self, in_channels: int = 1, width: int = 64):
        super().__init__()
        layers: list[nn.Module] = [nn.Conv2d(in_channels, width, 4, stride=2, padding=1),
                                   nn.LeakyReLU(0.2, inplace=True)]
        ch = width
        for _ in range(3):
            layers += [nn.Conv2d(ch, ch * 2, 4, stride=2, padding=1, bias=False), nn.BatchNorm2d(ch * 2),
                       nn.LeakyReLU(0.2, inplace=True)]
            ch *= 2
        layers.append(nn.Conv2d(ch, 1, 3, padding=1))
        self.net = nn.Sequential(*layers)

    def forward(self, s: torch.Tensor) -> torch.Tensor:
        return self.net(s).mean(dim=(1, 2, 3))


def build(cfg: ModelConfig) -> tuple[UNet, Discriminator]:
    return UNet(cfg), Discriminator(1, cfg.disc_width)


def n_params(module: nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())
