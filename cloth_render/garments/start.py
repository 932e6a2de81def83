"""Start shape of the welded garments for the pose simulation (pure numpy).

The garments were sewn on a slimmer dress form; here their relaxed shape is moved out of
the real body, and each outer layer out of the garments under it, relaxing edge lengths
between pushes so the extra girth spreads over the garment instead of stretching wherever
it touched the form (body friction would keep that stretch in Blender).
"""

from __future__ import annotations

import numpy as np

from cloth_render.garments.body import BodySurface
from cloth_render.garments.welding import relax_rest

NEAR_INNER_M = 0.03  # an outer-layer vertex this close to an inner garment is kept outside it


def push_out_of_layers(x: np.ndarray, faces: np.ndarray, layer: np.ndarray, gap: float) -> np.ndarray:
    """Move each layer's vertices that lie within NEAR_INNER_M of a lower layer (or under
    it) to `gap` outside it, along that garment's outward normal."""
    x = np.array(x, np.float64)
    levels = np.unique(layer)
    for lv in levels[1:]:
        inner_v = layer < lv
        inner_f = faces[inner_v[faces].all(axis=1)]
        if not len(inner_f):
            continue
        ids = np.nonzero(inner_v)[0]
        remap = np.full(len(x), -1)
        remap[ids] = np.arange(len(ids))
        surface = BodySurface(x[ids], remap[inner_f])
        outer = np.nonzero(layer == lv)[0]
        sd, n = surface.signed_distance(x[outer])
        dist, _ = surface.tree.query(x[outer])
        bad = (sd < gap) & (dist < NEAR_INNER_M)
        x[outer[bad]] += n[bad] * (gap - sd[bad])[:, None]
    return x


def welded_start(rest: np.ndarray, faces: np.ndarray, edges: np.ndarray, lengths: np.ndarray,
                 body: BodySurface, layer: np.ndarray, clearance: float, layer_gap: float,
                 rounds: int = 8, iterations: int = 10) -> np.ndarray:
    """rest (W, 3) relaxed welded shape -> start positions outside the body and inner layers.

    layer (W,) outfit layer of every welded vertex; clearance: distance kept from the skin;
    layer_gap: distance kept from the garment underneath.
    """
    return resolve(body.push_out(rest, clearance), faces, edges, lengths, body, layer, clearance,
                   layer_gap, rounds, iterations)


def resolve(x: np.ndarray, faces: np.ndarray, edges: np.ndarray, lengths: np.ndarray, body: BodySurface,
            layer: np.ndarray, clearance: float, layer_gap: float, rounds: int = 8, iterations: int = 10,
            stretch_only: bool = False) -> np.ndarray:
    """Alternate edge-length relaxation with pushes out of the body and the inner layers."""
    multi = len(np.unique(layer)) > 1
    for _ in range(rounds):
        x = body.push_out(relax_rest(x, edges, lengths, iterations=iterations, stretch_only=stretch_only),
                          clearance)
        if multi:
            x = push_out_of_layers(x, faces, layer, layer_gap)
    return x


def clean_up(x: np.ndarray, faces: np.ndarray, edges: np.ndarray, lengths: np.ndarray, body: BodySurface,
             layer: np.ndarray, clearance: float, layer_gap: float, rounds: int = 8) -> np.ndarray:
    """The clean-up of a posed garment (drape.clean_up): resolve's rounds with over-long edges
    shortened only, then one last push out of the skin. A round ends pushing each outer layer
    out of the one below along that garment's normal; where the layers are squeezed between
    two parts of the body (an arm hanging against the torso) that is into the other part, and
    cloth under the skin shows the skin through it, where cloth under cloth hardly shows."""
    x = resolve(x, faces, edges, lengths, body, layer, clearance, layer_gap, rounds, stretch_only=True)
    return body.push_out(x, clearance)

