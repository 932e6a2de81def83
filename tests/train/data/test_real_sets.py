"""{I_real} / {S_real} folder sets: decoding, labels, errors, step-keyed batches."""

import json
from itertools import islice

import numpy as np
import pytest
import torch
from PIL import Image

from train.config import DataConfig
from train.data import real_sets
from train.data.loader import DataError


def _png(path, arr):
    Image.fromarray(arr).save(path)


@pytest.fixture
def real_dirs(tmp_path):
    """The layout train.realdata writes: I_real 8-bit sRGB, S_real 16-bit linear grey."""
    i_dir, s_dir = tmp_path / "I_real", tmp_path / "S_real"
    i_dir.mkdir()
    s_dir.mkdir()
    mask = np.zeros((10, 6), np.uint8)
    mask[2:8, 1:5] = 255
    for n, ident in enumerate(("a", "b", "c")):
        rgb = np.full((10, 6, 3), 128, np.uint8)
        rgb[..., n] = 200
        _png(i_dir / f"{ident}.png", rgb * (mask[..., None] > 0))
        _png(i_dir / f"{ident}.mask.png", mask)
    items = [{"id": "a", "label": "single_colour"}, {"id": "b", "label": "textured"},
             {"id": "c", "label": "textured"}]
    (i_dir / "manifest.json").write_text(json.dumps({"colour_space": "srgb", "items": items}))
    grey = np.where(mask > 0, 32768, 0).astype(np.uint16)
    Image.fromarray(grey).save(s_dir / "a.png")
    _png(s_dir / "a.mask.png", mask)
    (s_dir / "manifest.json").write_text(json.dumps({"colour_space": "linear", "items": items[:1]}))
    return i_dir, s_dir


def test_folder_sets_decode_srgb_and_16bit_linear(real_dirs):
    i_set, s_set = real_sets.FolderSet(real_dirs[0]), real_sets.FolderSet(real_dirs[1])
    assert i_set.ids == ["a", "b", "c"] and not i_set.linear and s_set.linear
    rgb, m = i_set.read(1)
    assert rgb.shape == (10, 6, 3) and m.sum() == 24
    srgb128 = ((128 / 255 + 0.055) / 1.055) ** 2.4      # IEC 61966-2-1 decoding
    np.testing.assert_allclose(rgb[4, 2], [srgb128, ((200 / 255 + 0.055) / 1.055) ** 2.4, srgb128], rtol=1e-5)
    assert (rgb[0] == 0).all()
    shade, _ = s_set.read(0)
    np.testing.assert_allclose(shade[4, 2], 32768 / 65535, rtol=1e-6)


def test_textured_subset_uses_labels_and_the_shading_set(real_dirs):
    i_set, s_set = real_sets.FolderSet(real_dirs[0]), real_sets.FolderSet(real_dirs[1])
    assert real_sets.textured_subset(i_set, s_set).ids == ["b", "c"]
    assert real_sets.textured_subset(i_set, None).ids == ["b", "c"]   # labels alone exclude "a"


def test_folder_errors_name_the_file(real_dirs):
    i_dir = real_dirs[0]
    (i_dir / "c.mask.png").unlink()
    with pytest.raises(DataError, match=r"c\.mask\.png"):
        real_sets.FolderSet(i_dir)
    (i_dir / "c.png").unlink()
    (i_dir / "manifest.json").write_text("{not json")
    with pytest.raises(DataError, match="manifest.json"):
        real_sets.FolderSet(i_dir)
    (i_dir / "manifest.json").write_text('{"colour_space": "adobe"}')
    with pytest.raises(DataError, match="colour_space"):
        real_sets.FolderSet(i_dir)


def test_real_batches_are_a_function_of_the_step(real_dirs):
    i_set = real_sets.FolderSet(real_dirs[0])
    cfg = DataConfig(size=8, batch_size=3, crop_scale=(0.6, 1.0))
    first = list(islice(real_sets.real_loader(i_set, cfg, False, seed=5, stream=1), 4))
    again = next(real_sets.real_loader(i_set, cfg, False, seed=5, stream=1, start_step=3))
    assert again["key"] == first[3]["key"] and torch.equal(again["image"], first[3]["image"])
    assert first[0]["image"].shape == (3, 3, 8, 8) and first[0]["mask"].shape == (3, 1, 8, 8)
    assert ((first[0]["image"] > 0) <= (first[0]["mask"] > 0)).all()   # nothing outside the mask
    grey = next(real_sets.real_loader(i_set, cfg, True, seed=5, stream=1))
    assert grey["image"].shape == (3, 1, 8, 8)


def test_bright_subset_drops_near_black_shading_crops_and_says_which_setting_emptied_it(real_dirs):
    s_dir = real_dirs[1]
    mask = np.zeros((10, 6), np.uint8)
    mask[2:8, 1:5] = 255
    Image.fromarray(np.where(mask > 0, 655, 0).astype(np.uint16)).save(s_dir / "d.png")   # Y = 0.01
    _png(s_dir / "d.mask.png", mask)
    s_set = real_sets.FolderSet(s_dir)
    assert real_sets.mean_luminance(s_set, 0) == pytest.approx(0.5, abs=1e-3)
    assert real_sets.mean_luminance(s_set, 1) == pytest.approx(0.01, abs=1e-3)   # the mask's mean, not the crop's
    assert real_sets.bright_subset(s_set, 0.02).ids == ["a"]
    assert real_sets.bright_subset(s_set, 0.005).ids == ["a", "d"]
    with pytest.raises(DataError, match="real_shading_min_luminance"):
        real_sets.bright_subset(s_set, 0.9)
