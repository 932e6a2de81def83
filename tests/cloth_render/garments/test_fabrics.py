import pytest

from cloth_render.configio import ManifestError
from cloth_render.garments.fabrics import load_fabrics


def test_presets_map_to_blender_settings_with_resolution_independent_weight():
    fab = load_fabrics()
    assert {"cotton_jersey", "denim", "silk", "wool_knit", "wool_suiting"} <= set(fab)
    d = fab["denim"]
    coarse = d.cloth_settings(area_m2=1.0, n_vertices=1000)
    fine = d.cloth_settings(area_m2=1.0, n_vertices=4000)
    # the garment's total mass is the same at any resolution
    assert coarse["mass"] * 1000 == pytest.approx(fine["mass"] * 4000)
    assert coarse["mass"] == pytest.approx(d.mass_scale * 0.380 / 1000)
    assert coarse["tension_stiffness"] == d.tension == 40 and coarse["bending_stiffness"] == d.bending == 0.4
    assert fab["silk"].bending < fab["cotton_jersey"].bending < fab["denim"].bending


def test_bad_fabric_file_names_file_and_key(tmp_path):
    p = tmp_path / "fabrics.yaml"
    p.write_text("fabrics:\n  felt: {gsm: 300, tension: 10}\n")
    with pytest.raises(ManifestError, match=r"fabrics.yaml: fabrics.felt.compression must be a number"):
        load_fabrics(p)
    p.write_text("fabrics:\n  felt: {gsm: 300, tensoin: 10}\n")
    with pytest.raises(ManifestError, match=r"fabrics.felt: unknown key\(s\) \['tensoin'\]"):
        load_fabrics(p)
