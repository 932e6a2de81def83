"""YAML -> frozen dataclasses with one clear error per problem, naming file and key.

Shared by pipeline configs, manifests and training configs, so every YAML file
in the project fails the same way: `file.yaml: render.samples: expected int, got 'many'`.

Dataclass fields may carry `metadata={"min": .., "max": .., "choices": (..)}`;
a field typed `tuple[float, float]` is a closed range and must be ordered.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from pathlib import Path
from typing import Any, Literal, Union, get_args, get_origin, get_type_hints

import yaml


class ConfigError(ValueError):
    """A config or manifest problem, always phrased `<file>: <key>: <what to fix>`.

    `ConfigError(source, key, message)`; `ConfigError(text)` takes a message that already names
    its file and key (manifest readers that build the location themselves)."""

    def __init__(self, source: str | Path, key: str = "", message: str | None = None):
        if message is None:
            self.source, self.key = "", key
            super().__init__(str(source))
            return
        self.source, self.key = str(source), key
        where = f"{source}: {key}: " if key else f"{source}: "
        super().__init__(where + message)


class ManifestError(ConfigError):
    """A manifest (bodies, poses, garments, fabrics, textures) entry that cannot be used."""


def load_yaml(path: str | Path, error: type[ConfigError] = ConfigError) -> Any:
    """Safe-load a YAML file (the project's one YAML reader); syntax errors name the file and line."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise error(path, "", "file not found") from None
    except OSError as exc:
        raise error(path, "", f"cannot read ({exc.strerror})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise error(path, "", f"malformed YAML: {where}{problem}") from None


def load_mapping(path: str | Path, what: str = "file", error: type[ConfigError] = ManifestError) -> dict:
    """A YAML file whose top level must be a mapping (manifests), or ONE error naming the file."""
    data = load_yaml(path, error)
    if not isinstance(data, dict):
        raise error(path, "", f"the {what} must be a YAML mapping, got {type(data).__name__}")
    return data


def _type_name(tp) -> str:
    return getattr(tp, "__name__", None) or str(tp).replace("typing.", "")


def _convert(value: Any, tp, source, key: str):
    origin = get_origin(tp)
    if tp is Any:
        return value
    if origin is Union or origin is types.UnionType:
        args = get_args(tp)
        if value is None and type(None) in args:
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _convert(value, arg, source, key)
            except ConfigError as exc:
                errors.append(exc)
        raise errors[0] if len(errors) == 1 else ConfigError(
            source, key, f"expected {' or '.join(_type_name(a) for a in args)}, got {value!r}")
    if origin is Literal:
        choices = get_args(tp)
        if value not in choices:
            raise ConfigError(source, key, f"must be one of {list(choices)}, got {value!r}")
        return value
    if dataclasses.is_dataclass(tp):
        return from_dict(tp, value, source, key)
    if origin in (tuple, list):
        args = get_args(tp)
        if not isinstance(value, (list, tuple)):
            raise ConfigError(source, key, f"expected a list, got {value!r}")
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise ConfigError(source, key, f"expected {len(args)} values, got {len(value)}")
            items = [_convert(v, a, source, f"{key}[{i}]") for i, (v, a) in enumerate(zip(value, args))]
        else:
            item_tp = args[0] if args else Any
            items = [_convert(v, item_tp, source, f"{key}[{i}]") for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        kt, vt = get_args(tp) or (Any, Any)
        if not isinstance(value, dict):
            raise ConfigError(source, key, f"expected a mapping, got {value!r}")
        return {_convert(k, kt, source, key): _convert(v, vt, source, f"{key}.{k}") for k, v in value.items()}
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(source, key, f"expected true/false, got {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(source, key, f"expected int, got {value!r}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(source, key, f"expected a number, got {value!r}")
        return float(value)
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(source, key, f"expected a string, got {value!r}")
        return value
    if isinstance(tp, type) and issubclass(tp, Path):
        if not isinstance(value, (str, Path)):
            raise ConfigError(source, key, f"expected a path, got {value!r}")
        return Path(value)
    return value


def _check_bounds(value, meta: dict, source, key: str) -> None:
    lo, hi, choices = meta.get("min"), meta.get("max"), meta.get("choices")
    values = value if isinstance(value, (tuple, list)) else (value,)
    for v in values:
        if not isinstance(v, (int, float)) or isinstance(v, bool):
            continue
        if lo is not None and v < lo:
            raise ConfigError(source, key, f"{v!r} is below the minimum {lo}")
        if hi is not None and v > hi:
            raise ConfigError(source, key, f"{v!r} is above the maximum {hi}")
    if choices is not None:
        for v in values:
            if v not in choices:
                raise ConfigError(source, key, f"{v!r} is not one of {list(choices)}")
    if meta.get("range") and isinstance(value, tuple) and len(value) == 2 and value[0] > value[1]:
        raise ConfigError(source, key, f"range {list(value)} has min > max")


def from_dict(cls, data: Any, source: str | Path = "<config>", prefix: str = ""):
    """Build dataclass `cls` from a mapping, rejecting unknown keys and wrong types."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(source, prefix, f"expected a mapping, got {type(data).__name__}")
    hints = get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        key = f"{prefix}.{unknown[0]}" if prefix else str(unknown[0])
        raise ConfigError(source, key, f"unknown key (known: {', '.join(sorted(fields))})")
    kwargs = {}
    for name, f in fields.items():
        key = f"{prefix}.{name}" if prefix else name
        if name not in data:
            if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
                raise ConfigError(source, key, "missing required key")
            continue
        value = _convert(data[name], hints[name], source, key)
        _check_bounds(value, dict(f.metadata), source, key)
        kwargs[name] = value
    try:
        return cls(**kwargs)
    except (ValueError, TypeError) as exc:  # __post_init__ cross-field checks
        if isinstance(exc, ConfigError):
            raise
        raise ConfigError(source, prefix, str(exc)) from None


def to_dict(obj) -> Any:
    """Dataclasses -> plain YAML/JSON-able data (tuples become lists, paths strings)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_dict(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, (list, tuple)):
        return [to_dict(v) for v in obj]
    if isinstance(obj, dict):
        return {str(k): to_dict(v) for k, v in obj.items()}
    if isinstance(obj, Path):
        return str(obj)
    if hasattr(obj, "item") and callable(obj.item):  # numpy scalars
        return obj.item()
    return obj


def apply_overrides(data: dict, overrides: "typing.Iterable[str] | dict") -> bool:
    """Apply command-line `section.key=value` items (value parsed as YAML) to a config mapping in
    place; a dict {"section.key": value} is applied as is. True if anything was applied."""
    items = overrides.items() if isinstance(overrides, dict) else (parse_override(o) for o in overrides)
    applied = False
    for dotted, value in items:
        set_by_path(data, dotted, value)
        applied = True
    return applied


def parse_override(text: str) -> tuple[str, Any]:
    """`section.key=value` -> ("section.key", YAML-parsed value), or one ConfigError saying what to fix."""
    dotted, sep, raw = text.partition("=")
    dotted = dotted.strip()
    if not sep or not dotted:
        raise ConfigError("<command line>", text, "override must look like section.key=value")
    try:
        return dotted, yaml.safe_load(raw)
    except yaml.YAMLError:
        raise ConfigError("<command line>", dotted, f"cannot parse value {raw!r}") from None


def set_by_path(data: dict, dotted: str, value: Any) -> None:
    """Apply a CLI override `a.b.c=value` to nested dicts (value parsed as YAML)."""
    parts = dotted.split(".")
    node = data
    for p in parts[:-1]:
        node = node.setdefault(p, {})
        if not isinstance(node, dict):
            raise ConfigError("<command line>", dotted, f"{p!r} is not a section")
    node[parts[-1]] = value


def bounded(default, lo=None, hi=None, **extra):
    """Shorthand for a dataclass field with bounds checked by from_dict."""
    meta = {"min": lo, "max": hi, **extra}
    if isinstance(default, (list, dict)):
        return dataclasses.field(default_factory=lambda: typing.cast(Any, default).copy(), metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def range_field(default: tuple, lo=None, hi=None):
    return dataclasses.field(default=default, metadata={"min": lo, "max": hi, "range": True})


def safe_path(root: Path, rel, source: str | Path, key: str) -> Path:
    """Resolve a manifest's asset path under `root`; '..', absolute paths and symlinks that lead
    outside are refused (manifests are data: they may not point the pipeline anywhere else)."""
    if not isinstance(rel, (str, Path)) or not str(rel):
        raise ConfigError(source, key, f"must be a non-empty path, got {rel!r}")
    root_r = Path(root).resolve()
    p = Path(rel)
    full = (p if p.is_absolute() else root_r / p).resolve()
    if not full.is_relative_to(root_r):
        raise ConfigError(source, key, f"{str(rel)!r} resolves to {full}, outside the asset root {root_r}")
    return full
