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

``/daemon/summary`` (:class:`TickSummary`, one per tick) is what a report needs of each tick's
snapshot (built by ``foxglove.tick_summary``), so ``slingdrone report`` reads it instead of
re-running the daemon; replay skips it.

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
from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from typing import Any

from ...core.geometry import Vec3
from ...core.requests import OperatorRequest
from ...core.snapshot import Mode, Transition
from ...core.vehicle import DroneCommand, Telemetry
from ...errors import SlingDroneError
from ...mocap.base import RawDatagram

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
TOPIC_SUMMARY = "/daemon/summary"

_DATAGRAM_HEAD = struct.Struct("<dHB")  # t_s, destination port, sender length
NON_FINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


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


@dataclass(frozen=True, slots=True)
class TickSummary:
    """What a report's trials and timeline need of one tick's snapshot (30 Hz).

    The same fields, in the same order, as the study's ``TickSample`` (its ``/study/state``
    channel), so the two decode alike. ``end_m`` is where the shown trajectory ends;
    ``path_m`` is that trajectory (thinned), only while it is frozen in RELEASED (a few ticks
    per release). ``speed_to_p_des_mps`` is −v·D/|D| (positive: springing back).
    """

    t_s: float
    mode: Mode
    hover_m: Vec3
    drone_m: Vec3 | None
    displacement_norm_m: float
    speed_to_p_des_mps: float
    pull_force_n: float
    end_m: Vec3 | None
    frozen: bool
    ball_m: Vec3 | None
    mocap_rate_hz: float
    mocap_ok: bool
    link_ok: bool
    battery_v: float
    path_m: tuple[Vec3, ...] = ()


# topic -> the dataclass each JSON message is (the datagram channel is binary, see above)
JSON_TOPICS: dict[str, type] = {
    TOPIC_TELEMETRY: Telemetry,
    TOPIC_COMMAND: CommandRecord,
    TOPIC_REQUEST: RequestRecord,
    TOPIC_TICK: TickRecord,
    TOPIC_TRANSITION: Transition,
    TOPIC_SUMMARY: TickSummary,
}


# ----- the codec: one encoder and one decoder per type hint, built once -----

Codec = Callable[[Any], Any]


@functools.cache
def field_hints(cls: type) -> tuple[tuple[str, Any], ...]:
    hints = typing.get_type_hints(cls)
    return tuple((f.name, hints[f.name]) for f in dataclasses.fields(cls))


def union_args(hint: Any) -> tuple[Any, ...] | None:
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        return typing.get_args(hint)
    return None


def _fixed_items(hint: Any) -> tuple[Any, ...] | None:
    """Element hints of a fixed-length tuple; None for ``tuple[X, ...]``."""
    items = typing.get_args(hint)
    return None if len(items) == 2 and items[1] is Ellipsis else items


def _encode_float(x: float) -> float | str:
    if math.isfinite(x):
        return x
    return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")


def _decode_float(v: Any) -> float:
    kind = type(v)
    if kind is float:
        return v
    if kind is int:
        try:
            return float(v)
        except OverflowError:  # an integer beyond any double
            raise MalformedRecord(f"number {v} is out of range") from None
    if kind is str and v in NON_FINITE:
        return NON_FINITE[v]
    raise MalformedRecord(f"expected a number, got {v!r}")


def _identity(v: Any) -> Any:
    return v


@functools.cache
def encoder(hint: Any) -> Codec:
    """A function turning a value of type ``hint`` into JSON-ready Python data."""
    args = union_args(hint)
    if args is not None:
        choices = [a for a in args if a is not type(None)]
        if len(choices) == 1:
            inner = encoder(choices[0])
            return lambda v: None if v is None else inner(v)
        tags = {c: (c.__name__, encoder(c)) for c in choices}

        def encode_tagged(v: Any) -> Any:
            if v is None:
                return None
            name, encode = tags[type(v)]
            return {"type": name, **encode(v)}

        return encode_tagged
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        fields = [(name, encoder(h)) for name, h in field_hints(hint)]
        return lambda v: {name: encode(getattr(v, name)) for name, encode in fields}
    if typing.get_origin(hint) is tuple:
        items = _fixed_items(hint)
        if items is None:
            item = encoder(typing.get_args(hint)[0])
            return lambda v: [item(x) for x in v]
        encoders = [encoder(h) for h in items]
        return lambda v: [encode(x) for encode, x in zip(encoders, v, strict=True)]
    if hint is float:
        return _encode_float
    if isinstance(hint, type) and issubclass(hint, Enum):
        return lambda v: v.value
    if hint in (int, bool, str):
        return _identity
    raise MalformedRecord(f"cannot encode type {hint}")


@functools.cache
def decoder(hint: Any) -> Codec:
    """Inverse of :func:`encoder`; the function raises MalformedRecord on data that does not fit."""
    args = union_args(hint)
    if args is not None:
        return _union_decoder(args)
    if isinstance(hint, type) and dataclasses.is_dataclass(hint):
        return _dataclass_decoder(hint)
    if typing.get_origin(hint) is tuple:
        return _tuple_decoder(hint)
    if hint is float:
        return _decode_float
    if isinstance(hint, type) and issubclass(hint, Enum):
        values = {m.value: m for m in hint}
        return lambda v: _lookup(values, v, hint.__name__)
    if hint in (int, bool, str):
        return lambda v: v if type(v) is hint else _wrong(hint.__name__, v)
    raise MalformedRecord(f"cannot decode type {hint}")


def _lookup(table: dict[Any, Any], key: Any, what: str) -> Any:
    try:
        return table[key]
    except (KeyError, TypeError):
        raise MalformedRecord(f"{key!r} is not a {what}") from None


def _wrong(what: str, v: Any) -> Any:
    raise MalformedRecord(f"expected {what}, got {v!r}")


def _union_decoder(args: tuple[Any, ...]) -> Codec:
    nullable = type(None) in args
    choices = [a for a in args if a is not type(None)]
    if len(choices) == 1:
        inner = decoder(choices[0])
        return (lambda v: None if v is None else inner(v)) if nullable else inner
    tags = {c.__name__: decoder(c) for c in choices}

    def decode_tagged(v: Any) -> Any:
        if v is None and nullable:
            return None
        tag = v.get("type") if type(v) is dict else None
        return _lookup(tags, tag, f"type tag (one of {', '.join(tags)})")(v)

    return decode_tagged


def _dataclass_decoder(cls: type) -> Codec:
    fields = [(name, decoder(h)) for name, h in field_hints(cls)]

    def decode_dataclass(v: Any) -> Any:
        if type(v) is not dict:
            raise MalformedRecord(f"{cls.__name__}: expected an object, got {type(v).__name__}")
        try:
            return cls(**{name: decode(v[name]) for name, decode in fields if name in v})
        except (TypeError, ValueError) as exc:  # a missing field, a failed __post_init__ check
            raise MalformedRecord(f"{cls.__name__}: {exc}") from None

    return decode_dataclass


def _tuple_decoder(hint: Any) -> Codec:
    items = _fixed_items(hint)
    if items is None:
        item = decoder(typing.get_args(hint)[0])
        return lambda v: tuple(map(item, v)) if type(v) is list else _wrong("an array", v)
    decoders = [decoder(h) for h in items]
    n = len(items)
    if all(h is float for h in items):  # Vec3, Quat: the common case, kept tight
        return lambda v: tuple(map(_decode_float, v)) if type(v) is list and len(v) == n \
            else _wrong(f"an array of {n} numbers", v)

    def decode_fixed(v: Any) -> tuple[Any, ...]:
        if type(v) is not list or len(v) != n:
            raise MalformedRecord(f"expected an array of {n}, got {v!r}")
        return tuple(decode(x) for decode, x in zip(decoders, v))

    return decode_fixed


def to_json(hint: Any, value: Any) -> Any:
    """``value`` (of type ``hint``) as JSON-ready Python data."""
    try:
        return encoder(hint)(value)
    except (TypeError, AttributeError, KeyError, ValueError) as exc:
        raise MalformedRecord(f"cannot encode {type(value).__name__} as {hint}: {exc}") from None


def from_json(hint: Any, value: Any) -> Any:
    """Inverse of :func:`to_json`; MalformedRecord when ``value`` does not fit ``hint``."""
    return decoder(hint)(value)


def encode_json(value: Any) -> bytes:
    return json.dumps(to_json(type(value), value), separators=(",", ":"), allow_nan=False).encode()


def decode_json(topic: str, data: bytes) -> Any:
    try:
        raw = json.loads(data)
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise MalformedRecord(f"{topic}: not JSON: {exc}") from None
    return from_json(JSON_TOPICS[topic], raw)



# ----- the binary datagram channel -----


def encode_datagram(t_s: float, sender: str, port: int, data: bytes) -> bytes:
    try:
        host = sender.encode()[:255]
        return _DATAGRAM_HEAD.pack(t_s, port & 0xFFFF, len(host)) + host + bytes(data)
    except (struct.error, TypeError, UnicodeEncodeError) as exc:
        raise MalformedRecord(f"{TOPIC_DATAGRAM}: cannot encode ({exc})") from None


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
