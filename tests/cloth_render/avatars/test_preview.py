import numpy as np
from PIL import Image

from cloth_render.avatars.__main__ import main
from cloth_render.avatars.preview import HEADER, TILE

LIB = """
joint_limits:
  upperarm01.L: {min: [-90, -60, -30], max: [30, 45, 30]}
poses:
  - {name: a_pose, description: rest}
  - name: arms_down
    description: arms down
    symmetric: {upperarm01.L: [0, 30, 0]}
  - name: t_pose
    description: arms out
    symmetric: {upperarm01.L: [0, -46, 0]}
"""


def test_preview_cli_draws_one_cell_per_pose(tmp_path, capsys):
    lib = tmp_path / "poses.yaml"
    lib.write_text(LIB)
    out = tmp_path / "sheet.png"
    assert main(["preview", "--out", str(out), "--poses", str(lib), "--bodies", "1", "--columns", "2"]) == 0
    img = np.asarray(Image.open(out))
    # 3 poses in 2 columns = 2 rows; a cell is 1 front view + 1 side view.
    assert img.shape == (2 * (TILE[0] + HEADER), 2 * 2 * TILE[1], 3)
    assert "3 poses x 1 bodies" in capsys.readouterr().out
    # The empty last cell is white; the others have a body in them.
    cell_h, cell_w = TILE[0] + HEADER, 2 * TILE[1]
    assert img[cell_h:, cell_w:].min() == 255
    assert img[HEADER:cell_h, :cell_w].min() < 200
