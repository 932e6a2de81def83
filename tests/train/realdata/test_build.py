import json

import numpy as np
import pytest
from PIL import Image

from tests.helpers.realdata_fixture import (
    DRESS,
    MIN_AREA,
    SKIRT,
    H,
    W,
    band_0002,
    photos,
    write_ccp,
    write_generic,
)
from train.evaluation import annotations
from train.realdata.__main__ import main
from train.realdata.build import BuildParams, build
from train.realdata.items import ItemParams
from train.realdata.labels import Label
from train.realdata.parsing import RealDataError

PARAMS = BuildParams(items=ItemParams(min_area=MIN_AREA))


def srgb_decode(v):
    v = v / 255.0
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("rd")
    src = write_ccp(root / "ccp")
    manifest = build(f"ccp:{src}", root / "out", params=PARAMS, progress=False)
    return root / "out", manifest


def test_layout_and_item_sets(built):
    out, m = built
    names = lambda d: sorted(p.name for p in (out / d).iterdir())
    assert names("I_real") == ["0001_skirt_1.mask.png", "0001_skirt_1.png", "0001_t-shirt_0.mask.png",
                               "0001_t-shirt_0.png", "0002_bag_0.mask.png", "0002_bag_0.png",
                               "0002_dress_0.mask.png", "0002_dress_0.png", "manifest.json"]
    assert names("S_real") == ["0001_skirt_1.mask.png", "0001_skirt_1.png", "0002_dress_0.mask.png",
                               "0002_dress_0.png", "manifest.json"]
    assert names("annotated") == ["0001.json", "0001.png", "0002.json", "0002.png"]
    c = m["counts"]
    assert (c["photos"], c["items"], c["single_colour"], c["dropped_small"], c["dropped_fragments"]) == (2, 4, 2, 2, 0)
    assert c["by_group"] == {"bag": {"items": 1, "single_colour": 0}, "dress": {"items": 1, "single_colour": 1},
                             "skirt": {"items": 1, "single_colour": 1},
                             "upper-clothes": {"items": 1, "single_colour": 0}}
    assert (c["annotated_photos"], c["annotated_regions"]) == (2, 2)
    on_disk = json.loads((out / "manifest.json").read_text())
    assert on_disk["counts"] == c and len(on_disk["items"]) == 4


def test_crop_and_mask_files(built):
    out, _ = built
    img = photos()["0001"][0]
    crop = np.asarray(Image.open(out / "I_real" / "0001_skirt_1.png"))
    mask = np.asarray(Image.open(out / "I_real" / "0001_skirt_1.mask.png"))
    expected = np.zeros((38, 38, 3), np.uint8)
    expected[4:34, 4:34] = img[SKIRT]
    np.testing.assert_array_equal(crop, expected)
    assert mask.dtype == np.uint8 and set(np.unique(mask)) == {0, 255}
    np.testing.assert_array_equal(mask == 255, np.pad(np.ones((30, 30), bool), 4))


def test_shading_is_16_bit_linear_luminance(built):
    out, _ = built
    img = photos()["0002"][0]
    with Image.open(out / "S_real" / "0002_dress_0.png") as im:
        assert im.mode == "I;16"
        grey = np.asarray(im)
    lin = srgb_decode(img[DRESS].astype(np.float64))
    y = lin @ np.array([0.2126, 0.7152, 0.0722])
    expected = np.zeros((68, 38), np.uint16)      # dress 60 x 30 plus the 4 px margin
    expected[4:64, 4:34] = np.round(y * 65535)
    np.testing.assert_array_equal(grey, expected)
    record = next(r for r in built[1]["items"] if r["id"] == "0002_dress_0")
    assert record["mean_linear_luminance"] == pytest.approx(y.mean(), abs=1e-5)
    manifest = json.loads((out / "S_real" / "manifest.json").read_text())
    assert manifest["colour_space"] == "linear"
    assert [i["id"] for i in manifest["items"]] == ["0001_skirt_1", "0002_dress_0"]


def test_annotation_json_loads_with_the_metric_loader(built):
    out, _ = built
    ann = annotations.load(out / "annotated" / "0002.json")
    assert ann.source == "auto-parsing" and ann.image == "0002.png" and (ann.height, ann.width) == (H, W)
    region = np.zeros((H, W), bool)
    region[13:67, 8:32] = True                # dress rows 10..69, cols 5..34 eroded by 3
    assert len(ann.regions) == 1
    np.testing.assert_array_equal(annotations.region_mask(ann.regions[0], H, W), region)
    np.testing.assert_array_equal(annotations.rle_decode(ann.reflectance_edge_mask_rle), band_0002())
    img = np.asarray(Image.open(out / "annotated" / "0002.png"))
    np.testing.assert_array_equal(img, photos()["0002"][0])


def test_folders_read_with_the_trainers_folder_set(built):
    from train.data.real_sets import FolderSet, textured_subset
    out, _ = built
    shading, images = FolderSet(out / "S_real"), FolderSet(out / "I_real")
    assert shading.linear and not images.linear
    assert textured_subset(images, shading).ids == ["0001_t-shirt_0", "0002_bag_0"]
    rgb, m = shading.read(shading.ids.index("0002_dress_0"))
    y = srgb_decode(np.array(photos()["0002"][0][20, 20], np.float64)) @ np.array([0.2126, 0.7152, 0.0722])
    assert rgb[14, 19, 0] == pytest.approx(round(y * 65535) / 65535, abs=1e-6) and m[14, 19] == 1


def test_generic_layout_builds_the_same_items(tmp_path, built):
    _, ccp = built
    src = write_generic(tmp_path / "gen")
    gen = build(f"generic:{src}", tmp_path / "out", params=PARAMS, progress=False)
    assert gen["items"] == ccp["items"] and gen["counts"] == ccp["counts"]


def test_labels_override_the_classifier_and_are_measured(tmp_path):
    src = write_ccp(tmp_path / "ccp")
    labels = {"0001_t-shirt_0": Label(True, {"split": "test"}), "0002_dress_0": Label(True, {"split": "test"}),
              "0009_hat_0": Label(False)}
    m = build(f"ccp:{src}", tmp_path / "out", labels, PARAMS, progress=False)
    top = next(r for r in m["items"] if r["id"] == "0001_t-shirt_0")
    assert (top["classifier"], top["override"], top["label"]) == ("textured", "single_colour", "single_colour")
    assert (tmp_path / "out" / "S_real" / "0001_t-shirt_0.png").exists()
    assert m["counts"]["overrides_used"] == 2 and m["counts"]["overrides_unmatched"] == 0  # photo 0009 not in source
    vs = m["classifier_vs_labels"]["test"]
    assert (vs["n"], vs["true_pos"], vs["false_pos"], vs["false_neg"]) == (2, 1, 0, 1)


def test_an_existing_build_is_not_overwritten_without_force(tmp_path):
    src = write_ccp(tmp_path / "ccp")
    build(f"ccp:{src}", tmp_path / "out", params=PARAMS, progress=False)
    with pytest.raises(RealDataError, match="--force"):
        build(f"ccp:{src}", tmp_path / "out", params=PARAMS, progress=False)
    build(f"ccp:{src}", tmp_path / "out", params=PARAMS, progress=False, force=True)


def test_cli_builds_and_reports_errors_in_one_line(tmp_path, capsys):
    src = write_ccp(tmp_path / "ccp")
    assert main(["build", "--source", f"ccp:{src}", "--out", str(tmp_path / "o"), "--min-area", "200"]) == 0
    assert json.loads(capsys.readouterr().out)["counts"]["single_colour"] == 2
    assert main(["build", "--source", f"atr:{src}", "--out", str(tmp_path / "o2")]) == 2
    assert "unknown layout 'atr'" in capsys.readouterr().err


def test_photo_range_builds_a_photo_level_split(tmp_path, capsys):
    src = write_ccp(tmp_path / "ccp")
    first = build(f"ccp:{src}", tmp_path / "a", params=PARAMS, progress=False, photos=("0001", "0001"))
    second = build(f"ccp:{src}", tmp_path / "b", params=PARAMS, progress=False, photos=("0002", "0009"))
    assert first["source"]["photos"] == {"first": "0001", "last": "0001", "n": 1}
    assert {r["id"].split("_")[0] for r in first["items"]} == {"0001"}
    assert {r["id"].split("_")[0] for r in second["items"]} == {"0002"}
    assert not {p.stem for p in (tmp_path / "a/annotated").glob("*.json")} & {
        p.stem for p in (tmp_path / "b/annotated").glob("*.json")}
    for bad, why in (("0001", "FIRST-LAST"), ("0009-0001", "FIRST-LAST"), ("0100-0200", "no photo")):
        assert main(["build", "--source", f"ccp:{src}", "--out", str(tmp_path / "c"), "--photos", bad]) == 2
        assert why in capsys.readouterr().err
