"""Construction details on the flats (garments/details.py): inside their panels, mirrored, carried to the drape."""

import numpy as np
import pytest
from matplotlib.path import Path

from cloth_render.garments.assemble import build_flat
from cloth_render.garments.catalogue import garment_spec, load_catalogue
from cloth_render.garments.drape import detail_segments
from cloth_render.garments.measure import measure_body


@pytest.fixture(scope="module")
def setup():
    from cloth_render.avatars import default_body, get_model
    from cloth_render.config import PROJECT_ROOT

    mdl = get_model()
    m = measure_body(mdl.rest(default_body()), mdl.faces)
    cat = load_catalogue(PROJECT_ROOT / "assets_manifest/garments.yaml", PROJECT_ROOT / "assets_manifest/fabrics.yaml")
    return m, cat


def flats(setup, gtype):
    m, cat = setup
    return [build_flat(garment_spec(x, 0), m, 0.008) for x in cat.models if x.garment_type == gtype]


@pytest.mark.parametrize("gtype", ["jeans", "trousers", "shorts", "shirt", "coat", "blazer", "cardigan", "jacket",
                                   "dress", "long_dress"])
def test_every_detail_lies_inside_its_panel(setup, gtype):
    total = 0
    for flat in flats(setup, gtype):
        for p in flat.panels:
            path = Path(p.outline())
            for line in p.details:
                assert path.contains_points(np.asarray(line)).all(), (flat.name, p.name, line)
                total += 1
    assert total > 0


def test_the_types_carry_what_their_real_counterparts_have(setup):
    # jeans: two scoop pockets, the fly stitch, two yokes, two back patch pockets, on every model
    assert all(sum(len(p.details) for p in f.panels) == 7 for f in flats(setup, "jeans"))
    for f in flats(setup, "shirt"):       # a placket on every shirt (two lines), a chest pocket on some
        assert len(f.panel("front").details) in (2, 3)
    assert {len(f.panel("front").details) for f in flats(setup, "shirt")} == {2, 3}
    for f in flats(setup, "coat"):        # a pocket flap each side
        assert sum(len(p.details) for p in f.panels) == 2
    for f in flats(setup, "dress"):       # princess lines, two on the front and two on the back
        assert len(f.panel("front").details) == 2 and len(f.panel("back").details) == 2
    for f in flats(setup, "tshirt") + flats(setup, "sweater"):
        assert not any(p.details for p in f.panels)


def test_left_pieces_mirror_the_details_of_right_ones(setup):
    f = flats(setup, "jeans")[0]
    right, left = f.panel("back_right"), f.panel("back_left")
    def points(panel, sx):
        return sorted((round(sx * x, 2), round(y, 2)) for line in panel.details for x, y in line)

    assert len(right.details) == 2 and points(right, 1.0) == points(left, -1.0)


def test_the_draped_garment_gets_its_details_as_segments_in_metres(setup):
    f = flats(setup, "jeans")[0]
    seg = detail_segments(f)
    n_segments = sum(len(line) - 1 for p in f.panels for line in p.details)
    assert seg.shape == (n_segments, 5) and seg.dtype == np.float32
    names = [p.name for p in f.panels]
    back = seg[seg[:, 0] == names.index("back_left")]
    pts = np.concatenate([back[:, 1:3], back[:, 3:5]]) * 100.0
    assert Path(f.panel("back_left").outline()).contains_points(pts).all()
    assert detail_segments(None).shape == (0, 5)
