"""The feed schema's one codec: dataclass ↔ JSON by field, wire names, NaN/inf → null.

Kept apart from the message classes in ``schema.py`` so the rules for turning any schema
dataclass into rosbridge JSON (and strictly back) live in one place, whatever the message.
"""

from __future__ import annotations

import dataclasses
import json
import math
import typing
from collections.abc import Mapping
from dataclasses import field
from enum import Enum
from typing import Any

from ...errors import MalformedFeedMessage

MAX_INT_LIST = 64  # the longest integer list a client may send (a questionnaire sheet is 8)


def wire_name(name: str) -> Any:
    """A field whose JSON key differs from its Python name (``from`` is a keyword)."""
    return field(metadata={"wire": name})


def omit_none() -> Any:
    """An optional protocol field that is left out of the JSON when None."""
    return field(default=None, metadata={"omit_none": True})


_PLAIN = frozenset({int, str, bool, type(None)})
_FIELDS: dict[type, tuple[tuple[str, str, bool], ...]] = {}  # class → (name, wire key, omit_none)


def _fields(cls: type) -> tuple[tuple[str, str, bool], ...]:
    """A dataclass's fields as the codec needs them, worked out once per class: walking
    ``dataclasses.fields`` on every call was half the cost of each feed tick."""
    plan = _FIELDS.get(cls)
    if plan is None:
        plan = _FIELDS[cls] = tuple((f.name, f.metadata.get("wire", f.name), bool(f.metadata.get("omit_none")))
                                    for f in dataclasses.fields(cls))
    return plan


def to_wire(value: Any) -> Any:
    """The one codec: dataclass → dict (by field, wire names), tuples → lists, NaN/inf → None."""
    cls = type(value)
    if cls in _PLAIN:
        return value
    if cls is float:
        return value if math.isfinite(value) else None
    if hasattr(cls, "__dataclass_fields__"):
        out: dict[str, Any] = {}
        for name, key, omit_none in _fields(cls):
            item = getattr(value, name)
            if item is None and omit_none:
                continue
            out[key] = to_wire(item)
        return out
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Enum):
        return value.value
    if isinstance(value, (tuple, list)):
        return [to_wire(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): to_wire(v) for k, v in value.items()}
    return value


def encode_frame(frame: Any) -> str:
    """Compact JSON text of one rosbridge frame; ``allow_nan=False`` guards the NaN rule."""
    body = {"op": frame.op, **to_wire(frame)}
    return json.dumps(body, allow_nan=False, separators=(",", ":"))


def from_wire(cls: type[Any], obj: Any, where: str = "msg") -> Any:
    """Inverse of :func:`to_wire` for incoming messages: strict types, extra keys ignored."""
    if not isinstance(obj, dict):
        raise MalformedFeedMessage(f"{where} must be an object, got {type(obj).__name__}")
    hints = typing.get_type_hints(cls)
    values = {}
    for f in dataclasses.fields(cls):
        key = f.metadata.get("wire", f.name)
        if key not in obj:
            raise MalformedFeedMessage(f"{where}.{key} is missing")
        values[f.name] = _typed(hints[f.name], obj[key], f"{where}.{key}")
    return cls(**values)


def _typed(hint: Any, value: Any, where: str) -> Any:
    if dataclasses.is_dataclass(hint):
        return from_wire(hint, value, where)
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise MalformedFeedMessage(f"{where} must be a finite number, got {value!r:.40}")
        return float(value)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise MalformedFeedMessage(f"{where} must be an integer, got {value!r:.40}")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise MalformedFeedMessage(f"{where} must be a string, got {value!r:.40}")
        return value
    if typing.get_origin(hint) is tuple and typing.get_args(hint) == (int, ...):
        if not isinstance(value, list) or len(value) > MAX_INT_LIST:
            raise MalformedFeedMessage(f"{where} must be a list of at most {MAX_INT_LIST} integers")
        return tuple(_typed(int, v, f"{where}[{i}]") for i, v in enumerate(value))
    raise MalformedFeedMessage(f"{where}: cannot decode {hint}")  # only reached by schema bugs
