"""The result of a trajectory prediction, shared by ballistics, flight planning and outputs."""

from __future__ import annotations

import struct
from collections.abc import Iterator
from dataclasses import dataclass
from enum import Enum
from typing import Any

import numpy as np

from .geometry import Vec3

_VEC3 = struct.Struct("=3d")  # one row of a C-order (n, 3) float64 array


class Samples:
    """Samples kept as a numpy array that read as the tuple of its rows (floats or Vec3s).

    Prediction runs at 30 Hz and a frame often only draws the samples (``np.asarray`` gets
    the array itself, read-only) or reads a few, so the tuple of Python floats, which costs
    as much to build as the closed form costs to compute, is built on first use, once.
    Equal to, and hashed like, that tuple; indexing, slicing (a tuple), ``len``, ``in``,
    iteration and ``+`` act on it as on the tuple.
    """

    __slots__ = ("_array", "_items")

    def __init__(self, array: np.ndarray) -> None:
        """Takes ownership of ``array`` (n,) or (n, 3): the caller must not change it after."""
        array = np.asarray(array, dtype=float, order="C")  # C order: struct reads rows in place
        if not (array.ndim == 1 or (array.ndim == 2 and array.shape[1] == 3)):
            raise ValueError(f"samples must be (n,) or (n, 3), got shape {array.shape}")
        self._array = array
        self._items: tuple[Any, ...] | None = None

    @property
    def items(self) -> tuple[Any, ...]:
        """The samples as a plain tuple (built once)."""
        if self._items is None:
            a = self._array
            self._items = tuple(a.tolist()) if a.ndim == 1 else tuple(_VEC3.iter_unpack(a))
        return self._items

    def __len__(self) -> int:
        return len(self._array)

    def __getitem__(self, index: Any) -> Any:
        return self.items[index]

    def __iter__(self) -> Iterator[Any]:
        return iter(self.items)

    def __reversed__(self) -> Iterator[Any]:
        return reversed(self.items)

    def __contains__(self, value: object) -> bool:
        return value in self.items

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Samples):
            return self.items == other.items
        return self.items == other if isinstance(other, tuple) else NotImplemented

    def __hash__(self) -> int:
        return hash(self.items)

    def __add__(self, other: object) -> tuple[Any, ...]:
        if isinstance(other, Samples):
            return self.items + other.items
        return self.items + other if isinstance(other, tuple) else NotImplemented

    def __radd__(self, other: object) -> tuple[Any, ...]:
        return other + self.items if isinstance(other, tuple) else NotImplemented

    def __repr__(self) -> str:
        return repr(self.items)

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> np.ndarray:
        if copy:
            return self._array.astype(dtype or self._array.dtype)  # the caller's to change
        view = self._array.view()  # numpy casts it if another dtype was asked for
        view.flags.writeable = False  # the samples stay what the tuple says
        return view


class EndKind(str, Enum):
    """Why a predicted trajectory stops."""

    FLOOR = "floor"
    OBJECT = "object"
    ARENA = "arena"  # left the arena box, or max_flight_time_s ran out inside it


@dataclass(frozen=True, slots=True)
class Trajectory:
    """A predicted flight from ``start_m``: samples in time plus how and where it ends.

    ``times_s[i]`` and ``points_m[i]`` are parallel; ``times_s[0] == 0`` at ``start_m`` and the
    last sample is exactly the end point. Both are tuples or, from ballistics, :class:`Samples`
    (array-backed, and equal to the tuple they stand for).
    """

    model: str
    start_m: Vec3
    v0_mps: Vec3
    times_s: tuple[float, ...]
    points_m: tuple[Vec3, ...]
    end: EndKind
    end_m: Vec3
    flight_time_s: float
    apex_m: Vec3
    hit_object: str | None = None

    @property
    def landing_m(self) -> Vec3:
        return self.end_m
