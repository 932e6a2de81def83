"""python -m cloth_render.avatars {preview,stats} ...  (see --help)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np


def _threads():
    import torch
    torch.set_num_threads(1)          # one worker = one core; Anny is fast enough single-threaded


def main(argv=None) -> int:
    from cloth_render.avatars.body import BODIES_YAML, SKIN_TONES_YAML
    from cloth_render.avatars.intersect import DEFAULT_MAX_AREA_CM2
    from cloth_render.avatars.poses import POSES_YAML

    ap = argparse.ArgumentParser(prog="python -m cloth_render.avatars",
                                 description="Avatar tools: pose contact sheet and self-intersection statistics.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    pv = sub.add_parser("preview", help="draw every library pose on a few bodies into one PNG")
    pv.add_argument("--out", type=Path, required=True, help="output PNG path")
    pv.add_argument("--poses", type=Path, default=POSES_YAML, help="pose library YAML (default: %(default)s)")
    pv.add_argument("--bodies", type=int, default=3, help="bodies per pose, drawn from bodies.yaml (default: 3)")
    pv.add_argument("--seed", type=int, default=0, help="seed for the bodies (default: 0)")
    pv.add_argument("--columns", type=int, default=3, help="poses per sheet row (default: 3)")
    st = sub.add_parser("stats", help="rejection rate of self-intersecting (body, perturbed pose) samples, timings")
    st.add_argument("-n", type=int, default=200, help="samples to draw (default: 200)")
    st.add_argument("--seed", type=int, default=0)
    st.add_argument("--poses", type=Path, default=POSES_YAML)
    st.add_argument("--bodies", type=Path, default=BODIES_YAML, help="phenotype ranges YAML")
    st.add_argument("--skin-tones", type=Path, default=SKIN_TONES_YAML)
    st.add_argument("--frames", type=int, default=0, help="also time a transition of this many frames")
    for p in (pv, st):
        p.add_argument("--max-area", type=float, default=DEFAULT_MAX_AREA_CM2,
                       help="self-intersection threshold, cm^2 (default: %(default)s)")
    a = ap.parse_args(argv)
    _threads()
    if a.cmd == "preview":
        from cloth_render.avatars.preview import contact_sheet
        rows = contact_sheet(a.out, a.poses, a.bodies, a.seed, a.columns, a.max_area)
        for r in rows:
            if r.repaired or r.rejected:
                print(f"  {r.pose}: worst as authored {r.worst_pair}; repaired {r.repaired}, rejected {r.rejected}")
        print(f"wrote {a.out}: {len(rows)} poses x {a.bodies} bodies")
        return 0
    from cloth_render.avatars.body import load_body_ranges
    from cloth_render.avatars.model import get_model
    from cloth_render.avatars.poses import load_pose_library
    from cloth_render.avatars.stats import measure
    ranges = load_body_ranges(a.bodies, a.skin_tones)
    library = load_pose_library(a.poses, get_model().bone_labels)
    print(measure(np.random.default_rng(a.seed), ranges, library, a.n, a.max_area, a.frames).summary())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
