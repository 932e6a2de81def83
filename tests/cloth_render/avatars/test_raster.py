import numpy as np

from cloth_render.avatars.raster import render


def _quad(y, z0=0.0):
    # A 1 x 1 m square in the x-z plane at depth y, split in two triangles.
    v = np.array([[0, y, z0], [1, y, z0], [1, y, z0 + 1], [0, y, z0 + 1]], dtype=np.float64)
    return v, np.array([[0, 1, 2], [0, 2, 3]])


def test_square_covers_its_pixels_exactly():
    v, f = _quad(0.0)
    img = render(v, f, "front", (20, 40), bounds=(-1.0, 3.0, -0.5, 1.5), colour=(0.5, 0.5, 0.5))
    covered = np.any(img < 250, axis=2)
    # 10 px per metre: the square spans columns 10..19 and rows 5..14.
    assert covered.sum() == 100
    rows, cols = np.nonzero(covered)
    assert (rows.min(), rows.max(), cols.min(), cols.max()) == (5, 14, 10, 19)


def test_nearest_surface_wins():
    near, f = _quad(-1.0)          # the front camera looks along +Y: y = -1 is in front
    far, _ = _quad(1.0)
    v = np.concatenate([far, near])
    faces = np.concatenate([f, f + 4])
    colours = np.array([[1.0, 0, 0]] * 2 + [[0, 0, 1.0]] * 2)
    img = render(v, faces, "front", (20, 40), bounds=(-1.0, 3.0, -0.5, 1.5), face_colours=colours)
    px = img[10, 15]
    assert px[2] > 100 and px[0] == 0
    img = render(v, faces, "back", (20, 40), bounds=(-3.0, 1.0, -0.5, 1.5), face_colours=colours)
    assert img[10, 24][0] > 100 and img[10, 24][2] == 0
