"""Exact bytes of the values a daemon outputs, for the replay digest.

Equal bytes mean equal values to the last bit: floats are their IEEE-754 doubles, a tuple of
floats is one ``struct.pack``, array-backed samples (``trajectory_types.Samples``) are their
buffer, dataclasses are their fields in order. Every value starts with a tag and every
container with its length, so two different values never give the same bytes however they
nest. Why not ``repr``, which is exact too: it formats ~0.25 µs a float, and a snapshot carries
dozens of floats (hundreds with a trajectory) 30 times a recorded second — most of what a
replay spent on its digest.
"""

from __future__ import annotations

import dataclasses
import operator
import struct
from collections.abc import Callable
from enum import Enum
from typing import Any

import numpy as np

_Part = Callable[[Any, list[bytes]], None]  # appends the bytes of one value of one type
_LEN = struct.Struct("<I")
_FLOAT = struct.Struct("<cd")


class ExactEncoder:
    """``encode(value)``: its bytes. One small part per type, made on first sight of the type."""

    def __init__(self) -> None:
        self._parts: dict[type, _Part] = {
            float: _float, bool: _bool, int: _int, str: _str, type(None): _none,
            tuple: self._tuple, list: self._list, dict: self._dict,
        }  # fmt: skip
        self._floats: dict[int, struct.Struct] = {}  # float tuples by length: tag, length, values

    def encode(self, value: Any) -> bytes:
        out: list[bytes] = []
        self._add(value, out)
        return b"".join(out)

    def _add(self, value: Any, out: list[bytes]) -> None:
        part = self._parts.get(type(value)) or self._new_part(type(value))
        part(value, out)

    def _new_part(self, cls: type) -> _Part:
        part = self._parts[cls] = self._part_for(cls)
        return part

    def _part_for(self, cls: type) -> _Part:
        if dataclasses.is_dataclass(cls):
            return self._dataclass(cls)
        if issubclass(cls, Enum):
            return _enum_part(cls)
        if hasattr(cls, "__array__"):  # Samples (and numpy arrays): the buffer, not the floats
            return _array
        head = b"r" + _sized(cls.__qualname__.encode())  # anything else: its repr
        return lambda value, out: out.append(head + _sized(repr(value).encode("utf-8", "surrogatepass")))

    def _dataclass(self, cls: type) -> _Part:
        head = b"D" + _sized(cls.__qualname__.encode())
        names = [f.name for f in dataclasses.fields(cls)]
        fields = operator.attrgetter(*names) if len(names) > 1 else lambda v: [getattr(v, n) for n in names]
        parts, new_part, pack_float, tuple_part = self._parts, self._new_part, _FLOAT.pack, self._tuple

        def part(value: Any, out: list[bytes]) -> None:
            out.append(head)
            for field_value in fields(value):  # _add, inlined: a snapshot has ~40 fields in all
                kind = type(field_value)
                if kind is float:  # the commonest two, without the lookup by type
                    out.append(pack_float(b"f", field_value))
                elif kind is tuple:
                    tuple_part(field_value, out)
                else:
                    (parts.get(kind) or new_part(kind))(field_value, out)

        return part

    def _tuple(self, value: tuple[Any, ...], out: list[bytes]) -> None:
        n = len(value)
        if n:  # Vec3, Quat: the common case, tag, length and values in one pack
            for item in value:
                if type(item) is not float:
                    break
            else:
                packer = self._floats.get(n)
                if packer is None:
                    packer = self._floats[n] = struct.Struct(f"<cI{n}d")
                out.append(packer.pack(b"d", n, *value))
                return
        out.append(b"(" + _LEN.pack(n))
        for item in value:
            self._add(item, out)

    def _list(self, value: list[Any], out: list[bytes]) -> None:
        out.append(b"[")
        self._tuple(tuple(value), out)

    def _dict(self, value: dict[Any, Any], out: list[bytes]) -> None:
        out.append(b"{" + _LEN.pack(len(value)))
        for key, item in value.items():
            self._add(key, out)
            self._add(item, out)


def _sized(data: bytes) -> bytes:
    return _LEN.pack(len(data)) + data


def _enum_part(cls: type[Enum]) -> _Part:
    members: dict[Enum, bytes] = {}  # a member's bytes never change: made once per member

    def part(value: Enum, out: list[bytes]) -> None:
        data = members.get(value)
        if data is None:
            data = members[value] = b"e" + _sized(f"{cls.__qualname__}.{value!r}".encode())
        out.append(data)

    return part


def _float(value: float, out: list[bytes]) -> None:
    out.append(_FLOAT.pack(b"f", value))


def _bool(value: bool, out: list[bytes]) -> None:
    out.append(b"T" if value else b"F")


def _int(value: int, out: list[bytes]) -> None:
    out.append(b"i" + _sized(str(value).encode()))


def _str(value: str, out: list[bytes]) -> None:
    out.append(b"s" + _sized(value.encode("utf-8", "surrogatepass")))


def _none(_value: None, out: list[bytes]) -> None:
    out.append(b"N")


def _array(value: Any, out: list[bytes]) -> None:
    array = np.asarray(value)
    out.append(b"a" + _sized(array.dtype.str.encode()) + _LEN.pack(array.ndim))
    out.append(struct.pack(f"<{array.ndim}Q", *array.shape) + array.tobytes())
