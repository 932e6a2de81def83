import numpy as np
import pytest

from cloth_render.dataset import exr


def test_round_trip_from_non_contiguous_view():
    rng = np.random.default_rng(0)
    img = rng.random((17, 23, 4), dtype=np.float32)
    view = img[..., 1:4]  # non-contiguous: the case OpenEXR 3.5 gets wrong unguarded
    data = exr.encode(view, ("R", "G", "B"), "float", "zip")
    back = exr.decode(data, ("R", "G", "B"))
    np.testing.assert_array_equal(back, view)


@pytest.mark.parametrize("compression", sorted(exr.LOSSLESS))
def test_half_round_trip_is_exact_for_lossless_codecs(compression):
    rng = np.random.default_rng(1)
    img = rng.random((9, 11, 3)).astype(np.float16)
    back = exr.decode(exr.encode(img, ("R", "G", "B"), "half", compression), ("R", "G", "B"))
    np.testing.assert_array_equal(back, img.astype(np.float32))


def test_single_channel_and_errors():
    z = np.linspace(0, 5, 12, dtype=np.float32).reshape(3, 4)
    back = exr.decode(exr.encode(z, ("Z",), "float"), ("Z",))
    np.testing.assert_array_equal(back[..., 0], z)
    with pytest.raises(exr.ExrError, match="lacks channels"):
        exr.decode(exr.encode(z, ("Z",), "float"), ("R",))
    with pytest.raises(exr.ExrError, match="does not match"):
        exr.encode(z, ("R", "G"), "float")
    with pytest.raises(exr.ExrError, match="cannot decode"):
        exr.decode(b"not an exr at all")
