"""The garment catalogue (assets_manifest/garments.yaml) and outfit drawing.

A manifest lists garment *models*: a template type with fixed parameters and a fabric (so a
model id names one reproducible garment), or an external mesh.  Outfits are drawn from it:
a dress, or a top over a bottom, sometimes with an outer layer (jacket) over either.
Layers: bottom 0, top 1 (worn over the waistband), dress 0, outer above the rest; a scarf
(drawn with the drape's accessories, not with the outfit) goes over everything.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cloth_render.configio import ConfigError, ManifestError, load_mapping, safe_path
from cloth_render.garments.fabrics import FABRICS_YAML, Fabric, load_fabrics
from cloth_render.garments.spec import GarmentSpec, OutfitSpec
from cloth_render.garments.templates import TEMPLATES

GARMENTS_YAML = Path(__file__).resolve().parents[2] / "assets_manifest" / "garments.yaml"
ROLES = ("top", "bottom", "dress", "outer", "scarf")


@dataclass(frozen=True)
class Model:
    model_id: str
    garment_type: str
    role: str
    params: dict[str, float]
    fabric: Fabric
    source: str = ""  # external meshes only


@dataclass(frozen=True)
class Catalogue:
    models: tuple[Model, ...]
    fabrics: dict[str, Fabric]
    dress_probability: float = 0.25
    outer_probability: float = 0.2
    path: str = ""

    def by_role(self, role: str) -> list[Model]:
        return [m for m in self.models if m.role == role]

    def get(self, model_id: str) -> Model:
        for m in self.models:
            if m.model_id == model_id:
                return m
        raise KeyError(f"{self.path}: no garment model {model_id!r}")

    @property
    def types(self) -> list[str]:
        """Garment types, sorted; scarves (added by accessories, not drawn in outfits) last, so
        plans made type by type from one stream (garments rates) keep the other types' draws."""
        return sorted({m.garment_type for m in self.models}, key=lambda t: (t == "scarf", t))


def _fail(path, key: str, why: str):
    raise ManifestError(f"{path}: {key}: {why}")


def _number(path, key, v, lo=-np.inf, hi=np.inf) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v) or not lo <= v <= hi:
        _fail(path, key, f"must be a number in [{lo}, {hi}], got {v!r}")
    return float(v)


def _model(path: Path, i: int, raw, fabrics: dict[str, Fabric]) -> Model:
    where = f"models[{i}]"
    if not isinstance(raw, dict):
        _fail(path, where, "must be a mapping with id, type, fabric, params")
    unknown = set(raw) - {"id", "type", "fabric", "params", "role", "source"}
    if unknown:
        _fail(path, where, f"unknown key(s) {sorted(unknown)}")
    mid = raw.get("id")
    if not isinstance(mid, str) or not mid:
        _fail(path, f"{where}.id", "must be a non-empty string")
    where = f"models[{i}] ({mid})"
    gtype = raw.get("type")
    fab = raw.get("fabric")
    if fab not in fabrics:
        _fail(path, f"{where}.fabric", f"unknown fabric {fab!r}; known: {sorted(fabrics)}")
    if gtype == "external":
        role = raw.get("role")
        if role not in ROLES:
            _fail(path, f"{where}.role", f"external garments need a role in {ROLES}, got {role!r}")
        src = raw.get("source")
        if not isinstance(src, str) or not src:
            _fail(path, f"{where}.source", "external garments need a mesh path (OBJ, glTF/GLB, PLY)")
        try:
            full = safe_path(path.parent, src, path, f"{where}.source")
        except ConfigError as exc:
            raise ManifestError(str(exc)) from None
        from cloth_render.garments.external import (
            load_external,  # validates now: a bad file fails at load time
        )

        try:
            load_external(full, name=mid)
        except ValueError as exc:
            _fail(path, f"{where}.source", str(exc))
        return Model(mid, "external", role, {}, fabrics[fab], str(full))
    if gtype not in TEMPLATES:
        _fail(path, f"{where}.type", f"unknown garment type {gtype!r}; known: {sorted(TEMPLATES)} or 'external'")
    tmpl = TEMPLATES[gtype]
    params = raw.get("params")
    if not isinstance(params, dict):
        _fail(path, f"{where}.params", "must be a mapping")
    missing = set(tmpl.PARAM_RANGES) - set(params)
    extra = set(params) - set(tmpl.PARAM_RANGES)
    if missing or extra:
        _fail(path, f"{where}.params", f"missing {sorted(missing)}, unknown {sorted(extra)} "
                                       f"(a {gtype} takes {sorted(tmpl.PARAM_RANGES)})")
    vals = {k: _number(path, f"{where}.params.{k}", params[k], *tmpl.PARAM_RANGES[k]) for k in sorted(params)}
    role = raw.get("role", tmpl.ROLE)
    if role != tmpl.ROLE:
        _fail(path, f"{where}.role", f"a {gtype} is a {tmpl.ROLE}, not {role!r}")
    return Model(mid, gtype, role, vals, fabrics[fab])


def load_catalogue(manifest: Path = GARMENTS_YAML, fabrics: Path = FABRICS_YAML,
                   types: tuple[str, ...] | list[str] = ()) -> Catalogue:
    """Read and check the manifest; `types` keeps only those garment types (empty: all)."""
    path = Path(manifest)
    table = load_fabrics(fabrics)
    raw = load_mapping(path, "garment manifest")
    if not isinstance(raw.get("models"), list) or not raw["models"]:
        _fail(path, "models", "must be a non-empty list of garment models")
    models = [_model(path, i, m, table) for i, m in enumerate(raw["models"])]
    ids = [m.model_id for m in models]
    dup = sorted({x for x in ids if ids.count(x) > 1})
    if dup:
        _fail(path, "models", f"duplicate ids {dup}")
    rules = raw.get("outfits", {}) or {}
    if not isinstance(rules, dict) or set(rules) - {"dress_probability", "outer_probability"}:
        _fail(path, "outfits", "may only set dress_probability and outer_probability")
    known = set(TEMPLATES) | {"external"}
    bad = [t for t in types if t not in known]
    if bad:
        _fail(path, "types", f"unknown garment type(s) {bad}; known: {sorted(known)}")
    if types:
        models = [m for m in models if m.garment_type in types]
        if not models:
            _fail(path, "models", f"no model of the requested types {list(types)}")
    return Catalogue(tuple(models), table,
                     _number(path, "outfits.dress_probability", rules.get("dress_probability", 0.25), 0, 1),
                     _number(path, "outfits.outer_probability", rules.get("outer_probability", 0.2), 0, 1),
                     str(path))


def garment_spec(m: Model, layer: int) -> GarmentSpec:
    fabric = {k: v for k, v in m.fabric.to_dict().items() if k != "name"}
    return GarmentSpec(m.model_id, m.garment_type, dict(m.params), m.fabric.name, layer, 1, fabric, m.source)


def draw_outfit(rng: np.random.Generator, cat: Catalogue) -> OutfitSpec:
    """A dress, or a bottom + a top, then maybe an outer layer; whatever the catalogue holds."""
    pick = lambda ms: ms[int(rng.integers(len(ms)))]  # noqa: E731
    tops, bottoms, dresses, outers = (cat.by_role(r) for r in ("top", "bottom", "dress", "outer"))
    use_dress = bool(dresses) and (not (tops and bottoms) or rng.random() < cat.dress_probability)
    if use_dress:
        chosen = [pick(dresses)]
    elif tops and bottoms:
        chosen = [pick(bottoms), pick(tops)]
    else:
        chosen = [pick(tops or bottoms or outers)]
    if outers and chosen[0].role != "outer" and rng.random() < cat.outer_probability:
        chosen.append(pick(outers))
    return OutfitSpec(tuple(garment_spec(m, layer) for layer, m in enumerate(chosen)))


def with_scarf(outfit: OutfitSpec, rng: np.random.Generator, cat: Catalogue) -> OutfitSpec:
    """The outfit with one of the catalogue's scarves over its outermost layer (unchanged when the
    catalogue holds none, e.g. a run restricted to other types)."""
    scarves = cat.by_role("scarf")
    if not scarves:
        return outfit
    m = scarves[int(rng.integers(len(scarves)))]
    return OutfitSpec(outfit.garments + (garment_spec(m, len(outfit.garments)),))


def generate_models(rng: np.random.Generator, per_type: int) -> list[dict]:
    """Manifest entries: `per_type` models of every template, parameters uniform in range."""
    out = []
    for gtype, tmpl in TEMPLATES.items():
        for k in range(per_type):
            params = {p: round(float(rng.uniform(lo, hi)), 3) for p, (lo, hi) in tmpl.PARAM_RANGES.items()}
            fabric = tmpl.FABRICS[int(rng.integers(len(tmpl.FABRICS)))]
            out.append({"id": f"{gtype}-{k:03d}", "type": gtype, "fabric": fabric, "params": params})
    return out
