"""One long-lived worker: imports bpy once, simulates each drape once, renders its variants.

A task is a whole shard. The worker stages every finished sample as it goes (so
a kill loses at most the sample in flight), packs the shard when all of its
indices are staged or rejected, and returns the shard's index entry to the
coordinator, which alone publishes it.
"""

from __future__ import annotations

import os
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from cloth_render.config import RunConfig
from cloth_render.dataset import denoise, intrinsics, shards
from cloth_render.dataset.passes import Pass
from cloth_render.pipeline import faults
from cloth_render.pipeline.drape_jobs import DrapeOutcome, Prefetcher, draped_scene, panel_groups, simulate_group
from cloth_render.pipeline.run_dir import RunDir, software_versions
from cloth_render.sample import compose
from cloth_render.sample.seeding import sample_key
from cloth_render.sample.spec import (
    DrapeSpec,
    Libraries,
    SampleSpec,
    draw_variant,
    group_of,
    render_settings,
    split_of,
)


@dataclass
class Timing:
    seconds: dict[str, float] = field(default_factory=lambda: defaultdict(float))

    def add(self, stage: str, t0: float) -> float:
        now = time.perf_counter()
        self.seconds[stage] += now - t0
        return now


class Worker:
    def __init__(self, cfg: RunConfig, out_dir: Path, log_path: str | None = None):
        self.cfg = cfg
        self.run = RunDir(Path(out_dir), cfg)
        self.libs = Libraries.load(cfg)
        self.passes = tuple(Pass(p) for p in cfg.render.passes)
        self.versions = software_versions()
        self.samples_done = 0
        self._avatar = None
        # Simulate the next drapes in a side process while this one renders (run.overlap_sim).
        self.prefetcher = Prefetcher(cfg, log_path) if cfg.run.overlap_sim else None

    # ------------------------------------------------------------- drapes
    @property
    def avatar(self):
        if self._avatar is None:
            from cloth_render.avatars.model import get_model

            self._avatar = get_model()
        return self._avatar

    def drape_outcome(self, group: int, timing: Timing) -> DrapeOutcome:
        t0 = time.perf_counter()
        if self.prefetcher is not None:
            out = self.prefetcher.get(group)
        else:
            out = simulate_group(self.cfg, self.libs, group)
        timing.add("drape_wait", t0)
        timing.seconds["drape_sim"] += out.seconds
        for i, why in enumerate(out.reasons):
            self.run.log("drape_rejected", group=group, attempt=i, reason=why.split(": ", 1)[-1])
        return out

    # ------------------------------------------------------------- renders
    def render_sample(self, bscene, dscene, drape: DrapeSpec, groups: tuple[int, ...], index: int, timing: Timing,
                      fit: list[dict] | None = None, accessories: dict | None = None):
        """Render one index; returns encoded members, or None after max_attempts.

        fit: the measured ease and fit class of each garment (garments/fit.py), for the JSON;
        accessories: what was placed (accessories/place.py), for the JSON."""
        items = tuple(dscene.item_parts.items())
        for attempt in range(self.cfg.run.max_attempts):
            v = draw_variant(self.cfg, self.libs, index, drape, groups, attempt, items)
            t0 = time.perf_counter()
            var, realised = compose.variant(drape, v, dscene, self.libs.textures, self.cfg.render.resolution)
            bscene.apply(var)
            t0 = timing.add("apply", t0)
            res = bscene.render()
            timing.seconds["cycles"] += res.seconds_cycles
            timing.seconds["readback"] += res.seconds_readback
            t0 = time.perf_counter()
            p = res.passes
            faults.maybe("pixels", index=index, attempt=attempt, passes=p)
            raw = intrinsics.check(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], p[Pass.ALPHA])
            if not raw.ok:
                timing.add("check", t0)
                self.run.log("render_rejected", index=index, attempt=attempt, reason=raw.reason())
                continue
            t0 = timing.add("check", t0)
            p, seconds_denoise = self.denoised(p)
            t0 = timing.add("denoise", t0)
            p, stored = self.for_storage(p)
            if not stored.ok:
                timing.add("check", t0)
                self.run.log("render_rejected", index=index, attempt=attempt, reason="stored: " + stored.reason())
                continue
            spec = SampleSpec(sample_key(self.run.run_id, index), self.run.run_id, drape, v,
                              render_settings(self.cfg))
            # "split": the drape's train/val/test (shards.SPLIT_FIELD; index.json copies it)
            meta = {"spec": spec.to_dict(), "split": split_of(self.cfg, index), "realised": realised,
                    "fit": list(fit or []), "versions": self.versions,
                    "labels": {str(k): n for k, n in dscene.labels.items()},
                    "accessories": accessories or {},
                    "identity": {"max_rel_error_float32": raw.max_rel_error,
                                 "max_rel_error_stored": stored.max_rel_error},
                    "seconds": {"cycles": res.seconds_cycles, "denoise": seconds_denoise}}
            members = shards.encode_sample(shards.Sample(spec.key, p, meta), self.cfg.render.precision,
                                           self.cfg.render.compression)
            timing.add("encode", t0)
            return members
        return None

    def denoised(self, p: dict) -> tuple[dict, float]:
        """render.denoise: shading replaces image and shading (the identity was checked on Cycles'
        own passes first, so a broken material still fails there, before the denoiser hides it)."""
        if self.cfg.render.denoise == "none":
            return p, 0.0
        d = denoise.apply(p)
        return d.passes, d.seconds

    def for_storage(self, p: dict) -> tuple[dict, intrinsics.IdentityReport]:
        """Round the triple (and the noisy pair, if kept) with the identity kept; only asked-for passes."""
        prec = self.cfg.render.precision
        img, alb, shd = intrinsics.for_storage(p[Pass.IMAGE], p[Pass.ALBEDO], p[Pass.SHADING], prec)
        out = dict(p, **{Pass.IMAGE: img, Pass.ALBEDO: alb, Pass.SHADING: shd})
        if Pass.IMAGE_NOISY in self.passes or Pass.SHADING_NOISY in self.passes:
            # The noisy pair is stored like a plain render: image_noisy = albedo x shading_noisy too.
            n_img, _, n_shd = intrinsics.for_storage(p[Pass.IMAGE_NOISY], p[Pass.ALBEDO], p[Pass.SHADING_NOISY], prec)
            out[Pass.IMAGE_NOISY], out[Pass.SHADING_NOISY] = n_img, n_shd
        out = {k: v for k, v in out.items() if k in self.passes}
        return out, intrinsics.check(img, alb, shd, p[Pass.ALPHA])

    # --------------------------------------------------------------- shards
    def _groups(self, shard_id: int | None, n: int) -> dict[int, list[int]]:
        by_group: dict[int, list[int]] = defaultdict(list)
        if shard_id is not None:
            for i in self.run.shard_indices(shard_id, n):
                if not self.run.is_done(i):
                    by_group[group_of(self.cfg, i)].append(i)
        return by_group

    def run_shard(self, shard_id: int, n: int, on_sample=None, next_shard: int | None = None) -> dict:
        """Render every unfinished index of a shard and pack it; `next_shard` is prefetched."""
        from cloth_render.blender.scene import BlenderScene

        timing = Timing()
        by_group = self._groups(shard_id, n)
        if self.prefetcher is not None:
            ahead = list(by_group) + list(self._groups(next_shard, n))[:1]
            self.prefetcher.forget_except(set(ahead))
            for g in ahead:
                self.prefetcher.submit(g)
        for group, indices in by_group.items():
            outcome = self.drape_outcome(group, timing)
            drape_spec, result = outcome.spec, outcome.result
            if drape_spec is None:
                for i in indices:
                    self.run.reject(i, "drape failed the quality gates", {"detail": "; ".join(outcome.reasons)})
                    if on_sample:
                        on_sample()
                continue
            t0 = time.perf_counter()
            pl = outcome.placement
            dscene = draped_scene(outcome, self.avatar, self.cfg.garments.thickness)
            bscene = BlenderScene(dscene.desc, self.cfg.render, self.passes)
            groups = panel_groups(outcome)
            fit = [dict(g.fit, model_id=g.model_id) for g in result.garments]
            acc = pl.to_dict() if pl is not None else None
            for why in (pl.dropped if pl is not None else []):
                self.run.log("accessory_dropped", group=group, reason=why)
            timing.add("build", t0)
            try:
                for i in indices:
                    faults.maybe("sample", index=i)
                    members = self.render_sample(bscene, dscene, drape_spec, groups, i, timing, fit, acc)
                    t0 = time.perf_counter()
                    if members is None:
                        self.run.reject(i, "render failed the identity check")
                    else:
                        self.run.stage(i, members)
                        self.samples_done += 1
                        faults.maybe("staged", index=i)   # a sample is safe on disk, its shard is not packed
                    timing.add("stage", t0)
                    if on_sample:
                        on_sample()
            finally:
                bscene.close()
        t0 = time.perf_counter()
        entry = self.run.pack(shard_id, n)
        timing.add("pack", t0)
        entry["seconds"] = {k: round(v, 4) for k, v in timing.seconds.items()}
        entry["worker_pid"] = os.getpid()
        entry["peak_rss_mb"] = peak_rss_mb()
        entry["rss_mb"] = current_rss_mb()
        return entry

    def close(self) -> None:
        if self.prefetcher is not None:
            self.prefetcher.close()


def peak_rss_mb() -> float:
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def current_rss_mb() -> float:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2 ** 20
    except OSError:
        return float("nan")

