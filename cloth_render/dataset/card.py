"""The dataset card (DIR/README.md) in the Hugging Face layout, and DIR/SHA256SUMS.

A YAML metadata block (pretty_name, license, task_categories, size_categories, tags, configs /
data_files, ...), then summary, uses, structure (fields table from a real sample, splits, a plain
webdataset reader), limitations, size on disk, checksums, licences and attribution, citation, and
the histograms and contact sheet. Counts come from the data (card_stats.py), fixed words from
card_text.py, the fields table from card_fields.py.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import Callable

import numpy as np
import yaml

from cloth_render.atomic import atomic_write
from cloth_render.dataset import card_fields, card_stats, card_text, shards

SUMS = "SHA256SUMS"
SIZE_CATEGORIES = ((1_000, "n<1K"), (10_000, "1K<n<10K"), (100_000, "10K<n<100K"),
                   (1_000_000, "100K<n<1M"), (10_000_000, "1M<n<10M"))


def size_category(n: int) -> str:
    return next((name for limit, name in SIZE_CATEGORIES if n < limit), "n>10M")


def licence_ids(texture_licences: dict) -> set[str]:
    """Hugging Face licence ids of everything in the renders ('other' for what has none)."""
    spdx = {s for _, _, s in card_text.ASSET_LICENCES} | {str(t).split()[0] for t in texture_licences if t}
    return {card_text.HF_LICENCE.get(s, "other") for s in spdx}


def dataset_licence(texture_licences: dict) -> str:
    ids = licence_ids(texture_licences)
    if "other" in ids:
        return "other"
    return max(ids, key=card_text.STRICTNESS.index)


def data_files(st: dict) -> list[dict]:
    """configs[0].data_files: one entry per split when every shard holds a single split, else all
    shards as one `train` split (the per-sample split is then in each JSON and index.json)."""
    per = st["shard_splits"]
    if per and all(len(s) == 1 for s in per.values()):
        by: dict[str, list[str]] = {}
        for name, s in sorted(per.items()):
            by.setdefault(next(iter(s)), []).append(f"shards/{name}")
        return [{"split": s, "path": paths} for s, paths in sorted(by.items())]
    return [{"split": "train", "path": "shards/*.tar"}]


def metadata(st: dict, texture_licences: dict) -> dict:
    n = st["index"].get("n_samples", 0)
    return {
        "pretty_name": card_text.PRETTY_NAME,
        "license": dataset_licence(texture_licences),
        "task_categories": list(card_text.TASK_CATEGORIES),
        "size_categories": [size_category(n)],
        "tags": list(card_text.TAGS),
        "annotations_creators": ["machine-generated"],
        "source_datasets": ["original"],
        "configs": [{"config_name": "default", "data_files": data_files(st)}],
    }


def checksums(st: dict) -> list[tuple[str, str, bool]]:
    """(shards/<name>, sha256 computed now, whether index.json records the same)."""
    out = []
    for path in st["published"]:
        digest = shards.sha256_file(path)
        out.append((f"shards/{path.name}", digest, st["index"]["shards"].get(path.name, {}).get("sha256") == digest))
    return out


def gib_per_1k(bytes_per_sample: float) -> str:
    return f"{bytes_per_sample * 1000 / 2 ** 30:.2f} GiB"


def size_lines(st: dict) -> list[str]:
    n = st["index"].get("n_samples", 0)
    res = ", ".join(f"{r}²" for r in st["resolution"])
    lines = [f"- this dataset: {st['bytes'] / 2 ** 20:.1f} MiB in {len(st['published'])} shards, "
             f"{st['bytes'] / max(n, 1) / 2 ** 10:.0f} KiB per sample at {res}: "
             f"{gib_per_1k(st['bytes'] / max(n, 1))} per 1k samples (shard bytes / samples)"]
    lines.append(f"- measured on this project's renders at the paper's settings ({card_text.MEASURED_AT}):")
    for r, m in sorted(card_text.MEASURED_SIZE.items()):
        if m["bytes_per_sample"]:
            lines.append(f"  - {r}²: {m['bytes_per_sample'] / 2 ** 10:.0f} KiB per sample, "
                         f"{gib_per_1k(m['bytes_per_sample'])} per 1k samples ({m['how']})")
    return lines


def bar_plot(counter: Counter, title: str, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    items = sorted(counter.items(), key=lambda kv: (-kv[1], str(kv[0])))[:40]
    fig, ax = plt.subplots(figsize=(max(4, 0.35 * len(items) + 2), 3))
    ax.bar([str(k) for k, _ in items], [v for _, v in items], color="#4c72b0")
    ax.set_title(title)
    ax.tick_params(axis="x", rotation=70, labelsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def summary_lines(st: dict, families: Counter) -> list[str]:
    index = st["index"]
    n = index.get("n_samples", 0)
    secs = np.asarray(st["seconds_cycles"], float)
    secs = secs[np.isfinite(secs)]
    worker = Counter()
    for e in index["shards"].values():
        worker.update(e.get("seconds", {}))
    sim = worker.pop("drape_sim", 0.0)   # runs in the worker's side process, not inside its time
    return [
        f"- samples: **{n}** in {index.get('n_shards', 0)} shards; rejected: {index.get('n_rejected', 0)}",
        f"- resolution: {', '.join(f'{k}²' for k in st['resolution'])}; samples per pixel: "
        f"{', '.join(str(k) for k in st['spp'])}",
        f"- {card_stats.label_line(st)}",
        f"- render cost: Cycles {secs.mean() if secs.size else float('nan'):.2f} s per image (mean); "
        f"worker time per image: {sum(worker.values()) / max(n, 1):.2f} s "
        f"({', '.join(f'{k} {v / max(n, 1):.2f}' for k, v in worker.most_common())}); "
        f"cloth simulation beside it: {sim / max(n, 1):.2f} s per image",
        f"- garment types: {len(st['garment_type'])}; textures used: {len(st['texture'])} "
        f"from {len(families)} families; poses: {len(st['pose'])}; Monk skin tones: {len(st['skin_tone'])}",
        "- fit (measured ease at chest or hip, cloth_render/garments/fit.py): "
        + (", ".join(f"{k} {v}" for k, v in sorted(st["fit"].items())) or "not recorded (older run)"),
        f"- {card_stats.accessory_line(st)}",
        "- software: " + ", ".join(f"{k} {v}" for k, v in sorted(st["versions"].items())),
    ]


def structure_lines(st: dict) -> list[str]:
    lines = ["Each shard is a POSIX tar in WebDataset layout: the members of a sample share its key "
             "(`<key>.<member>`), one sample after another. index.json lists every shard's keys and the "
             "sha256 of every member.", ""]
    if st["sample"] is None:
        return lines + ["(no published sample to describe)"]
    key, members = st["sample"]
    return lines + [f"Members of a sample (stored as read from sample `{key}`):", "",
                    *card_fields.table(key, members)]


def dataset_card(root: Path, out: Path, load_textures: Callable | None = None) -> Path:
    """Write root/README.md and root/SHA256SUMS; the histograms go into `out`."""
    root, out = Path(root), Path(out)
    out.mkdir(parents=True, exist_ok=True)
    st = card_stats.collect(root)
    families, licences = card_stats.texture_families(st["texture"], load_textures)
    plots = {"garment_types.png": (st["garment_type"], "garment types"),
             "texture_families.png": (families, "texture families"),
             "poses.png": (st["pose"], "poses"),
             "light_counts.png": (st["lights"], "point lights per image"),
             "skin_tones.png": (st["skin_tone"], "Monk skin tones"),
             "fit_classes.png": (st["fit"], "garments per fit class (measured ease)")}
    for name, (counter, title) in plots.items():
        if counter:
            bar_plot(counter, title, out / name)
    sums = checksums(st)
    atomic_write(root / SUMS, "".join(f"{d}  {p}\n" for p, d, _ in sums).encode())
    stale = [p for p, _, same in sums if not same]
    rel = out.relative_to(root) if out.is_relative_to(root) else out
    lights = sorted(st["lights"])
    limitations = [card_stats.identity_line(st), card_stats.age_line(st), *card_text.LIMITATIONS]
    if lights:
        limitations.append(f"lighting: a sky hemisphere and point lights, {lights[0]} to {lights[-1]} per image in these samples")
    meta = yaml.safe_dump(metadata(st, licences), sort_keys=False, allow_unicode=True)
    lines = [
        "---", meta.rstrip(), "---", "",
        f"# Dataset Card for {card_text.PRETTY_NAME}: {root.name}", "",
        "## Dataset Summary", "",
        "Synthetic clothed people rendered by Blender Cycles with exact intrinsic labels: per pixel "
        "image = albedo × shading, plus coverage, garment/skin segmentation, normals and depth. "
        "Written by `python -m cloth_render.generate`; this card by `python -m cloth_render.preview`.", "",
        *summary_lines(st, families), "",
        "## Uses", "", "### Direct Use", "", *(f"- {u}" for u in card_text.DIRECT_USE), "",
        "### Out-of-Scope Use", "", *(f"- {u}" for u in card_text.OUT_OF_SCOPE), "",
        "## Dataset Structure", "", *structure_lines(st), "",
        "### Splits", "", f"- {card_stats.split_line(st)}", "",
        "### Reading the shards without this package", "",
        "Plain webdataset + numpy + OpenEXR; checks image = albedo × shading on every sample of a shard:", "",
        "```python", card_text.READ_SNIPPET.rstrip(), "```", "",
        "## Bias, Risks, and Limitations", "", *(f"- {x}" for x in limitations), "",
        "## Size on Disk", "", *size_lines(st), "",
        "## Checksums", "",
        f"sha256 of each shard, computed when this card was written; also in `{SUMS}` "
        f"(check with `sha256sum -c {SUMS}` in this directory). "
        + (f"**{len(stale)} differ from index.json: run `python -m cloth_render.validate`.**" if stale
           else "All match index.json."), "",
        "```", *(f"{d}  {p}" for p, d, _ in sums), "```", "",
        "## Licensing and Attribution", "",
        *(f"- {asset}: {text}" for asset, text, _ in card_text.ASSET_LICENCES),
        *(f"- textures: {lic} ({c} uses)" for lic, c in sorted(licences.items())),
        f"- the `license` above is the strictest of these ({', '.join(sorted(licence_ids(licences)))})", "",
        "## Citation", "", "```bibtex", card_text.BIBTEX, "```", "",
        "## Histograms", "",
        *(f"![{t}]({rel / name})" for name, (c, t) in plots.items() if c), "",
        "## Contact sheet", "", f"![samples]({rel / 'contact_sheet.png'})", "",
        "Columns: image (tone-mapped), albedo, shading (normalised), segmentation "
        "(skin, garments by layer).", "",
    ]
    card = root / "README.md"
    atomic_write(card, "\n".join(lines).encode())
    return card
