"""Yarn-structure families: knit (stockinette and colourwork) and melange (heather).

The stitch relief and fibre speckle are colour variations of the yarn itself:
this is an albedo texture, the knit's geometry is not modelled.
"""

from __future__ import annotations

import numpy as np

from cloth_render.textures import params as P
from cloth_render.textures.raster import box_down, lin, periodic_smooth, spectral_noise
from cloth_render.textures.registry import family

KNIT_MOTIFS = ("plain", "stripes", "fairisle", "argyle", "birdseye", "nordic")
_KNIT = {
    "colours": P.Colours(1, 4),
    "motif": P.Choice(KNIT_MOTIFS, default="plain"),
    "stitches": P.Num(8, 96, integer=True),     # stitch columns per tile
    "rows": P.Num(8, 128, integer=True),        # stitch rows per tile
    "motif_size": P.Num(2, 16, integer=True, default=6),
    "relief": P.Num(0.0, 0.35, default=0.18),
}


def _check_knit(p):
    m, motif = p["motif_size"], p["motif"]
    if motif in ("fairisle", "argyle", "nordic") and (p["stitches"] % m or p["rows"] % m):
        raise P.ParamError("motif_size", f"{motif} motifs of {m} stitches must divide stitches "
                           f"({p['stitches']}) and rows ({p['rows']})")
    if motif == "birdseye" and (p["stitches"] % 2 or p["rows"] % 2):
        raise P.ParamError("stitches", "birdseye needs even stitch and row counts")


def knit_chart(p, rng) -> np.ndarray:
    """Colour index per stitch, (rows, stitches)."""
    rows, cols, m, nc = p["rows"], p["stitches"], p["motif_size"], len(p["colours"])
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    motif = p["motif"]
    if motif == "plain" or nc == 1:
        return np.zeros((rows, cols), dtype=np.int64)
    if motif == "stripes":
        widths = rng.integers(1, m + 1, 8)
        seq = np.concatenate([np.full(w, k % nc) for k, w in enumerate(widths)])
        return np.broadcast_to(seq[np.arange(rows) % len(seq)][:, None], (rows, cols)).copy()
    if motif == "birdseye":
        return ((r + c) % 2).astype(np.int64) % nc
    if motif == "argyle":
        d = np.abs((c % m) - (m - 1) / 2) + np.abs((r % m) - (m - 1) / 2)
        return np.where(d <= m / 2 - 0.5, 1 + ((r // m + c // m) % 2) % max(1, nc - 1), 0) % nc
    # fairisle / nordic: a random left-right and up-down symmetric chart of m x m stitches,
    # repeated; nordic adds a plain band between motif rows.
    half = rng.integers(0, nc, ((m + 1) // 2, (m + 1) // 2))
    half[0, :] = 0
    tile = np.concatenate([half, half[:m // 2][::-1]], axis=0)
    tile = np.concatenate([tile, tile[:, :m // 2][:, ::-1]], axis=1)
    chart = tile[r % m, c % m]
    if motif == "nordic":
        chart = np.where((r // m) % 2 == 1, (r % 2 == 0) * (nc - 1), chart)
    return chart


@family("knit", _KNIT, "stockinette stitches, plain or colourwork (stripes, fair isle, argyle, "
        "birdseye, nordic)", check=_check_knit)
def knit(p, rng, n):
    ss = 2
    m = n * ss
    cols = lin(p["colours"])
    chart = knit_chart(p, rng)
    t = (np.arange(m) + 0.5) / m
    u, v = np.meshgrid(t, t, indexing="xy")
    x, y = u * p["stitches"], v * p["rows"]
    ci, ri = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
    fx, fy = x - ci, y - ri
    # Each stitch is a V of two legs meeting at the bottom centre of its cell; the yarn
    # is brightest along each leg's centre line and darker where the legs part.
    spread = 0.4 * (1.0 - fy)
    dist = np.minimum(np.abs(fx - (0.5 - spread)), np.abs(fx - (0.5 + spread)))
    shade = 1.0 - p["relief"] * (1.0 - np.exp(-(dist / 0.16) ** 2))
    colour = cols[chart[ri % p["rows"], ci % p["stitches"]]]
    tone = 1.0 + 0.04 * rng.standard_normal((p["rows"], p["stitches"]))
    out = colour * (shade * tone[ri % p["rows"], ci % p["stitches"]])[..., None]
    return box_down(out.astype(np.float32), ss).astype(np.float64)


_MELANGE = {
    "colours": P.Colours(2, 4),
    "weights": P.Nums(0.05, 1.0, 2, 4),
    "fibre": P.Num(1.0, 16.0, default=6.0),
    "fineness": P.Num(32, 256, integer=True, default=160),
    "drift": P.Num(0.0, 0.2, default=0.04),
}


@family("melange", _MELANGE, "heathered yarn: fibres of 2-4 colours blended, stretched along the warp",
        check=lambda p: P.same_length(p, "weights", "colours"))
def melange(p, rng, n):
    cols = lin(p["colours"])
    w = np.asarray(p["weights"], dtype=np.float64)
    w = w / w.sum()
    # Each pixel shows the fibre whose (noise + log weight) is largest: a Gumbel-style pick
    # with the weights as colour proportions.
    fields = [spectral_noise(rng, n, fmax=p["fineness"], beta=1.0, aniso=(1.0, p["fibre"])) for _ in cols]
    score = np.stack([f + 1.2 * np.log(wk) for f, wk in zip(fields, w)])
    pick = score.argmax(axis=0)
    img = cols[pick]
    drift = 1.0 + p["drift"] * (2.0 * periodic_smooth(rng, n, fmax=4) - 1.0)
    return img * drift[..., None]
