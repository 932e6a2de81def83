"""A small skirt drape through Blender: gates pass, same seed -> same cloth, cache hit skips the sim."""

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("bpy")

import cloth_render.garments.drape as drape_mod  # noqa: E402
from cloth_render.config import DrapeSection
from cloth_render.garments.drape import drape, drape_key  # noqa: E402
from cloth_render.garments.spec import GarmentSpec, OutfitSpec  # noqa: E402

pytestmark = pytest.mark.blender

SKIRT = OutfitSpec((GarmentSpec("skirt-test", "skirt",
                                {"length": 0.4, "waist_ease_cm": 3.0, "hip_ease_cm": 8.0, "flare": 0.4,
                                 "drop_cm": 2.0}, "cotton_jersey"),))


@pytest.fixture(scope="module")
def body():
    from cloth_render.avatars import default_body, get_model

    m = get_model()
    # a small step forward with the left leg: the skirt must follow the thigh
    frames = m.transition(default_body(), {"upperleg01.L": (-20.0, 0.0, 0.0)}, 4)
    return frames, m.faces


def small(tmp_path, **kw):
    kw = {"sew_frames": 6, "settle_frames": 8, "hold_frames": 1, "resolution_m": 0.022, "retries": 0, **kw}
    return DrapeSection(cache_dir=tmp_path, **kw)


def test_small_drape_passes_gates_is_deterministic_and_cached(body, tmp_path, monkeypatch):
    frames, faces = body
    calls = []
    real = drape_mod.simulate_cloth
    bands = []
    monkeypatch.setattr(drape_mod, "simulate_cloth",
                        lambda job: calls.append(len(job.start)) or bands.append(job.band) or real(job))
    s = small(tmp_path)

    first = drape(SKIRT, frames, faces, s, seed=3)
    # both runs stiffen the waistband (Panel.bands): a band of vertices along the top edge
    assert all(b is not None and 0.05 < b.mean() < 0.4 for b in bands)
    assert first.gates.band_slide_m < 0.05   # the waistband stays at the waist
    # two Blender runs: sewing the ~1k vertex panels, then posing the welded skirt
    assert len(calls) == 2 and 600 < calls[0] < 1500 and calls[1] < calls[0]
    g = first.garments[0]
    assert first.gates.passed, first.gates.reason
    assert first.gates.inside_fraction <= 0.005
    assert first.gates.max_seam_gap_m <= 0.01
    assert first.gates.stretch_p99 <= 1.3
    assert np.isfinite(g.vertices).all()
    # the skirt hangs from the waist: above the knee, below the chest, around the hips
    from cloth_render.garments.measure import measure_body
    mb = measure_body(frames[0], faces)
    assert mb.knee_z < g.vertices[:, 2].min() and g.vertices[:, 2].max() < mb.chest_z
    assert g.uv.shape == (len(g.faces), 3, 2) and g.panel_group.shape == (len(g.faces),)

    again = drape(SKIRT, frames, faces, s, seed=3)
    assert len(calls) == 2 and again.cached and again.key == first.key
    np.testing.assert_array_equal(again.garments[0].vertices, g.vertices)
    np.testing.assert_array_equal(again.garments[0].faces, g.faces)

    fresh = drape(SKIRT, frames, faces, s, seed=3, use_cache=False)
    assert len(calls) == 4 and not fresh.cached
    np.testing.assert_allclose(fresh.garments[0].vertices, g.vertices, atol=1e-6)


def test_key_changes_with_every_input(body):
    frames, faces = body
    s = DrapeSection()
    k = drape_key(SKIRT, frames, faces, s, 0)
    assert drape_key(SKIRT, frames, faces, s, 0) == k
    assert drape_key(SKIRT, frames, faces, s, 1) != k
    assert drape_key(SKIRT, frames[:-1], faces, s, 0) != k
    assert drape_key(SKIRT, frames, faces, DrapeSection(settle_frames=31), 0) != k
    other = OutfitSpec((GarmentSpec("skirt-test", "skirt", {**SKIRT.garments[0].params, "flare": 0.5},
                                    "cotton_jersey"),))
    assert drape_key(other, frames, faces, s, 0) != k
    # where the cache lives does not change the drape
    assert drape_key(SKIRT, frames, faces, DrapeSection(cache_dir=Path("/elsewhere")), 0) == k


def test_key_covers_the_outfits_templates_and_no_other(body, monkeypatch):
    """A template edit re-drapes its types (and those built on it), not the rest of the wardrobe."""
    frames, faces = body
    s = DrapeSection()
    assert [f.name for f in drape_mod.template_files("maxi_skirt")] == ["maxi_skirt.py", "skirt.py"]
    assert [f.name for f in drape_mod.template_files("hoodie")] == ["bodice.py", "hoodie.py"]
    assert drape_mod.template_files("no-such-type") == []
    real = drape_mod.hash_files

    def key_after_editing(name):
        # pretend `name` was edited: any set of files holding it hashes differently
        monkeypatch.setattr(drape_mod, "hash_files", lambda fs: real(fs) + str(any(f.name == name for f in fs)))
        monkeypatch.setattr(drape_mod, "CORE_HASH", drape_mod.hash_files(drape_mod.core_files()))
        drape_mod.code_hash.cache_clear()
        return drape_key(SKIRT, frames, faces, s, 0)

    k = key_after_editing("nothing.py")
    assert key_after_editing("bodice.py") == k and key_after_editing("rates.py") == k
    assert key_after_editing("skirt.py") != k and key_after_editing("gates.py") != k
    assert key_after_editing("cloth.py") != k   # the Blender call
    monkeypatch.undo()
    drape_mod.code_hash.cache_clear()


def test_an_outfit_that_cannot_be_built_is_dropped_with_its_reason(body, tmp_path, monkeypatch):
    frames, faces = body
    monkeypatch.setattr(drape_mod, "simulate_cloth", lambda job: pytest.fail("must not simulate"))
    ext = OutfitSpec((GarmentSpec("coat-9", "external", {}, "denim", source=str(tmp_path / "missing.obj")),))
    r = drape(ext, frames, faces, small(tmp_path), seed=0)
    assert not r.gates.passed and r.garments == []
    assert "cannot build the outfit" in r.gates.reason and "coat-9" in r.gates.reason


def test_an_unsewn_attempt_is_retried_with_longer_sewing_and_no_pose_simulation(body, tmp_path, monkeypatch):
    frames, faces = body
    jobs = []

    def fake(job):   # sewing leaves the seams open the first time and closes them the second
        jobs.append(job)
        x = np.array(job.start, np.float64)
        if len(job.sew_pairs):
            if sum(1 for j in jobs if len(j.sew_pairs)) > 1:
                x[job.sew_pairs[:, 1]] = x[job.sew_pairs[:, 0]]
            return {k: x for k in job.record}
        return {len(job.body_frames) - 1: x}

    monkeypatch.setattr(drape_mod, "simulate_cloth", fake)
    s = small(tmp_path, retries=1)
    r = drape(SKIRT, frames, faces, s, seed=0, use_cache=False)
    kinds = ["sew" if len(j.sew_pairs) else "pose" for j in jobs]
    assert kinds == ["sew", "sew", "pose"]                    # the open attempt skipped its pose
    assert len(jobs[1].body_frames) == 2 * len(jobs[0].body_frames) == 2 * s.sew_frames
    assert r.gates.attempts == 2 and r.gates.max_seam_gap_m == 0.0


def test_the_third_attempt_starts_sleeves_closed_round_the_arms(body, tmp_path, monkeypatch):
    """Two attempts that leave a seam open (the widest is most often a cuff's end) -> the
    third starts from a different placement: the sleeves wrapped closed round the forearms."""
    from cloth_render.garments.templates import TEMPLATES

    frames, faces = body
    params = {k: lo for k, (lo, hi) in TEMPLATES["sweater"].PARAM_RANGES.items()}   # the tightest cuffs
    sweater = OutfitSpec((GarmentSpec("sweater-test", "sweater", params, "cotton_jersey"),))
    sews = []

    def fake(job):   # sewing closes the seams on the third attempt only
        x = np.array(job.start, np.float64)
        if len(job.sew_pairs):
            sews.append(x.copy())
            for _ in range(10 if len(sews) == 3 else 0):   # corners are in several pairs
                x[job.sew_pairs[:, 1]] = x[job.sew_pairs[:, 0]]
            return {k: x for k in job.record}
        return {len(job.body_frames) - 1: x}

    monkeypatch.setattr(drape_mod, "simulate_cloth", fake)
    r = drape(sweater, frames, faces, small(tmp_path, retries=2), seed=0, use_cache=False)
    assert len(sews) == 3 and r.gates.attempts == 3 and r.gates.max_seam_gap_m == 0.0
    moved = [np.linalg.norm(x - sews[0], axis=1) for x in sews[1:]]
    assert moved[0].max() < 0.02                        # the second: the same start, a new jitter
    assert moved[1].max() > 0.03                        # the third: sleeves started elsewhere
