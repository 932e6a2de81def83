import numpy as np
import pytest

from cloth_render.scene.desc import MeshDesc, SceneDesc


def tri(**kw):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    return dict(name="cloth", vertices=v, faces=np.array([[0, 1, 2]], np.int32), seg_label=2) | kw


@pytest.mark.parametrize("change, message", [
    ({"vertices": np.array([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]], np.float32)}, "finite"),
    ({"faces": np.array([[0, 1, 3]], np.int32)}, "indices into 3 vertices"),
    ({"uv": np.zeros((1, 3), np.float32)}, "uv must be"),
    ({"material_index": np.zeros(2, np.int32)}, "one entry per face"),
])
def test_bad_meshes_are_refused_by_name(change, message):
    with pytest.raises(ValueError, match=f"mesh 'cloth': .*{message}"):
        MeshDesc(**tri(**change)).validate()


def test_duplicate_names_refused():
    with pytest.raises(ValueError, match="unique"):
        SceneDesc([MeshDesc(**tri()), MeshDesc(**tri())]).validate()
