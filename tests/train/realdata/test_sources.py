"""CCP and generic readers: what they deliver and the one clear error for each kind of bad input."""

import numpy as np
import pytest
import scipy.io
import yaml
from PIL import Image

from tests.helpers.realdata_fixture import NAMES, photos, write_ccp, write_generic
from train.realdata.build import open_source
from train.realdata.ccp import CcpSource
from train.realdata.generic import GenericSource
from train.realdata.groups import GROUP_OF, GROUPS
from train.realdata.parsing import RealDataError


def test_ccp_reader_delivers_photo_labels_and_groups(tmp_path):
    src = CcpSource(write_ccp(tmp_path))
    assert src.ids() == ["0001", "0002"] and src.n_unannotated == 0
    p = src.load("0001")
    img, lab = photos()["0001"]
    np.testing.assert_array_equal(p.image, img)
    np.testing.assert_array_equal(p.labels, lab)
    assert p.labels.dtype == np.int32
    assert p.label_map.names == dict(enumerate(NAMES))
    assert p.label_map.groups == {0: "exclude", 1: "skirt", 2: "upper-clothes", 3: "exclude", 4: "hat",
                                  5: "dress", 6: "bag"}


def test_generic_reader_matches_ccp(tmp_path):
    a, b = CcpSource(write_ccp(tmp_path / "c")), GenericSource(write_generic(tmp_path / "g"))
    for pid in ("0001", "0002"):
        pa, pb = a.load(pid), b.load(pid)
        np.testing.assert_array_equal(pa.image, pb.image)
        np.testing.assert_array_equal(pa.labels, pb.labels)
    assert a.label_map == b.label_map


def test_photos_without_parsing_are_counted_not_used(tmp_path):
    root = write_ccp(tmp_path)
    Image.fromarray(np.zeros((4, 4, 3), np.uint8)).save(root / "photos" / "0003.png")
    src = CcpSource(root)
    assert src.ids() == ["0001", "0002"] and src.n_unannotated == 1


def test_wrong_layout(tmp_path):
    root = write_ccp(tmp_path / "c")
    (root / "annotations" / "pixel-level").rename(root / "annotations" / "pixels")
    with pytest.raises(RealDataError, match=r"not a CCP folder, missing annotations/pixel-level"):
        CcpSource(root)
    with pytest.raises(RealDataError, match=r"not a generic parsing folder, missing images"):
        GenericSource(root)
    with pytest.raises(RealDataError, match=r"expected ccp:PATH or generic:PATH"):
        open_source(str(root))


def test_annotation_without_photo(tmp_path):
    root = write_ccp(tmp_path)
    (root / "photos" / "0002.png").unlink()
    with pytest.raises(RealDataError, match=r"0002\.mat: annotation without a photo"):
        CcpSource(root)


def test_unreadable_mat_names_the_file(tmp_path):
    root = write_ccp(tmp_path)
    (root / "annotations" / "pixel-level" / "0002.mat").write_bytes(b"not a MATLAB file at all")
    src = CcpSource(root)
    with pytest.raises(RealDataError, match=r"0002\.mat: cannot read MATLAB file"):
        src.load("0002")


def test_mat_without_groundtruth_names_the_variable(tmp_path):
    root = write_ccp(tmp_path)
    scipy.io.savemat(root / "annotations" / "pixel-level" / "0001.mat", {"gt": np.zeros((2, 2), np.uint8)})
    with pytest.raises(RealDataError, match=r"0001\.mat: no variable 'groundtruth' \(found \['gt'\]\)"):
        CcpSource(root).load("0001")


def test_labels_outside_the_map(tmp_path):
    root = write_ccp(tmp_path)
    lab = photos()["0001"][1].copy()
    lab[0, 0] = 99
    scipy.io.savemat(root / "annotations" / "pixel-level" / "0001.mat", {"groundtruth": lab})
    with pytest.raises(RealDataError, match=r"0001\.mat \(groundtruth\): label values \[99\] are not in the label map"):
        CcpSource(root).load("0001")
    groot = write_generic(tmp_path / "g")
    Image.fromarray(lab).save(groot / "labels" / "0001.png")
    with pytest.raises(RealDataError, match=r"labels/0001\.png: label values \[99\]"):
        GenericSource(groot).load("0001")


def test_label_list_name_without_group(tmp_path):
    root = write_ccp(tmp_path)
    names = np.empty((1, 2), dtype=object)
    names[0, :] = ["null", "cummerbund"]
    scipy.io.savemat(root / "label_list.mat", {"label_list": names})
    with pytest.raises(RealDataError, match=r"label_list\[1\] = 'cummerbund' has no entry in the group table"):
        CcpSource(root)


def test_unreadable_label_png_and_photo(tmp_path):
    root = write_generic(tmp_path)
    (root / "labels" / "0002.png").write_bytes(b"\x89PNG broken")
    with pytest.raises(RealDataError, match=r"labels/0002\.png: cannot read label PNG"):
        GenericSource(root).load("0002")
    Image.fromarray(np.zeros((4, 4, 3), np.uint8)).save(root / "labels" / "0002.png")
    with pytest.raises(RealDataError, match=r"0002\.png: label PNG must be single-channel indices"):
        GenericSource(root).load("0002")
    (root / "images" / "0001.png").write_bytes(b"garbage")
    with pytest.raises(RealDataError, match=r"images/0001\.png: cannot read image"):
        GenericSource(root).load("0001")


def test_size_mismatch(tmp_path):
    root = write_generic(tmp_path)
    Image.fromarray(np.zeros((10, 10), np.uint8)).save(root / "labels" / "0001.png")
    with pytest.raises(RealDataError, match=r"0001\.png: label map is 10x10 but 0001\.png is 80x60"):
        GenericSource(root).load("0001")


@pytest.mark.parametrize("doc, message", [
    ({"labels": {0: "background", 1: "cummerbund"}}, r"labels\.1 = 'cummerbund' is not in the built-in group"),
    ({"labels": {0: "background", 1: "cummerbund"}, "groups": {"cummerbund": "belts"}},
     r"groups\.cummerbund: group 'belts' is not one of"),
    ({"labels": {"zero": "background"}}, r"labels\.zero: index must be a non-negative integer"),
    ({"labels": []}, r"key 'labels' must be a non-empty mapping"),
    ({"labels": {0: "background"}, "colours": {}}, r"unknown key\(s\) \['colours'\]"),
])
def test_label_map_yaml_errors(tmp_path, doc, message):
    root = write_generic(tmp_path)
    (root / "label_map.yaml").write_text(yaml.safe_dump(doc))
    with pytest.raises(RealDataError, match=message):
        GenericSource(root)


def test_label_map_groups_extend_the_table(tmp_path):
    root = write_generic(tmp_path)
    (root / "label_map.yaml").write_text(yaml.safe_dump(
        {"labels": {**dict(enumerate(NAMES)), 7: "Cummerbund"}, "groups": {"cummerbund": "upper-clothes",
                                                                           "bag": "exclude"}}))
    m = GenericSource(root).label_map
    assert m.groups[7] == "upper-clothes" and m.groups[6] == "exclude" and m.groups[5] == "dress"


def test_group_table_covers_ccp_and_only_uses_paper_groups():
    ccp = ["null", "accessories", "bag", "belt", "blazer", "blouse", "bodysuit", "boots", "bra", "bracelet",
           "cape", "cardigan", "clogs", "coat", "dress", "earrings", "flats", "glasses", "gloves", "hair", "hat",
           "heels", "hoodie", "intimate", "jacket", "jeans", "jumper", "leggings", "loafers", "necklace",
           "panties", "pants", "pumps", "purse", "ring", "romper", "sandals", "scarf", "shirt", "shoes",
           "shorts", "skin", "skirt", "sneakers", "socks", "stockings", "suit", "sunglasses", "sweater",
           "sweatshirt", "swimwear", "t-shirt", "tie", "tights", "top", "vest", "wallet", "watch", "wedges"]
    assert len(ccp) == 59 and all(n in GROUP_OF for n in ccp)
    assert set(GROUP_OF.values()) == set(GROUPS) | {"exclude"}
    assert [n for n in ccp if GROUP_OF[n] == "pants"] == ["jeans", "leggings", "pants", "shorts"]
