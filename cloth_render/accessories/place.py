"""Fit a drape's accessories (sample/accessories.py) to its posed body and draped garments.

Runs after the drape, beside it in the drape process (numpy, no Blender): the items are rigid
meshes, collision-free by construction and then checked, so only a scarf would add cloth to
the simulation. Per item:

* hair: built on the body (hair.py), then pushed out of every garment it lies on, inner layer
  first (long hair over a collar and the shoulders of a coat);
* hat: built round the hair style's shell (hats.py);
* shoes: both feet (shoes.py; heeled ones on the heel-up pose `with_heels` made); a garment's
  vertices inside a shoe are moved out of it, so a trouser hem falls over the shoe instead of
  through it (the rendered garment only: the drape cache keeps the simulated one);
* bag: slid clear of the skin and the garments, straps pushed out of both (bags.py).

The gate (the cloth gates' own tolerance, 2 mm inside): every item's clearance off the skin
and off every garment, and every garment vertex's off the shoes. An item that fails is dropped
and the reason kept (`Placement.dropped`, the sample JSON), never rendered through the cloth.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.spatial import cKDTree

from cloth_render.accessories.anatomy import Anatomy, anatomy_of
from cloth_render.accessories.bags import build_bag
from cloth_render.accessories.hair import build_hair
from cloth_render.accessories.hats import build_hat
from cloth_render.accessories.mesh import ClothSurface, ItemMesh, TriangleSurface, push_out, sample_points
from cloth_render.accessories.shoes import SHOE_TYPES, build_shoe, heel_rotations

INSIDE_TOLERANCE_M = 0.002   # the cloth gates' (garments/gates.py): a sheet 2 mm inside still passes
CLOTH_GAP_M = 0.004          # hair and straps lie this far off the cloth
REACH_M = 0.05               # a garment pushes only items within this of it (not the far side)
PUSH_STEPS = 16             # push-out steps off the cloth (along the body normal: ≥ 1 mm each)
HEM_GAP_M = 0.003            # a hem lies this far off a shoe
# what an item that fails the gate gives way to, in order (shorter hair, lower shoes)
HAIR_FALLBACK = ("bob", "short", "crop")
SHOE_FALLBACK = ("ankle_boots", "loafers", "flats")
BAG_FALLBACK = ("shoulder_bag", "tote", "clutch")


@dataclass(frozen=True, eq=False)
class PlacedItem:
    kind: str                 # hair, hat, shoes, bag (the seg label's name)
    mesh: ItemMesh
    clearance_mm: dict        # "body" and each garment's name -> smallest signed distance, mm

    def to_dict(self) -> dict:
        return {"kind": self.kind, "name": self.mesh.name, "clearance_mm": self.clearance_mm}


@dataclass(eq=False)
class Placement:
    items: list[PlacedItem] = field(default_factory=list)
    garments: list = field(default_factory=list)     # draped garments, hems moved off the shoes
    dropped: list[str] = field(default_factory=list)  # "<kind> <name>: why", every failed try (a fallback may follow)
    hem_vertices_moved: int = 0
    lift_m: float = 0.0       # ShoeFit.lift_m: recorded; the scene has no floor to stand on
    seconds: float = 0.0

    def to_dict(self) -> dict:
        """For the sample JSON: what is on the person, what was dropped and why."""
        # a scarf is cloth, simulated with the outfit (garments/templates/scarf.py): listed here
        # beside the rigid items so the JSON and the dataset card name every accessory
        cloth = [{"kind": "scarf", "name": g.model_id, "simulated": True}
                 for g in self.garments if g.garment_type == "scarf"]
        return {"items": [it.to_dict() for it in self.items] + cloth, "dropped": list(self.dropped),
                "hem_vertices_moved": self.hem_vertices_moved, "shoe_lift_m": round(self.lift_m, 4),
                "seconds": round(self.seconds, 2)}


def foot_length(rest: np.ndarray, anatomy: Anatomy) -> float:
    return float(np.ptp(np.asarray(rest)[anatomy.of("foot.L"), 1]))


def with_heels(pose, body, shoes: str):
    """The pose with both heels raised by the shoe's heel height (unchanged for flat shoes)."""
    from cloth_render.avatars.model import get_model

    heel = SHOE_TYPES[shoes].heel_m
    if not heel:
        return pose
    model = get_model()
    length = foot_length(model.rest(body), anatomy_of(model))
    rot = dict(pose.rotations_deg)
    for side in "LR":
        for bone, delta in heel_rotations(heel, length, side).items():
            # small rotations add (heel_rotations' contract); a walking pose's own foot turn stays
            base = rot.get(bone, (0.0, 0.0, 0.0))
            rot[bone] = tuple(float(a + d) for a, d in zip(base, delta))
    return replace(pose, rotations_deg=rot)


def _surface(g, skin: TriangleSurface) -> ClothSurface:
    return ClothSurface(np.asarray(g.vertices, np.float64), np.asarray(g.faces), body=skin)


def _clearances(mesh: ItemMesh, skin: TriangleSurface, cloth: list[tuple[str, ClothSurface]],
                garments: list) -> dict:
    """Smallest signed distances, mm: the item off the skin, and off each garment it is near.
    Shoes sit inside a trouser leg as the ankle does, so for them it is the other way round:
    each garment's vertices off the shoes."""
    pts = sample_points(mesh)
    out = {"body": round(1000 * float(skin.signed_distance(pts)[0].min()), 2)}
    if mesh.kind == "shoes":
        shoe = ClothSurface(mesh.vertices, mesh.faces)   # open at the collar: above it is outside
        for (name, _), g in zip(cloth, garments):
            v = np.asarray(g.vertices, np.float64)
            near = cKDTree(mesh.vertices).query(v)[0] <= REACH_M
            if near.any():
                out[name] = round(1000 * float(shoe.signed_distance(v[near])[0].min()), 2)
        return out
    for name, s in cloth:
        near = s.tree.query(pts)[0] <= REACH_M
        if near.any():
            out[name] = round(1000 * float(s.signed_distance(pts[near])[0].min()), 2)
    return out


def _join(kind: str, name: str, meshes: list[ItemMesh]) -> ItemMesh:
    """Several pieces (the two shoes) as one item mesh."""
    n = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
    return ItemMesh(kind, name, np.concatenate([m.vertices for m in meshes]),
                    np.concatenate([m.faces + k for m, k in zip(meshes, n)]).astype(np.int32),
                    np.concatenate([m.uv for m in meshes]), np.concatenate([m.part for m in meshes]),
                    meshes[0].parts)


def hems_off(garments: list, shoes: ItemMesh) -> tuple[list, int]:
    """Garment vertices inside (or within HEM_GAP_M of) the shoes moved out along the shoe's
    normal: the hem lies on the shoe. Returns the garments and how many vertices moved."""
    surface = ClothSurface(shoes.vertices, shoes.faces)   # a hem above the collar is not inside
    lo, hi = shoes.vertices.min(axis=0) - 0.02, shoes.vertices.max(axis=0) + 0.02
    out, moved = [], 0
    for g in garments:
        v = np.array(g.vertices, np.float64)
        box = np.flatnonzero(((v >= lo) & (v <= hi)).all(axis=1))
        if len(box):
            sd, n = surface.signed_distance(v[box])
            bad = sd < HEM_GAP_M
            v[box[bad]] += n[bad] * (HEM_GAP_M - sd[bad])[:, None]
            moved += int(bad.sum())
        out.append(replace(g, vertices=v.astype(np.asarray(g.vertices).dtype)) if len(box) else g)
    return out, moved


def place(spec, model, body, posed: np.ndarray, garments: list) -> Placement:
    """spec: the drape's AccessorySpec; posed: the body's vertices on the drape's last frame;
    garments: the drape's DrapedGarment list (outfit order = layer order)."""
    t0 = time.perf_counter()
    an = anatomy_of(model)
    rest = np.asarray(model.rest(body), np.float64)
    posed = np.asarray(posed, np.float64)
    skin = TriangleSurface(posed, model.faces)
    out = Placement(garments=list(garments))
    draped = list(garments)
    cloth = [(f"garment{i}", _surface(g, skin)) for i, g in enumerate(draped)]

    def passes(kind: str, mesh: ItemMesh) -> PlacedItem | str:
        c = _clearances(mesh, skin, cloth, out.garments)
        worst = min(c.values())
        if worst < -1000 * INSIDE_TOLERANCE_M:
            return f"{kind} {mesh.name}: {-worst:.1f} mm inside {min(c, key=c.get)}"
        return PlacedItem(kind, mesh, c)

    def first_fit(kind: str, tries) -> None:
        """The first candidate that passes the gate is placed; every failure is recorded."""
        for build in tries:
            try:
                item = passes(kind, build())
            except RuntimeError as e:       # a bag with no room within 40 cm (bags._slide)
                item = f"{kind}: {e}"
            if isinstance(item, PlacedItem):
                out.items.append(item)
                return
            out.dropped.append(item)

    if spec.shoes is not None:
        def shoes(kind):
            fits = [build_shoe(kind, rest, posed, an, side) for side in "LR"]
            pair = _join("shoes", kind, [f.mesh for f in fits])
            out.lift_m = float(max(f.lift_m for f in fits))
            # the hems lie on this pair: the gate then checks the moved garments against it
            out.garments, out.hem_vertices_moved = hems_off(draped, pair)
            return pair
        # everyone wears shoes: a shaft a long hem cannot fall clear of gives way to lower
        # shoes of the same heel height (the drape's pose stands on that heel)
        heel = SHOE_TYPES[spec.shoes].heel_m
        kinds = [spec.shoes] + [k for k in SHOE_FALLBACK if k != spec.shoes and SHOE_TYPES[k].heel_m == heel]
        first_fit("shoes", [lambda k=k: shoes(k) for k in kinds])
        if not any(it.kind == "shoes" for it in out.items):
            out.garments, out.hem_vertices_moved, out.lift_m = draped, 0, 0.0
    if spec.hair_style is not None:
        def hair(style):
            h = build_hair(style, rest, an, posed)
            for _, s in cloth:      # inner layer first: the outer one pushes last and wins
                h = push_out(h, s, CLOTH_GAP_M, reach_m=REACH_M, iterations=PUSH_STEPS, along=skin)
            return h
        # everyone has hair: a style that cannot lie clear of the cloth (long hair over a raised
        # sleeve, a hood) gives way to shorter ones, down to a crop on the scalp
        styles = [spec.hair_style] + [x for x in HAIR_FALLBACK if x != spec.hair_style]
        first_fit("hair", [lambda st=st: hair(st) for st in styles])
    style = next((it.mesh.name for it in out.items if it.kind == "hair"), spec.hair_style)
    if spec.hat is not None:
        first_fit("hat", [lambda: build_hat(spec.hat, rest, an, posed, style)])
    if spec.bag is not None:
        cloth_mesh = [(np.asarray(g.vertices, np.float64), np.asarray(g.faces)) for g in out.garments]

        def bag(kind, side):
            b = build_bag(kind, posed, an, side, cloth=cloth_mesh)
            for _, s in cloth:
                b = push_out(b, s, CLOTH_GAP_M, reach_m=REACH_M, iterations=PUSH_STEPS, along=skin)
            return b
        # the drawn bag on the drawn side first, then the other shoulder or hand (a raised arm
        # has no room), then smaller bags (backpack straps under the arms of a coat may not fit):
        # a person drawn with a bag carries one
        kinds = [spec.bag] + [k for k in BAG_FALLBACK if k != spec.bag]
        sides = [spec.bag_side] + [x for x in "LR" if x != spec.bag_side]
        first_fit("bag", [lambda k=k, sd=sd: bag(k, sd) for k in kinds for sd in sides])
    out.seconds = time.perf_counter() - t0
    return out
