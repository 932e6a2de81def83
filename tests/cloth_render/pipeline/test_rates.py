"""`python -m cloth_render.pipeline.rates`: the rates plan dressed as the generator dresses it."""

from dataclasses import replace

from cloth_render import config
from cloth_render.garments import rates
from cloth_render.garments.catalogue import load_catalogue
from cloth_render.pipeline.rates import dress


def test_dressing_keeps_the_draws_and_adds_heel_poses_and_scarves_only():
    cat = load_catalogue()
    draws = rates.plan(cat, [], 0, 8, seed=5)
    cfg = config.load(config.PROJECT_ROOT / "pipelines/clointrinsics.yaml")
    scarves = replace(cfg, accessories=replace(cfg.accessories, scarf_odds=1.0))
    dressed = dress(draws, cat, scarves, seed=5)
    assert dress(draws, cat, scarves, seed=5) == dressed            # seeded per draw
    heeled = 0
    for d, x in zip(draws, dressed):
        assert (x.body, x.seed) == (d.body, d.seed)
        *under, scarf = x.outfit.garments
        assert tuple(under) == d.outfit.garments and scarf.garment_type == "scarf"
        assert x.name == d.name + "+scarf"
        if x.pose != d.pose:
            heeled += 1
            assert x.pose.rotations_deg["foot.L"][0] > d.pose.rotations_deg.get("foot.L", (0, 0, 0))[0]
    assert 0 < heeled < len(draws)     # heels (26 % of shoes) stand some draws heel-up, not all
    bare = replace(cfg, accessories=replace(cfg.accessories, shoes=False, scarves=False))
    assert dress(draws, cat, bare, seed=5) == draws
