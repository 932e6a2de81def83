"""place(): items fitted to a posed body and to the garments on it, gated, with fallbacks.

The garments are shells cut from the body itself (its faces in a height band, moved out along
the normals): open sheets with a neckline, sleeve holes and a hem, like a draped garment."""

from dataclasses import dataclass

import numpy as np
import pytest

from cloth_render.accessories.anatomy import anatomy_of, shoulder_top_z
from cloth_render.accessories.mesh import ClothSurface, TriangleSurface, sample_points
from cloth_render.accessories.place import INSIDE_TOLERANCE_M, REACH_M, place
from cloth_render.avatars import draw_body, get_model, load_body_ranges, load_pose_library
from cloth_render.sample.accessories import AccessorySpec
from cloth_render.scene.normals import vertex_normals


@dataclass(frozen=True)
class Shell:            # the fields place() reads and replaces on a DrapedGarment
    vertices: np.ndarray
    faces: np.ndarray
    garment_type: str = "shirt"
    model_id: str = "shirt-test"


@pytest.fixture(scope="module")
def person():
    model = get_model()
    body = draw_body(np.random.default_rng(7), load_body_ranges())
    rot = load_pose_library().get("stand_arms_slightly_out").rotations_deg
    posed = model.posed(body, dict(rot)).astype(np.float64)
    return model, body, posed


def shell(posed, faces, z_lo, z_hi, offset):
    """The body's faces with every corner in [z_lo, z_hi], moved `offset` out along the normals."""
    keep = faces[((posed[faces, 2] >= z_lo) & (posed[faces, 2] <= z_hi)).all(axis=1)]
    used, inverse = np.unique(keep, return_inverse=True)
    v = posed + offset * vertex_normals(posed, faces)
    return Shell(v[used], inverse.reshape(-1, 3).astype(np.int32))


def spec(**kw):
    base = dict(seed=1, hair_style="long_straight", hair_colour="natural", hair_albedo=(0.2, 0.1, 0.05),
                shoes="sneakers", bag=None, hat=None)
    return AccessorySpec(**{**base, **kw})


def gate_holds(item, posed, faces, garments):
    """An independent check of the gate: off the skin and off every garment it is near."""
    pts = sample_points(item.mesh)
    if TriangleSurface(posed, faces).signed_distance(pts)[0].min() < -INSIDE_TOLERANCE_M:
        return False
    for g in garments:
        s = ClothSurface(g.vertices, g.faces)
        near = s.tree.query(pts)[0] <= REACH_M
        if near.any() and s.signed_distance(pts[near])[0].min() < -INSIDE_TOLERANCE_M:
            return False
    return True


def test_long_hair_a_bag_and_a_hat_lie_over_a_shirt(person):
    model, body, posed = person
    top = shoulder_top_z(posed, anatomy_of(model))
    shirt = shell(posed, model.faces, 0.9, top + 0.05, 0.025)     # loose, up to the neck: a collar
    pl = place(spec(bag="shoulder_bag", bag_side="R", hat="cap"), model, body, posed, [shirt])
    kinds = {it.kind: it for it in pl.items}
    assert set(kinds) == {"hair", "shoes", "bag", "hat"}, pl.dropped
    assert kinds["hair"].mesh.name == "long_straight"           # no fallback needed over a shirt
    for it in pl.items:
        assert gate_holds(it, posed, model.faces, pl.garments), it.mesh.name
    # the hair really lies on the shirt (the test would pass vacuously far from it)
    hair = kinds["hair"].mesh.vertices
    assert ClothSurface(shirt.vertices, shirt.faces).tree.query(hair)[0].min() < 0.01
    assert "garment0" in kinds["hair"].clearance_mm and "garment0" in kinds["bag"].clearance_mm
    assert pl.to_dict()["items"][0]["kind"] == "shoes"


def test_hair_that_cannot_clear_the_cloth_gives_way_to_a_shorter_style(person, monkeypatch):
    """With the push-out switched off, long hair lies inside a loose shirt: the gate must catch
    it and a shorter style (ending above the collar) take its place; everyone keeps hair."""
    from cloth_render.accessories import place as place_mod

    model, body, posed = person
    top = shoulder_top_z(posed, anatomy_of(model))
    shirt = shell(posed, model.faces, 0.9, top - 0.02, 0.025)   # loose, open at the neck
    monkeypatch.setattr(place_mod, "push_out", lambda item, *a, **k: item)
    pl = place(spec(), model, body, posed, [shirt])
    assert pl.dropped[0].startswith("hair long_straight:") and "inside garment0" in pl.dropped[0]
    hair = next(it for it in pl.items if it.kind == "hair")
    assert hair.mesh.name in place_mod.HAIR_FALLBACK
    assert gate_holds(hair, posed, model.faces, [shirt])


def test_trouser_hems_fall_over_boots(person):
    model, body, posed = person
    legs = shell(posed, model.faces, 0.08, 0.8, 0.010)          # trousers down over the instep
    pl = place(spec(hair_style="crop", shoes="boots"), model, body, posed, [legs])
    shoes = next(it for it in pl.items if it.kind == "shoes")
    assert shoes.mesh.name == "boots" and pl.hem_vertices_moved > 0
    moved = pl.garments[0].vertices
    assert not np.array_equal(moved, legs.vertices)
    sd, _ = ClothSurface(shoes.mesh.vertices, shoes.mesh.faces).signed_distance(moved)
    assert sd.min() >= -INSIDE_TOLERANCE_M          # no trouser vertex inside a boot
    # the simulated garment is left as it was (the drape cache keeps it)
    assert np.array_equal(legs.vertices, shell(posed, model.faces, 0.08, 0.8, 0.010).vertices)


def test_a_simulated_scarf_is_recorded_beside_the_rigid_items():
    from types import SimpleNamespace

    from cloth_render.accessories.place import Placement

    garments = [SimpleNamespace(garment_type="coat", model_id="coat-001"),
                SimpleNamespace(garment_type="scarf", model_id="scarf-004")]
    assert Placement(garments=garments).to_dict()["items"] == [{"kind": "scarf", "name": "scarf-004", "simulated": True}]
    assert Placement(garments=garments[:1]).to_dict()["items"] == []
