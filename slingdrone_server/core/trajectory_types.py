"""The result of a trajectory prediction, shared by ballistics, flight planning and outputs."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from .geometry import Vec3


class EndKind(str, Enum):
    """Why a predicted trajectory stops."""

    FLOOR = "floor"
    OBJECT = "object"
    ARENA = "arena"  # left the arena box, or max_flight_time_s ran out inside it


@dataclass(frozen=True, slots=True)
class Trajectory:
    """A predicted flight from ``start_m``: samples in time plus how and where it ends.

    ``times_s[i]`` and ``points_m[i]`` are parallel; ``times_s[0] == 0`` at ``start_m`` and the
    last sample is exactly the end point.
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
