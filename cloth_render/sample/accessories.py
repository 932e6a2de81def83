"""AccessorySpec: what one drape wears besides its garments, as plain data from a seed.

Every drape gets hair (a style and an albedo) and shoes (a type); a bag, a hat and a scarf
each come with the odds measured on CCP training photos (odds.yaml), unless the config
section (config.AccessorySection) switches an item off or overrides its odds. A bun does not
fit under a hat: a hat is drawn only over other styles, with its odds raised so the share of
drapes with a hat stays the measured one. Each choice has its own seeded stream
(sample/seeding.py), so switching an item off never changes the others.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from cloth_render.accessories.colours import draw_hair_colour
from cloth_render.accessories.hair import STYLES
from cloth_render.accessories.odds import Odds
from cloth_render.accessories.shoes import SHOE_TYPES
from cloth_render.config import AccessorySection
from cloth_render.sample import seeding

BAG_KINDS = ("tote", "shoulder_bag", "backpack", "clutch")
HAT_KINDS = ("beanie", "cap", "brimmed_hat")
SIDES = ("L", "R")


@dataclass(frozen=True)
class AccessorySpec:
    seed: int
    hair_style: str | None
    hair_colour: str                        # "natural", "grey" or a dyed name
    hair_albedo: tuple[float, float, float]
    shoes: str | None
    bag: str | None = None
    bag_side: str = "L"                     # the shoulder or hand that carries it
    hat: str | None = None
    scarf: bool = False

    def __post_init__(self):
        checks = ((self.hair_style, STYLES), (self.shoes, SHOE_TYPES), (self.bag, BAG_KINDS), (self.hat, HAT_KINDS))
        for value, known in checks:
            if value is not None and value not in known:
                raise ValueError(f"accessory {value!r} is not one of {sorted(known)}")
        if self.bag_side not in SIDES:
            raise ValueError(f"bag_side must be one of {SIDES}, got {self.bag_side!r}")

    def to_dict(self) -> dict[str, Any]:
        return {"seed": self.seed, "hair_style": self.hair_style, "hair_colour": self.hair_colour,
                "hair_albedo": list(self.hair_albedo), "shoes": self.shoes, "bag": self.bag,
                "bag_side": self.bag_side, "hat": self.hat, "scarf": self.scarf}

    @staticmethod
    def from_dict(d: dict) -> "AccessorySpec":
        return AccessorySpec(int(d["seed"]), d["hair_style"], str(d["hair_colour"]),
                             tuple(float(c) for c in d["hair_albedo"]), d["shoes"], d.get("bag"),
                             str(d.get("bag_side", "L")), d.get("hat"), bool(d.get("scarf", False)))


def _odds(override: float | None, measured: float) -> float:
    return measured if override is None else override


def draw_accessories(seed: int, odds: Odds, cfg: AccessorySection) -> AccessorySpec:
    """The accessories of the drape with this seed (sample/spec.py's drape seed)."""
    g = lambda name: seeding.rng(seed, "accessories", name)   # noqa: E731  one stream per choice
    styles = sorted(STYLES)
    style = styles[int(g("hair").integers(len(styles)))] if cfg.hair else None
    colour, albedo = draw_hair_colour(g("hair_colour"))
    shoes = None
    if cfg.shoes:
        kinds = sorted(odds.shoe_kinds)
        w = np.array([odds.shoe_kinds[k] for k in kinds])
        shoes = kinds[int(g("shoes").choice(len(kinds), p=w / w.sum()))]
    bag, side = None, SIDES[int(g("bag_side").integers(2))]
    if cfg.bags and g("bag").random() < _odds(cfg.bag_odds, odds.bag):
        bag = BAG_KINDS[int(g("bag_kind").integers(len(BAG_KINDS)))]
    hat = None
    p_hat = _odds(cfg.hat_odds, odds.hat)
    p_bun = 1.0 / len(styles) if cfg.hair else 0.0
    if cfg.hats and style != "bun" and g("hat").random() < min(1.0, p_hat / (1.0 - p_bun)):
        hat = HAT_KINDS[int(g("hat_kind").integers(len(HAT_KINDS)))]
    scarf = bool(cfg.scarves and g("scarf").random() < _odds(cfg.scarf_odds, odds.scarf))
    return AccessorySpec(int(seed), style, colour, albedo, shoes, bag, side, hat, scarf)
