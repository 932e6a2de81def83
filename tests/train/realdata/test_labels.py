from pathlib import Path

import pytest

from train.realdata.labels import read_labels, write_labels
from train.realdata.parsing import RealDataError

COMMITTED = Path(__file__).resolve().parents[3] / "train" / "realdata" / "labels" / "ccp_single_colour.csv"


def test_round_trip(tmp_path):
    write_labels(tmp_path / "l.csv", [("0001_skirt_1", True, "dev"), ("0351_bag_0", False, "test")])
    got = read_labels(tmp_path / "l.csv")
    assert {k: (v.single_colour, v.extra) for k, v in got.items()} == {
        "0001_skirt_1": (True, {"split": "dev"}), "0351_bag_0": (False, {"split": "test"})}


@pytest.mark.parametrize("text, message", [
    ("id,single_colour\nx,1\n", r"missing column 'item'"),
    ("item,single_colour\nx,maybe\n", r"l\.csv:2: 'single_colour' must be 1 or 0, got 'maybe'"),
    ("item,single_colour\nx,1\nx,0\n", r"l\.csv:3: item 'x' is labelled twice"),
    ("item,single_colour\n,1\n", r"l\.csv:2: empty 'item'"),
])
def test_bad_labels_files(tmp_path, text, message):
    (tmp_path / "l.csv").write_text(text)
    with pytest.raises(RealDataError, match=message):
        read_labels(tmp_path / "l.csv")


def test_committed_hand_labels_cover_the_brief():
    labels = read_labels(COMMITTED)
    assert len(labels) >= 150
    photos = {int(k[:4]) for k in labels}
    assert min(photos) >= 1 and max(photos) <= 700
    assert {v.extra["split"] for v in labels.values()} == {"dev", "test"}
    assert all((v.extra["split"] == "dev") == (int(k[:4]) <= 350) for k, v in labels.items())
