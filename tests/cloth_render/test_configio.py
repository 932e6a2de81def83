from dataclasses import dataclass

import pytest

from cloth_render.configio import ConfigError, bounded, from_dict, safe_path


def test_safe_path_refuses_escapes(tmp_path):
    root = tmp_path / "assets"
    (root / "meshes").mkdir(parents=True)
    (root / "meshes/ok.obj").write_text("v 0 0 0\n")
    (tmp_path / "secret.obj").write_text("v 1 1 1\n")
    (root / "meshes/link.obj").symlink_to(tmp_path / "secret.obj")
    assert safe_path(root, "meshes/ok.obj", "m.yaml", "models[0].source") == (root / "meshes/ok.obj").resolve()
    for bad in ("../secret.obj", str(tmp_path / "secret.obj"), "meshes/link.obj"):
        with pytest.raises(ConfigError, match=r"m.yaml: models\[0\].source: .*outside the asset root"):
            safe_path(root, bad, "m.yaml", "models[0].source")
    with pytest.raises(ConfigError, match="must be a non-empty path"):
        safe_path(root, "", "m.yaml", "k")


@dataclass(frozen=True)
class Inner:
    rate: float = bounded(0.5, 0.0, 1.0)


@dataclass(frozen=True)
class Outer:
    name: str = "x"
    inner: Inner = Inner()
    sizes: tuple[int, ...] = ()


def test_from_dict_nested_errors_name_the_dotted_key():
    assert from_dict(Outer, {"inner": {"rate": 1}, "sizes": [1, 2]}, "f.yaml") == Outer("x", Inner(1.0), (1, 2))
    with pytest.raises(ConfigError, match=r"f.yaml: inner.rate: 2.0 is above the maximum 1.0"):
        from_dict(Outer, {"inner": {"rate": 2}}, "f.yaml")
    with pytest.raises(ConfigError, match=r"f.yaml: sizes\[1\]: expected int, got 'b'"):
        from_dict(Outer, {"sizes": [1, "b"]}, "f.yaml")
    with pytest.raises(ConfigError, match=r"f.yaml: inner: expected a mapping"):
        from_dict(Outer, {"inner": 3}, "f.yaml")
    with pytest.raises(ConfigError, match="expected true/false"):
        from_dict(_Flag, {"on": "yes"}, "f.yaml")


@dataclass(frozen=True)
class _Flag:
    on: bool = False
