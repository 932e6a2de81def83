"""Poses that fit the body: measure self-intersection, repair it, or redraw.

A library pose is authored on an average body; on a heavier or wider body the
same arm angle can push the arm into the torso or a swinging hand into the
thigh. Repair walks the offending limb chain back towards the rest A-pose
(arms out, legs straight, which never self-intersects on the shipped ranges)
by scaling its rotation vectors — a slerp towards rest — in steps, until the
measured intersection is under the threshold. If the worst pair involves no
limb (torso/head), or the limb would have to lose more than half its motion,
the pose is rejected and the caller redraws.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cloth_render.avatars.body import BodySpec
from cloth_render.avatars.intersect import (
    DEFAULT_MAX_AREA_CM2,
    IntersectionReport,
    get_checker,
)
from cloth_render.avatars.model import get_model
from cloth_render.avatars.poses import PoseLibrary, PoseSpec, draw_pose

ARM_CHAIN = ("clavicle", "shoulder01", "upperarm01", "upperarm02", "lowerarm01", "lowerarm02", "wrist")
LEG_CHAIN = ("upperleg01", "upperleg02", "lowerleg01", "lowerleg02", "foot")
REPAIR_STEP = 0.1          # scale lost per repair step
MIN_REPAIR_SCALE = 0.5     # below this the pose is no longer the library pose: reject


def limb_of(part: str) -> str | None:
    """Coarse part ('forearm.L', 'thigh.R', 'torso') -> limb chain ('arm.L', 'leg.R', None)."""
    if part[-2:] not in (".L", ".R"):
        return None
    side = part[-1]
    return ("arm." if part[:-2] in ("upperarm", "forearm", "hand") else "leg.") + side


def chain_bones(limb: str) -> list[str]:
    kind, side = limb.split(".")
    chain = ARM_CHAIN if kind == "arm" else LEG_CHAIN
    return [f"{b}.{side}" for b in chain]


def _scaled(pose: PoseSpec, base: PoseSpec, scale: dict[str, float]) -> PoseSpec:
    rot = dict(pose.rotations_deg)
    for limb, s in scale.items():
        for b in chain_bones(limb):
            if b in rot:
                rot[b] = tuple(float(v) * s for v in pose.rotations_deg[b])
    pert = {}
    for b, a in rot.items():
        d = np.asarray(a) - np.asarray(base.rotations_deg.get(b, (0.0, 0.0, 0.0)))
        if np.any(d != 0):
            pert[b] = tuple(float(v) for v in d)
    return PoseSpec(pose.name, rot, pert, dict(scale))


@dataclass(frozen=True)
class FitResult:
    pose: PoseSpec | None          # None: rejected
    report: IntersectionReport     # of the returned pose, or of the last try when rejected
    initial: IntersectionReport    # of the pose as drawn
    steps: int                     # repair steps taken


def repair_pose(body: BodySpec, pose: PoseSpec, library: PoseLibrary,
                max_area_cm2: float = DEFAULT_MAX_AREA_CM2) -> FitResult:
    """The pose as drawn if it passes; else the limb-scaled repair; else pose=None."""
    model, checker = get_model(), get_checker()
    base = library.get(pose.name)
    rep = first = checker.measure(model.posed(body, pose))
    scale: dict[str, float] = {}
    steps = 0
    current = pose
    while not rep.passed(max_area_cm2):
        limbs = set()
        for pair, area in rep.pairs_cm2.items():
            if area > 0:
                limbs |= {limb_of(p) for p in pair.split("/")} - {None}
        if not limbs:
            return FitResult(None, rep, first, steps)
        for limb in limbs:
            scale[limb] = round(scale.get(limb, 1.0) - REPAIR_STEP, 6)
        if min(scale.values()) < MIN_REPAIR_SCALE - 1e-9:
            return FitResult(None, rep, first, steps)
        steps += 1
        current = _scaled(pose, base, scale)
        rep = checker.measure(model.posed(body, current))
    return FitResult(current, rep, first, steps)


def draw_fitting_pose(rng: np.random.Generator, body: BodySpec, library: PoseLibrary,
                      max_area_cm2: float = DEFAULT_MAX_AREA_CM2, max_draws: int = 8) -> tuple[PoseSpec, list[FitResult]]:
    """draw_pose, then repair; redraw (same rng, so deterministic) until one fits.

    Returns the pose and every attempt's result (for the sample log). Raises
    RuntimeError after `max_draws` rejections: the body ranges are then wrong."""
    tries = []
    for _ in range(max_draws):
        fit = repair_pose(body, draw_pose(rng, library), library, max_area_cm2)
        tries.append(fit)
        if fit.pose is not None:
            return fit.pose, tries
    raise RuntimeError(f"no pose of {library.path} fits body {body.phenotype} after {max_draws} draws "
                       f"(last: {tries[-1].report.worst()})")
