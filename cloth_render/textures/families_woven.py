"""Woven and yarn-dyed families: solid, stripes, plaid, gingham, houndstooth, checks, twill.

Everything but solid and stripes goes through one thread-level weave model:
each warp thread (running along v, one column band) and weft thread (one row
band) has a colour from a sett, and the weave decides which one is on top at
each crossing. Houndstooth, glen check and gingham are then just setts, which
is how mills make them too.
"""

from __future__ import annotations

import numpy as np

from cloth_render.textures import params as P
from cloth_render.textures.raster import box_down, lin, profile, spectral_noise
from cloth_render.textures.registry import family

WEAVES = ("plain", "twill21", "twill22", "twill31", "herringbone")
_HERRING = 8  # warp threads per herringbone zig


def weave_period(weave: str) -> int:
    return {"plain": 2, "twill21": 3, "twill22": 4, "twill31": 4, "herringbone": 2 * _HERRING}[weave]


def warp_up(weave: str, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """True where the warp thread i floats over weft thread j."""
    if weave == "plain":
        return (i + j) % 2 == 0
    if weave == "twill21":
        return (i + j) % 3 < 2
    if weave == "twill22":
        return (i + j) % 4 < 2
    if weave == "twill31":
        return (i + j) % 4 < 3
    if weave == "herringbone":
        d = np.where((i // _HERRING) % 2 == 0, i + j, j - i)
        return d % 4 < 2
    raise ValueError(f"unknown weave {weave!r}")


def weave(n: int, warp: np.ndarray, weft: np.ndarray, kind: str, *, yarn: float = 0.06,
          warp_tone: np.ndarray | None = None, weft_tone: np.ndarray | None = None,
          ss: int = 2) -> np.ndarray:
    """Render a weave: warp (Nu, 3) colours per warp thread, weft (Nv, 3) per weft thread.

    `yarn` darkens each float towards its edges (the round yarn's cross-section);
    tones are per-thread brightness factors (slubs, dye lots).
    """
    m = n * ss
    t = (np.arange(m) + 0.5) / m
    nu, nv = len(warp), len(weft)
    i = np.floor(t * nu).astype(np.int64)
    j = np.floor(t * nv).astype(np.int64)
    up = warp_up(kind, i[None, :], j[:, None])
    cu = warp * (1.0 if warp_tone is None else warp_tone[:, None])
    cv = weft * (1.0 if weft_tone is None else weft_tone[:, None])
    relief_u = 1.0 - yarn * (2.0 * np.mod(t * nu, 1.0) - 1.0) ** 2
    relief_v = 1.0 - yarn * (2.0 * np.mod(t * nv, 1.0) - 1.0) ** 2
    out = np.where(up[..., None], (cu[i] * relief_u[:, None])[None, :, :], (cv[j] * relief_v[:, None])[:, None, :])
    return box_down(out.astype(np.float32), ss).astype(np.float64)


def expand_sett(bands, counts, symmetric: bool) -> np.ndarray:
    """Colour index per thread for one sett repeat; a symmetric sett mirrors about its ends."""
    seq = list(zip(bands, counts))
    if symmetric and len(seq) > 2:
        seq = seq + seq[-2:0:-1]
    return np.concatenate([np.full(c, b, dtype=np.int64) for b, c in seq])


def _check_threads(key: str, threads: int, weave_kind: str, limit: int = 320) -> None:
    period = weave_period(weave_kind)
    if threads % period:
        raise P.ParamError(key, f"gives {threads} threads per tile, not a multiple of the {weave_kind} period {period}")
    if threads > limit:
        raise P.ParamError(key, f"gives {threads} threads per tile; at most {limit} stay resolvable at 512 px")


# ----------------------------------------------------------------- solid
@family("solid", {"colour": P.Colour()}, "one flat colour (single-colour garments)")
def solid(p, rng, n):
    del rng
    return np.broadcast_to(lin([p["colour"]])[0], (n, n, 3)).copy()


# ----------------------------------------------------------------- stripes
_STRIPES = {
    "colours": P.Colours(2, 8),
    "widths": P.Nums(0.01, 100.0, 2, 8),
    "repeats": P.Num(1, 64, integer=True),
    "direction": P.Choice(("vertical", "horizontal", "diagonal"), default="vertical"),
}


@family("stripes", _STRIPES, "printed or yarn-dyed bands, repeated a whole number of times per tile",
        check=lambda p: P.same_length(p, "widths", "colours"))
def stripes(p, rng, n):
    del rng
    cols = lin(p["colours"])
    edges = np.cumsum([0.0] + p["widths"])[:-1] / sum(p["widths"])

    def band(t):
        return cols[np.searchsorted(edges, np.mod(t * p["repeats"], 1.0), side="right") - 1]

    if p["direction"] == "diagonal":
        ss = 4
        # Along the diagonal the colour depends only on (column + row) on the supersampled grid.
        m = n * ss
        line = band((np.arange(2 * m - 1) + 1.0) / m).astype(np.float32)
        k = np.arange(m)
        return box_down(line[k[:, None] + k[None, :]], ss).astype(np.float64)
    prof = profile(n, band)
    if p["direction"] == "vertical":
        return np.broadcast_to(prof[None, :, :], (n, n, 3)).copy()
    return np.broadcast_to(prof[:, None, :], (n, n, 3)).copy()


# ----------------------------------------------------------------- plaid / tartan
_PLAID = {
    "colours": P.Colours(2, 8),
    "bands": P.Nums(0, 7, 2, 16, integer=True),
    "counts": P.Nums(1, 96, 2, 16, integer=True),
    "symmetric": P.Flag(default=True),
    "repeats": P.Num(1, 8, integer=True, default=1),
    "weave": P.Choice(WEAVES, default="twill22"),
    "yarn": P.Num(0.0, 0.2, default=0.06),
}


def _plaid_threads(p) -> np.ndarray:
    return np.tile(expand_sett(p["bands"], p["counts"], p["symmetric"]), p["repeats"])


def _check_plaid(p):
    P.same_length(p, "counts", "bands")
    bad = [b for b in p["bands"] if b >= len(p["colours"])]
    if bad:
        raise P.ParamError("bands", f"colour index {bad[0]} but only {len(p['colours'])} colours are given")
    _check_threads("counts", len(_plaid_threads(p)), p["weave"])


@family("plaid", _PLAID, "tartan-style sett, the same in warp and weft, twill woven", check=_check_plaid)
def plaid(p, rng, n):
    del rng
    cols = lin(p["colours"])
    threads = cols[_plaid_threads(p)]
    return weave(n, threads, threads, p["weave"], yarn=p["yarn"])


# ----------------------------------------------------------------- gingham
_GINGHAM = {
    "colour": P.Colour(),
    "ground": P.Colour(default="#f1eee6"),
    "checks": P.Num(2, 40, integer=True),
    "threads": P.Num(2, 16, integer=True, default=4),
    "yarn": P.Num(0.0, 0.2, default=0.05),
}


def _check_gingham(p):
    _check_threads("checks", 2 * p["threads"] * p["checks"], "plain")


@family("gingham", _GINGHAM, "even check of one colour and ground, plain weave", check=_check_gingham)
def gingham(p, rng, n):
    del rng
    c = lin([p["ground"], p["colour"]])
    idx = np.tile(np.repeat([1, 0], p["threads"]), p["checks"])
    return weave(n, c[idx], c[idx], "plain", yarn=p["yarn"])


# ----------------------------------------------------------------- houndstooth
_HOUNDS = {
    "colours": P.Colours(2, 2),
    "repeats": P.Num(2, 40, integer=True),
    "yarn": P.Num(0.0, 0.2, default=0.04),
}


@family("houndstooth", _HOUNDS, "4-and-4 sett in 2/2 twill: the broken-tooth check")
def houndstooth(p, rng, n):
    del rng
    c = lin(p["colours"])
    idx = np.tile(np.repeat([0, 1], 4), p["repeats"])
    return weave(n, c[idx], c[idx], "twill22", yarn=p["yarn"])


# ----------------------------------------------------------------- checks
CHECK_STYLES = ("glen", "gunclub", "windowpane", "buffalo", "tattersall", "shepherd", "madras")
_CHECKS = {
    "style": P.Choice(CHECK_STYLES),
    "colours": P.Colours(2, 5),
    "repeats": P.Num(1, 16, integer=True),
    "scale": P.Num(1, 4, integer=True, default=1),
    "yarn": P.Num(0.0, 0.2, default=0.05),
}


def _check_sett(p, rng) -> tuple[list[int], list[int], str]:
    k, nc = p["scale"], len(p["colours"])
    c = [i % nc for i in range(5)]
    style = p["style"]
    if style == "glen":
        return [c[0], c[1]] * 4 + [c[0], c[1]] * 4, [4 * k] * 8 + [2 * k] * 8, "twill22"
    if style == "gunclub":
        return [c[0], c[2], c[1], c[2]], [4 * k] * 4, "twill22"
    if style == "windowpane":
        return [c[0], c[1]], [22 * k, 2 * k], "plain"
    if style == "buffalo":
        return [c[0], c[1]], [12 * k, 12 * k], "twill22"
    if style == "tattersall":
        return [c[0], c[1], c[0], c[2]], [10 * k, 2 * k, 10 * k, 2 * k], "plain"
    if style == "shepherd":
        return [c[0], c[1]], [6 * k, 6 * k], "twill22"
    # madras: an irregular multi-colour sett drawn from the seed, in plain weave.
    nb = int(rng.integers(4, 9))
    return [int(b) for b in rng.integers(0, nc, nb)], [2 * k * int(x) for x in rng.integers(1, 7, nb)], "plain"


def _check_checks(p):
    if p["style"] == "gunclub" and len(p["colours"]) < 3:
        raise P.ParamError("colours", "gunclub needs 3 colours (ground, two over-checks)")
    if p["style"] == "tattersall" and len(p["colours"]) < 3:
        raise P.ParamError("colours", "tattersall needs 3 colours (ground, two line colours)")
    if p["style"] != "madras":
        bands, counts, kind = _check_sett(p, None)
        _check_threads("repeats", sum(counts) * p["repeats"], kind)


@family("checks", _CHECKS, "classic woven checks: glen, gun club, windowpane, buffalo, tattersall, "
        "shepherd's, madras", check=_check_checks)
def checks(p, rng, n):
    bands, counts, kind = _check_sett(p, rng)
    idx = np.tile(np.repeat(bands, counts), p["repeats"])
    if len(idx) % weave_period(kind):  # only madras can land here: pad the last band
        idx = np.concatenate([idx, np.full(weave_period(kind) - len(idx) % weave_period(kind), idx[-1])])
    threads = lin(p["colours"])[idx]
    return weave(n, threads, threads, kind, yarn=p["yarn"])


# ----------------------------------------------------------------- twill / denim
_TWILL = {
    "warp": P.Colour(),
    "weft": P.Colour(),
    "weave": P.Choice(WEAVES, default="twill31"),
    "threads": P.Num(16, 320, integer=True),
    "slub": P.Num(0.0, 0.4, default=0.08),
    "fade": P.Num(0.0, 0.5, default=0.0),
    "yarn": P.Num(0.0, 0.25, default=0.1),
}


def _check_twill(p):
    _check_threads("threads", p["threads"], p["weave"])


@family("twill", _TWILL, "denim, chino, drill, chambray and herringbone: two yarn colours, "
        "slubby warp, optional wash fade", check=_check_twill)
def twill(p, rng, n):
    t = p["threads"]
    warp_tone = np.clip(1.0 + p["slub"] * rng.standard_normal(t), 0.5, 1.6)
    weft_tone = np.clip(1.0 + 0.3 * p["slub"] * rng.standard_normal(t), 0.7, 1.3)
    warp = np.repeat(lin([p["warp"]]), t, axis=0)
    weft = np.repeat(lin([p["weft"]]), t, axis=0)
    img = weave(n, warp, weft, p["weave"], yarn=p["yarn"], warp_tone=warp_tone, weft_tone=weft_tone)
    if p["fade"] > 0:
        # Wash fade: the indigo wears towards the weft colour in streaks along the warp.
        streak = spectral_noise(rng, n, fmax=24, beta=2.0, aniso=(1.0, 8.0))
        f = p["fade"] * (0.5 + 0.5 * np.tanh(streak))[..., None]
        img = img * (1.0 - f) + lin([p["weft"]])[0] * f
    return img
