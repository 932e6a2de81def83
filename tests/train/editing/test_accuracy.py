"""The edits against the renderer's ground truth (tiny Cycles renders of the reference scene).

Measured at 64 px / 16 spp on 2 cores (figures at 128 px / 48 spp: docs/apply.md): ground-truth
recolour 32.0 dB on the garment (34.9 dB without its 1-px rim), hue shift 22.4 dB; SH fit of the
true shading with true normals 0.116 (light A) and 0.234 (light B, one hard side light) relative
error; normals from shading 27.7° mean (silhouette prior 32.5°), re-shading error under B 0.37 vs
0.48 (prior), 0.69 (flat normals) and 0.70 (shading left unchanged). The bounds leave room for
Monte Carlo noise and another Blender build.
"""

import json

import pytest

pytest.importorskip("bpy")

from cloth_render.dataset.passes import Pass
from tests.helpers import realdata_fixture as rf
from train import apply
from train.editing import accuracy, reference_scene

pytestmark = pytest.mark.blender


@pytest.fixture(scope="module")
def renders(tmp_path_factory):
    return reference_scene.render_all(tmp_path_factory.mktemp("ref"), resolution=64, samples=16)


def test_the_reference_scene_has_a_garment_skin_and_an_exact_decomposition(renders):
    p = renders.photo
    assert set(p[Pass.SEGMENTATION].ravel()) == {0, 1, 2}
    g = p[Pass.SEGMENTATION] == 2
    assert g.sum() > 900
    rel = abs(p[Pass.ALBEDO] * p[Pass.SHADING] - p[Pass.IMAGE])[g].max() / p[Pass.IMAGE][g].max()
    assert rel < 1e-3
    assert p[Pass.IMAGE].max() < 1.0          # PSNR in sRGB sees no clipping


def test_recolour_with_the_true_decomposition_matches_a_re_render(renders):
    numbers, _ = accuracy.recolour_results(renders)
    gt, naive = numbers["ground truth"], numbers["hue shift"]
    assert gt["psnr_garment_db"] >= 30.0
    assert gt["psnr_garment_db"] >= naive["psnr_garment_db"] + 3.0
    assert gt["psnr_inner_db"] >= gt["psnr_garment_db"]
    # the shading really changes with the colour (interreflection), more than noise alone
    assert numbers["shading_change_recoloured_blurred"] > 1.5 * numbers["shading_change_reseeded_blurred"]


def test_sh_fit_and_normals_from_shading_against_a_render_under_the_new_light(renders):
    numbers, _ = accuracy.relight_results(renders)
    assert numbers["sh_fit_relative_error"]["A"] < 0.15
    assert numbers["sh_fit_relative_error"]["B"] < 0.30
    n = numbers["normals"]
    assert n["estimated"]["mean_angle_deg"] < n["silhouette prior"]["mean_angle_deg"]
    est = n["estimated"]["reshading_relative_error_vs_B"]
    assert est < 0.85 * n["silhouette prior"]["reshading_relative_error_vs_B"]
    assert est < 0.65 * numbers["unchanged_shading_vs_B"]
    assert n["true"]["reshading_relative_error_vs_B"] == numbers["sh_fit_relative_error"]["B"]


def test_figures_command_writes_the_docs_figures(tmp_path, capsys):
    root = rf.write_ccp(tmp_path / "ccp")
    out = tmp_path / "figs"
    rc = apply.main(["figures", "--method", "retinex", "--ccp", str(root), "--photos", "0001:skirt,0002:dress",
                     "--resolution", "48", "--samples", "4", "--out", str(out)])
    assert rc == 0, capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["ccp_recolour.png", "ccp_relight.png", "reference.png",
                                                    "results.json"]
    res = json.loads((out / "results.json").read_text())
    assert res["method"] == "retinex" and set(res["ccp"]) == {"0001", "0002"}
    assert {"ground truth", "hue shift", "retinex"} <= set(res["reference"]["recolour"])
