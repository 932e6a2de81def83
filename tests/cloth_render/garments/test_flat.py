import numpy as np
import pytest

from cloth_render.garments.flat import (
    Edge,
    GarmentError,
    GarmentFlat,
    Panel,
    Placement,
    Seam,
    curve,
    mirror_panel,
    polygon_area,
    resample_polyline,
    validate,
)

PL = Placement("torso", 0.0, 0.0, 0.0, "waist_z")


def rect(name, w, h, right_h=None):
    rh = h if right_h is None else right_h
    return Panel(name, (Edge("bottom", ((0, 0), (w, 0))), Edge("right", ((w, 0), (w, rh))),
                        Edge("top", ((w, rh), (0, h))), Edge("left", ((0, h), (0, 0)))), PL)


def test_matching_seam_is_accepted_and_mismatch_names_garment_and_seam():
    ok = GarmentFlat("tube", "test", (rect("a", 30, 50), rect("b", 30, 50)),
                     (Seam("side", ("a", "right"), ("b", "left")),))
    validate(ok)
    bad = GarmentFlat("tube-7", "test", (rect("a", 30, 50), rect("b", 30, 40)),
                      (Seam("side", ("a", "right"), ("b", "left")),))
    with pytest.raises(GarmentError, match=r"garment 'tube-7': seam 'side' joins edges of 50.0 cm .* and 40.0 cm"):
        validate(bad)
    # within tolerance (3 % of 50 cm = 1.5 cm): eased seams are allowed
    validate(GarmentFlat("tube", "test", (rect("a", 30, 50), rect("b", 30, 49)),
                         (Seam("side", ("a", "right"), ("b", "left")),)))


def test_broken_outlines_are_rejected():
    cw = Panel("p", (Edge("a", ((0, 0), (0, 10))), Edge("b", ((0, 10), (10, 10))), Edge("c", ((10, 10), (0, 0)))), PL)
    with pytest.raises(GarmentError, match="clockwise"):
        validate(GarmentFlat("g", "t", (cw,), ()))
    gap = Panel("p", (Edge("a", ((0, 0), (10, 0))), Edge("b", ((10, 1), (0, 10))), Edge("c", ((0, 10), (0, 0)))), PL)
    with pytest.raises(GarmentError, match="edge 'a' ends at"):
        validate(GarmentFlat("g", "t", (gap,), ()))
    bow = Panel("p", (Edge("a", ((0, 0), (10, 0))), Edge("b", ((10, 0), (10, 10), (5, -3))),
                      Edge("c", ((5, -3), (0, 10), (0, 0)))), PL)
    with pytest.raises(GarmentError, match="crosses itself"):
        validate(GarmentFlat("g", "t", (bow,), ()))
    with pytest.raises(GarmentError, match="missing edge a.nope"):
        validate(GarmentFlat("g", "t", (rect("a", 5, 5),), (Seam("s", ("a", "nope"), ("a", "left")),)))
    with pytest.raises(GarmentError, match="in seams 's1' and 's2'"):
        validate(GarmentFlat("g", "t", (rect("a", 5, 5),), (Seam("s1", ("a", "left"), ("a", "right")),
                                                             Seam("s2", ("a", "left"), ("a", "right")))))


def test_geometry_helpers():
    sq = np.array([[0, 0], [2, 0], [2, 3], [0, 3]], float)
    assert polygon_area(sq) == pytest.approx(6.0)
    pts = resample_polyline(np.array([[0, 0], [3, 0], [3, 4]], float), 7)
    assert len(pts) == 8
    np.testing.assert_allclose(np.linalg.norm(np.diff(pts, axis=0), axis=1), 1.0)
    c = curve([(0, 0), (5, 5), (10, 0)], 12)
    assert c[0] == (0, 0) and c[-1] == (10, 0) and len(c) == 13
    m = mirror_panel(rect("r", 4, 2), "l", PL)
    assert polygon_area(m.outline()) == pytest.approx(8.0)  # still counter-clockwise
    assert m.outline()[:, 0].max() == pytest.approx(0.0) and m.outline()[:, 0].min() == pytest.approx(-4.0)
    assert m.edge("right").points == ((-4, 2), (-4, 0))  # mirrored and reversed
