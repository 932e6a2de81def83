"""`python -m cloth_render.pipeline.rates`: `garments rates` on draws dressed as the generator dresses them.

`garments rates` drapes outfits on library poses. The generator also gives every drape an
AccessorySpec (cloth_render/sample/accessories.py): heeled shoes stand the pose heel-up and
a scarf joins the outfit as its outermost cloth. This drapes the same plan (same models,
bodies and poses, the same options) with each draw's accessories applied, so its table is
what the generator's drapes pass. Each draw's accessories come from its own seed, so the
plan's other draws do not move. `--config` is required: its `accessories` section and odds
are the ones applied, e.g. `--set accessories.scarf_odds=1` puts a scarf on every draw.
(The garments package cannot do this itself: accessories and sampling import it.)

    python -m cloth_render.pipeline.rates --outfits 48 --config pipelines/clointrinsics.yaml --out rates.json
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace

from cloth_render import config
from cloth_render.accessories.odds import load_odds
from cloth_render.accessories.place import with_heels
from cloth_render.garments.__main__ import add_rates_args, cmd_rates
from cloth_render.garments.catalogue import GARMENTS_YAML, with_scarf
from cloth_render.garments.fabrics import FABRICS_YAML
from cloth_render.garments.rates import Draw
from cloth_render.sample import seeding
from cloth_render.sample.accessories import draw_accessories


def dress(draws: list[Draw], cat, cfg: config.RunConfig, seed: int) -> list[Draw]:
    """Each draw with its accessories: the heel-up pose of heeled shoes, and a scarf when drawn."""
    odds = load_odds(cfg.resolve(cfg.accessories.odds))
    out = []
    for i, d in enumerate(draws):
        acc_seed = seeding.derive_seed(seed, "rates", i)
        acc = draw_accessories(acc_seed, odds, cfg.accessories)
        pose = with_heels(d.pose, d.body, acc.shoes) if acc.shoes is not None else d.pose
        outfit = with_scarf(d.outfit, seeding.rng(acc_seed, "scarf_model"), cat) if acc.scarf else d.outfit
        name = "+".join(g.garment_type for g in outfit.garments)
        out.append(replace(d, name=name, outfit=outfit, pose=pose))
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m cloth_render.pipeline.rates", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--manifest", default=str(GARMENTS_YAML), help="garment manifest (default: %(default)s)")
    p.add_argument("--fabrics", default=str(FABRICS_YAML), help="fabric presets (default: %(default)s)")
    add_rates_args(p)
    a = p.parse_args(argv)
    if not a.config:
        p.error("--config is required: its accessories section is what dresses the draws")
    cfg = config.load(a.config, a.set)
    return cmd_rates(a, dress=lambda draws, cat: dress(draws, cat, cfg, a.seed))


if __name__ == "__main__":
    sys.exit(main())
