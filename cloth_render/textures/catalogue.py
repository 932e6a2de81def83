"""The default procedural catalogue: what `textures catalogue` writes into the manifest.

Each family has a candidate drawer (params + physical repeat in cm) fed by
its own seeded Generator. Candidates are accepted greedily, family by
family, only if they are not near-identical (metrics.tile_distance, with a
safety margin) to anything accepted before, until each family's quota is met.
The result is fixed by CATALOGUE_SEED and the code: rerunning gives the same list.
"""

from __future__ import annotations

import numpy as np
from tqdm import tqdm

from cloth_render.textures import metrics, registry
from cloth_render.textures.palettes import (
    ANIMAL,
    BRIGHT,
    CAMO,
    COLOURS,
    DARK,
    LIGHT,
    colourway,
    pick,
)

CATALOGUE_SEED = 20240617
PREVIEW_SIZE = 128          # catalogue screening resolution (signatures are 64 px)
MARGIN = 1.2                # accept only at MARGIN x NEAR_IDENTICAL from everything accepted
LICENCE = "CC0-1.0"         # generated here; the glyphs come from Pillow's CC0 Aileron font


def _r(rng, lo, hi, digits=2):
    return round(float(rng.uniform(lo, hi)), digits)


def _i(rng, lo, hi):
    return int(rng.integers(lo, hi + 1))


def solid(rng, k):
    names = sorted(COLOURS)
    c = COLOURS[names[rng.permutation(len(names))[k % len(names)]]] if k < len(names) else pick(rng, names)[0]
    p = {"colour": c}
    if k % 2:
        p["grain"] = 0.015
    return p, 10.0


def stripes(rng, k):
    style = ("pinstripe", "breton", "awning", "regimental", "bengal", "multi")[k % 6]
    if style == "pinstripe":
        cols = pick(rng, DARK) + pick(rng, LIGHT + BRIGHT)
        return {"colours": cols, "widths": [_i(rng, 8, 16), 1], "repeats": _i(rng, 8, 20)}, 20.0
    if style == "breton":
        cols = pick(rng, DARK + BRIGHT) + [COLOURS[str(rng.choice(["white", "cream", "ecru"]))]]
        return {"colours": cols, "widths": [1, _r(rng, 1, 2.5)], "repeats": _i(rng, 6, 14),
                "direction": "horizontal"}, 15.0
    if style == "awning":
        cols = colourway(rng, 2)
        return {"colours": cols, "widths": [1, 1], "repeats": _i(rng, 2, 6)}, 20.0
    if style == "regimental":
        cols = colourway(rng, 3)
        return {"colours": cols, "widths": [_i(rng, 4, 8), 1, _i(rng, 1, 3)], "repeats": _i(rng, 3, 7),
                "direction": "diagonal"}, 15.0
    if style == "bengal":
        cols = colourway(rng, 2)
        return {"colours": cols, "widths": [1, 1], "repeats": _i(rng, 16, 40), "grain": 0.03}, 12.0
    n = _i(rng, 3, 6)
    return {"colours": colourway(rng, n), "widths": [_r(rng, 0.5, 6) for _ in range(n)],
            "repeats": _i(rng, 1, 4), "direction": str(rng.choice(["vertical", "horizontal"]))}, 25.0


def plaid(rng, k):
    nc = _i(rng, 3, 6)
    nb = _i(rng, 4, 7)
    bands = [int(b) for b in rng.integers(0, nc, nb)]
    for i in range(1, nb):   # neighbouring bands differ, else they merge into one
        if bands[i] == bands[i - 1]:
            bands[i] = (bands[i] + 1) % nc
    counts = [int(c) for c in rng.choice([2, 4, 6, 8, 12, 16, 24, 32], nb)]
    total = 2 * sum(counts) - counts[0] - counts[-1]
    while total > 240:
        counts = [max(2, (c // 4) * 2) for c in counts]
        total = 2 * sum(counts) - counts[0] - counts[-1]
    if total % 4:
        counts[0] += 2
        total += 2
    repeats = 2 if total <= 120 and rng.random() < 0.5 else 1
    return ({"colours": colourway(rng, nc), "bands": bands, "counts": counts, "repeats": repeats,
             "weave": str(rng.choice(["twill22", "twill22", "plain"]))}, round(repeats * _r(rng, 8, 18), 1))


def gingham(rng, k):
    colour = pick(rng, DARK + BRIGHT)[0]
    ground = COLOURS["white"] if k % 3 else pick(rng, LIGHT, exclude=[colour])[0]
    threads = _i(rng, 4, 8)
    checks = _i(rng, 4, min(16, 256 // (2 * threads)))
    return ({"colour": colour, "ground": ground, "checks": checks, "threads": threads},
            round(checks * 2 * _r(rng, 0.3, 2.0), 1))


def houndstooth(rng, k):
    a = pick(rng, DARK)[0]
    b = pick(rng, LIGHT + BRIGHT, exclude=[a])[0]
    repeats = _i(rng, 6, 24)
    return {"colours": [a, b], "repeats": repeats}, round(repeats * _r(rng, 0.4, 2.5), 1)


_CHECK_UNITS = {"glen": 48, "gunclub": 16, "windowpane": 24, "buffalo": 24, "tattersall": 24,
                "shepherd": 12, "madras": 60}


def checks(rng, k):
    style = ("glen", "gunclub", "windowpane", "buffalo", "tattersall", "shepherd", "madras")[k % 7]
    scale = 1 if style in ("glen", "madras") else _i(rng, 1, 2)
    cols = colourway(rng, 4 if style == "madras" else 3)
    repeats = max(1, _i(rng, 1, max(1, 240 // (_CHECK_UNITS[style] * scale))))
    p = {"style": style, "colours": cols, "repeats": repeats, "scale": scale}
    return p, round(repeats * scale * _CHECK_UNITS[style] / _r(rng, 12, 25), 1)


_DENIM = ["#1d2f5a", "#22335e", "#2b3f6e", "#3b5487", "#18213a", "#4a6a9a", "#2a3550"]


def twill(rng, k):
    kind = ("denim", "denim", "denim", "black", "chino", "drill", "herringbone", "chambray")[k % 8]
    threads = 16 * _i(rng, 8, 14)
    if kind == "denim":
        p = {"warp": str(rng.choice(_DENIM)), "weft": pick(rng, ("cream", "ecru", "white", "beige"))[0],
             "fade": _r(rng, 0.0, 0.35), "slub": _r(rng, 0.05, 0.2)}
    elif kind == "black":
        p = {"warp": COLOURS["ink"], "weft": pick(rng, ("grey", "slate", "stone"))[0], "fade": _r(rng, 0, 0.3)}
    elif kind == "chino":
        c = pick(rng, ("khaki", "camel", "tan", "stone", "olive", "navy", "burgundy", "sage"))[0]
        p = {"warp": c, "weft": c, "weave": "twill21", "slub": 0.05, "yarn": 0.15}
        threads = 48 * _i(rng, 2, 5)
    elif kind == "drill":
        p = {"warp": pick(rng, DARK)[0], "weft": pick(rng, DARK + BRIGHT)[0], "weave": "twill22"}
    elif kind == "herringbone":
        p = {"warp": pick(rng, DARK)[0], "weft": pick(rng, LIGHT)[0], "weave": "herringbone", "slub": 0.05}
    else:
        p = {"warp": pick(rng, ("royal", "cobalt", "sky", "navy", "pink", "slate"))[0], "weft": COLOURS["white"],
             "weave": "plain", "slub": 0.1, "yarn": 0.05}
    p.update({"threads": threads, "grain": 0.04})
    return p, round(threads / _r(rng, 20, 40), 1)


def dots(rng, k):
    lattice = ("square", "hex", "random")[k % 3]
    count = 2 * _i(rng, 2, 8)
    ground = pick(rng, DARK + LIGHT)[0]
    cols = pick(rng, tuple(COLOURS), _i(rng, 1, 3), exclude=[ground])
    p = {"ground": ground, "colours": cols, "lattice": lattice, "count": count, "radius": _r(rng, 0.12, 0.32)}
    if lattice == "random":
        p["size_var"] = _r(rng, 0.1, 0.5)
    elif rng.random() < 0.3:
        p["jitter"] = _r(rng, 0.02, 0.1)
    if rng.random() < 0.2:
        p["ring"] = _r(rng, 0.4, 0.7)
    return p, round(count * _r(rng, 0.6, 4.0), 1)


def floral(rng, k):
    size, count = [(_r(rng, 0.02, 0.035), _i(rng, 60, 110)), (_r(rng, 0.05, 0.08), _i(rng, 15, 35)),
                   (_r(rng, 0.1, 0.15), _i(rng, 4, 10))][k % 3]
    ground = pick(rng, DARK + LIGHT)[0]
    petals = pick(rng, tuple(COLOURS), _i(rng, 1, 3), exclude=[ground])
    p = {"ground": ground, "petals": petals, "centre": pick(rng, BRIGHT + LIGHT, exclude=petals + [ground])[0],
         "leaf": pick(rng, ("olive", "forest", "sage", "emerald", "teal", "mint"), exclude=[ground])[0],
         "leaves": bool(rng.random() < 0.75), "count": count, "size": size,
         "petal_count": _i(rng, 4, 8), "roundness": _r(rng, 0.4, 2.0)}
    return p, round(_r(rng, 0.5, 4.0) / size, 1)


def paisley(rng, k):
    size, count = [(0.05, _i(rng, 18, 28)), (0.08, _i(rng, 8, 14)), (0.12, _i(rng, 3, 6))][k % 3]
    ground = pick(rng, DARK + LIGHT)[0]
    cols = pick(rng, tuple(COLOURS), _i(rng, 2, 4), exclude=[ground])
    return ({"ground": ground, "colours": cols, "count": count, "size": size, "dots": bool(rng.random() < 0.7),
             "filler": int(rng.choice([0, 0, 40, 80]))}, round(_r(rng, 1.5, 5.0) / size, 1))


_GEOM_REPEATS = {"checkerboard": (4, 16), "chevron": (4, 12), "argyle": (2, 5), "hexagons": (2, 6),
                 "triangles": (3, 8), "rings": (3, 8), "waves": (4, 12), "diamonds": (3, 8)}


def geometric(rng, k):
    style = tuple(_GEOM_REPEATS)[k % len(_GEOM_REPEATS)]
    lo, hi = _GEOM_REPEATS[style]
    repeats = _i(rng, lo, hi) * (2 if style == "hexagons" else 1)
    nc = _i(rng, 2, 2) if style == "checkerboard" else _i(rng, 3, 4)
    p = {"style": style, "colours": colourway(rng, nc), "repeats": repeats}
    if style in ("chevron", "waves"):
        p["amplitude"] = _r(rng, 0.3, 0.9)
    if style in ("argyle", "hexagons"):
        p["line"] = _r(rng, 0.03, 0.12)
    return p, round(repeats * _r(rng, 1.0, 6.0), 1)


_CAMO_STYLE = ("woodland", "desert", "digital", "blotch", "tiger", "digital", "woodland", "blotch",
               "desert", "woodland")


def camo(rng, k):
    return ({"style": _CAMO_STYLE[k % 10], "colours": CAMO[k % len(CAMO)], "scale": _i(rng, 3, 7),
             "coverage": _r(rng, 0.3, 0.5)}, round(_r(rng, 30, 60), 0))


_ANIMAL_ORDER = ("leopard", "cheetah", "zebra", "giraffe", "snake", "tiger", "leopard", "cow", "zebra",
                 "cheetah", "giraffe", "snake", "leopard", "tiger")


def animal(rng, k):
    style = _ANIMAL_ORDER[k % len(_ANIMAL_ORDER)]
    ground, *cols = ANIMAL[style][(k // len(_ANIMAL_ORDER) + _ANIMAL_ORDER[:k].count(style)) % len(ANIMAL[style])]
    size = {"leopard": _r(rng, 0.04, 0.06), "cheetah": _r(rng, 0.025, 0.04), "zebra": _r(rng, 0.04, 0.08),
            "giraffe": _r(rng, 0.06, 0.12), "cow": _r(rng, 0.08, 0.14), "snake": _r(rng, 0.02, 0.04),
            "tiger": _r(rng, 0.04, 0.07)}[style]
    count = {"leopard": _i(rng, 30, 50), "cheetah": _i(rng, 50, 80), "giraffe": _i(rng, 20, 40)}.get(style, 20)
    return ({"style": style, "ground": ground, "colours": list(cols), "count": count, "size": size},
            round(_r(rng, 25, 50), 0))


_KNIT_ORDER = ("plain", "fairisle", "stripes", "nordic", "argyle", "birdseye")


def knit(rng, k):
    motif = _KNIT_ORDER[k % len(_KNIT_ORDER)]
    m = _i(rng, 6, 10) if motif != "argyle" else 8
    nc = 1 if motif == "plain" else (2 if motif == "birdseye" else _i(rng, 2, 3))
    charted = motif in ("fairisle", "argyle", "nordic")   # stitch and row counts must hold whole motifs
    stitches = m * _i(rng, 3, 6) if charted else 2 * _i(rng, 14, 30)
    rows = m * max(1, round(stitches * 1.25 / m)) if charted else 2 * round(stitches * 0.62)
    return ({"colours": colourway(rng, nc) if nc > 1 else pick(rng, tuple(COLOURS)), "motif": motif,
             "stitches": stitches, "rows": rows, "motif_size": m}, round(stitches / _r(rng, 2.5, 5.0), 1))


_MELANGE = [("#7f7f7f", "#c8c8c8", "#3a3a3a"), ("#22406a", "#8aa0c0"), ("#d8cdb8", "#a89a80", "#f0ead8"),
            ("#8b2a2a", "#d08080"), ("#3a4a3a", "#8a9a7a"), ("#5a5a62", "#9a9aa8", "#2a2a30"),
            ("#c8a0a8", "#f0dce0"), ("#4a3a5a", "#9a8ab0"), ("#2a2a2a", "#6a6a6a"), ("#6a8ab0", "#e0e8f0")]


def melange(rng, k):
    cols = list(_MELANGE[k % len(_MELANGE)])
    w = [round(float(x), 2) for x in rng.dirichlet(np.full(len(cols), 3.0)) + 0.05]
    return ({"colours": cols, "weights": w, "fibre": _r(rng, 3, 12), "fineness": int(rng.choice([96, 128, 192])),
             "drift": _r(rng, 0.0, 0.08)}, round(_r(rng, 5, 10), 1))


_WORDS = [["CLOTH", "SUMMER", "NO 7"], ["LOREM", "IPSUM", "DOLOR"], ["ATELIER"], ["LOVE", "PEACE"],
          ["01", "23", "45", "67", "89"], ["BONJOUR", "CIAO", "HOLA"], ["RUN", "JUMP", "PLAY"], ["XOXO"]]
_ICONS = [["star"], ["heart"], ["star", "moon"], ["bolt", "cross"], ["arrow"], ["diamond", "triangle"],
          ["heart", "star", "bolt"]]


def graphic(rng, k):
    ground = pick(rng, DARK + LIGHT)[0]
    inks = pick(rng, tuple(COLOURS), _i(rng, 1, 2), exclude=[ground])
    if k % 2 == 0:
        words = _WORDS[(k // 2) % len(_WORDS)]
        cols = _i(rng, 2, 5)
        rows = _i(rng, 4, 12)
        size = round(min(0.85 / (cols * 0.62 * max(map(len, words))), 0.7 / rows), 3)
        p = {"words": words, "rows": rows, "cols": cols, "size": size,
             "angle": float(rng.choice([0.0, 0.0, -30.0, 45.0, 90.0]))}
    else:
        icons = _ICONS[(k // 2) % len(_ICONS)]
        n = _i(rng, 4, 12)
        p = {"icons": icons, "rows": n, "cols": n, "size": round(0.7 / n, 3), "jitter": _r(rng, 0, 30)}
    p.update({"ground": ground, "inks": inks})
    return p, round(_r(rng, 15, 40), 0)


# family -> (quota, candidate drawer)
QUOTAS = {
    "solid": (32, solid), "stripes": (26, stripes), "plaid": (16, plaid), "gingham": (12, gingham),
    "houndstooth": (10, houndstooth), "checks": (14, checks), "twill": (16, twill), "dots": (14, dots),
    "floral": (14, floral), "paisley": (10, paisley), "geometric": (16, geometric), "camo": (10, camo),
    "animal": (14, animal), "knit": (12, knit), "melange": (10, melange), "graphic": (14, graphic),
}


def build_catalogue(progress: bool = True, max_tries: int = 4) -> list[dict]:
    """Manifest entries (without sha256) for the procedural catalogue."""
    entries: list[dict] = []
    sigs: list[np.ndarray] = []
    bar = tqdm(total=sum(q for q, _ in QUOTAS.values()), desc="catalogue", disable=not progress)
    for fi, (fam, (quota, draw)) in enumerate(QUOTAS.items()):
        rng = np.random.default_rng([CATALOGUE_SEED, fi])
        accepted, k = 0, 0
        while accepted < quota:
            if k >= quota * max_tries:
                raise RuntimeError(f"catalogue: only {accepted}/{quota} distinct {fam} textures "
                                   f"after {k} candidates")
            params, repeat = draw(rng, k)
            seed = int(rng.integers(0, 2 ** 31))
            k += 1
            registry.validate_params(fam, params)
            sig = metrics.signature(registry.render(fam, params, seed, PREVIEW_SIZE))
            if sigs:
                if metrics.distances_to(sig, np.stack(sigs)).min() < MARGIN * metrics.NEAR_IDENTICAL:
                    continue
            sigs.append(sig)
            entries.append({"id": f"{fam}-{accepted:03d}", "family": fam, "source": "procedural",
                            "seed": seed, "params": params, "repeat_cm": float(repeat),
                            "colour_space": "sRGB", "single_colour": fam == "solid", "licence": LICENCE})
            accepted += 1
            bar.update(1)
    bar.close()
    return entries
