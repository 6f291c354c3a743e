"""Executes DroneCommands like the Crazyflie's high-level commander, for the simulated drone.

Takeoff, goto and land are smooth (septic) moves; HoverAt jumps the set-point (a position
set-point, like ``cmd_position``); FlyTrajectory plays the uploaded FlightPlan with position,
velocity and acceleration feed-forward. EmergencyStop cuts the motors and stays latched:
every motion command is refused until a new TakeOff (the operator resets the core first).
Positions are the vehicle's own estimate, as on the real one: the true state, or with
``fuse_extpos`` the estimate that follows the poses it is sent (:mod:`.estimator`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from ..core.flightplan import plans as flightplan
from ..core.geometry import Vec3, is_finite
from ..core.vehicle import (
    DroneCommand,
    EmergencyStop,
    ExternalPose,
    FlightPlan,
    FlyTrajectory,
    GoTo,
    Grip,
    HoverAt,
    Land,
    Stop,
    TakeOff,
)
from ..errors import CommandRejected
from .estimator import FusedEstimate
from .profile import ZERO, SmoothMove
from .quad import Demand
from .world import World

LAND_SETTLE_S = 0.3  # after the descent, motors idle this long on the floor, then stop
HL_COMMANDER_RATE_HZ = 100.0  # the Crazyflie evaluates its high-level commander at 100 Hz
FLOOR_Z_M = 0.0


class _Motion(Protocol):
    def at(self, t_s: float) -> tuple[Vec3, Vec3, Vec3]: ...


@dataclass(frozen=True, slots=True)
class _Hold:
    position_m: Vec3

    def at(self, t_s: float) -> tuple[Vec3, Vec3, Vec3]:
        return self.position_m, ZERO, ZERO


class _PlayPlan:
    """The uploaded plan, evaluated once for every commander tick it spans (one vectorised call:
    per-tick evaluation cost ~1 ms, which an hour-long soak or 10,000 throws cannot afford)."""

    def __init__(self, plan: FlightPlan, t0_s: float, time_scale: float) -> None:
        self.plan, self.t0_s, self.time_scale = plan, t0_s, time_scale
        self._first_tick = math.floor(t0_s * HL_COMMANDER_RATE_HZ + 1e-9)
        last_tick = math.ceil((t0_s + plan.duration_s * time_scale) * HL_COMMANDER_RATE_HZ) + 1
        ticks = np.arange(self._first_tick, last_tick + 1, dtype=float)
        local_s = np.clip((ticks / HL_COMMANDER_RATE_HZ - t0_s) / time_scale, 0.0, plan.duration_s)
        pos, vel, acc = flightplan.sample_at(plan, local_s)
        moving = (local_s < plan.duration_s)[:, None]  # the commander holds the last point
        self._pos = pos.tolist()
        self._vel = np.where(moving, vel / time_scale, 0.0).tolist()
        self._acc = np.where(moving, acc / time_scale**2, 0.0).tolist()

    def at(self, t_s: float) -> tuple[Vec3, Vec3, Vec3]:
        i = math.floor(t_s * HL_COMMANDER_RATE_HZ + 1e-9) - self._first_tick
        i = min(max(i, 0), len(self._pos) - 1)
        return tuple(self._pos[i]), tuple(self._vel[i]), tuple(self._acc[i])  # type: ignore[return-value]


def _check(cmd: DroneCommand) -> None:
    """Refuse what a real vehicle would refuse: non-finite values, non-positive durations."""
    numbers: tuple[float, ...] = ()
    positive: tuple[float, ...] = ()
    if isinstance(cmd, TakeOff):
        numbers, positive = (cmd.height_m,), (cmd.duration_s,)
    elif isinstance(cmd, Land):
        positive = (cmd.duration_s,)
    elif isinstance(cmd, (HoverAt, GoTo)):
        numbers = (*cmd.position_m, cmd.yaw_rad)
        positive = (cmd.duration_s,) if isinstance(cmd, GoTo) else ()
    elif isinstance(cmd, FlyTrajectory):
        if not cmd.plan.pieces:
            raise CommandRejected("FlyTrajectory with an empty plan")
        numbers = (*cmd.plan.start_m, *(p.duration_s for p in cmd.plan.pieces))
        numbers += tuple(c for p in cmd.plan.pieces for c in (*p.x, *p.y, *p.z))
        positive = (cmd.time_scale,)
    if not is_finite(numbers + positive) or any(v <= 0.0 for v in positive):
        raise CommandRejected(f"{type(cmd).__name__}: non-finite or non-positive value in {cmd}")


class SimFirmware:
    """``apply(t_s, cmd)`` changes what the vehicle does; ``setpoint(t_s)`` says what that is."""

    def __init__(self, world: World, fuse_extpos: bool = False) -> None:
        self._world = world
        self.fused: FusedEstimate | None = FusedEstimate() if fuse_extpos else None
        self._motors_on = False
        self._latched = False
        self._motion: _Motion = _Hold(world.drone_position_m)
        self._cached: tuple[_Motion, int, tuple[Vec3, Vec3, Vec3]] | None = None
        self._hold_integral = False
        self._grip_closed = False
        self._motors_off_at_s = math.inf

    @property
    def estop_latched(self) -> bool:
        return self._latched

    @property
    def estimate_m(self) -> Vec3:
        """Where the vehicle believes it is (what its telemetry reports)."""
        true_m = self._world.drone_position_m
        return true_m if self.fused is None else self.fused.of(true_m)

    def apply(self, t_s: float, cmd: DroneCommand) -> None:
        """Execute ``cmd`` from ``t_s`` on; raises CommandRejected (never for EmergencyStop)."""
        if isinstance(cmd, EmergencyStop):
            self._motors_on, self._latched = False, True
            self._motion = _Hold(self._world.drone_position_m)
            return
        if isinstance(cmd, ExternalPose):
            if self.fused is not None and is_finite(cmd.pose.position_m):
                self.fused.fuse(cmd.pose.position_m, self._world.drone_position_m)
            return  # else the simulated estimator knows the true state already
        _check(cmd)
        if isinstance(cmd, Grip):
            self._grip_closed = cmd.closed
        elif isinstance(cmd, Stop):
            self._motors_on, self._motors_off_at_s = False, math.inf
        elif isinstance(cmd, TakeOff):
            self._takeoff(t_s, cmd)
        elif self._latched:
            raise CommandRejected(f"{type(cmd).__name__} refused: emergency stop latched")
        else:
            self._fly(t_s, cmd)

    def _takeoff(self, t_s: float, cmd: TakeOff) -> None:
        x, y, z = start = self.estimate_m
        self._latched, self._motors_on, self._hold_integral = False, True, False
        self._motors_off_at_s = math.inf
        self._motion = SmoothMove(start, (x, y, cmd.height_m), t_s, cmd.duration_s)

    def _fly(self, t_s: float, cmd: Land | HoverAt | GoTo | FlyTrajectory) -> None:
        here_m = self._current_setpoint_m(t_s)
        if isinstance(cmd, Land):
            if not self._motors_on:
                return
            self._motion = SmoothMove(here_m, (here_m[0], here_m[1], FLOOR_Z_M), t_s, cmd.duration_s)
            self._motors_off_at_s = t_s + cmd.duration_s + LAND_SETTLE_S
            self._hold_integral = False
            return
        self._motors_on, self._motors_off_at_s = True, math.inf
        self._hold_integral = isinstance(cmd, HoverAt) and cmd.reset_integral
        if isinstance(cmd, HoverAt):
            self._motion = _Hold(cmd.position_m)
        elif isinstance(cmd, GoTo):
            self._motion = SmoothMove(here_m, cmd.position_m, t_s, cmd.duration_s)
        else:
            self._motion = _PlayPlan(cmd.plan, t_s, cmd.time_scale)

    def _current_setpoint_m(self, t_s: float) -> Vec3:
        return self._motion.at(t_s)[0] if self._motors_on else self.estimate_m

    def setpoint(self, t_s: float) -> Demand:
        """What the vehicle is asked to do at ``t_s`` (call with non-decreasing times)."""
        if t_s >= self._motors_off_at_s:
            self._motors_on, self._motors_off_at_s = False, math.inf
        if not self._motors_on:
            return Demand(False, self._world.drone_position_m, grip_closed=self._grip_closed)
        position_m, velocity_mps, accel_mps2 = self._evaluate(t_s)
        if self.fused is not None:  # the controller closes its loop on the estimate
            ox, oy, oz = self.fused.offset_m
            position_m = (position_m[0] - ox, position_m[1] - oy, position_m[2] - oz)
        return Demand(True, position_m, velocity_mps, accel_mps2, self._hold_integral, self._grip_closed)

    def _evaluate(self, t_s: float) -> tuple[Vec3, Vec3, Vec3]:
        """The motion at the last commander tick, held between ticks (as the firmware does)."""
        tick = math.floor(t_s * HL_COMMANDER_RATE_HZ + 1e-9)
        cached = self._cached
        if cached is None or cached[0] is not self._motion or cached[1] != tick:
            cached = self._cached = (self._motion, tick, self._motion.at(tick / HL_COMMANDER_RATE_HZ))
        return cached[2]
