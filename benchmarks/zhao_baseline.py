"""Zhao et al. 2012 (train/evaluation/zhao.py): seconds per photo beside Retinex, and MIT LMSE.

    python benchmarks/zhao_baseline.py --photos ../shared/data/ccp/photos -n 8 --mit ../shared/data/mit_intrinsic

Photos (whole frame, as the real test set runs them): wall and CPU seconds of zhao, split into
building the system (chromaticity, texture groups, matrix) and the multigrid solve, and of grey and
colour Retinex on the same photo in the same run, so a loaded machine slows all alike; the load
average is printed with them. MIT (inside each object's mask): LMSE of the three, and the largest
difference of log R between zhao's multigrid and direct solves.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from train.evaluation import baselines as bl  # noqa: E402
from train.evaluation import mit, zhao  # noqa: E402
from train.evaluation.evaluate import read_srgb_image  # noqa: E402


def timed(fn, *args):
    w, c = time.perf_counter(), time.process_time()
    out = fn(*args)
    return out, time.perf_counter() - w, time.process_time() - c


def photo_rows(files: list[Path]) -> list[dict]:
    rows = []
    z = zhao.Zhao()
    for f in files:
        _, image = read_srgb_image(f)
        mask = np.ones(image.shape[:2], bool)
        row = {"photo": f.stem, "size": f"{image.shape[1]}x{image.shape[0]}"}
        (i, a, b, k), row["system_wall"], row["system_cpu"] = timed(z.system, image.astype(np.float64), mask)
        _, row["solve_wall"], row["solve_cpu"] = timed(zhao.solve_with_groups, a, b, k, z.solver, z.tol)
        for name, method in (("zhao", z), ("retinex", bl.GreyRetinex()), ("retinex-color", bl.ColourRetinex())):
            _, row[f"{name}_wall"], row[f"{name}_cpu"] = timed(method, image, None)
        row["load"] = os.getloadavg()[0]
        rows.append(row)
        print(f"{row['photo']} {row['size']}  zhao {row['zhao_wall']:5.2f} s (cpu {row['zhao_cpu']:5.2f}; "
              f"system {row['system_wall']:.2f}, solve {row['solve_wall']:.2f})  retinex {row['retinex_wall']:5.2f} s "
              f"(cpu {row['retinex_cpu']:5.2f})  retinex-color {row['retinex-color_wall']:5.2f} s "
              f"(cpu {row['retinex-color_cpu']:5.2f})  load {row['load']:.1f}", flush=True)
    return rows


def mit_rows(root: Path) -> None:
    means = {}
    for d in mit.find_objects(root):
        o = mit.load_object(d)
        line = [f"{o.name:<8}"]
        for name, method in (("zhao", zhao.Zhao()), ("retinex", bl.GreyRetinex()),
                             ("retinex-color", bl.ColourRetinex())):
            (r, s), wall, _ = timed(method, o.image, o.mask)
            sc = mit.lmse(o.reflectance, o.shading, r, s, o.mask)
            means.setdefault(name, []).append(sc)
            line.append(f"{name} R {sc['LMSE_R']:.4f} S {sc['LMSE_S']:.4f} LMSE {sc['LMSE']:.4f} ({wall:.2f} s)")
        r_direct, _ = zhao.Zhao(solver="direct")(o.image, o.mask)
        r_amg, _ = zhao.Zhao()(o.image, o.mask)
        diff = np.abs(np.log(r_amg.mean(-1)[o.mask]) - np.log(r_direct.mean(-1)[o.mask])).max()
        print("  ".join(line) + f"  zhao amg-direct max|dlogR| {diff:.1e}", flush=True)
    for name, scores in means.items():
        print(f"mean     {name:<14} " + "  ".join(f"{c} {np.mean([s[c] for s in scores]):.4f}"
                                                  for c in ("LMSE_R", "LMSE_S", "LMSE")))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--photos", type=Path, help="folder of photos (e.g. CCP's photos/)")
    p.add_argument("--first", default="0451", help="first photo id (default 0451, the validation photos)")
    p.add_argument("-n", type=int, default=8, help="photos to time")
    p.add_argument("--mit", type=Path, help="MIT Intrinsic Images folder")
    a = p.parse_args(argv)
    if a.photos:
        files = [f for f in sorted(a.photos.glob("*.jpg")) if f.stem >= a.first][: a.n]
        if not files:
            p.error(f"--photos {a.photos}: no .jpg from {a.first} on")
        rows = photo_rows(files)
        for key in ("zhao", "retinex", "retinex-color"):
            wall = np.median([r[f"{key}_wall"] for r in rows])
            cpu = np.median([r[f"{key}_cpu"] for r in rows])
            print(f"median over {len(rows)} photos: {key:<14} {wall:.2f} s wall, {cpu:.2f} s CPU")
    if a.mit:
        mit_rows(a.mit)
    return 0


if __name__ == "__main__":
    sys.exit(main())
