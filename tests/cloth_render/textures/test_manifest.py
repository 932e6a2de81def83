"""Manifest validation: every bad input is one ManifestError naming the file, entry and key."""

import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from cloth_render.textures import ManifestError, load_library
from tests.helpers.textures_fixture import exr_image, procedural, rgb_image, user, write


def expect_error(root: Path, entries, *needles, **top):
    m = write(root, entries, **top)
    with pytest.raises(ManifestError) as info:
        load_library(m)
    msg = str(info.value)
    assert str(m) in msg
    for n in needles:
        assert n in msg, msg
    return msg


def test_good_manifest_loads_with_absolute_paths(tmp_path):
    rgb_image(tmp_path / "user" / "linen.png", 64)
    m = write(tmp_path, [procedural("a"), user("b", "user/linen.png", family="linen", single_colour=True)])
    lib = load_library(m)
    a, b = lib.entries
    assert a.path == (tmp_path / "db" / "a.png").resolve() and a.source == "procedural" and a.size == 64
    assert a.params == {"colour": "#336699", "grain": 0.0} and a.colour_space == "sRGB" and a.single_colour
    assert b.path == (tmp_path / "user" / "linen.png").resolve() and b.source == "file"
    assert b.family == "linen" and b.colour_space == "sRGB" and len(b.sha256) == 64
    assert lib.families() == ["linen", "solid"]
    assert lib.by_id("b") is b
    assert lib.select(single_colour=True) == [a, b]
    with pytest.raises(KeyError, match="'zzz' is not in"):
        lib.by_id("zzz")


@pytest.mark.parametrize("entry, needles", [
    (procedural("a", repeat_cm=-2), ["textures[0] (id 'a')", "repeat_cm", "positive"]),
    ({k: v for k, v in procedural("a").items() if k != "repeat_cm"}, ["missing required key 'repeat_cm'"]),
    ({k: v for k, v in procedural("a").items() if k != "licence"}, ["missing required key 'licence'"]),
    (procedural("a", colour="#000000"), ["unknown key 'colour'"]),
    (procedural("a", family="tartan"), ["family", "unknown family 'tartan'"]),
    (procedural("a", params={"colour": "blue"}), ["params.colour", "#rrggbb"]),
    (procedural("a", params={}), ["params.colour", "is required"]),
    (procedural("a", seed="x"), ["seed", "integer"]),
    (procedural("a", size=100), ["size", "one of"]),
    (procedural("a", colour_space="linear"), ["colour_space", "stored as sRGB"]),
    (procedural("a", single_colour="yes"), ["single_colour", "true or false"]),
    (procedural("a", sha256="abc"), ["sha256", "64 lowercase hex"]),
    (procedural("Bad Id"), ["id: must match"]),
    (procedural("a", source="url"), ["source", "one of"]),
])
def test_entry_errors_name_the_key(tmp_path, entry, needles):
    expect_error(tmp_path, [entry], *needles)


def test_document_level_errors(tmp_path):
    expect_error(tmp_path, [procedural("a"), procedural("a")], "textures[1]", "repeats textures[0]")
    expect_error(tmp_path, [procedural("a")], "version", version=2)
    expect_error(tmp_path, [procedural("a")], "unknown top-level key 'extra'", extra=1)
    expect_error(tmp_path, ["just a string"], "textures[0]", "mapping")
    m = tmp_path / "bad.yaml"
    m.write_text("version: 1\ntextures: [a: b\n")
    with pytest.raises(ManifestError, match="malformed YAML") as info:
        load_library(m)
    assert str(m) in str(info.value)
    with pytest.raises(ManifestError, match="file not found"):
        load_library(tmp_path / "missing.yaml")


def test_only_safe_yaml(tmp_path):
    m = tmp_path / "m.yaml"
    m.write_text("version: 1\ntextures: !!python/object/apply:os.getcwd []\n")
    with pytest.raises(ManifestError, match="malformed YAML"):
        load_library(m)


def test_paths_may_not_escape_the_root(tmp_path):
    root = tmp_path / "root"
    outside = rgb_image(tmp_path / "outside.png")
    expect_error(root, [user("u", "../outside.png")], "file", "outside the texture root")
    expect_error(root, [user("u", str(outside))], "file", "outside the texture root")
    (root / "user").mkdir(parents=True, exist_ok=True)
    os.symlink(outside, root / "user" / "link.png")
    expect_error(root, [user("u", "user/link.png")], "file", "outside the texture root")
    # a symlinked db folder would send the built images elsewhere
    os.symlink(tmp_path, root / "db")
    expect_error(root, [procedural("a")], "output path", "outside the texture root")


def test_root_argument_is_the_boundary(tmp_path):
    # Paths are relative to the root, which defaults to the manifest's folder.
    rgb_image(tmp_path / "user" / "x.png")
    m = write(tmp_path / "manifests", [user("u", "user/x.png")])
    with pytest.raises(ManifestError, match="does not exist"):
        load_library(m)
    lib = load_library(m, root=tmp_path)
    assert lib.entries[0].path == (tmp_path / "user" / "x.png").resolve() and lib.root == tmp_path.resolve()
    m2 = write(tmp_path / "manifests", [user("u", "../x.png")], name="m2.yaml")
    with pytest.raises(ManifestError, match="outside the texture root"):
        load_library(m2, root=tmp_path / "user")


def test_user_file_problems_name_the_file(tmp_path):
    bad = tmp_path / "user" / "garbage.png"
    bad.parent.mkdir(parents=True)
    bad.write_bytes(b"definitely not a png")
    expect_error(tmp_path, [user("u", "user/garbage.png")], "garbage.png", "not a readable image")
    rgb_image(tmp_path / "user" / "tiny.png", 32)
    expect_error(tmp_path, [user("u", "user/tiny.png")], "tiny.png", "too small")
    Image.new("RGB", (96, 64)).save(tmp_path / "user" / "wide.png")
    expect_error(tmp_path, [user("u", "user/wide.png")], "wide.png", "not square")
    rgb_image(tmp_path / "user" / "pal.png", mode="P")
    expect_error(tmp_path, [user("u", "user/pal.png")], "pal.png", "mode 'P'")
    Image.fromarray(np.zeros((64, 64), np.uint16)).save(tmp_path / "user" / "deep.png")  # 16-bit grey
    expect_error(tmp_path, [user("u", "user/deep.png")], "deep.png", "mode 'I;16'")
    rgb_image(tmp_path / "user" / "cmyk.jpg", mode="CMYK", fmt="JPEG")
    expect_error(tmp_path, [user("u", "user/cmyk.jpg")], "cmyk.jpg", "mode 'CMYK'")
    rgb_image(tmp_path / "user" / "x.gif", fmt="GIF")
    expect_error(tmp_path, [user("u", "user/x.gif")], "x.gif", "unsupported type")
    rgb_image(tmp_path / "user" / "fake.png", fmt="BMP")
    expect_error(tmp_path, [user("u", "user/fake.png")], "fake.png", "BMP")
    expect_error(tmp_path, [user("u", "user/none.png")], "none.png", "does not exist")


def test_colour_space_and_checksum_of_user_files(tmp_path):
    exr_image(tmp_path / "user" / "a.exr")
    lib = load_library(write(tmp_path, [user("e", "user/a.exr")]))
    assert lib.entries[0].colour_space == "linear"
    expect_error(tmp_path, [user("e", "user/a.exr", colour_space="sRGB")], "EXR", "linear")
    expect_error(tmp_path, [user("e", "user/a.exr", colour_space="XYZ")], "colour_space", "one of")
    rgb_image(tmp_path / "user" / "p.png")
    expect_error(tmp_path, [user("p", "user/p.png", sha256="0" * 64)], "p.png", "the file changed")
