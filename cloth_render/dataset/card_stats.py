"""What the dataset card counts, read from the shards and index.json of a run directory.

One pass over every sample's JSON (histograms, splits, body ages, the identity error), the byte
sizes of the published shards, their sha256, and the members of one sample (the fields table).
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Callable

import numpy as np

from cloth_render.dataset import progress, shards

# Anny's age phenotype -> years, the anchors of assets_manifest/bodies.yaml (linear in between).
AGE_ANCHORS = ((-1 / 3, 0.0), (0.0, 1.0), (1 / 3, 11.0), (2 / 3, 25.0), (1.0, 90.0))
ADULT_YEARS = 18.0


def age_years(age: float) -> float:
    xs, ys = zip(*AGE_ANCHORS)
    return float(np.interp(age, xs, ys))


def collect(root: Path) -> dict:
    """Counters and lists over every published sample (see dataset_card for what each feeds)."""
    root = Path(root)
    index = shards.load_index(root)
    st = {"garment_type": Counter(), "texture": Counter(), "pose": Counter(), "lights": Counter(),
          "seconds_cycles": [], "resolution": Counter(), "spp": Counter(), "denoise": Counter(),
          "seconds_denoise": [], "versions": {}, "fit": Counter(), "skin_tone": Counter(), "ages": [],
          "identity": [], "split": Counter(), "shard_splits": {}, "sample": None,
          "accessory": Counter(), "accessory_dropped": Counter()}
    published = progress.progress(root).published
    for path in published:
        here = set()
        for key, members in shards.iter_shard(path):
            if st["sample"] is None:
                st["sample"] = (key, members)
            meta = json.loads(members[f"{key}.json"])
            spec = meta["spec"]
            for g in spec["drape"]["outfit"]["garments"]:
                st["garment_type"][g["garment_type"]] += 1
            for garment in spec["variant"]["textures"]:
                for c in garment:
                    st["texture"][c["texture_id"]] += 1
            for f in meta.get("fit", []):     # older runs: no measured fit; external meshes: none
                if "class" in f:
                    st["fit"][f"{f['class']} ({f['at']})"] += 1
            acc = meta.get("accessories") or {}     # older runs: none
            for it in acc.get("items", []):
                st["accessory"][f"{it['kind']}: {it['name']}"] += 1
            for why in acc.get("dropped", []):
                st["accessory_dropped"][why.split(":")[0]] += 1
            st["accessory"]["(samples)"] += 1 if "items" in acc else 0
            body = spec["drape"]["body"]
            if "age" in body.get("phenotype", {}):
                st["ages"].append(float(body["phenotype"]["age"]))
            if "skin_tone" in body:
                st["skin_tone"][body["skin_tone"]] += 1
            if "max_rel_error_stored" in meta.get("identity", {}):
                st["identity"].append(float(meta["identity"]["max_rel_error_stored"]))
            split = meta.get(shards.SPLIT_FIELD)   # index.json's entry mirrors it (shards.shard_entry)
            if split is not None:
                st["split"][split] += 1
                here.add(split)
            st["pose"][spec["drape"]["pose"]["name"]] += 1
            st["lights"][len(spec["variant"]["lighting"]["points"])] += 1
            st["resolution"][spec["render"].get("resolution")] += 1
            st["spp"][spec["render"].get("samples")] += 1
            st["denoise"][spec["render"].get("denoise", "none")] += 1   # older runs: no key, no denoiser
            st["seconds_denoise"].append(meta.get("seconds", {}).get("denoise", 0.0))
            st["seconds_cycles"].append(meta.get("seconds", {}).get("cycles", float("nan")))
            st["versions"] = meta.get("versions", {})
        st["shard_splits"][path.name] = here
    st["index"] = index
    st["published"] = published
    st["bytes"] = sum(p.stat().st_size for p in published)
    return st


def accessory_line(st: dict) -> str:
    """Samples with each accessory kind, and the item names (accessories/place.py)."""
    c = st.get("accessory", Counter())
    n = c.get("(samples)", 0)
    if not n:
        return "accessories: none recorded (older run, or switched off)"
    kinds = Counter()
    for k, v in c.items():
        if k != "(samples)":
            kinds[k.split(":")[0]] += v
    names = ", ".join(f"{k.split(': ')[1]} {v}" for k, v in sorted(c.items()) if k != "(samples)")
    dropped = st.get("accessory_dropped", Counter())
    tail = ("; tries that failed the gate (a fallback followed or the item was left off): "
            + ", ".join(f"{k} {v}" for k, v in sorted(dropped.items()))) if dropped else ""
    return (f"accessories, samples of {n} wearing each: "
            + ", ".join(f"{k} {v} ({100 * v / n:.0f} %)" for k, v in sorted(kinds.items()))
            + f" ({names}){tail}")


def split_line(st: dict) -> str:
    """'train 80, val 10, test 10' when samples carry a split, else 'not split'."""
    if not st["split"]:
        return "not split (no sample carries a `split`)"
    known = [f"{s} {st['split'][s]}" for s in shards.SPLITS if s in st["split"]]
    other = [f"{s} {n}" for s, n in sorted(st["split"].items()) if s not in shards.SPLITS]
    return ", ".join(known + other)


def age_line(st: dict) -> str:
    if not st["ages"]:
        return "body ages not recorded in the sample JSON"
    lo, hi = min(st["ages"]), max(st["ages"])
    who = "adults only" if age_years(lo) >= ADULT_YEARS else "INCLUDES BODIES UNDER 18"
    span = f"{lo:.2f}" if lo == hi else f"{lo:.2f}–{hi:.2f}"
    years = f"{age_years(lo):.0f}" if lo == hi else f"{age_years(lo):.0f}–{age_years(hi):.0f}"
    return f"{who}: Anny age phenotype {span}, about {years} years (anchors of assets_manifest/bodies.yaml)"


def identity_line(st: dict) -> str:
    """Diffuse only, and what that buys: the stored triple's measured identity error."""
    base = "diffuse only (no specular, sheen, transmission or subsurface scattering): image = albedo × shading"
    if not st["identity"]:
        return base
    return f"{base}, stored triple within {max(st['identity']):.1e} relative (max over samples, sample JSON `identity`)"


def label_line(st: dict) -> str:
    """What the image and shading are: Cycles' own passes, or albedo x denoised shading."""
    if set(st["denoise"]) <= {"none"}:
        return ("labels: Cycles' passes as rendered (render.denoise: none): image = albedo × shading "
                "exactly, shading carries the path-tracing noise of its samples per pixel")
    dn = np.asarray(st["seconds_denoise"], float)
    return (f"labels: render.denoise: shading on {st['denoise'].get('shading', 0)} samples: shading = "
            f"Intel Open Image Denoise of Cycles' light passes (guided by normals), image = albedo × "
            f"denoised shading (exact by construction, not Cycles' own image); denoising "
            f"{dn.mean() if dn.size else float('nan'):.2f} s per image")


def texture_families(ids: Counter, load_textures: Callable | None) -> tuple[Counter, dict]:
    """Texture-family histogram and licences of the textures used (from the texture manifest).

    `load_textures() -> TextureLibrary` is passed in by the CLI: this package holds the on-disk
    format and does not depend on the texture database."""
    fam, lic = Counter(), Counter()
    try:
        if load_textures is None:
            raise LookupError("no texture library given")
        lib = load_textures()
        for tid, c in ids.items():
            try:
                e = lib.by_id(tid)
                fam[e.family] += c
                lic[e.licence] += c
            except KeyError:
                fam["(not in manifest)"] += c
    except Exception as exc:  # the card must still be written without the manifest
        fam["(manifest unavailable: %s)" % type(exc).__name__] += sum(ids.values())
    return fam, dict(lic)
