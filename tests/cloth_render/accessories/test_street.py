import numpy as np
import pytest
from PIL import Image

from cloth_render.accessories import street
from tests.helpers.dataset_fixture import make_dataset


def ccp(tmp_path, numbers):
    d = tmp_path / "ccp" / "photos"
    d.mkdir(parents=True)
    for i in numbers:
        Image.fromarray(np.full((80, 40, 3), i % 255, np.uint8)).save(d / f"{i:04d}.jpg")
    return d.parent


def test_renders_beside_training_photos_only(tmp_path):
    data = tmp_path / "run"
    make_dataset(data)
    root = ccp(tmp_path, [1, 2, 3, 460, 600])          # 460 and 600 are test photos
    picked = street.training_photos(root, 5, seed=0)
    assert [p.name for p in picked] == ["0001.jpg", "0002.jpg", "0003.jpg"]
    with pytest.raises(ValueError, match="only the CCP training photos"):
        street.training_photos(root, 5, seed=0, last=600)
    sheet = street.street_sheet(data, root, count=4)
    assert sheet.height == street.TILE_H + 24           # one row of each half
    # a render tile is scaled to the common height
    assert street.person_tile(street.pick(data, 1)[0]).height == street.TILE_H
    out = tmp_path / "sheet.png"
    assert street.main([str(data), "--ccp", str(root), "--count", "4", "--out", str(out)]) == 0 and out.is_file()
    assert street.main([str(tmp_path / "nothing"), "--ccp", str(root), "--out", str(out)]) == 2
