import numpy as np
from PIL import Image

from cloth_render.textures import build, load_library
from cloth_render.textures.quality import check_library
from tests.helpers.textures_fixture import procedural, user, write

STRIPES = {"colours": ["#8a3030", "#d0c8b0"], "widths": [1, 1], "repeats": 4}


def test_clean_library_has_no_problems(tmp_path):
    lib = load_library(write(tmp_path, [procedural("a"), procedural("b", "stripes", STRIPES)]))
    build(lib, progress=False)
    rep = check_library(lib, progress=False)
    assert rep.problems == []
    assert rep.seam == {"a": 0.0, "b": rep.seam["b"]} and rep.seam["b"] <= 2.0
    assert rep.nearest["a"][0] == "b" and rep.nearest["a"][1] > 5
    assert "no problems" in rep.summary()


def test_planted_problems_are_reported(tmp_path):
    (tmp_path / "user").mkdir()
    ramp = np.tile(np.linspace(60, 200, 64)[None, :, None], (64, 1, 3)).astype(np.uint8)
    Image.fromarray(ramp).save(tmp_path / "user" / "ramp.png")        # does not tile
    Image.fromarray(np.full((64, 64, 3), 255, np.uint8)).save(tmp_path / "user" / "white.png")
    entries = [procedural("a"), procedural("a2"),                     # identical colours
               procedural("st", "stripes", STRIPES, single_colour=True),
               user("ramp", "user/ramp.png"), user("white", "user/white.png")]
    lib = load_library(write(tmp_path, entries))
    build(lib, progress=False)
    problems = "\n".join(check_library(lib, progress=False).problems)
    assert "ramp: seam ratio" in problems
    assert "white: 100.00% of pixels outside the albedo range" in problems
    assert "st: flagged single_colour" in problems
    assert "a and a2 are near-identical" in problems
