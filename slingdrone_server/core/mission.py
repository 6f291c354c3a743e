"""Pieces of the grab mission: flight timing, pick detection and the search point.

The gripper is a magnet with no sensor, so "attached" is judged from mocap alone: an object
whose centre stays at the gripper point for a few consecutive frames is being carried, and
one that stays away for as many frames has been taken (or dropped).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .geometry import Vec3, norm, sub
from .vehicle import FlightPlan

SETTLE_S = 0.3  # after a plan's last piece, let the drone come to rest before judging it
ATTACH_FRAMES = 3  # consecutive frames at (or away from) the gripper to change "holding"


@dataclass(frozen=True, slots=True)
class FlightTimer:
    """When a commanded plan started and how long it runs (None plan = nothing to fly)."""

    start_t_s: float
    plan: FlightPlan | None

    @property
    def duration_s(self) -> float:
        return self.plan.duration_s if self.plan is not None else 0.0

    def done(self, t_s: float, extra_s: float = 0.0) -> bool:
        return t_s >= self.start_t_s + self.duration_s + SETTLE_S + extra_s


def gripper_point(drone_m: Vec3, pick_height_m: float) -> Vec3:
    """Where a picked object's centre sits: ``pick_height_m`` below the drone's origin."""
    return (drone_m[0], drone_m[1], drone_m[2] - pick_height_m)


def pick_point(end_m: Vec3, object_center_z_m: float, pick_height_m: float) -> Vec3:
    """The search centre: the trajectory's end in X–Y at pick height above the object."""
    return (end_m[0], end_m[1], object_center_z_m + pick_height_m)


class AttachmentTracker:
    """Debounced "which object is on the gripper", fed one mocap frame at a time."""

    def __init__(self, pick_radius_m: float, pick_height_m: float) -> None:
        self.pick_radius_m = pick_radius_m
        self.pick_height_m = pick_height_m
        self._near: dict[str, int] = {}
        self._away = 0
        self._holding: str | None = None

    @property
    def holding(self) -> str | None:
        return self._holding

    def reset(self) -> None:
        """Gripper opened (or closed afresh): nothing held, counts restart."""
        self._near.clear()
        self._away = 0
        self._holding = None

    def feed(self, drone_m: Vec3, objects: dict[str, Vec3]) -> None:
        """One frame: the drone position and the objects seen in that frame."""
        grip = gripper_point(drone_m, self.pick_height_m)
        if self._holding is None:
            self._pick(grip, objects)
        else:
            self._check_still_held(grip, objects.get(self._holding))

    def _within(self, grip: Vec3, center_m: Vec3) -> bool:
        distance_m = norm(sub(center_m, grip))
        return math.isfinite(distance_m) and distance_m <= self.pick_radius_m

    def _pick(self, grip: Vec3, objects: dict[str, Vec3]) -> None:
        for name, center_m in objects.items():
            count = self._near.get(name, 0) + 1 if self._within(grip, center_m) else 0
            self._near[name] = count
            if count >= ATTACH_FRAMES and self._holding is None:
                self._holding = name
                self._away = 0

    def _check_still_held(self, grip: Vec3, center_m: Vec3 | None) -> None:
        if center_m is None:
            return  # occluded under the drone: no evidence either way
        self._away = 0 if self._within(grip, center_m) else self._away + 1
        if self._away >= ATTACH_FRAMES:
            self._holding = None
            self._near.clear()
