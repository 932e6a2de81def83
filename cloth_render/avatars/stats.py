"""Measured self-intersection rejection rate and timings over drawn samples.

Draws (body, perturbed pose) pairs exactly as the generator does (draw_body,
draw_pose), poses them, measures self-intersection, tries the limb repair
(fit.py), and times each stage.
"""

from __future__ import annotations

import time
from collections import Counter
from dataclasses import dataclass, field

import numpy as np
from tqdm import tqdm

from cloth_render.avatars.body import BodyRanges, draw_body
from cloth_render.avatars.fit import repair_pose
from cloth_render.avatars.intersect import DEFAULT_MAX_AREA_CM2
from cloth_render.avatars.model import get_model
from cloth_render.avatars.poses import PoseLibrary, draw_pose


@dataclass
class RejectionStats:
    n: int = 0
    failed_check: int = 0      # over the threshold as drawn
    repaired: int = 0          # of those, fixed by scaling a limb towards rest
    rejected: int = 0          # neither: the caller redraws
    repair_steps: int = 0
    per_pose: Counter = field(default_factory=Counter)          # pose -> samples drawn
    rejected_per_pose: Counter = field(default_factory=Counter)
    worst_pairs: Counter = field(default_factory=Counter)       # "partA/partB" -> rejected samples
    seconds: dict = field(default_factory=lambda: {"rest": 0.0, "posed": 0.0, "transition": 0.0,
                                                   "check+repair": 0.0})
    transition_frames: int = 0

    @property
    def rate(self) -> float:
        return self.rejected / max(self.n, 1)

    def summary(self) -> str:
        ms = {k: 1e3 * v / max(self.n, 1) for k, v in self.seconds.items()}
        f = 100.0 / max(self.n, 1)
        lines = [f"{self.n} samples: {self.failed_check} ({f * self.failed_check:.1f} %) over the threshold as drawn, "
                 f"{self.repaired} repaired ({self.repair_steps} steps), "
                 f"{self.rejected} rejected ({100 * self.rate:.1f} %)",
                 f"ms per sample: rest {ms['rest']:.1f}, posed {ms['posed']:.1f}, "
                 f"transition({self.transition_frames} frames) {ms['transition']:.1f}, "
                 f"self-intersection check + repair {ms['check+repair']:.1f}"]
        for pose, n in sorted(self.per_pose.items()):
            r = self.rejected_per_pose[pose]
            if r:
                lines.append(f"  {pose}: {r}/{n} over the threshold as drawn")
        for pair, k in self.worst_pairs.most_common(8):
            lines.append(f"  worst pair as drawn {pair}: {k}")
        return "\n".join(lines)


def measure(rng: np.random.Generator, ranges: BodyRanges, library: PoseLibrary, n: int,
            max_area_cm2: float = DEFAULT_MAX_AREA_CM2, transition_frames: int = 0) -> RejectionStats:
    model = get_model()
    st = RejectionStats(transition_frames=transition_frames)
    for _ in tqdm(range(n), desc="samples", unit="sample"):
        body, pose = draw_body(rng, ranges), draw_pose(rng, library)
        t0 = time.perf_counter()
        model.rest(body)
        t1 = time.perf_counter()
        model.posed(body, pose)
        t2 = time.perf_counter()
        if transition_frames:
            model.transition(body, pose, transition_frames)
        t3 = time.perf_counter()
        fit = repair_pose(body, pose, library, max_area_cm2)
        t4 = time.perf_counter()
        for k, dt in zip(("rest", "posed", "transition", "check+repair"), (t1 - t0, t2 - t1, t3 - t2, t4 - t3)):
            st.seconds[k] += dt
        st.n += 1
        st.per_pose[pose.name] += 1
        if not fit.initial.passed(max_area_cm2):
            st.failed_check += 1
            st.rejected_per_pose[pose.name] += 1
            st.worst_pairs[max(fit.initial.pairs_cm2, key=fit.initial.pairs_cm2.get)] += 1
            st.repaired += fit.pose is not None
            st.rejected += fit.pose is None
            st.repair_steps += fit.steps
    return st
