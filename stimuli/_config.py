"""Frozen configuration objects built from mappings (YAML), with errors that name the
key, the allowed values and what was given."""
from __future__ import annotations

from dataclasses import fields

from motion_core.errors import ParameterError


class SpecError(ParameterError):
    """A stimulus specification is wrong; the message names the key."""


def from_mapping(cls, data, where: str):
    """Build the frozen dataclass ``cls`` from ``data`` (a dict); ``where`` names the
    place in the spec for messages, e.g. ``"style"``."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise SpecError(f"{where}: expected a mapping of keys to values; got {type(data).__name__}")
    allowed = [f.name for f in fields(cls) if not f.name.startswith("_")]
    for key in data:
        if key not in allowed:
            raise SpecError(f"{where}: unknown key {key!r}; allowed: {', '.join(allowed)}")
    try:
        return cls(**data)
    except SpecError:
        raise
    except (TypeError, ValueError) as exc:
        raise SpecError(f"{where}: {exc}") from None


def colour(name: str, value):
    """An RGB colour from 3 ints 0-255 or '#rrggbb'."""
    if isinstance(value, str) and value.startswith("#") and len(value) == 7:
        try:
            return tuple(int(value[i:i + 2], 16) for i in (1, 3, 5))
        except ValueError:
            pass
    elif isinstance(value, (list, tuple)) and len(value) == 3 and all(
            isinstance(v, (int, float)) and 0 <= v <= 255 for v in value):
        return tuple(int(v) for v in value)
    raise SpecError(f"{name} must be [r, g, b] with values 0-255 or '#rrggbb'; got {value!r}")
