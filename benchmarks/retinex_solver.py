"""Retinex's Poisson solve: algebraic multigrid vs scipy's sparse direct solve, side by side.

    python benchmarks/retinex_solver.py --mit ../shared/data/mit_intrinsic --photos ../shared/data/ccp/photos -n 4

For each MIT object (inside its mask, as the evaluator runs it) and each photo (whole
frame, as the real test set runs it): seconds per method and solver, the speed-up, the
largest difference of R and S between the two solvers, and on MIT the LMSE of both.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from train.evaluation import baselines as bl  # noqa: E402
from train.evaluation import mit  # noqa: E402
from train.evaluation.evaluate import read_srgb_image  # noqa: E402


def run(cls, image, mask, solver):
    t = time.perf_counter()
    r, s = cls(solver=solver)(image, mask)
    return r, s, time.perf_counter() - t


def compare(name: str, image, mask, truth=None) -> list[str]:
    lines = []
    for cls in (bl.GreyRetinex, bl.ColourRetinex):
        r0, s0, t0 = run(cls, image, mask, "direct")
        r1, s1, t1 = run(cls, image, mask, "amg")
        diff = max(float(np.abs(r1 - r0).max()), float(np.abs(s1 - s0).max()))
        extra = ""
        if truth is not None:
            a = mit.lmse(*truth, r0, s0, mask)["LMSE"]
            b = mit.lmse(*truth, r1, s1, mask)["LMSE"]
            extra = f"  LMSE direct {a:.6f} amg {b:.6f}"
        lines.append(f"{name:<12} {cls.__name__:<14} direct {t0:6.2f} s  amg {t1:6.2f} s  "
                     f"x{t0 / t1:5.1f}  max|diff| {diff:.1e}{extra}")
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mit", type=Path, help="MIT Intrinsic Images folder")
    p.add_argument("--photos", type=Path, help="folder of photos (e.g. CCP's photos/)")
    p.add_argument("-n", type=int, default=4, help="photos to time")
    a = p.parse_args(argv)
    speedups = []
    if a.mit:
        for d in mit.find_objects(a.mit):
            o = mit.load_object(d)
            for line in compare(o.name, o.image, o.mask, (o.reflectance, o.shading)):
                print(line)
    if a.photos:
        for f in sorted(a.photos.glob("*.jpg"))[: a.n]:
            _, image = read_srgb_image(f)
            for line in compare(f.stem, image, None):
                print(line)
                speedups.append(float(line.split(" x")[1].split()[0]))
    if speedups:
        print(f"photos: median speed-up x{np.median(speedups):.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
