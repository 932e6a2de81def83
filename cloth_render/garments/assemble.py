"""Outfit -> one cloth: flats built for the body, meshed, placed, merged (pure numpy).

All garments of an outfit become one cloth object so layers collide through Blender's
self-collision; each keeps its own vertex range so results split back per garment.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cloth_render.garments.body import BodySurface
from cloth_render.garments.details import add_details
from cloth_render.garments.external import load_external
from cloth_render.garments.flat import GarmentFlat, validate
from cloth_render.garments.measure import BodyMeasurements, Slicer, measure_body
from cloth_render.garments.placement import TubeSections, place
from cloth_render.garments.spec import GarmentSpec, OutfitSpec
from cloth_render.garments.templates import get_template
from cloth_render.garments.triangulate import GarmentMesh, triangulate

REST_PANEL_SPACING_M = 3.0  # panels sit apart in the rest shape: no rest-state contacts


@dataclass
class PreparedGarment:
    spec: GarmentSpec
    flat: GarmentFlat | None     # None for external meshes
    mesh: GarmentMesh
    start: np.ndarray            # (N, 3) m
    rest: np.ndarray             # (N, 3) m: the flat pattern (panels spaced apart) or the external mesh
    panel_group: np.ndarray      # (M,) int32 texture group per face
    offset: int                  # first vertex in the merged cloth
    drafted_offset_m: float = 0.0  # the pattern is drafted for the body grown by this much (build_flat)


@dataclass
class PreparedOutfit:
    garments: list[PreparedGarment]
    measurements: BodyMeasurements
    start: np.ndarray            # (N, 3)
    rest: np.ndarray             # (N, 3) rest shape: spring lengths come from it
    faces: np.ndarray            # (M, 3)
    sew_pairs: np.ndarray        # (K, 2)
    band: np.ndarray             # (N,) 1 on stiffened bands (waistbands, Panel.bands), else 0

    @property
    def area_m2(self) -> float:
        v = self.rest[self.faces]
        return float(0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1).sum())


def build_flat(spec: GarmentSpec, m: BodyMeasurements, skin_offset_m: float = 0.0) -> GarmentFlat:
    """The garment's flats graded to the measured body, checked, on its outfit layer.

    skin_offset_m: how far off the skin the simulation keeps cloth; the pattern is drafted
    for the body inflated by that much (BodyMeasurements.inflated), so a parameter's ease
    stays ease over the skin instead of being eaten by the collision distance.
    """
    drafted_for = m.inflated(skin_offset_m)
    flat = add_details(get_template(spec.garment_type).build(spec.model_id, dict(spec.params), drafted_for),
                       drafted_for)
    validate(flat)
    return flat.with_layer(spec.layer)


def panel_groups_of(flat: GarmentFlat, mesh: GarmentMesh) -> np.ndarray:
    groups = np.array([p.group for p in flat.panels], np.int32)
    return groups[mesh.face_panel]


def covers_upper_body(spec: GarmentSpec) -> bool:
    """Tops, dresses and outer layers (external meshes too): what a garment over them must fit round."""
    return spec.garment_type == "external" or get_template(spec.garment_type).ROLE != "bottom"


def prepare_outfit(outfit: OutfitSpec, rest_body: np.ndarray, body_faces: np.ndarray,
                   resolution_m: float, clearance_m: float, layer_gap_m: float,
                   skin_offset_m: float = 0.0, layer_spacing_m: float = 0.0,
                   close_limbs: bool = False) -> PreparedOutfit:
    """The outfit's garments built, meshed and placed on the rest body, from the innermost out.

    A garment worn over tops or dresses is drafted for the body grown by layer_spacing_m (how
    far apart the simulation keeps two layers) per such garment under it, as a coat is cut to
    go over a sweater: drafted for the bare body its ease is eaten by the layers under it and
    the cloth ends stretched round them.  A top over a bottom is not (they meet at the hem).
    """
    rest_body = np.asarray(rest_body, np.float64)
    m = measure_body(rest_body, body_faces)
    slicer = Slicer(rest_body, body_faces)
    surface = BodySurface(rest_body, body_faces)
    sections = TubeSections(m, slicer)
    out: list[PreparedGarment] = []
    offset, panel_base, upper_below = 0, 0, 0
    for spec in outfit.garments:
        drafted_offset = skin_offset_m + upper_below * layer_spacing_m
        upper_below += covers_upper_body(spec)
        if spec.garment_type == "external":
            ext = load_external(spec.source, name=spec.model_id)
            mesh, flat, groups = ext.mesh, None, ext.panel_group
            rest = ext.vertices.astype(np.float64)
            start = surface.push_out(rest, 0.5 * clearance_m + layer_gap_m * spec.layer)
        else:
            flat = build_flat(spec, m, drafted_offset)
            mesh = triangulate(flat, resolution_m * 100.0)
            start = place(mesh, flat, m, slicer, surface, clearance_m, layer_gap_m, sections, close_limbs)
            groups = panel_groups_of(flat, mesh)
            rest = np.zeros((len(mesh.flat_cm), 3))
            rest[:, :2] = mesh.flat_cm / 100.0
            rest[:, 2] = (mesh.vertex_panel + panel_base) * REST_PANEL_SPACING_M
        panel_base += len(mesh.panel_names)
        out.append(PreparedGarment(spec, flat, mesh, start, rest, groups, offset, drafted_offset))
        offset += len(start)
    return PreparedOutfit(
        out, m, np.vstack([g.start for g in out]), np.vstack([g.rest for g in out]),
        np.vstack([g.mesh.faces + g.offset for g in out]).astype(np.int32),
        np.vstack([g.mesh.seam_pairs + g.offset for g in out]).astype(np.int32),
        np.concatenate([g.mesh.band if g.mesh.band is not None else np.zeros(len(g.start)) for g in out]))
