"""The store's files: written with the mode a plain open() gives (not mkstemp's 0600), photos read
to exactly the 8-bit pixels train.evaluate reads, and the edit replayer's memory bounded."""

import os
import stat

import cv2
import numpy as np
import pytest

from tests.helpers.annotation_photos import H, W, photo
from train.annotation_tool.edits import Replayer
from train.annotation_tool.store import PhotoStore, StoreError, atomic_write, read_srgb8
from train.evaluation.evaluate import read_srgb_image


@pytest.mark.parametrize("umask", [0o022, 0o002, 0o077])
def test_written_files_get_the_umask_mode(tmp_path, umask):
    old = os.umask(umask)
    try:
        atomic_write(tmp_path / "a" / "x.json", b"{}")
        atomic_write(tmp_path / "a" / "x.json", b"{}")         # replacing keeps the rule
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a" / "x.json").stat().st_mode) == 0o666 & ~umask
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["x.json"]     # no temporary left


def write(path, img):
    path.parent.mkdir(parents=True, exist_ok=True)
    assert cv2.imwrite(str(path), img)
    return path


@pytest.mark.parametrize("name, make", [
    ("rgb.png", lambda rgb: cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)),
    ("rgba.png", lambda rgb: cv2.cvtColor(rgb, cv2.COLOR_RGB2BGRA)),
    ("grey.png", lambda rgb: cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)),
    ("deep.png", lambda rgb: cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR).astype(np.uint16) * 257 + 100),
    ("photo.jpg", lambda rgb: cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)),
])
def test_read_srgb8_is_what_train_evaluate_reads(tmp_path, name, make):
    p = write(tmp_path / name, make(photo(0)))
    got = read_srgb8(p)
    assert got.dtype == np.uint8 and got.shape == (H, W, 3) and (got == read_srgb_image(p)[0]).all()


def test_unreadable_photos_are_named(tmp_path):
    (tmp_path / "photos").mkdir()
    (tmp_path / "photos" / "bad.png").write_bytes(b"not a png")
    st = PhotoStore(tmp_path / "photos", tmp_path / "ann")
    with pytest.raises(StoreError, match="bad.png: cannot read image"):
        st.srgb8("bad")


def test_the_replayers_cache_is_bounded_in_bytes():
    h, w = 300, 400                                           # 480 kB of labels per state
    r = Replayer(size=32, max_bytes=3 * h * w * 4)
    ops = [{"op": "polygon", "id": i + 1, "points": [[i, 0], [i + 5, 0], [i + 5, 5]]} for i in range(10)]
    for n in range(1, len(ops) + 1):
        r.replay("p", None, ops[:n], h, w, "t")
    assert len(r._states) <= 3 and r._bytes <= r.max_bytes
    assert r.replay("p", None, ops, h, w, "t").labels.shape == (h, w)       # still answers
