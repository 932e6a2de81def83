from PIL import Image

from cloth_render.textures.__main__ import main
from tests.helpers.textures_fixture import procedural, user, write

STRIPES = {"colours": ["#8a3030", "#d0c8b0"], "widths": [1, 1], "repeats": 4}


def test_build_preview_check(tmp_path, capsys):
    m = write(tmp_path, [procedural("a"), procedural("b", "stripes", STRIPES)])
    assert main(["build", "--manifest", str(m), "--no-progress", "--workers", "1", "--update-manifest"]) == 0
    assert "built 2, up to date 0" in capsys.readouterr().out
    assert main(["build", "--manifest", str(m), "--no-progress", "--workers", "1"]) == 0
    assert "built 0, up to date 2" in capsys.readouterr().out
    out = tmp_path / "sheet.png"
    assert main(["preview", "--manifest", str(m), "--out", str(out), "--no-progress", "--thumb", "32"]) == 0
    assert Image.open(out).size[0] == 2 * 36 + 4   # two thumbnails of 32 px, 4 px gaps
    assert main(["check", "--manifest", str(m), "--no-progress"]) == 0
    assert "no problems" in capsys.readouterr().out


def test_errors_are_one_line_naming_the_file(tmp_path, capsys):
    m = write(tmp_path, [user("u", "../escape.png")])
    assert main(["build", "--manifest", str(m), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and str(m) in err and "outside the texture root" in err
    assert err.count("\n") == 1
