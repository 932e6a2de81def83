import numpy as np
import pytest
import yaml

from cloth_render.configio import ManifestError
from cloth_render.garments.catalogue import GARMENTS_YAML, draw_outfit, load_catalogue
from cloth_render.garments.spec import OutfitSpec
from cloth_render.garments.templates import TEMPLATES


def test_shipped_manifest_has_12_models_of_every_template_within_their_ranges():
    cat = load_catalogue()
    counts = {t: sum(m.garment_type == t for m in cat.models) for t in TEMPLATES}
    assert min(counts.values()) >= 12, counts
    # the wardrobe of the real photos (issue 18): coats, blazers, jeans, long dresses ...
    assert set(cat.types) >= {"coat", "blazer", "cardigan", "tank", "jeans", "leggings", "maxi_skirt",
                              "long_dress"}
    for m in cat.models:
        for k, v in m.params.items():
            lo, hi = TEMPLATES[m.garment_type].PARAM_RANGES[k]
            assert lo <= v <= hi
    assert len({(m.garment_type, tuple(sorted(m.params.items()))) for m in cat.models}) == len(cat.models)


def test_outfits_are_a_dress_or_top_over_bottom_with_an_optional_outer_layer():
    cat = load_catalogue()
    rng = np.random.default_rng(0)
    kinds = set()
    for _ in range(200):
        o = draw_outfit(rng, cat)
        roles = [cat.get(g.model_id).role for g in o.garments]
        assert [g.layer for g in o.garments] == list(range(len(roles)))
        assert roles in (["dress"], ["dress", "outer"], ["bottom", "top"], ["bottom", "top", "outer"])
        kinds.add(tuple(roles))
        assert OutfitSpec.from_dict(o.to_dict()) == o
        assert all(g.fabric_params["gsm"] > 0 for g in o.garments)
    assert len(kinds) == 4
    # the same generator state gives the same outfit
    assert draw_outfit(np.random.default_rng(5), cat) == draw_outfit(np.random.default_rng(5), cat)


def test_type_filter_falls_back_to_single_garments():
    cat = load_catalogue(types=("skirt",))
    o = draw_outfit(np.random.default_rng(1), cat)
    assert [g.garment_type for g in o.garments] == ["skirt"]


def write(tmp_path, models, **extra):
    p = tmp_path / "garments.yaml"
    p.write_text(yaml.safe_dump({"models": models, **extra}))
    return p


GOOD = {"id": "s1", "type": "skirt", "fabric": "denim",
        "params": {"length": 0.5, "waist_ease_cm": 3, "hip_ease_cm": 8, "flare": 0.2, "drop_cm": 1}}


@pytest.mark.parametrize("change, key, why", [
    ({"type": "cape"}, r"models\[0\] \(s1\)\.type", "unknown garment type 'cape'"),
    ({"fabric": "tweed"}, r"models\[0\] \(s1\)\.fabric", "unknown fabric 'tweed'"),
    ({"params": {**GOOD["params"], "flare": 3.0}}, r"models\[0\] \(s1\)\.params\.flare", r"in \[0.0, 1.0\]"),
    ({"params": {"length": 0.5}}, r"models\[0\] \(s1\)\.params", "missing"),
    ({"colour": "red"}, r"models\[0\]", "unknown key"),
    ({"type": "external", "role": "top", "source": "nope.obj"}, r"models\[0\] \(s1\)\.source", "file not found"),
    ({"type": "external", "role": "top", "source": "../../escape.obj"}, r"models\[0\] \(s1\)\.source",
     "outside the asset root"),
    ({"type": "external", "role": "top", "source": "/etc/passwd"}, r"models\[0\] \(s1\)\.source",
     "outside the asset root"),
])
def test_bad_entries_name_the_file_and_key(tmp_path, change, key, why):
    path = write(tmp_path, [{**GOOD, **change}])
    with pytest.raises(ManifestError, match=rf"{tmp_path}.*garments.yaml: {key}: .*{why}"):
        load_catalogue(path)


def test_duplicate_ids_and_unknown_types_filter(tmp_path):
    with pytest.raises(ManifestError, match=r"models: duplicate ids \['s1'\]"):
        load_catalogue(write(tmp_path, [GOOD, GOOD]))
    with pytest.raises(ManifestError, match="types: unknown garment type"):
        load_catalogue(write(tmp_path, [GOOD]), types=("kilt",))
    assert GARMENTS_YAML.name == "garments.yaml"
