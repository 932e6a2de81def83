import json

from cloth_render import config
from cloth_render.sample.spec import SampleSpec, draw_sample, group_of


def test_same_seed_and_index_give_the_same_spec(smoke_setup):
    cfg, libs = smoke_setup
    a = draw_sample(cfg, libs, cfg.content_hash(), 5, _groups(cfg, libs, 5))
    b = draw_sample(cfg, libs, cfg.content_hash(), 5, _groups(cfg, libs, 5))
    assert a.to_dict() == b.to_dict()
    assert SampleSpec.from_dict(json.loads(json.dumps(a.to_dict()))).to_dict() == a.to_dict()


def _groups(cfg, libs, index):
    from cloth_render.sample.spec import draw_drape

    return tuple(1 for _ in draw_drape(cfg, libs, group_of(cfg, index)).outfit.garments)


def test_indices_of_one_group_share_the_drape_and_differ_in_the_variant(smoke_setup):
    cfg, libs = smoke_setup
    r = cfg.run.renders_per_drape
    a = draw_sample(cfg, libs, "run", 0, _groups(cfg, libs, 0))
    b = draw_sample(cfg, libs, "run", r - 1, _groups(cfg, libs, r - 1))
    c = draw_sample(cfg, libs, "run", r, _groups(cfg, libs, r))
    assert a.drape == b.drape and a.drape != c.drape
    assert a.variant.lighting != b.variant.lighting and a.variant.camera != b.variant.camera
    assert a.key != b.key and a.key.startswith("run-")


def test_another_run_seed_changes_everything(smoke_setup):
    cfg, libs = smoke_setup
    other = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"run.seed": cfg.run.seed + 1})
    a = draw_sample(cfg, libs, "r", 3, _groups(cfg, libs, 3))
    b = draw_sample(other, libs, "r", 3, _groups(other, libs, 3))
    assert a.drape.body != b.drape.body and a.variant.lighting != b.variant.lighting


def test_a_shared_drape_seed_draws_the_same_drapes_under_new_textures_lights_and_cameras(smoke_setup):
    cfg, libs = smoke_setup
    first = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"run.drape_seed": 77})
    second = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"run.seed": cfg.run.seed + 1,
                                                                         "run.drape_seed": 77})
    a = draw_sample(first, libs, "r", 3, _groups(first, libs, 3))
    b = draw_sample(second, libs, "r", 3, _groups(second, libs, 3))
    assert a.drape == b.drape                         # same body, pose, outfit and sim seed: one drape key
    assert a.variant.lighting != b.variant.lighting and a.variant.camera != b.variant.camera
    plain = draw_sample(cfg, libs, "r", 3, _groups(cfg, libs, 3))
    assert plain.drape.body != a.drape.body           # drape_seed is used, not ignored


def test_a_retry_attempt_redraws_only_its_part(smoke_setup):
    cfg, libs = smoke_setup
    g = _groups(cfg, libs, 2)
    base = draw_sample(cfg, libs, "r", 2, g)
    again = draw_sample(cfg, libs, "r", 2, g, variant_attempt=1)
    assert again.drape == base.drape and again.variant != base.variant and again.variant.attempt == 1


def test_textures_follow_the_single_colour_fraction(smoke_setup):
    cfg, libs = smoke_setup
    solid = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"textures.single_colour_fraction": 1.0})
    s = draw_sample(solid, libs, "r", 0, _groups(solid, libs, 0))
    for garment in s.variant.textures:
        for choice in garment:
            assert libs.textures.by_id(choice.texture_id).single_colour


def test_thread_follows_the_stitching_probability_and_never_shifts_other_draws(smoke_setup):
    cfg, libs = smoke_setup
    g = _groups(cfg, libs, 0)
    none = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"stitching.probability": 0.0})
    every = config.load(config.PROJECT_ROOT / "pipelines/smoke.yaml", {"stitching.probability": 1.0,
                                                                     "stitching.contrast_fraction": 0.0})
    a, b = draw_sample(none, libs, "r", 0, g), draw_sample(every, libs, "r", 0, g)
    assert len(a.variant.stitches) == len(g) and all(s is None for s in a.variant.stitches)
    assert all(s is not None and s.colour is None and 0.5 <= s.tone <= 0.85 for s in b.variant.stitches)
    for s in b.variant.stitches:
        assert 0.0008 <= s.width_m <= 0.0015 and 0.002 <= s.seam_offset_m <= 0.007
    assert a.variant.textures == b.variant.textures and a.variant.lighting == b.variant.lighting
    assert a.variant.camera == b.variant.camera
    # the JSON round trip keeps the thread; a sample JSON written before stitching loads without it
    d = json.loads(json.dumps(b.to_dict()))
    assert SampleSpec.from_dict(d).variant.stitches == b.variant.stitches
    del d["variant"]["stitches"]
    assert SampleSpec.from_dict(d).variant.stitches == ()


def test_drapes_carry_accessories_and_heels_raise_the_pose(smoke_setup):
    from dataclasses import replace

    from cloth_render.accessories.shoes import SHOE_TYPES
    from cloth_render.sample.spec import DrapeSpec, draw_drape

    cfg, libs = smoke_setup
    no_shoes = replace(cfg, accessories=replace(cfg.accessories, shoes=False))
    heeled = flat = 0
    for g in range(40):
        d = draw_drape(cfg, libs, g)
        assert d.accessories is not None and d.accessories.hair_style and d.accessories.shoes
        assert DrapeSpec.from_dict(json.loads(json.dumps(d.to_dict()))) == d
        bare = draw_drape(no_shoes, libs, g)
        # switching shoes off changes nothing but the shoes and (for heels) the feet
        assert (bare.body, bare.outfit, bare.accessories.hair_style) == (d.body, d.outfit, d.accessories.hair_style)
        changed = {b for b in set(d.pose.rotations_deg) | set(bare.pose.rotations_deg)
                   if d.pose.rotations_deg.get(b) != bare.pose.rotations_deg.get(b)}
        if SHOE_TYPES[d.accessories.shoes].heel_m:
            heeled += 1
            assert {"foot.L", "foot.R"} <= changed and all(b.split(".")[0] in ("foot",) or "toe" in b
                                                           for b in changed), changed
            assert d.pose.rotations_deg["foot.L"][0] > bare.pose.rotations_deg.get("foot.L", (0, 0, 0))[0]
        else:
            flat += 1
            assert not changed
    assert heeled and flat


def test_a_drawn_scarf_is_the_outfits_outermost_garment_and_nothing_else_moves(smoke_setup):
    from dataclasses import replace

    from cloth_render.garments.catalogue import Catalogue
    from cloth_render.sample.spec import DrapeSpec, draw_drape

    cfg, libs = smoke_setup
    off = replace(cfg, accessories=replace(cfg.accessories, scarves=False))
    always = replace(cfg, accessories=replace(cfg.accessories, scarf_odds=1.0))
    drawn = 0
    for g in range(40):
        d, bare, scarfed = draw_drape(cfg, libs, g), draw_drape(off, libs, g), draw_drape(always, libs, g)
        assert not bare.accessories.scarf and all(x.garment_type != "scarf" for x in bare.outfit.garments)
        assert scarfed.accessories.scarf
        *under, scarf = scarfed.outfit.garments
        # on top of the very outfit drawn without it, one layer further out; body and pose kept
        assert tuple(under) == bare.outfit.garments and scarf.garment_type == "scarf"
        assert scarf.layer == len(under) and (scarfed.body, scarfed.pose) == (bare.body, bare.pose)
        assert DrapeSpec.from_dict(json.loads(json.dumps(scarfed.to_dict()))) == scarfed
        drawn += d.accessories.scarf
        assert d.outfit == (scarfed.outfit if d.accessories.scarf else bare.outfit)
    assert drawn < 40   # at the measured odds (9.8 %), not on everyone
    # a catalogue without scarves (a run restricted to other types) draws none, and says so
    plain = Catalogue(tuple(m for m in libs.garments.models if m.role != "scarf"), libs.garments.fabrics)
    d = draw_drape(always, replace(libs, garments=plain), 0)
    assert not d.accessories.scarf and all(x.garment_type != "scarf" for x in d.outfit.garments)
