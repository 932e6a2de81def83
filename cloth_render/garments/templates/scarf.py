"""Scarf: a strip of cloth wrapped round the neck, its two ends hanging down the front.

Not part of an outfit's draw (role "scarf"): a drape whose AccessorySpec draws a scarf (odds
measured on CCP training photos, cloth_render/accessories/odds.yaml) gets one as its outermost
layer, over every collar and hood (catalogue.with_scarf), simulated with the garments.

The pattern is what a wrapped scarf is made of once worn: a wrap (front and back panels sewn
at the sides, a loose loop round the neck, the strip gathered to a few centimetres) and two ends sewn to
the wrap's front edge, hanging side by side over the chest as a knotted scarf's do. Short
ends (`ends_cm` under MIN_END_CM) leave a snood: the wrap alone. Why not one long loop started
as a tall tube: the drape's rest shape is the sewn one, so an upright loop wider than the
shoulders stands on them as a chimney whatever the fabric (measured: chiffon kept its cylinder
round the head); a wrap round the neck and ends on the chest start where the scarf ends up,
and the folds are the cloth's own. The cloth gates judge it with the rest of the outfit.
"""

from __future__ import annotations

from cloth_render.garments.flat import Edge, GarmentFlat, Panel, Placement, Seam
from cloth_render.garments.measure import BodyMeasurements

GARMENT_TYPE = "scarf"
FABRICS = ('wool_knit', 'wool_knit', 'fleece', 'cotton_jersey', 'silk', 'chiffon')  # the manifest draws from these
ROLE = "scarf"
PARAM_RANGES = {
    "ease_cm": (28.0, 45.0),      # the wrap's length round the neck over the neck's girth (see build)
    "wrap_cm": (6.0, 10.0),       # the wrap's height on the neck (the strip gathered round it; see build)
    "width_cm": (12.0, 20.0),     # each hanging end's width (at most a third of the wrap's front)
    "ends_cm": (0.0, 55.0),       # each hanging end's length; under MIN_END_CM: no ends (a snood)
}
LIFT_CM = 2.0        # the wrap's lower edge starts this far above the neck's base (see build)
MIN_END_CM = 10.0


def _rect(w: float, h: float, names: tuple[str, str, str, str]) -> tuple[Edge, ...]:
    """A w x h rectangle centred on x = 0, bottom at y = 0: bottom, right, top, left (CCW)."""
    bottom, right, top, left = names
    return (Edge(bottom, ((-w / 2, 0.0), (w / 2, 0.0))), Edge(right, ((w / 2, 0.0), (w / 2, h))),
            Edge(top, ((w / 2, h), (-w / 2, h))), Edge(left, ((-w / 2, h), (-w / 2, 0.0))))


def build(name: str, p: dict, m: BodyMeasurements) -> GarmentFlat:
    half = 0.5 * (m.neck_cm + p["ease_cm"])
    w = p["wrap_cm"]
    ends = p["ends_cm"] >= MIN_END_CM
    end_w = min(p["width_cm"], 0.35 * half)       # both ends side by side under the front of the wrap
    # The wrap starts as a loop round the neck itself, its lower edge LIFT_CM above the neck's
    # base, and drops onto the collar and shoulders. Started lower, its rows lay on the
    # shoulders' cross-section (~1 m round), which the loop cannot close: its side seams started
    # 14-22 cm open and 3 of 12 first attempts failed the seam gate (1.0-1.1 cm). The ease is
    # what the loop needs to close round an outer layer's start too (the placement starts layer
    # k 1.2 k cm further out): at 20 cm the side seams of a fourth layer started 7-10 cm open,
    # at 35 cm 1.6 cm. The wrap is low (6-10 cm): at 8-14 cm its top edge rode up to the hairline
    # and ears, and 6 of 9 hats and every hair style of 2 of 12 people failed the accessories'
    # gate against it.
    wrap_at = Placement("torso", 0.0, 0.0, -LIFT_CM, "neck_z")   # row y = -LIFT_CM at the neck's base
    if ends:
        # the front's lower edge in pieces: the two ends are sewn to the middle ones
        x = (-half / 2, -end_w, 0.0, end_w, half / 2)
        names = ("bottom_left", "end_l", "end_r", "bottom_right")
        bottom = tuple(Edge(n, ((x[i], 0.0), (x[i + 1], 0.0))) for i, n in enumerate(names))
        front_edges = bottom + _rect(half, w, ("_", "side_right", "top", "side_left"))[1:]
    else:
        front_edges = _rect(half, w, ("bottom", "side_right", "top", "side_left"))
    panels = [Panel("front", front_edges, wrap_at),
              Panel("back", _rect(half, w, ("bottom", "side_right", "top", "side_left")),
                    Placement("torso", 180.0, 0.0, -LIFT_CM, "neck_z"))]
    seams = [Seam("side_left_of_wearer", ("front", "side_right"), ("back", "side_left")),
             Seam("side_right_of_wearer", ("back", "side_right"), ("front", "side_left"))]
    if ends:
        length = p["ends_cm"]
        span = 360.0 * end_w / m.chest_cm
        for side, centre in (("l", -end_w / 2), ("r", end_w / 2)):
            # the end's top row at the wrap's lower edge; its centre under its piece of that edge
            at = Placement("torso", 0.0, -centre, length - LIFT_CM, "neck_z", span_deg=span)
            panels.append(Panel(f"end_{side}", _rect(end_w, length, ("hem", "side_right", "top", "side_left")), at))
            seams.append(Seam(f"end_{side}", ("front", f"end_{side}"), (f"end_{side}", "top")))
    return GarmentFlat(name, GARMENT_TYPE, tuple(panels), tuple(seams))
