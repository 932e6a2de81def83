import numpy as np
from PIL import Image

from cloth_render.textures import build, load_library
from cloth_render.textures.colour import hex_to_linear, to_srgb8
from cloth_render.textures.preview import contact_sheet
from tests.helpers.textures_fixture import procedural, write


def test_sheet_layout_and_content(tmp_path):
    colours = ["#203050", "#8a3030", "#d0c8b0"]
    lib = load_library(write(tmp_path, [procedural(f"s{i}", params={"colour": c}) for i, c in enumerate(colours)]))
    build(lib, progress=False)
    out = contact_sheet(lib, tmp_path / "sheet.png", thumb=32, cols=2)
    im = np.asarray(Image.open(out).convert("RGB"))
    gap, cell_h = 4, 32 + 9 + 3
    assert im.shape == (2 * (cell_h + gap) + gap, 2 * (32 + gap) + gap, 3)
    for k, c in enumerate(colours):
        x, y = gap + (k % 2) * (32 + gap), gap + (k // 2) * (cell_h + gap)
        np.testing.assert_array_equal(im[y + 16, x + 16], to_srgb8(hex_to_linear(c)[None, None])[0, 0])
    small = contact_sheet(lib, tmp_path / "q.png", thumb=32, cols=2, colours=16, labels=False)
    assert Image.open(small).mode == "P"
