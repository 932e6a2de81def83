"""Fabric presets (assets_manifest/fabrics.yaml) -> Blender cloth settings."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

from cloth_render.configio import ManifestError, load_mapping

FABRICS_YAML = Path(__file__).resolve().parents[2] / "assets_manifest" / "fabrics.yaml"
FIELDS = ("gsm", "tension", "compression", "shear", "bending", "damping", "bending_damping",
          "air", "friction", "self_friction")
# Optional keys and their defaults. thickness_mm: the cloth's thickness in the render (the
# simulation's cloth is a sheet): garments are given that shell so hems and open edges read
# as cloth (cloth_render/scene/shell.py).
OPTIONAL = {"thickness_mm": 0.0}


@dataclass(frozen=True)
class Fabric:
    name: str
    gsm: float
    tension: float
    compression: float
    shear: float
    bending: float
    damping: float
    bending_damping: float
    air: float
    friction: float
    self_friction: float
    thickness_mm: float = 0.0
    mass_scale: float = 1.0

    def to_dict(self) -> dict:
        return asdict(self)

    def cloth_settings(self, area_m2: float, n_vertices: int) -> dict:
        """ClothSettings attributes for a cloth of this area and vertex count."""
        vertex_mass = self.mass_scale * self.gsm / 1000.0 * area_m2 / max(n_vertices, 1)
        return {
            "mass": max(vertex_mass, 1e-5),
            "tension_stiffness": self.tension, "compression_stiffness": self.compression,
            "shear_stiffness": self.shear, "bending_stiffness": self.bending,
            "tension_damping": self.damping, "compression_damping": self.damping,
            "shear_damping": self.damping, "bending_damping": self.bending_damping,
            "air_damping": self.air,
        }


def load_fabrics(path: Path = FABRICS_YAML) -> dict[str, Fabric]:
    path = Path(path)
    raw = load_mapping(path, "fabric presets")
    if not isinstance(raw.get("fabrics"), dict) or not raw["fabrics"]:
        raise ManifestError(f"{path}: key 'fabrics' must map fabric names to settings")
    scale = raw.get("mass_scale", 1.0)
    if not isinstance(scale, (int, float)) or scale <= 0:
        raise ManifestError(f"{path}: key 'mass_scale' must be a positive number, got {scale!r}")
    out = {}
    for name, d in raw["fabrics"].items():
        if not isinstance(d, dict):
            raise ManifestError(f"{path}: fabrics.{name} must be a mapping")
        unknown = set(d) - set(FIELDS) - set(OPTIONAL)
        if unknown:
            raise ManifestError(f"{path}: fabrics.{name}: unknown key(s) {sorted(unknown)}")
        vals = {}
        for k in FIELDS + tuple(OPTIONAL):
            v = d.get(k, OPTIONAL.get(k))
            if not isinstance(v, (int, float)) or isinstance(v, bool) or v < 0:
                raise ManifestError(f"{path}: fabrics.{name}.{k} must be a number >= 0, got {v!r}")
            vals[k] = float(v)
        if vals["gsm"] <= 0:
            raise ManifestError(f"{path}: fabrics.{name}.gsm must be > 0")
        out[str(name)] = Fabric(str(name), mass_scale=float(scale), **vals)
    return out
