"""Typed parameter schemas for the procedural families.

Each family declares its parameters once; the manifest loader validates a
manifest entry against that declaration, so a typo or an out-of-range value
is one error naming the key instead of a crash deep inside a generator.
Values stay plain YAML data (numbers, '#rrggbb' strings, lists).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

from cloth_render.textures.colour import is_hex


class ParamError(ValueError):
    """A parameter is missing, unknown or out of range; `key` names it."""

    def __init__(self, key: str, message: str):
        super().__init__(f"params.{key}: {message}")
        self.key = key
        self.message = message

    def __reduce__(self):  # picklable across build worker processes
        return type(self), (self.key, self.message)


MISSING = object()


def _list(key, v, lo: int, hi: int, what: str) -> list:
    if not isinstance(v, (list, tuple)) or not lo <= len(v) <= hi:
        raise ParamError(key, f"must be a list of {lo}..{hi} {what}, got {v!r}")
    return list(v)


def same_length(p: dict, key: str, other: str) -> None:
    """Cross-parameter rule: list `key` pairs up with list `other`."""
    if len(p[key]) != len(p[other]):
        raise ParamError(key, f"has {len(p[key])} entries but {other} has {len(p[other])}")


@dataclass(frozen=True)
class Num:
    lo: float
    hi: float
    default: Any = MISSING
    integer: bool = False

    def check(self, key, v):
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ParamError(key, f"must be a number, got {v!r}")
        if self.integer and int(v) != v:
            raise ParamError(key, f"must be an integer, got {v!r}")
        if not self.lo <= v <= self.hi:
            raise ParamError(key, f"must be in [{self.lo}, {self.hi}], got {v!r}")
        return int(v) if self.integer else float(v)


@dataclass(frozen=True)
class Nums:
    lo: float
    hi: float
    min_len: int = 1
    max_len: int = 64
    default: Any = MISSING
    integer: bool = False

    def check(self, key, v):
        item = Num(self.lo, self.hi, integer=self.integer)
        v = _list(key, v, self.min_len, self.max_len, "numbers")
        return [item.check(f"{key}[{i}]", x) for i, x in enumerate(v)]


@dataclass(frozen=True)
class Colour:
    default: Any = MISSING

    def check(self, key, v):
        if not is_hex(v):
            raise ParamError(key, f"must be an sRGB colour '#rrggbb', got {v!r}")
        return v.lower()


@dataclass(frozen=True)
class Colours:
    min_len: int = 1
    max_len: int = 16
    default: Any = MISSING

    def check(self, key, v):
        v = _list(key, v, self.min_len, self.max_len, "'#rrggbb' colours")
        return [Colour().check(f"{key}[{i}]", c) for i, c in enumerate(v)]


@dataclass(frozen=True)
class Choice:
    options: tuple[str, ...]
    default: Any = MISSING

    def check(self, key, v):
        if v not in self.options:
            raise ParamError(key, f"must be one of {list(self.options)}, got {v!r}")
        return v


@dataclass(frozen=True)
class Words:
    min_len: int = 1
    max_len: int = 16
    max_chars: int = 24
    default: Any = MISSING

    def check(self, key, v):
        v = _list(key, v, self.min_len, self.max_len, "strings")
        for i, w in enumerate(v):
            if not isinstance(w, str) or not 0 < len(w) <= self.max_chars:
                raise ParamError(f"{key}[{i}]", f"must be a string of 1..{self.max_chars} characters, got {w!r}")
        return v


@dataclass(frozen=True)
class Flag:
    default: Any = MISSING

    def check(self, key, v):
        if not isinstance(v, bool):
            raise ParamError(key, f"must be true or false, got {v!r}")
        return v


def validate(schema: dict, params) -> dict:
    """Check `params` against `schema`; return a new dict with defaults filled in."""
    if params is None:
        params = {}
    if not isinstance(params, dict):
        raise ParamError("<all>", f"must be a mapping, got {type(params).__name__}")
    unknown = sorted(set(params) - set(schema))
    if unknown:
        raise ParamError(unknown[0], f"unknown parameter; this family takes {sorted(schema)}")
    out = {}
    for key, kind in schema.items():
        if key in params:
            out[key] = kind.check(key, params[key])
        elif kind.default is not MISSING:
            out[key] = copy.deepcopy(kind.default)
        else:
            raise ParamError(key, "is required")
    return out
