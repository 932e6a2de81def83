"""Build: renders, skips what matches its hashes, catches generator drift, checks user files."""

import hashlib

import numpy as np
import pytest
import yaml
from PIL import Image

from cloth_render.textures import (
    BuildError,
    UserImageError,
    build,
    ensure_built,
    load_library,
    registry,
)
from cloth_render.textures.builder import pixels_sha256
from tests.helpers.textures_fixture import procedural, rgb_image, user, write

STRIPES = {"colours": ["#8a3030", "#d0c8b0"], "widths": [1, 1], "repeats": 4}
DOTS = {"ground": "#d0c8b0", "colours": ["#203050"], "lattice": "random", "count": 4, "radius": 0.3}


def small(tmp_path):
    return write(tmp_path, [procedural("a"), procedural("b", "stripes", STRIPES),
                            procedural("c", "dots", DOTS, seed=5)])


def test_build_renders_then_skips(tmp_path):
    m = small(tmp_path)
    lib = load_library(m)
    assert ensure_built(lib, progress=False) == ["a", "b", "c"]
    img = np.asarray(Image.open(tmp_path / "db" / "c.png"))
    assert img.shape == (64, 64, 3) and img.dtype == np.uint8
    np.testing.assert_array_equal(img, registry.render("dots", DOTS, 5, 64))
    # Without hashes in the manifest nothing can be trusted: record them, then builds skip.
    rep = build(lib, progress=False, update_manifest=True)
    lib = load_library(m)
    assert all(len(e.sha256) == 64 and len(e.pixels_sha256) == 64 for e in lib.entries)
    assert lib.by_id("c").sha256 == hashlib.sha256((tmp_path / "db" / "c.png").read_bytes()).hexdigest()
    assert ensure_built(lib, progress=False) == []
    assert rep.bytes_total == sum(e.path.stat().st_size for e in lib.entries)


def test_stale_or_missing_files_are_rebuilt(tmp_path):
    m = small(tmp_path)
    build(load_library(m), progress=False, update_manifest=True)
    lib = load_library(m)
    (tmp_path / "db" / "a.png").unlink()
    Image.new("RGB", (64, 64), (1, 2, 3)).save(tmp_path / "db" / "b.png")
    assert ensure_built(lib, progress=False) == ["a", "b"]
    assert ensure_built(lib, progress=False) == []


def test_same_pixels_other_encoder_counts_as_built(tmp_path):
    m = small(tmp_path)
    build(load_library(m), progress=False, update_manifest=True)
    lib = load_library(m)
    p = tmp_path / "db" / "c.png"
    before = p.read_bytes()
    Image.open(p).save(p, compress_level=1)   # what another zlib would do: new bytes, same pixels
    assert p.read_bytes() != before
    assert ensure_built(lib, progress=False) == []


def test_generator_drift_is_an_error_unless_updating(tmp_path):
    m = small(tmp_path)
    build(load_library(m), progress=False, update_manifest=True)
    doc = yaml.safe_load(m.read_text())
    doc["textures"][1]["params"]["repeats"] = 5        # same hashes, different pixels
    m.write_text(yaml.safe_dump(doc, sort_keys=False))
    lib = load_library(m)
    (tmp_path / "db" / "b.png").unlink()
    with pytest.raises(BuildError, match=r"\(b\).*pixels_sha256"):
        build(lib, progress=False)
    build(lib, progress=False, update_manifest=True)
    e = load_library(m).by_id("b")
    assert e.pixels_sha256 == pixels_sha256(registry.render("stripes", {**STRIPES, "repeats": 5}, 1, 64))


def test_update_keeps_user_entries_and_order(tmp_path):
    rgb_image(tmp_path / "user" / "u.png")
    m = write(tmp_path, [procedural("a"), user("u", "user/u.png", note="kept")])
    build(load_library(m), progress=False, update_manifest=True)
    doc = yaml.safe_load(m.read_text())
    assert [d["id"] for d in doc["textures"]] == ["a", "u"]
    assert doc["textures"][1]["note"] == "kept"
    assert doc["textures"][1]["sha256"] == hashlib.sha256((tmp_path / "user" / "u.png").read_bytes()).hexdigest()
    assert load_library(m).by_id("u").sha256 == doc["textures"][1]["sha256"]


def test_user_files_are_fully_decoded_at_build(tmp_path):
    good = rgb_image(tmp_path / "user" / "t.png", 128)
    data = good.read_bytes()
    good.write_bytes(data[: len(data) // 2])   # header intact, pixels cut off
    m = write(tmp_path, [user("t", "user/t.png")])
    lib = load_library(m)                       # the header alone looks fine
    with pytest.raises(UserImageError, match="t.png"):
        build(lib, progress=False)
    arr = np.full((64, 64, 4), 200, np.uint8)
    arr[0, 0, 3] = 10
    Image.fromarray(arr, "RGBA").save(tmp_path / "user" / "alpha.png")
    with pytest.raises(UserImageError, match="alpha.png.*transparent"):
        build(load_library(write(tmp_path, [user("a", "user/alpha.png")])), progress=False)


def test_parallel_build_writes_the_same_bytes(tmp_path):
    one, two = tmp_path / "one", tmp_path / "two"
    entries = [procedural("a"), procedural("b", "stripes", STRIPES), procedural("c", "dots", DOTS, seed=5)]
    build(load_library(write(one, entries)), progress=False)
    build(load_library(write(two, entries)), progress=False, workers=2)
    for tid in "abc":
        assert (one / "db" / f"{tid}.png").read_bytes() == (two / "db" / f"{tid}.png").read_bytes()
