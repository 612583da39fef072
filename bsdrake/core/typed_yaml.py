"""The strict YAML loader for config structs: dataclasses or pydrake's serializable structs.

Unknown keys, wrong types and non-finite numbers are errors naming the file,
the dotted key and the value, because a silently ignored typo in a GA
profile wastes hours of compute.  Files overlay one another key by key.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from pathlib import Path
from typing import Any

import yaml

from bsdrake.core.errors import ConfigError


def struct_fields(schema: Any) -> dict[str, Any]:
    """Field name -> type for a dataclass or a pydrake serializable struct."""
    if dataclasses.is_dataclass(schema):
        hints = typing.get_type_hints(schema)
        return {f.name: hints[f.name] for f in dataclasses.fields(schema)}
    if hasattr(schema, "__fields__"):
        return {f.name: f.type for f in schema.__fields__}
    raise TypeError(f"{schema} is not a config struct")


def is_struct(kind: Any) -> bool:
    return isinstance(kind, type) and (dataclasses.is_dataclass(kind) or hasattr(kind, "__fields__"))


def _convert(kind: Any, value: Any, key: str, source: str) -> Any:
    """Convert a parsed YAML value to `kind`, or raise ConfigError naming it."""

    def bad(expected: str) -> ConfigError:
        return ConfigError(source, key, value, f"expected {expected}")

    origin = typing.get_origin(kind)
    if is_struct(kind):
        if not isinstance(value, dict):
            raise bad("a mapping")
        return _build(kind, value, key, source, kind())
    if origin in (list, tuple):
        if not isinstance(value, list):
            raise bad("a list")
        (item_kind,) = typing.get_args(kind)[:1]
        return [_convert(item_kind, v, f"{key}[{i}]", source) for i, v in enumerate(value)]
    if origin in (typing.Union, types.UnionType):
        options = typing.get_args(kind)
        if value is None and type(None) in options:
            return None
        inner = [o for o in options if o is not type(None)]
        if len(inner) == 1:
            return _convert(inner[0], value, key, source)
        for option in inner:  # int | str: the first that takes the value
            try:
                return _convert(option, value, key, source)
            except ConfigError:
                continue
        raise bad(" or ".join(getattr(o, "__name__", str(o)) for o in inner))
    if kind is bool:
        if not isinstance(value, bool):
            raise bad("true or false")
        return value
    if kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise bad("an integer")
        return value
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise bad("a number")
        if not math.isfinite(value):
            raise bad("a finite number")
        return float(value)
    if kind is str:
        if not isinstance(value, str):
            raise bad("a string")
        return value
    if kind is dict:  # a mapping checked later against a schema (a world's scenario overlay)
        if not isinstance(value, dict):
            raise bad("a mapping")
        return value
    raise TypeError(f"unsupported config type {kind!r} at {key}")


def _build(schema: Any, data: dict, prefix: str, source: str, base: Any) -> Any:
    """Overlay `data` onto a copy of `base`, field by field."""
    fields = struct_fields(schema)
    for name, value in data.items():
        key = f"{prefix}.{name}" if prefix else str(name)
        if name not in fields:
            raise ConfigError(source, key, value, f"unknown key (known: {', '.join(fields)})")
        current = getattr(base, name)
        kind = fields[name]
        if is_struct(kind) and isinstance(value, dict):
            setattr(base, name, _build(kind, value, key, source, current))
        else:
            setattr(base, name, _convert(kind, value, key, source))
    return base


# libyaml's safe loader where PyYAML was built with it (the same documents, parsed
# about 6x faster: a map of moves' library file is 430 KB), else PyYAML's own.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def read_yaml_mapping(path: Path) -> dict:
    """Parse a YAML file that must hold a mapping; errors name the file."""
    try:
        text = Path(path).read_text()
    except OSError as e:
        raise ConfigError(str(path), "", None, f"cannot read file ({e.strerror})") from None
    try:
        data = yaml.load(text, Loader=SAFE_LOADER)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        raise ConfigError(str(path), "", None, f"not valid YAML{where}") from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(str(path), "", None, "expected a mapping at the top level")
    return data


def load_struct(schema: type, data: dict, source: str, base: Any | None = None, prefix: str = "") -> Any:
    """Build a config struct of type `schema` from parsed YAML `data`, over
    `base` (changed in place) or the defaults; errors name keys after `prefix`."""
    return _build(schema, data, prefix, source, base if base is not None else schema())


def check(condition: bool, source: str, key: str, value: Any, requirement: str) -> None:
    """Raise ConfigError unless `condition`; the message states `requirement`."""
    if not condition:
        raise ConfigError(source, key, value, requirement)


def struct_to_dict(struct: Any) -> Any:
    """A config struct as plain data (nested dicts and lists), for writing as YAML."""
    if is_struct(type(struct)):
        return {name: struct_to_dict(getattr(struct, name)) for name in struct_fields(type(struct))}
    if isinstance(struct, list):
        return [struct_to_dict(v) for v in struct]
    return struct
