"""The scripted person of the "grab" and "aim" scenarios.

One attempt: wait for a steady hover at p_des → reach for the hanging holder and grasp it →
swing the (still slack) leash toward the pull direction → pull along the aimed D → close
the loop on the TRUE displacement until it matches → hold still (tremor only) → let go
("grab": then wait for the drone to come back, take the object, put it somewhere new) or
relax slowly back to D = 0 and let go of a slack leash ("aim": no release may fire).
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from enum import Enum

from ..config import SlingDroneConfig
from ..core.geometry import Vec3, add, norm, scale, sub
from .profile import PEAK_SPEED_FACTOR, ZERO, SmoothMove, smoothstep7
from .pull import LeashStatics
from .spots import SpotSampler
from .world import HAND_REST_OFFSET_M, World

STEADY_NEAR_M = 0.01  # "hovering steadily at p_des" before an attempt starts …
STEADY_SPEED_MPS = 0.02
STEADY_S = 1.0  # … for this long
GRASP_SLACK_M = 0.01  # the grasped holder is this much inside the rest length (no pull yet)
REACH_S = 1.0
SWING_S = 0.6
PULL_SPEED_MPS = 0.04  # peak drone speed while pulling out
PULL_MIN_S = 1.5
SETTLE_TOLERANCE_M = 0.0005  # |D − D_aim| a careful person gets to, watching the line
SETTLE_STEADY_S = 0.3
SETTLE_MAX_S = 5.0
CORRECTION_GAIN_PER_S = 2.0
CORRECTION_MAX_MPS = 0.005  # corrections are slow, so they never look like a release
HOLD_S = 0.8
RELAX_SPEED_MPS = 0.006  # aim scenario: back to p_des far slower than a release
RETRACT_S = 1.5
DEPART_M = 0.3  # the drone has left on its flight
RETURN_NEAR_M = 0.05  # … and is back at p_des, steady, for RETURN_STEADY_S
RETURN_SPEED_MPS = 0.05
RETURN_STEADY_S = 1.0
NO_FLIGHT_S = 8.0  # released but the drone never left: the release was not seen
ATTEMPT_TIMEOUT_S = 60.0


class Phase(str, Enum):
    WAIT = "wait"
    REACH = "reach"
    SWING = "swing"
    PULL = "pull"
    SETTLE = "settle"
    HOLD = "hold"
    RELAX = "relax"
    SLACKEN = "slacken"
    RETURN = "return"


@dataclass(frozen=True, slots=True)
class Attempt:
    """One aim, as a summary counts it."""

    index: int
    target: str | None  # object name ("grab"), None for a floor spot ("aim")
    target_m: Vec3
    aimed_d_m: Vec3
    hold_error_m: float  # worst |D − D_aim| while holding still
    release_t_s: float | None  # None: relaxed without a release
    released_d_m: Vec3 | None  # true D when let go
    outcome: str  # success | wrong_object | empty | no_flight | timeout | aimed
    end_t_s: float


@dataclass(slots=True)
class _Aim:
    """The attempt in progress."""

    target: str | None
    target_m: Vec3
    aim_m: Vec3
    direction: Vec3
    correction_m: Vec3 = ZERO
    hold_error_m: float = 0.0
    release_t_s: float | None = None
    released_d_m: Vec3 | None = None
    departed: bool = False


class ScriptedUser:
    wants_takeoff = True

    def __init__(self, config: SlingDroneConfig, rng: random.Random) -> None:
        self.scenario = config.sim.scenario
        self._hover_m = config.slingshot.hover_m
        self._statics = LeashStatics.from_config(config)
        self._spots = SpotSampler(config, rng)
        self._rng = rng
        self.attempts: list[Attempt] = []
        self.phase = Phase.WAIT
        self._phase_t0_s = 0.0
        self._duration_s = 0.0
        self._move: SmoothMove | None = None
        self._aim: _Aim | None = None
        self._since_s: float | None = None  # start of the current "condition holds" run
        self._last_t_s = 0.0

    @property
    def current_aim_m(self) -> Vec3 | None:
        """The displacement D this attempt aims for (None between attempts)."""
        return None if self._aim is None else self._aim.aim_m

    @property
    def current_target(self) -> str | None:
        """The object this attempt aims at (None between attempts and for floor spots)."""
        return None if self._aim is None else self._aim.target

    def summary(self) -> dict[str, int]:
        counts = {"attempts": len(self.attempts)}
        for a in self.attempts:
            counts[a.outcome] = counts.get(a.outcome, 0) + 1
        return counts

    def update(self, t_s: float, world: World) -> None:
        dt_s, self._last_t_s = max(0.0, t_s - self._last_t_s), t_s
        handler = {
            Phase.WAIT: self._wait, Phase.REACH: self._reach, Phase.SWING: self._swing,
            Phase.PULL: self._pull, Phase.SETTLE: self._settle, Phase.HOLD: self._hold,
            Phase.RELAX: self._relax, Phase.SLACKEN: self._slacken, Phase.RETURN: self._return,
        }[self.phase]
        handler(t_s, dt_s, world)

    # ----- helpers -----

    def _enter(
        self, phase: Phase, t_s: float, duration_s: float = 0.0, move: SmoothMove | None = None
    ) -> None:
        self.phase, self._phase_t0_s, self._duration_s, self._since_s = phase, t_s, duration_s, None
        if move is not None:
            self._move = move

    def _elapsed(self, t_s: float) -> float:
        return t_s - self._phase_t0_s

    def _held_for(self, t_s: float, condition: bool) -> float:
        """How long ``condition`` has held without a break (0 when it does not hold)."""
        if not condition:
            self._since_s = None
            return 0.0
        if self._since_s is None:
            self._since_s = t_s
        return t_s - self._since_s

    def _displacement_m(self, world: World) -> Vec3:
        return sub(world.drone_position_m, self._hover_m)

    def _follow_move(self, t_s: float, world: World, grasping: bool) -> None:
        if self._move is not None:
            world.set_hand(self._move.at(t_s)[0], grasping)
        elif world.grasping != grasping:
            world.set_hand(world.hand_target_m, grasping)

    def _hanging_grip_m(self, world: World) -> Vec3:
        return sub(world.drone_position_m, (0.0, 0.0, world.leash_rest_length_m - GRASP_SLACK_M))

    def _retract(self, t_s: float, world: World) -> SmoothMove:
        return SmoothMove(world.hand_target_m, add(self._hover_m, HAND_REST_OFFSET_M), t_s, RETRACT_S)

    # ----- phases -----

    def _wait(self, t_s: float, dt_s: float, world: World) -> None:
        self._follow_move(t_s, world, grasping=False)
        if world.holding is not None:
            self._hand_over(world)
        steady = (
            world.motors_on
            and norm(self._displacement_m(world)) < STEADY_NEAR_M
            and norm(world.drone_velocity_mps) < STEADY_SPEED_MPS
        )
        if self._held_for(t_s, steady) < STEADY_S:
            return
        self._aim = self._choose_aim(world)
        if self._aim is not None:
            reach = SmoothMove(world.hand_target_m, self._hanging_grip_m(world), t_s, REACH_S)
            self._enter(Phase.REACH, t_s, REACH_S, reach)

    def _reach(self, t_s: float, dt_s: float, world: World) -> None:
        self._follow_move(t_s, world, grasping=False)
        if self._elapsed(t_s) >= self._duration_s:
            assert self._aim is not None and self._move is not None
            grip_m = self._move.end_m
            start = add(self._hover_m, scale(self._aim.direction, self._statics.rest_length_m))
            self._enter(Phase.SWING, t_s, SWING_S, SmoothMove(grip_m, start, t_s, SWING_S))
            world.set_hand(grip_m, grasping=True)

    def _swing(self, t_s: float, dt_s: float, world: World) -> None:
        self._follow_move(t_s, world, grasping=True)
        if self._elapsed(t_s) >= self._duration_s:
            assert self._aim is not None
            pull_s = max(PULL_MIN_S, PEAK_SPEED_FACTOR * norm(self._aim.aim_m) / PULL_SPEED_MPS)
            self._enter(Phase.PULL, t_s, pull_s)
            self._move = None

    def _pull(self, t_s: float, dt_s: float, world: World) -> None:
        assert self._aim is not None
        s, _, _ = smoothstep7(self._elapsed(t_s) / self._duration_s)
        world.set_hand(self._statics.hand_m(scale(self._aim.aim_m, s), self._aim.direction), True)
        if s >= 1.0:
            self._enter(Phase.SETTLE, t_s)

    def _hold_at_aim(self, dt_s: float, world: World) -> float:
        """Aim at D_aim + a slow correction driven by the TRUE D's error; returns |error|.

        The correction shifts the displacement the hand aims for, not the hand itself: the
        leash is stiff along its length but soft across it, and the statics know both.
        """
        aim = self._aim
        assert aim is not None
        error = sub(aim.aim_m, self._displacement_m(world))
        rate = scale(error, CORRECTION_GAIN_PER_S)
        if norm(rate) > CORRECTION_MAX_MPS:
            rate = scale(rate, CORRECTION_MAX_MPS / norm(rate))
        aim.correction_m = add(aim.correction_m, scale(rate, dt_s))
        wanted = add(aim.aim_m, aim.correction_m)
        wanted = (wanted[0], wanted[1], min(0.0, wanted[2]))  # the leash cannot push up
        aim.direction = self._statics.direction(wanted)
        world.set_hand(self._statics.hand_m(wanted, aim.direction), True)
        return norm(error)

    def _settle(self, t_s: float, dt_s: float, world: World) -> None:
        error_m = self._hold_at_aim(dt_s, world)
        close_s = self._held_for(t_s, error_m < SETTLE_TOLERANCE_M)
        if close_s >= SETTLE_STEADY_S or self._elapsed(t_s) >= SETTLE_MAX_S:
            self._enter(Phase.HOLD, t_s, HOLD_S)

    def _hold(self, t_s: float, dt_s: float, world: World) -> None:
        aim = self._aim
        assert aim is not None
        aim.hold_error_m = max(aim.hold_error_m, self._hold_at_aim(dt_s, world))
        if self._elapsed(t_s) < self._duration_s:
            return
        if self.scenario == "aim":
            relax_s = PEAK_SPEED_FACTOR * norm(aim.aim_m) / RELAX_SPEED_MPS
            self._enter(Phase.RELAX, t_s, relax_s)
            return
        aim.release_t_s, aim.released_d_m = t_s, self._displacement_m(world)
        world.set_hand(world.hand_target_m, grasping=False)
        self._enter(Phase.RETURN, t_s, move=self._retract(t_s, world))

    def _relax(self, t_s: float, dt_s: float, world: World) -> None:
        aim = self._aim
        assert aim is not None
        s, _, _ = smoothstep7(self._elapsed(t_s) / self._duration_s)
        wanted = scale(add(aim.aim_m, aim.correction_m), 1.0 - s)
        world.set_hand(self._statics.hand_m(wanted, aim.direction), True)
        if s >= 1.0:
            move = SmoothMove(world.hand_target_m, self._hanging_grip_m(world), t_s, SWING_S)
            self._enter(Phase.SLACKEN, t_s, SWING_S, move)

    def _slacken(self, t_s: float, dt_s: float, world: World) -> None:
        self._follow_move(t_s, world, grasping=True)
        if self._elapsed(t_s) >= self._duration_s:
            world.set_hand(world.hand_target_m, grasping=False)
            self._finish(t_s, world, "aimed")

    def _return(self, t_s: float, dt_s: float, world: World) -> None:
        aim = self._aim
        assert aim is not None and aim.release_t_s is not None
        self._follow_move(t_s, world, grasping=False)
        away_m = norm(self._displacement_m(world))
        aim.departed = aim.departed or away_m > DEPART_M
        back = away_m < RETURN_NEAR_M and norm(world.drone_velocity_mps) < RETURN_SPEED_MPS
        back_s = self._held_for(t_s, back)
        since_release_s = t_s - aim.release_t_s
        if aim.departed and back_s >= RETURN_STEADY_S:
            held = world.holding
            outcome = "success" if held == aim.target else "empty" if held is None else "wrong_object"
            self._finish(t_s, world, outcome)
        elif not aim.departed and since_release_s >= NO_FLIGHT_S:
            self._finish(t_s, world, "no_flight")
        elif since_release_s >= ATTEMPT_TIMEOUT_S:
            self._finish(t_s, world, "timeout")

    # ----- attempts and objects -----

    def _choose_aim(self, world: World) -> _Aim | None:
        if self.scenario == "aim":
            found = self._spots.sample(world.on_floor().values())
            return None if found is None else self._new_aim(None, *found)
        floor = sorted(world.on_floor().items())
        self._rng.shuffle(floor)
        for name, centre_m in floor:
            pull = self._spots.aim(centre_m)
            if pull is not None:
                return self._new_aim(name, centre_m, pull)
        if floor:
            self._respawn(floor[0][0], world)  # nothing reachable: move one where it is
        return None

    def _new_aim(self, target: str | None, target_m: Vec3, aim_m: Vec3) -> _Aim:
        return _Aim(target, target_m, aim_m, self._statics.direction(aim_m))

    def _finish(self, t_s: float, world: World, outcome: str) -> None:
        aim = self._aim
        assert aim is not None
        self.attempts.append(Attempt(
            len(self.attempts), aim.target, aim.target_m, aim.aim_m, aim.hold_error_m,
            aim.release_t_s, aim.released_d_m, outcome, t_s,
        ))
        self._aim = None
        self._hand_over(world)
        self._enter(Phase.WAIT, t_s, move=self._retract(t_s, world))

    def _hand_over(self, world: World) -> None:
        """Take whatever the drone carries and put it down at a fresh reachable spot."""
        if world.holding is not None:
            name = world.holding
            world.take_object(name)
            self._respawn(name, world)

    def _respawn(self, name: str, world: World) -> None:
        others = [p for n, p in world.on_floor().items() if n != name]
        found = self._spots.sample(others) or self._spots.sample(())
        if found is not None:
            world.place_object(name, found[0])
