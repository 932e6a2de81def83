"""Body phenotypes and skin albedos, drawn from ranges in assets_manifest/.

`bodies.yaml` gives one [min, max] range per Anny phenotype (gender, age,
muscle, weight, height, proportions, all in Anny's [0, 1] units); `skin_tones.yaml`
gives a palette of linear diffuse skin albedos with sampling weights. Both are
validated on load: one error naming the file and the key.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from cloth_render.configio import ManifestError, load_mapping

MANIFEST_DIR = Path(__file__).resolve().parents[2] / "assets_manifest"
BODIES_YAML = MANIFEST_DIR / "bodies.yaml"
SKIN_TONES_YAML = MANIFEST_DIR / "skin_tones.yaml"

PHENOTYPES = ("gender", "age", "muscle", "weight", "height", "proportions")


@dataclass(frozen=True)
class SkinTone:
    id: str
    albedo: tuple[float, float, float]   # linear RGB, diffuse
    weight: float


@dataclass(frozen=True)
class BodyRanges:
    phenotype: dict[str, tuple[float, float]]
    skin_tones: tuple[SkinTone, ...]
    # Multiplicative per-channel jitter (uniform in [1 - j, 1 + j]) on the
    # palette albedo, so two bodies of one tone are not bit-identical.
    skin_jitter: float = 0.0


@dataclass(frozen=True)
class BodySpec:
    phenotype: dict[str, float]
    skin_tone: str
    skin_albedo: tuple[float, float, float]

    def to_dict(self) -> dict[str, Any]:
        return {"phenotype": dict(self.phenotype), "skin_tone": self.skin_tone,
                "skin_albedo": list(self.skin_albedo)}

    @staticmethod
    def from_dict(d: dict[str, Any]) -> "BodySpec":
        return BodySpec({k: float(v) for k, v in d["phenotype"].items()}, str(d["skin_tone"]),
                        tuple(float(c) for c in d["skin_albedo"]))


def default_body(skin_tone: str = "mst-04", albedo=(0.50, 0.38, 0.28)) -> BodySpec:
    """Anny's mean body (every phenotype 0.5), for previews and tests."""
    return BodySpec({k: 0.5 for k in PHENOTYPES}, skin_tone, tuple(albedo))


def _fail(path, key: str, why: str):
    raise ManifestError(path, key, why)


def _number(path, key: str, v, lo: float = -np.inf, hi: float = np.inf) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        _fail(path, key, f"expected a finite number, got {v!r}")
    if not lo <= v <= hi:
        _fail(path, key, f"{v} is outside [{lo}, {hi}]")
    return float(v)


def _mapping(path, key: str, v) -> dict:
    if not isinstance(v, dict):
        _fail(path, key, f"expected a mapping, got {type(v).__name__}")
    return v


def read_manifest(path: Path) -> dict:
    """The YAML mapping in `path` (unreadable or malformed files: ManifestError naming the file)."""
    return load_mapping(path, "manifest")


def load_phenotype_ranges(path: Path = BODIES_YAML) -> dict[str, tuple[float, float]]:
    data = read_manifest(path)
    ph = _mapping(path, "phenotype", data.get("phenotype"))
    unknown = set(ph) - set(PHENOTYPES)
    if unknown:
        _fail(path, f"phenotype.{sorted(unknown)[0]}", f"unknown phenotype; Anny has {list(PHENOTYPES)}")
    out = {}
    for k in PHENOTYPES:
        if k not in ph:
            _fail(path, f"phenotype.{k}", "missing")
        r = ph[k]
        if not isinstance(r, (list, tuple)) or len(r) != 2:
            _fail(path, f"phenotype.{k}", f"expected [min, max], got {r!r}")
        lo = _number(path, f"phenotype.{k}[0]", r[0], 0.0, 1.0)
        hi = _number(path, f"phenotype.{k}[1]", r[1], 0.0, 1.0)
        if lo > hi:
            _fail(path, f"phenotype.{k}", f"min {lo} > max {hi}")
        out[k] = (lo, hi)
    return out


def load_skin_tones(path: Path = SKIN_TONES_YAML) -> tuple[tuple[SkinTone, ...], float]:
    data = read_manifest(path)
    tones = data.get("tones")
    if not isinstance(tones, list) or not tones:
        _fail(path, "tones", "expected a non-empty list")
    out, seen = [], set()
    for i, t in enumerate(tones):
        t = _mapping(path, f"tones[{i}]", t)
        for f in ("id", "albedo"):
            if f not in t:
                _fail(path, f"tones[{i}].{f}", "missing")
        tid = str(t["id"])
        if tid in seen:
            _fail(path, f"tones[{i}].id", f"duplicate id {tid!r}")
        seen.add(tid)
        a = t["albedo"]
        if not isinstance(a, (list, tuple)) or len(a) != 3:
            _fail(path, f"tones[{tid}].albedo", f"expected [r, g, b], got {a!r}")
        # Albedo 0 or 1 would break image = albedo * shading in dark or blown pixels.
        albedo = tuple(_number(path, f"tones[{tid}].albedo", c, 0.005, 0.95) for c in a)
        w = _number(path, f"tones[{tid}].weight", t.get("weight", 1.0), 0.0)
        out.append(SkinTone(tid, albedo, w))
    if sum(t.weight for t in out) <= 0:
        _fail(path, "tones[*].weight", "all weights are zero")
    jitter = _number(path, "jitter", data.get("jitter", 0.0), 0.0, 0.5)
    return tuple(out), jitter


def load_body_ranges(bodies: Path = BODIES_YAML, skin_tones: Path = SKIN_TONES_YAML) -> BodyRanges:
    tones, jitter = load_skin_tones(skin_tones)
    return BodyRanges(load_phenotype_ranges(bodies), tones, jitter)


def draw_body(rng: np.random.Generator, ranges: BodyRanges) -> BodySpec:
    """Phenotype uniform in each range; skin tone by palette weight, then jittered."""
    phenotype = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in ranges.phenotype.items()}
    w = np.array([t.weight for t in ranges.skin_tones], dtype=np.float64)
    tone = ranges.skin_tones[int(rng.choice(len(w), p=w / w.sum()))]
    scale = rng.uniform(1.0 - ranges.skin_jitter, 1.0 + ranges.skin_jitter, 3)
    albedo = tuple(float(np.clip(a * s, 0.005, 0.95)) for a, s in zip(tone.albedo, scale))
    return BodySpec(phenotype, tone.id, albedo)
