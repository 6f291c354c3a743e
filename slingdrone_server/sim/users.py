"""The simulated person: a scripted one for headless scenarios, an interactive one for the demo.

Both only move the hand (the world adds tremor) and decide when the holder is grasped.
The scripted user lives in :mod:`.scripted`; this module is the one place to get a user.
"""

from __future__ import annotations

import math
import random
from typing import Protocol

from ..config import SlingDroneConfig
from ..core.geometry import Vec3, add, norm, scale, sub
from .scripted import Attempt, ScriptedUser
from .world import World

__all__ = ["Attempt", "InteractiveUser", "ScriptedUser", "User", "make_user"]

HAND_TIME_CONSTANT_S = 0.1  # a hand following a dragged gizmo lags a little
HAND_MAX_SPEED_MPS = 1.0  # and never teleports, even if the gizmo jumps
GRASP_SLACK_M = 0.005  # grasping a hanging holder leaves the leash this much slack


class User(Protocol):
    wants_takeoff: bool

    def update(self, t_s: float, world: World) -> None:
        """Look at the world at ``t_s`` and move the hand (``world.set_hand``)."""
        ...


class InteractiveUser:
    """The viewer's transform gizmo drives the hand; ``None`` means "let go"."""

    wants_takeoff = True

    def __init__(self) -> None:
        self._target_m: Vec3 | None = None
        self._hand_m: Vec3 | None = None
        self._last_t_s: float | None = None

    def set_hand_target(self, position_m: Vec3 | None) -> None:
        """Where the hand should go (it grasps the holder first), or None to let go."""
        if position_m is not None and not all(math.isfinite(v) for v in position_m):
            raise ValueError(f"hand target must be finite, got {position_m!r}")
        self._target_m = position_m

    def update(self, t_s: float, world: World) -> None:
        dt_s = 0.0 if self._last_t_s is None else max(0.0, t_s - self._last_t_s)
        self._last_t_s = t_s
        if self._target_m is None:
            if world.grasping:
                world.set_hand(world.hand_target_m, grasping=False)  # the hand stays, the leash hangs
            self._hand_m = None
            return
        if self._hand_m is None:  # grasp the holder where it hangs, then follow the gizmo
            slack_m = world.leash_rest_length_m - GRASP_SLACK_M
            self._hand_m = sub(world.drone_position_m, (0.0, 0.0, slack_m))
        step = scale(sub(self._target_m, self._hand_m), min(1.0, dt_s / HAND_TIME_CONSTANT_S))
        limit_m = HAND_MAX_SPEED_MPS * dt_s
        if norm(step) > limit_m:
            step = scale(step, limit_m / norm(step)) if limit_m > 0.0 else (0.0, 0.0, 0.0)
        self._hand_m = add(self._hand_m, step)
        world.set_hand(self._hand_m, grasping=True)


def make_user(config: SlingDroneConfig) -> ScriptedUser | InteractiveUser:
    """The user ``config.sim.scenario`` asks for, seeded from ``config.sim.seed``."""
    if config.sim.scenario == "interactive":
        return InteractiveUser()
    return ScriptedUser(config, random.Random(f"{config.sim.seed}:user"))
