"""One drape group -> a simulated drape that passed the gates (or the reasons it never did).

`simulate_group` is what a worker calls; `Prefetcher` runs the same function in a
side process so the next drapes simulate while the current one renders (bpy is
not thread-safe, so the overlap needs a second process with its own Blender).
"""

from __future__ import annotations

import multiprocessing as mp
import queue
import time
from dataclasses import dataclass, field, replace

import numpy as np

from cloth_render.config import DrapeSection, RunConfig
from cloth_render.configio import from_dict
from cloth_render.garments import GarmentError
from cloth_render.pipeline import faults
from cloth_render.sample.spec import DrapeSpec, Libraries, draw_drape


class DrapeFailed(RuntimeError):
    pass


@dataclass
class DrapeOutcome:
    group: int
    spec: DrapeSpec | None          # None: every attempt failed
    body: np.ndarray | None         # posed body vertices (last frame)
    result: object | None           # drape.DrapeResult
    reasons: list[str] = field(default_factory=list)
    seconds: float = 0.0
    cached: bool = False
    placement: object | None = None  # accessories/place.Placement: the items, hems moved off the shoes


def draped_scene(out: DrapeOutcome, avatar, thickness: bool = True):
    """The scene of a passing drape: body, garments (hems moved off the shoes) and the placed
    accessories, as the worker renders it (benchmarks build the same one through here)."""
    from cloth_render.sample import compose

    pl = out.placement
    return compose.build_scene(out.body, avatar.faces, avatar.uv[avatar.face_uv],
                               pl.garments if pl is not None else out.result.garments,
                               compose.thickness_of(out.spec.outfit, thickness), pl.items if pl is not None else ())


def panel_groups(out: DrapeOutcome) -> tuple[int, ...]:
    """Texture groups per garment of a passing drape (what draw_variant draws textures for)."""
    return tuple(int(g.panel_group.max()) + 1 if len(g.panel_group) else 1 for g in out.result.garments)


def drape_settings(cfg: RunConfig) -> DrapeSection:
    # The drape cache is shared across runs; a relative path is relative to the project root.
    cache = cfg.drape.cache_dir
    return replace(cfg.drape, cache_dir=cfg.resolve(cache) if cache is not None else None)


def simulate_group(cfg: RunConfig, libs: Libraries, group: int) -> DrapeOutcome:
    from cloth_render.avatars.model import get_model
    from cloth_render.garments.drape import drape

    avatar = get_model()
    settings = drape_settings(cfg)
    out = DrapeOutcome(group, None, None, None)
    t0 = time.perf_counter()
    for attempt in range(cfg.run.max_attempts):
        spec = draw_drape(cfg, libs, group, attempt)
        try:
            faults.maybe("drape", group=group, attempt=attempt)
            frames = avatar.transition(spec.body, spec.pose, cfg.drape.transition_frames)
            t_sim = time.perf_counter()
            result = drape(spec.outfit, frames, avatar.faces, settings, seed=spec.seed)
            out.cached = time.perf_counter() - t_sim < 0.5 and result.gates.passed
            faults.maybe("drape_result", garments=result.garments, group=group, attempt=attempt)
            if not result.gates.passed:
                raise DrapeFailed(result.gates.reason)
            # The gates check this too; a NaN must never reach the renderer whatever a backend does.
            bad = [g.model_id for g in result.garments if not np.isfinite(g.vertices).all()]
            if bad:
                raise DrapeFailed(f"non-finite cloth vertices in {bad}")
        except (DrapeFailed, GarmentError, FloatingPointError, faults.InjectedFault) as exc:
            out.reasons.append(f"attempt {attempt}: {exc}")
            continue
        out.spec, out.body, out.result = spec, frames[-1], result
        if spec.accessories is not None:
            from cloth_render.accessories.place import place

            # here, beside the drape (the side process overlaps Cycles), not in the render loop
            out.placement = place(spec.accessories, avatar, spec.body, frames[-1], result.garments)
        break
    out.seconds = time.perf_counter() - t0
    return out


# ------------------------------------------------------------------ side process
def _side_main(cfg_dict: dict, log_path: str | None, tasks, results) -> None:
    import os
    import queue
    import sys
    import traceback

    # A parent that already imported bpy passes on sys.path entries for Blender's bundled
    # scripts, where a second `bpy` package shadows the real module: drop them.
    sys.path[:] = [p for p in sys.path if "/bpy/" not in p]
    if log_path:
        from cloth_render.pipeline.procs import quiet

        quiet(log_path)
    from cloth_render import logs

    logs.inherit()          # the coordinator's --log-level (into the worker's log file)
    parent = os.getppid()
    cfg = from_dict(RunConfig, cfg_dict, "<drape process>")
    libs = Libraries.load(cfg)
    while True:
        try:
            group = tasks.get(timeout=2.0)
        except queue.Empty:
            if os.getppid() != parent:
                # The worker is gone. Exit at once: a normal exit would wait for the result queue's
                # feeder thread, blocked on a pipe nobody reads, and linger for ever.
                os._exit(0)
            continue
        if group is None:
            return
        try:
            results.put((group, simulate_group(cfg, libs, group), None))
        except Exception:
            results.put((group, None, traceback.format_exc(limit=8)))


class PrefetchError(RuntimeError):
    pass


class Prefetcher:
    """Simulates drape groups in a side process, in submission order, one at a time."""

    def __init__(self, cfg: RunConfig, log_path: str | None = None):
        self.cfg_dict, self.log_path = cfg.to_dict(), log_path
        self.ctx = mp.get_context("spawn")
        self.proc = None
        self.pending: list[int] = []          # submitted, result not yet read
        self.done: dict[int, DrapeOutcome] = {}

    def _start(self) -> None:
        if self.proc is None or not self.proc.is_alive():
            self.tasks, self.results = self.ctx.Queue(), self.ctx.Queue()
            self.pending.clear()
            self.proc = self.ctx.Process(target=_side_main, name="cloth-drape-prefetch", daemon=True,
                                         args=(self.cfg_dict, self.log_path, self.tasks, self.results))
            self.proc.start()

    def submit(self, group: int) -> None:
        if group in self.pending or group in self.done:
            return
        self._start()
        self.pending.append(group)
        self.tasks.put(group)

    def get(self, group: int) -> DrapeOutcome:
        self.submit(group)
        while group not in self.done:
            try:
                g, outcome, error = self.results.get(timeout=5.0)
            except queue.Empty:
                if not self.proc.is_alive():
                    self.proc = None
                    raise PrefetchError(f"drape process died (exit code {self.proc_exitcode()}) "
                                        f"while simulating group {group}") from None
                continue
            self.pending.remove(g)
            if error is not None:
                raise PrefetchError(f"drape group {g}: {error.strip().splitlines()[-1]}\n{error}")
            self.done[g] = outcome
        return self.done.pop(group)

    def proc_exitcode(self):
        return None if self.proc is None else self.proc.exitcode

    def forget_except(self, keep: set[int]) -> None:
        """Drop finished results no longer wanted (queued ones still run and fill the cache)."""
        for g in list(self.done):
            if g not in keep:
                del self.done[g]

    def close(self) -> None:
        if self.proc is not None:
            self.proc.terminate()
            self.proc.join(timeout=10)
            self.proc = None
