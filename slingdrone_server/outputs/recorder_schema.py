"""The recording's wire format: MCAP topics, their JSON schemas and the one codec for them.

One codec driven by type hints (viser's ``as_serializable_dict`` idea) turns the shared frozen
dataclasses into JSON and back, and the same hints generate the JSON Schemas stored in the file,
so schema and data cannot drift. Conventions, stated once:

- A dataclass is a JSON object of its fields; tuples are arrays; enums are their values.
- A field whose type is a union of dataclasses (a ``DroneCommand``, an ``OperatorRequest``) is
  tagged: the object gets ``"type": <class name>``. ``X | None`` is ``X`` or ``null``.
- JSON has no NaN/inf: non-finite floats are the strings ``"nan"``, ``"inf"``, ``"-inf"``
  (a telemetry battery of NaN means "not reported" and must survive the round trip).
- Times are the daemon's float seconds (``t_s``), stored exactly (JSON floats round-trip);
  the MCAP ``log_time`` (integer ns) is only for tools that browse the file.

Raw mocap datagrams are not JSON: channel ``/mocap/datagram`` has message encoding
``slingdrone.datagram.v1`` and no schema; each message is ``f64 t_s, u16 destination port,
u8 n, n bytes sender (UTF-8), payload`` (little-endian), the UDP payload exactly as received.
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import struct
import types
import typing
from dataclasses import dataclass
from enum import Enum
from typing import Any

from ..core.requests import OperatorRequest
from ..core.snapshot import Mode, Transition
from ..core.vehicle import DroneCommand, Telemetry
from ..errors import SlingDroneError
from ..mocap.recordings import RawDatagram

FORMAT_VERSION = "1"
PROFILE = "slingdrone"
METADATA_NAME = "slingdrone"
JSON_SCHEMA_DRAFT = "https://json-schema.org/draft/2020-12/schema"
DATAGRAM_ENCODING = "slingdrone.datagram.v1"

TOPIC_DATAGRAM = "/mocap/datagram"
TOPIC_TELEMETRY = "/drone/telemetry"
TOPIC_COMMAND = "/drone/command"
TOPIC_REQUEST = "/operator/request"
TOPIC_TICK = "/daemon/tick"
TOPIC_TRANSITION = "/daemon/transition"

_DATAGRAM_HEAD = struct.Struct("<dHB")  # t_s, destination port, sender length
_NON_FINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


class MalformedRecord(SlingDroneError):
    """A recorded message does not match its schema; replay counts and skips it."""


@dataclass(frozen=True, slots=True)
class TickRecord:
    """One daemon tick: replay runs its tick at exactly this ``t_s``."""

    t_s: float
    mode: Mode


@dataclass(frozen=True, slots=True)
class CommandRecord:
    """A command the drone link accepted, stamped with the daemon's clock when it was sent."""

    t_s: float
    command: DroneCommand


@dataclass(frozen=True, slots=True)
class RequestRecord:
    """An operator request as the core saw it, with its refusal (None = accepted)."""

    t_s: float
    request: OperatorRequest
    refusal: str | None = None


# topic -> the dataclass each JSON message is (the datagram channel is binary, see above)
JSON_TOPICS: dict[str, type] = {
    TOPIC_TELEMETRY: Telemetry,
    TOPIC_COMMAND: CommandRecord,
    TOPIC_REQUEST: RequestRecord,
    TOPIC_TICK: TickRecord,
    TOPIC_TRANSITION: Transition,
}


# ----- the codec -----


@functools.cache
def _hints(cls: type) -> tuple[tuple[str, Any], ...]:
    hints = typing.get_type_hints(cls)
    return tuple((f.name, hints[f.name]) for f in dataclasses.fields(cls))


def _union_args(hint: Any) -> tuple[Any, ...] | None:
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        return typing.get_args(hint)
    return None


def to_json(hint: Any, value: Any) -> Any:
    """``value`` (of type ``hint``) as JSON-ready Python data."""
    if isinstance(value, float):
        if math.isfinite(value):
            return value
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
    if isinstance(value, Enum):
        return value.value
    if value is None or isinstance(value, (bool, int, str)):
        return value
    args = _union_args(hint)
    if args is not None:
        choices = [a for a in args if a is not type(None)]
        if len(choices) == 1:
            return to_json(choices[0], value)
        return {"type": type(value).__name__, **to_json(type(value), value)}
    if isinstance(value, tuple):
        items = typing.get_args(hint)
        if len(items) == 2 and items[1] is Ellipsis:
            return [to_json(items[0], v) for v in value]
        return [to_json(h, v) for h, v in zip(items, value)]
    if dataclasses.is_dataclass(value):
        return {name: to_json(h, getattr(value, name)) for name, h in _hints(type(value))}
    raise MalformedRecord(f"cannot encode {type(value).__name__}")


def from_json(hint: Any, value: Any) -> Any:
    """Inverse of :func:`to_json`; MalformedRecord when ``value`` does not fit ``hint``."""
    args = _union_args(hint)
    if args is not None:
        return _from_union(args, value)
    if dataclasses.is_dataclass(hint):
        if not isinstance(value, dict):
            raise MalformedRecord(f"{hint.__name__}: expected an object, got {type(value).__name__}")
        kwargs = {name: from_json(h, value[name]) for name, h in _hints(hint) if name in value}
        try:
            return hint(**kwargs)
        except (TypeError, ValueError) as exc:
            raise MalformedRecord(f"{hint.__name__}: {exc}") from None
    if typing.get_origin(hint) is tuple:
        return _from_tuple(typing.get_args(hint), value)
    return _from_scalar(hint, value)


def _from_union(args: tuple[Any, ...], value: Any) -> Any:
    if value is None and type(None) in args:
        return None
    choices = [a for a in args if a is not type(None)]
    if len(choices) == 1:
        return from_json(choices[0], value)
    tag = value.get("type") if isinstance(value, dict) else None
    for cls in choices:
        if cls.__name__ == tag:
            return from_json(cls, value)
    raise MalformedRecord(f"unknown type tag {tag!r}; expected one of {[c.__name__ for c in choices]}")


def _from_tuple(items: tuple[Any, ...], value: Any) -> tuple[Any, ...]:
    if not isinstance(value, list):
        raise MalformedRecord(f"expected an array, got {type(value).__name__}")
    if len(items) == 2 and items[1] is Ellipsis:
        return tuple(from_json(items[0], v) for v in value)
    if len(value) != len(items):
        raise MalformedRecord(f"expected {len(items)} elements, got {len(value)}")
    return tuple(from_json(h, v) for h, v in zip(items, value))


def _from_scalar(hint: Any, value: Any) -> Any:
    if hint is float:
        if isinstance(value, str) and value in _NON_FINITE:
            return _NON_FINITE[value]
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return float(value)
    elif hint is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
    elif hint in (bool, str):
        if isinstance(value, hint):
            return value
    elif isinstance(hint, type) and issubclass(hint, Enum):
        try:
            return hint(value)
        except ValueError:
            pass
    else:
        raise MalformedRecord(f"unsupported type {hint}")
    raise MalformedRecord(f"expected {getattr(hint, '__name__', hint)}, got {value!r}")


def encode_json(value: Any) -> bytes:
    return json.dumps(to_json(type(value), value), separators=(",", ":"), allow_nan=False).encode()


def decode_json(topic: str, data: bytes) -> Any:
    try:
        raw = json.loads(data)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise MalformedRecord(f"{topic}: not JSON: {exc}") from None
    return from_json(JSON_TOPICS[topic], raw)


# ----- JSON Schema, generated from the same hints -----

_REAL_SCHEMA = {"oneOf": [{"type": "number"}, {"enum": sorted(_NON_FINITE)}]}


def json_schema(hint: Any) -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of what :func:`to_json` writes for ``hint``."""
    args = _union_args(hint)
    if args is not None:
        choices = [a for a in args if a is not type(None)]
        if len(choices) == 1:
            alternatives = [json_schema(choices[0])]
        else:
            alternatives = [_tagged_schema(c) for c in choices]
        if type(None) in args:
            alternatives.append({"type": "null"})
        return alternatives[0] if len(alternatives) == 1 else {"oneOf": alternatives}
    if dataclasses.is_dataclass(hint):
        fields = {f.name: f for f in dataclasses.fields(hint)}
        required = [n for n, f in fields.items()
                    if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING]
        return {"type": "object", "properties": {n: json_schema(h) for n, h in _hints(hint)},
                "required": required}
    if typing.get_origin(hint) is tuple:
        items = typing.get_args(hint)
        if len(items) == 2 and items[1] is Ellipsis:
            return {"type": "array", "items": json_schema(items[0])}
        return {"type": "array", "prefixItems": [json_schema(h) for h in items],
                "minItems": len(items), "maxItems": len(items)}
    return _scalar_schema(hint)


def _tagged_schema(cls: type) -> dict[str, Any]:
    schema = json_schema(cls)
    schema["properties"] = {"type": {"const": cls.__name__}, **schema["properties"]}
    schema["required"] = ["type", *schema["required"]]
    return schema


def _scalar_schema(hint: Any) -> dict[str, Any]:
    if hint is float:
        return dict(_REAL_SCHEMA)
    if isinstance(hint, type) and issubclass(hint, Enum):
        return {"enum": [m.value for m in hint]}
    names = {int: "integer", bool: "boolean", str: "string"}
    if hint in names:
        return {"type": names[hint]}
    raise MalformedRecord(f"no JSON schema for {hint}")


def topic_schema(topic: str) -> bytes:
    cls = JSON_TOPICS[topic]
    schema = {"$schema": JSON_SCHEMA_DRAFT, "title": f"slingdrone.{cls.__name__}", **json_schema(cls)}
    return json.dumps(schema, sort_keys=True).encode()


# ----- the binary datagram channel -----


def encode_datagram(t_s: float, sender: str, port: int, data: bytes) -> bytes:
    host = sender.encode()[:255]
    return _DATAGRAM_HEAD.pack(t_s, port & 0xFFFF, len(host)) + host + bytes(data)


def decode_datagram(buf: bytes) -> RawDatagram:
    if len(buf) < _DATAGRAM_HEAD.size:
        raise MalformedRecord(f"{TOPIC_DATAGRAM}: {len(buf)} B is shorter than its header")
    t_s, port, n = _DATAGRAM_HEAD.unpack_from(buf)
    start = _DATAGRAM_HEAD.size + n
    if len(buf) < start or not math.isfinite(t_s):
        raise MalformedRecord(f"{TOPIC_DATAGRAM}: bad header (t={t_s}, sender {n} B, {len(buf)} B)")
    try:
        sender = buf[_DATAGRAM_HEAD.size : start].decode()
    except UnicodeDecodeError:
        raise MalformedRecord(f"{TOPIC_DATAGRAM}: sender is not UTF-8") from None
    return RawDatagram(t_s, sender, port, bytes(buf[start:]))


def log_time_ns(t_s: float) -> int:
    """MCAP log_time (u64 ns) for a daemon time; negative or non-finite times map to 0."""
    return max(0, round(t_s * 1e9)) if math.isfinite(t_s) else 0
