from dataclasses import dataclass

import numpy as np
import pytest

from cloth_render.dataset.passes import SEG_ACCESSORIES, SEG_FIRST_GARMENT, SEG_SKIN
from cloth_render.sample import compose
from cloth_render.sample.spec import draw_drape, draw_variant


@dataclass
class FakeGarment:      # the fields compose reads from a DrapedGarment
    vertices: np.ndarray
    faces: np.ndarray
    uv: np.ndarray
    panel_group: np.ndarray
    garment_type: str = "tshirt"


def box(lo, hi, groups=1):
    v = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])], np.float32)
    f = np.array([[0, 1, 2], [1, 3, 2], [4, 5, 6], [5, 7, 6]], np.int32)
    return v, f, np.zeros((len(f), 3, 2), np.float32), (np.arange(len(f)) % groups).astype(np.int32)


def test_scene_labels_materials_and_framing(smoke_setup):
    cfg, libs = smoke_setup
    drape = draw_drape(cfg, libs, 0)
    n = len(drape.outfit.garments)
    bv, bf, buv, _ = box((-0.2, -0.1, 0.0), (0.2, 0.1, 1.7))
    garments = [FakeGarment(*box((-0.25, -0.15, 0.8), (0.25, 0.15, 1.2), groups=2)) for _ in range(n)]
    scene = compose.build_scene(bv, bf, buv, garments)
    labels = [m.seg_label for m in scene.desc.meshes]
    assert labels == [SEG_SKIN] + [SEG_FIRST_GARMENT + i for i in range(n)]
    np.testing.assert_allclose(scene.centre_garments, [0, 0, 1.0], atol=1e-6)
    v = draw_variant(cfg, libs, 0, drape, tuple(2 for _ in range(n)))
    var, realised = compose.variant(drape, v, scene, libs.textures, 96)
    assert len(var.materials["body"]) == 1 and var.materials["body"][0].texture is None
    for i in range(n):
        mats = var.materials[compose.garment_name(i)]
        assert len(mats) == 2 and all(m.texture and m.texture.endswith(".png") for m in mats)
    eye = np.asarray(realised["camera_location"])
    centre = scene.centre_garments if v.camera.framing == "garments" else scene.centre_body
    assert np.linalg.norm(eye - centre) > realised["subject_radius"]


def test_a_scarf_is_cloth_but_takes_the_scarf_label():
    bv, bf, buv, _ = box((-0.2, -0.1, 0.0), (0.2, 0.1, 1.7))
    coat = FakeGarment(*box((-0.25, -0.15, 0.8), (0.25, 0.15, 1.2)), garment_type="coat")
    dress = FakeGarment(*box((-0.25, -0.15, 0.8), (0.25, 0.15, 1.2)), garment_type="dress")
    scarf = FakeGarment(*box((-0.1, -0.1, 1.4), (0.1, 0.1, 1.5)), garment_type="scarf")
    scene = compose.build_scene(bv, bf, buv, [dress, coat, scarf])
    assert [m.seg_label for m in scene.desc.meshes] == [SEG_SKIN, SEG_FIRST_GARMENT, SEG_FIRST_GARMENT + 1,
                                                        SEG_ACCESSORIES["scarf"]]
    assert scene.labels == {0: "background", 1: "skin", 2: "garment0", 3: "garment1",
                            SEG_ACCESSORIES["scarf"]: "scarf"}
    plain = compose.build_scene(bv, bf, buv, [dress, coat])
    assert plain.labels == {0: "background", 1: "skin", 2: "garment0", 3: "garment1"}


def test_too_few_texture_choices_is_an_error(smoke_setup):
    cfg, libs = smoke_setup
    drape = draw_drape(cfg, libs, 0)
    n = len(drape.outfit.garments)
    bv, bf, buv, _ = box((-0.2, -0.1, 0.0), (0.2, 0.1, 1.7))
    scene = compose.build_scene(bv, bf, buv, [FakeGarment(*box((-0.2, -0.1, 0.8), (0.2, 0.1, 1.2), 3))
                                              for _ in range(n)])
    v = draw_variant(cfg, libs, 0, drape, tuple(1 for _ in range(n)))
    with pytest.raises(ValueError, match="3 panel groups but only 1 texture choices"):
        compose.variant(drape, v, scene, libs.textures, 96)


def test_garments_carry_their_thread_distances_and_thickness_can_be_switched_off(smoke_setup):
    cfg, libs = smoke_setup
    drape = draw_drape(cfg, libs, 0)
    assert compose.thickness_of(drape.outfit, enabled=False) == [0.0] * len(drape.outfit.garments)
    assert all(t > 0 for t in compose.thickness_of(drape.outfit))
    bv, bf, buv, _ = box((-0.2, -0.1, 0.0), (0.2, 0.1, 1.7))
    v, f, _, groups = box((-0.25, -0.15, 0.8), (0.25, 0.15, 1.2))
    uv = v[f][..., [0, 2]].copy()                  # one flat panel: every edge of the two quads is open
    scene = compose.build_scene(bv, bf, buv, [FakeGarment(v, f, uv, groups)], thickness_m=[0.004])
    mesh = scene.desc.meshes[1]
    attrs = mesh.corner_attributes
    assert set(attrs) == {"seam_distance", "hem_distance"}
    assert all(a.shape == (len(mesh.faces), 3) for a in attrs.values())
    assert (attrs["hem_distance"] < 1e-6).all()    # every corner of this sheet sits on an open edge
    assert (attrs["seam_distance"] == 10.0).all()  # and there is no seam anywhere
    var, _ = compose.variant(drape, draw_variant(cfg, libs, 0, drape, (1,) * len(drape.outfit.garments)),
                             scene, libs.textures, 96)
    assert var.materials[compose.garment_name(0)][0].stitch == draw_variant(
        cfg, libs, 0, drape, (1,) * len(drape.outfit.garments)).stitches[0]


@dataclass
class FakeItem:         # the fields compose reads from an accessories/place.PlacedItem
    kind: str
    mesh: object


@dataclass
class FakeItemMesh:
    vertices: np.ndarray
    faces: np.ndarray
    uv: np.ndarray
    part: np.ndarray
    parts: tuple


def test_accessories_get_their_labels_parts_and_materials_without_moving_the_camera(smoke_setup):
    from cloth_render.dataset.passes import SEG_ACCESSORIES

    cfg, libs = smoke_setup
    drape = draw_drape(cfg, libs, 0)
    n = len(drape.outfit.garments)
    bv, bf, buv, _ = box((-0.2, -0.1, 0.0), (0.2, 0.1, 1.7))
    garments = [FakeGarment(*box((-0.25, -0.15, 0.8), (0.25, 0.15, 1.2))) for _ in range(n)]
    hv, hf, huv, hpart = box((-0.1, -0.1, 1.6), (0.1, 0.1, 1.8), groups=2)
    sv, sf, suv, spart = box((-0.1, -0.15, 0.0), (0.1, 0.15, 0.08), groups=3)
    items = [FakeItem("hair", FakeItemMesh(hv, hf, huv, hpart, ("hair", "tie"))),
             FakeItem("shoes", FakeItemMesh(sv, sf, suv, spart, ("sole", "upper", "heel")))]
    plain = compose.build_scene(bv, bf, buv, garments)
    scene = compose.build_scene(bv, bf, buv, garments, items=items)
    labels = [m.seg_label for m in scene.desc.meshes]
    assert labels[-2:] == [SEG_ACCESSORIES["hair"], SEG_ACCESSORIES["shoes"]]
    assert len(set(labels)) == len(labels)        # no accessory shares a garment's or the skin's label
    assert scene.item_parts == {"hair": ("hair", "tie"), "shoes": ("sole", "upper", "heel")}
    # the framing is the garments' (and the body's), as without the items
    np.testing.assert_allclose(scene.centre_garments, plain.centre_garments)
    assert scene.radius_body == plain.radius_body
    v = draw_variant(cfg, libs, 0, drape, tuple(1 for _ in range(n)), items=tuple(scene.item_parts.items()))
    var, _ = compose.variant(drape, v, scene, libs.textures, 96)
    hair, tie = var.materials["hair"]
    assert hair.texture is None and tie.texture       # hair: the drape's albedo; the tie: a texture
    assert hair.roughness == compose.HAIR_ROUGHNESS
    assert len(var.materials["shoes"]) == 3 and all(m.texture for m in var.materials["shoes"])
    # a variant drawn without the items has no texture for them: one clear error, not a grey shoe
    bare = draw_variant(cfg, libs, 0, drape, tuple(1 for _ in range(n)))
    with pytest.raises(ValueError, match="hair: 2 parts but no texture choices"):
        compose.variant(drape, bare, scene, libs.textures, 96)
