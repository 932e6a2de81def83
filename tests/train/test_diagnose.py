"""train.diagnose: the routing table per method and size, on a small annotated folder."""

import json

import cv2
import numpy as np
import pytest

from tests.helpers.intrinsic_scene import scene
from train import diagnose
from train import evaluate as evaluate_cli
from train.evaluation import annotations as an
from train.evaluation import autoannotate as aa
from train.evaluation import routing


@pytest.fixture
def folder(tmp_path):
    d = tmp_path / "real"
    d.mkdir()
    image, albedo, shading, alpha = scene(64, 64)
    cv2.imwrite(str(d / "a01.png"), cv2.cvtColor(an.linear_to_srgb8(image), cv2.COLOR_RGB2BGR))
    a = an.to_dict(aa.annotate(image, albedo, shading, alpha).annotation)
    a["source"] = "human"
    (d / "a01.json").write_text(json.dumps(a))
    return d


def rows_of(path):
    return {(r["method"], r["size"]): r for r in json.loads(path.read_text())}


def test_a_resized_photo_loses_a_faint_edge_that_full_size_keeps():
    image = np.full((64, 64, 3), 0.5, np.float32)
    image[:, 32:] *= 0.85                                  # a soft shading step, 15 % darker
    e_s = np.zeros((64, 64), bool)
    e_s[8:56, 32] = True
    m = an.EvalMasks((), np.zeros((64, 64), np.int32), e_s, np.zeros_like(e_s), e_s)
    photo = diagnose.ResizedPhoto()
    kept = routing.route(*photo(image), m).fractions()["E_S"]
    photo.max_side = 16
    lost = routing.route(*photo(image), m).fractions()["E_S"]
    assert kept["both"] == 1.0 and lost["neither"] == 1.0


def test_rows_per_method_and_size(folder, tmp_path, capsys):
    out = tmp_path / "diag.json"
    assert diagnose.main(["--data", str(folder), "--method", "photo", "--method", "image-as-R",
                          "--sizes", "16,full", "--out", str(out)]) == 0
    rows = rows_of(out)
    assert set(rows) == {("photo (resized)", "16"), ("photo (resized)", "full"), ("image-as-R", "full")}
    assert rows[("photo (resized)", "full")]["cells"]["E_R"]["both"] > 0.9   # R = S = the photo
    # image-as-R puts every edge in R and none in S
    cells = rows[("image-as-R", "full")]["cells"]
    assert cells["E_R"]["S_only"] == cells["E_R"]["both"] == 0.0 and cells["E_R"]["R_only"] > 0.9
    assert "| photo (resized) | 16 |" in capsys.readouterr().out


def test_its_metric_rows_are_train_evaluates(folder, tmp_path, capsys):
    diag, ev = tmp_path / "diag.json", tmp_path / "ev.json"
    assert diagnose.main(["--data", str(folder), "--method", "image-as-R", "--out", str(diag)]) == 0
    assert evaluate_cli.main(["--method", "image-as-R", "--data", str(folder), "--out", str(ev)]) == 0
    mine = rows_of(diag)[("image-as-R", "full")]["summary"]
    theirs = json.loads(ev.read_text())["methods"][0]["summary"]
    for k in ("F_R", "F_S", "Acc_R^ER", "Acc_S^ES"):
        assert mine[k] == pytest.approx(theirs[k])


def test_a_bad_size_is_one_error_naming_the_flag(folder, tmp_path, capsys):
    assert diagnose.main(["--data", str(folder), "--method", "photo", "--sizes", "256,huge",
                          "--out", str(tmp_path / "d.json")]) == 2
    err = capsys.readouterr().err
    assert "--sizes" in err and "'huge'" in err and not (tmp_path / "d.json").exists()
