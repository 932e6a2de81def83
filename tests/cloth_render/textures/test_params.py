import pytest

from cloth_render.textures import params as P
from cloth_render.textures import registry

SCHEMA = {
    "n": P.Num(1, 10, integer=True),
    "w": P.Nums(0.0, 1.0, 2, 3, default=[0.5, 0.5]),
    "c": P.Colour(default="#102030"),
    "cs": P.Colours(1, 2),
    "mode": P.Choice(("a", "b"), default="a"),
    "on": P.Flag(default=False),
    "words": P.Words(0, 2, max_chars=4, default=[]),
}


def ok(**kw):
    base = {"n": 3, "cs": ["#aabbcc"]}
    base.update(kw)
    return base


def test_defaults_filled_and_values_normalised():
    out = P.validate(SCHEMA, ok(c="#A0B0C0"))
    assert out == {"n": 3, "w": [0.5, 0.5], "c": "#a0b0c0", "cs": ["#aabbcc"], "mode": "a", "on": False,
                   "words": []}
    out["w"].append(1.0)  # defaults are copies, never shared between entries
    assert P.validate(SCHEMA, ok())["w"] == [0.5, 0.5]


@pytest.mark.parametrize("params, key, text", [
    (ok(extra=1), "extra", "unknown parameter"),
    ({"cs": ["#aabbcc"]}, "n", "is required"),
    (ok(n=2.5), "n", "integer"),
    (ok(n=11), "n", r"\[1, 10\]"),
    (ok(n=True), "n", "number"),
    (ok(w=[0.5]), "w", "list of 2..3"),
    (ok(w=[0.5, 2.0]), "w[1]", r"\[0.0, 1.0\]"),
    (ok(c="red"), "c", "#rrggbb"),
    (ok(cs=["#aabbcc", "#zzzzzz"]), "cs[1]", "#rrggbb"),
    (ok(mode="c"), "mode", "one of"),
    (ok(on="yes"), "on", "true or false"),
    (ok(words=["TOOLONG"]), "words[0]", "1..4 characters"),
])
def test_each_bad_value_names_its_key(params, key, text):
    with pytest.raises(P.ParamError, match=text) as info:
        P.validate(SCHEMA, params)
    assert info.value.key == key
    assert str(info.value).startswith(f"params.{key}:")


def test_every_family_default_passes_its_own_check():
    # Re-validating filled-in params (what the builder does) must not fail on a default.
    for fam in registry.families().values():
        for key, kind in fam.schema.items():
            if kind.default is not P.MISSING:
                kind.check(key, kind.default)


def test_cross_parameter_checks_name_the_key():
    with pytest.raises(P.ParamError) as info:
        registry.validate_params("stripes", {"colours": ["#000000", "#ffffff"], "widths": [1], "repeats": 2})
    assert info.value.key == "widths"
    with pytest.raises(P.ParamError, match="period 4") as info:
        registry.validate_params("twill", {"warp": "#000000", "weft": "#ffffff", "threads": 18})
    assert info.value.key == "threads"
    with pytest.raises(P.ParamError, match="even row count"):
        registry.validate_params("dots", {"ground": "#000000", "colours": ["#ffffff"], "lattice": "hex",
                                          "count": 5, "radius": 0.2})
