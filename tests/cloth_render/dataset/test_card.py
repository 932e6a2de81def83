"""The dataset card (cloth_render/dataset/card.py): its YAML block, checksums, fields table, splits,
and the plain-webdataset reader it publishes, run on shards written by the project's own writer
(and, with Blender, on the smoke run's rendered shards)."""

from __future__ import annotations

import ast
import hashlib
import json
import re
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

import numpy as np
import pytest
import yaml

from cloth_render.dataset import card, card_fields, card_stats, card_text, shards
from cloth_render.dataset.passes import PASSES, Pass
from cloth_render.textures import load_library
from tests.helpers.dataset_fixture import make_dataset, meta, sample_arrays

ROOT = Path(__file__).resolve().parents[3]
REQUIRED_KEYS = {"pretty_name", "license", "task_categories", "size_categories", "tags", "configs"}
HF_LICENCES = {"cc0-1.0", "cc-by-4.0", "apache-2.0", "other"}
# What the published reader may import: the three packages it names and the standard library.
READER_IMPORTS = {"webdataset", "numpy", "OpenEXR"}


def write_card(root: Path) -> str:
    card.dataset_card(root, root / "preview", load_textures=load_library)
    return (root / "README.md").read_text()


def front_matter(text: str) -> dict:
    m = re.match(r"---\n(.*?)\n---\n", text, re.S)
    assert m, "the card does not open with a --- YAML block ---"
    return yaml.safe_load(m.group(1))


def section(text: str, heading: str) -> str:
    # sections are ## / ### headings (a `# ` line is a comment inside the reader's code)
    m = re.search(rf"^#{{2,}} {re.escape(heading)}\n(.*?)(?=^#{{2,}} |\Z)", text, re.S | re.M)
    assert m, f"no section {heading!r}"
    return m.group(1)


def code_block(text: str, lang: str = "") -> str:
    m = re.search(rf"```{lang}\n(.*?)```", text, re.S)
    assert m, f"no ```{lang} block"
    return m.group(1)


def members_in_shard(path: Path) -> set[str]:
    """Member suffixes straight from the tar (not through the project's reader)."""
    with tarfile.open(path) as tar:
        return {name.split(".", 1)[1] for name in tar.getnames()}


def run_reader(snippet: str, shard: Path, cwd: Path) -> subprocess.CompletedProcess:
    script = cwd / "read_shard.py"
    script.write_text(snippet)
    # -I: no PYTHONPATH, no cwd on sys.path; the reader finds only installed packages
    return subprocess.run([sys.executable, "-I", str(script), str(shard)], cwd=cwd, capture_output=True,
                          text=True, timeout=120)


def test_yaml_block_parses_and_carries_the_hugging_face_keys(tmp_path):
    make_dataset(tmp_path / "d", n_shards=2, per_shard=3)
    meta_block = front_matter(write_card(tmp_path / "d"))
    assert REQUIRED_KEYS <= set(meta_block)
    assert meta_block["license"] in HF_LICENCES and meta_block["license"] == "cc-by-4.0"   # Monk: CC-BY
    assert meta_block["size_categories"] == ["n<1K"]
    assert "image-to-image" in meta_block["task_categories"] and "intrinsic-images" in meta_block["tags"]
    files = meta_block["configs"][0]["data_files"]
    assert meta_block["configs"][0]["config_name"] == "default"
    assert files == [{"split": "train", "path": "shards/*.tar"}]


def test_size_categories_and_licence_follow_the_data():
    assert [card.size_category(n) for n in (0, 999, 1000, 5000, 99_999, 250_000)] == \
        ["n<1K", "n<1K", "1K<n<10K", "1K<n<10K", "10K<n<100K", "100K<n<1M"]
    assert card.dataset_licence({"CC0-1.0": 3}) == "cc-by-4.0"
    assert card.dataset_licence({"CC-BY-NC-4.0 someone": 1}) == "other"   # not a licence we can map


def test_checksums_in_the_card_and_sums_file_match_the_shards(tmp_path):
    root = tmp_path / "d"
    make_dataset(root, n_shards=3, per_shard=2)
    text = write_card(root)
    listed = [line.split("  ") for line in code_block(section(text, "Checksums")).splitlines()]
    truth = {f"shards/{p.name}": hashlib.sha256(p.read_bytes()).hexdigest() for p in shards.shard_paths(root)}
    assert {p: d for d, p in listed} == truth and len(listed) == 3
    assert (root / card.SUMS).read_text().splitlines() == [f"{d}  {p}" for d, p in listed]
    assert "All match index.json" in text
    # a shard changed behind the index's back: the card still lists what is on disk, and says so
    path = shards.shard_paths(root)[1]
    path.write_bytes(path.read_bytes()[:-512] + b"\x01" * 512)
    text = write_card(root)
    assert hashlib.sha256(path.read_bytes()).hexdigest() in section(text, "Checksums")
    assert "**1 differ from index.json" in text


def test_fields_table_has_a_described_row_for_every_member_of_the_shard(tmp_path):
    root = tmp_path / "d"
    make_dataset(root, n_shards=1, per_shard=2)
    text = write_card(root)
    rows = {m.group(1): m.group(0) for m in re.finditer(r"^\| `([^`]+)` \|.*$", text, re.M)}
    in_shard = members_in_shard(shards.shard_paths(root)[0])
    assert in_shard == set(rows), f"shard members {sorted(in_shard)} vs table rows {sorted(rows)}"
    for member, row in rows.items():
        assert card_fields.UNDOCUMENTED not in row, f"{member} has no description"
    assert "| `depth.exr` | Z float, EXR zip |" in text and "| `image.exr` | R, G, B half, EXR zip |" in text
    assert "| `seg.png` | L uint8, PNG |" in text


def test_every_pass_the_generator_can_write_has_a_row():
    assert set(PASSES) and {p.value for p in PASSES} | {"json"} <= set(card_fields.FIELDS)
    assert card_fields.field_of("albedo.exr") is card_fields.FIELDS["albedo"]
    assert card_fields.field_of("json") is card_fields.FIELDS["json"]
    assert card_fields.field_of("hair_mask.png") is None


def dataset_with_splits(root: Path, splits: list[str], per_shard: int) -> None:
    """make_dataset's samples with a `split` in each JSON, as the generator writes it (and so in
    index.json, which shards.shard_entry fills from the samples)."""
    (root / "shards").mkdir(parents=True)
    rng = np.random.default_rng(0)
    index = {"version": shards.INDEX_VERSION, "shards": {}}
    for sid in range(len(splits) // per_shard):
        keys, samples = [], []
        for j in range(per_shard):
            i = sid * per_shard + j
            key, m = f"fixture-{i:07d}", meta(f"fixture-{i:07d}", i)
            m["split"] = splits[i]
            samples.append(shards.encode_sample(shards.Sample(key, sample_arrays(rng), m)))
            keys.append(key)
        name = shards.SHARD_PATTERN.format(sid)
        entry = shards.shard_entry(name, shards.write_shard(root / "shards" / name, samples), samples, keys)
        assert entry[shards.SPLIT_FIELD] == dict(zip(keys, splits[sid * per_shard:(sid + 1) * per_shard]))
        index["shards"][name] = entry
    shards.save_index(root, index)


def test_split_counts_come_from_the_samples(tmp_path):
    dataset_with_splits(tmp_path / "a", ["train", "train", "val", "test"], per_shard=2)
    text = write_card(tmp_path / "a")
    assert "- train 2, val 1, test 1" in section(text, "Splits")
    # the second shard mixes val and test: the Hub config cannot name one split per file
    assert front_matter(text)["configs"][0]["data_files"] == [{"split": "train", "path": "shards/*.tar"}]
    dataset_with_splits(tmp_path / "b", ["train", "train", "test", "test"], per_shard=2)
    text = write_card(tmp_path / "b")
    assert "- train 2, test 2" in section(text, "Splits")
    assert front_matter(text)["configs"][0]["data_files"] == [
        {"split": "test", "path": ["shards/shard-000001.tar"]},
        {"split": "train", "path": ["shards/shard-000000.tar"]}]
    make_dataset(tmp_path / "c", n_shards=1, per_shard=2)
    assert "- not split" in section(write_card(tmp_path / "c"), "Splits")


def test_limitations_say_what_the_data_shows(tmp_path):
    st = {"ages": [0.55, 0.9], "identity": [2e-4, 6e-4]}
    assert card_stats.age_line(st).startswith("adults only") and "about 20–70 years" in card_stats.age_line(st)
    assert card_stats.age_line({"ages": [0.3, 0.9]}).startswith("INCLUDES BODIES UNDER 18")
    assert "within 6.0e-04 relative" in card_stats.identity_line(st)
    make_dataset(tmp_path / "d", n_shards=1, per_shard=2)
    lim = section(write_card(tmp_path / "d"), "Bias, Risks, and Limitations")
    assert "diffuse only" in lim and "rigid diffuse meshes" in lim and "10 to 11 per image in these samples" in lim


def test_citation_and_attribution(tmp_path):
    make_dataset(tmp_path / "d", n_shards=1, per_shard=1)
    text = write_card(tmp_path / "d")
    bib = code_block(section(text, "Citation"), "bibtex")
    assert bib.startswith("@misc{") and "Learning Intrinsic Images for Clothing" in bib
    assert "Jiang, Kuo and Wang, Zian and Yang, Xiaodong" in bib
    lic = section(text, "Licensing and Attribution")
    assert "Monk Skin Tone" in lic and "CC-BY 4.0" in lic and "Anny" in lic and "MakeHuman" in lic
    assert "textures: CC0-1.0 (1 uses)" in lic


def reader_of(text: str) -> str:
    return code_block(section(text, "Reading the shards without this package"), "python")


def test_the_published_reader_imports_nothing_of_this_project():
    tree = ast.parse(card_text.READ_SNIPPET)
    names = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    names |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert names - set(sys.stdlib_module_names) <= READER_IMPORTS, names


def test_the_readers_exr_gives_the_channels_in_r_g_b_order(tmp_path):
    """The identity holds whatever the channel order, so the order is checked on its own: the
    published `exr` function (taken from the card's text) against the project's decoder."""
    make_dataset(tmp_path / "d", n_shards=1, per_shard=1)
    tree = ast.parse(reader_of(write_card(tmp_path / "d")))
    defs = ast.Module([n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom, ast.FunctionDef))], [])
    scope: dict = {}
    exec(compile(defs, "reader", "exec"), scope)
    (key, members), = shards.iter_shard(shards.shard_paths(tmp_path / "d")[0])
    truth = shards.decode_sample(key, members)
    albedo = scope["exr"](members[f"{key}.albedo.exr"])
    assert albedo.dtype == np.float32 and np.array_equal(albedo, truth.passes[Pass.ALBEDO])
    assert np.ptp(albedo[..., 0] - albedo[..., 2]) > 0    # the fixture's channels differ: order shows
    assert np.array_equal(scope["exr"](members[f"{key}.depth.exr"])[..., 0], truth.passes[Pass.DEPTH])


def test_the_card_reader_reads_a_shard_and_checks_the_identity(tmp_path):
    root = tmp_path / "d"
    make_dataset(root, n_shards=1, per_shard=3)
    snippet = reader_of(write_card(root))
    assert snippet.strip() == card_text.READ_SNIPPET.strip()
    r = run_reader(snippet, shards.shard_paths(root)[0], tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "3 samples: image = albedo x shading; 32x32 float32"
    # a shard whose image is not albedo x shading: the reader says which sample
    rng = np.random.default_rng(1)
    bad = sample_arrays(rng)
    bad[Pass.IMAGE] = bad[Pass.IMAGE] * np.float16(1.01)
    members = shards.encode_sample(shards.Sample("bad-0000000", bad, meta("bad-0000000", 0)))
    shards.write_shard(tmp_path / "bad.tar", [members])
    r = run_reader(snippet, tmp_path / "bad.tar", tmp_path)
    assert r.returncode != 0 and "bad-0000000: image != albedo x shading" in r.stderr


def test_the_docs_page_shows_the_reader_the_card_publishes():
    page = (ROOT / "docs/dataset_card.md").read_text()
    assert card_text.READ_SNIPPET.strip() in page
    assert "```python\n" + card_text.READ_SNIPPET in page


@pytest.mark.blender
@pytest.mark.slow
def test_the_card_reader_on_the_smoke_runs_rendered_shards(reference_run, tmp_path):
    """The smoke run's Blender shards (conftest reference_run), copied so its directory stays as it is."""
    root = tmp_path / "run"
    shutil.copytree(reference_run[0], root)
    text = write_card(root)
    rows = set(re.findall(r"^\| `([^`]+)` \|", text, re.M))
    for path in shards.shard_paths(root):
        assert members_in_shard(path) <= rows
        r = run_reader(reader_of(text), path, tmp_path)
        assert r.returncode == 0, r.stderr
        n = json.loads((root / "index.json").read_text())["shards"][path.name]["n"]
        assert r.stdout.startswith(f"{n} samples: image = albedo x shading; 64x64")
    assert card_fields.UNDOCUMENTED not in text


def test_accessory_line_counts_samples_per_kind_and_failed_tries():
    from collections import Counter

    st = {"accessory": Counter({"(samples)": 4, "hair: bob": 3, "hair: crop": 1, "shoes: boots": 4, "bag: tote": 1}),
          "accessory_dropped": Counter({"hair long_wavy": 2})}
    line = card_stats.accessory_line(st)
    assert line.startswith("accessories, samples of 4 wearing each: bag 1 (25 %), hair 4 (100 %), shoes 4 (100 %)")
    assert "bob 3" in line and "crop 1" in line and "hair long_wavy 2" in line
    assert card_stats.accessory_line({"accessory": Counter()}).startswith("accessories: none recorded")
