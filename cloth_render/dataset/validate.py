"""`python -m cloth_render.validate DIR`: trust every sample of a dataset, or say which and why.

Each sample gets at most one problem, the most specific one found (a missing
member, then undecodable, non-finite, shape, range, identity, coverage, spec,
and only then a bare checksum mismatch), so one corruption reads as one line.
`--fix` quarantines bad samples: their members move to DIR/quarantine/ with a
reason file and the shard is rewritten without them; nothing is deleted.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from cloth_render import logs, pathargs
from cloth_render.dataset import intrinsics, runlock, shards
from cloth_render.dataset.progress import progress as published_view
from cloth_render.dataset.passes import PASSES, SEG_FIRST_GARMENT, SEG_LAST_GARMENT, Pass, Storage

log = logging.getLogger(__name__)

REQUIRED_SPEC = {
    "spec": {"key": None, "run_id": None, "render": None,
             "drape": {"body": None, "pose": None, "outfit": None, "seed": None},
             "variant": {"textures": None, "lighting": None, "camera": None, "render_seed": None}},
    "realised": None, "versions": None,
}
MIN_FOREGROUND = 0.005   # a sample whose subject covers less than 0.5 % of the frame is useless


@dataclass(frozen=True)
class Problem:
    shard: str
    key: str
    check: str
    detail: str

    def __str__(self) -> str:
        return f"{self.shard}: {self.key or '-'}: {self.check}: {self.detail}"


def _missing_keys(d, tree, prefix="") -> list[str]:
    out = []
    for k, sub in tree.items():
        if not isinstance(d, dict) or k not in d:
            out.append(prefix + k)
        elif sub:
            out += _missing_keys(d[k], sub, prefix + k + ".")
    return out


def expected_passes(root: Path) -> tuple[Pass, ...]:
    cfg = root / "config.yaml"
    if cfg.exists():
        names = (yaml.safe_load(cfg.read_text()) or {}).get("render", {}).get("passes")
        if names:
            return tuple(Pass(p) for p in names)
    from cloth_render.dataset.passes import DEFAULT_PASSES

    return DEFAULT_PASSES


def check_sample(key: str, members: dict[str, bytes], passes: tuple[Pass, ...],
                 resolution: int | None) -> tuple[str, str] | None:
    """(check, detail) of the first problem of one sample, or None."""
    names = [PASSES[p].member(key) for p in passes] + [f"{key}.json"]
    missing = [n for n in names if n not in members]
    if missing:
        return "missing member", ", ".join(missing)
    try:
        s = shards.decode_sample(key, members, passes)
    except shards.ShardError as exc:
        return "undecodable", str(exc).split(": ", 2)[-1]
    except json.JSONDecodeError as exc:
        return "undecodable", f"{key}.json: {exc}"
    p = s.passes
    for kind, arr in p.items():
        if PASSES[kind].storage is not Storage.UINT8 and not np.isfinite(arr).all():
            return "non-finite", f"{kind.value}: {int((~np.isfinite(arr)).sum())} values"
    shapes = {k.value: a.shape[:2] for k, a in p.items()}
    if len(set(shapes.values())) != 1:
        return "shape", f"passes disagree: {shapes}"
    h, w = next(iter(shapes.values()))
    if resolution and (h, w) != (resolution, resolution):
        return "shape", f"{h}x{w}, config says {resolution}x{resolution}"
    alpha = p[Pass.ALPHA]
    ranges = {Pass.ALBEDO: (0.0, 1.0), Pass.ALPHA: (0.0, 1.0), Pass.IMAGE: (0.0, None),
              Pass.SHADING: (0.0, None), Pass.DEPTH: (0.0, None)}
    for kind, (lo, hi) in ranges.items():
        if kind in p:
            a = p[kind]
            if a.min() < lo - 1e-3 or (hi is not None and a.max() > hi + 1e-3):
                return "range", f"{kind.value} spans [{a.min():.4g}, {a.max():.4g}], expected [{lo}, {hi or 'inf'}]"
    if Pass.NORMAL in p:
        norm = np.linalg.norm(p[Pass.NORMAL], axis=-1)
        if norm.max() > 1.02:
            return "range", f"normal length up to {norm.max():.3f}"
    rep = intrinsics.check(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], alpha)
    if not rep.ok:
        return "identity", rep.reason()
    fg = alpha > 0.5
    if fg.mean() < MIN_FOREGROUND:
        return "coverage", f"foreground covers {100 * fg.mean():.2f} % of the frame"
    if Pass.SEGMENTATION in p:
        seg = p[Pass.SEGMENTATION]
        if (seg[fg] == 0).mean() > 0.01:
            return "coverage", f"{100 * (seg[fg] == 0).mean():.1f} % of foreground pixels have no label"
        if not ((seg >= SEG_FIRST_GARMENT) & (seg <= SEG_LAST_GARMENT)).any():   # hair or a bag is no garment
            return "coverage", "no garment pixel in the segmentation"
    missing_spec = _missing_keys(s.meta, REQUIRED_SPEC)
    if missing_spec:
        return "spec", "json lacks " + ", ".join(missing_spec)
    return None


def validate(root: Path, progress: bool = True) -> tuple[list[Problem], dict]:
    root = Path(root)
    problems: list[Problem] = []
    try:
        index = shards.load_index(root)
        view = published_view(root)
    except shards.ShardError as exc:
        return [Problem("index.json", "", "index", str(exc))], {}
    passes = expected_passes(root)
    res = None
    if (root / "config.yaml").exists():
        res = (yaml.safe_load((root / "config.yaml").read_text()) or {}).get("render", {}).get("resolution")
    on_disk = {p.name: p for p in shards.shard_paths(root)}
    stats = Counter()
    for name in sorted(set(index["shards"]) - set(on_disk)):
        problems.append(Problem(name, "", "index", "listed in index.json but missing on disk"))
    if view.writer is None:   # beside a running job such a shard is one about to be published
        for name in sorted(set(on_disk) - set(index["shards"])):
            problems.append(Problem(name, "", "index", "shard on disk is not in index.json"))
    items = sorted(set(on_disk) & set(index["shards"]))
    if progress:
        from tqdm import tqdm

        items = tqdm(items, unit="shard", desc="validating")
    for name in items:
        entry = index["shards"][name]
        stats["shards"] += 1
        found_keys, shard_problems = [], []
        try:
            for key, members in shards.iter_shard(on_disk[name]):
                found_keys.append(key)
                stats["samples"] += 1
                bad = check_sample(key, members, passes, res)
                if bad is None:
                    want = entry.get("members", {}).get(key, {})
                    changed = sorted(n for n, b in members.items() if want.get(n) != shards.sha256(b))
                    if changed:
                        bad = ("checksum", f"members differ from index.json: {', '.join(changed)}")
                if bad:
                    shard_problems.append(Problem(name, key, *bad))
        except shards.ShardError as exc:
            shard_problems.append(Problem(name, "", "undecodable", str(exc)))
        for key in sorted(set(entry["keys"]) - set(found_keys)):
            shard_problems.append(Problem(name, key, "missing sample", "in index.json but not in the shard"))
        for key in sorted(set(found_keys) - set(entry["keys"])):
            shard_problems.append(Problem(name, key, "index", "in the shard but not in index.json"))
        if not shard_problems and shards.sha256(on_disk[name].read_bytes()) != entry.get("sha256"):
            shard_problems.append(Problem(name, "", "checksum", "shard sha256 differs from index.json"))
        problems += shard_problems
    stats["problems"] = len(problems)
    out = dict(stats)
    if view.note():
        out["note"] = view.note()
    return problems, out


def quarantine(root: Path, problems: list[Problem]) -> int:
    """Move bad samples out of their shards into DIR/quarantine/, update the index. Returns count."""
    root = Path(root)
    by_shard: dict[str, dict[str, Problem]] = {}
    for pr in problems:
        if pr.key and pr.check not in ("missing sample", "index"):
            by_shard.setdefault(pr.shard, {})[pr.key] = pr
    index = shards.load_index(root)
    moved = 0
    for name, bad in by_shard.items():
        path = root / "shards" / name
        qdir = root / "quarantine" / name.removesuffix(".tar")
        qdir.mkdir(parents=True, exist_ok=True)
        keep_keys, keep = [], []
        for key, members in shards.iter_shard(path):
            if key in bad:
                shards.write_shard(qdir / f"{key}.tar", [members])
                (qdir / f"{key}.reason.json").write_text(json.dumps(bad[key].__dict__, indent=1))
                moved += 1
            else:
                keep_keys.append(key)
                keep.append(members)
        digest = shards.write_shard(path, keep)
        old = index["shards"].get(name, {})
        entry = shards.shard_entry(name, digest, keep, keep_keys)
        entry.update({k: old[k] for k in ("rejected", "indices", "seconds") if k in old})
        entry["quarantined"] = sorted(set(old.get("quarantined", [])) | set(bad))
        index["shards"][name] = entry
    shards.save_index(root, index)
    return moved


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cloth_render.validate",
                                 description="Check every shard and sample of a generated dataset.")
    ap.add_argument("dir", type=Path, help="a generator output directory (holds index.json and shards/)")
    ap.add_argument("--fix", action="store_true",
                    help="quarantine bad samples into DIR/quarantine/ (moved, never deleted) and update the index")
    ap.add_argument("--rebuild-index", action="store_true", help="recreate index.json from the shards first")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    logs.inherit()          # $CLOTH_LOG_LEVEL (default INFO); docs/logging.md
    try:
        pathargs.existing_dir(args.dir, "DIR")
        if args.fix or args.rebuild_index:
            pathargs.output_dir(args.dir, "DIR")
            writer = runlock.holder(args.dir)
            if writer is not None:   # two writers of index.json would lose each other's entries
                raise ValueError(f"{args.dir}: a generate run is writing it ({writer}); "
                                 f"--fix and --rebuild-index must wait until it ends")
    except ValueError as exc:
        log.error("%s", exc)
        return 2
    if not (args.dir / "shards").is_dir():
        log.error("%s: no shards/ directory; is this a cloth_render output directory?", args.dir)
        return 2
    if args.rebuild_index:
        shards.rebuild_index(args.dir)
    problems, stats = validate(args.dir, progress=not args.no_progress)
    for pr in problems:
        print(pr)
    print(f"{stats.get('samples', 0)} samples in {stats.get('shards', 0)} shards checked: "
          f"{len(problems)} problem(s)" + ("" if problems else " — all good"))
    if stats.get("note"):
        print(f"note: {stats['note']}")
    if problems and args.fix:
        print(f"quarantined {quarantine(args.dir, problems)} sample(s) into {args.dir / 'quarantine'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
