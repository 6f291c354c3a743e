"""Faults injected into the whole simulated loop (sim link), in the mode they hit.

Each test drives the demo config's scripted "grab" person through the real decoder and core
(:class:`ClosedLoop`, one virtual clock) until the core is in the mode under test, injects
one fault at the wire (Vicon datagrams, telemetry samples, the physics, the clock) and checks
the outcome ``docs/safety.md`` promises. ``@fault(name, link, *modes)`` is what the fault
matrix there is checked against (tests/unit/test_fault_matrix.py): a row per declaration.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

import pytest

from slingdrone_server.config import SlingDroneConfig, load_config, replace
from slingdrone_server.core.geometry import Pose, Vec3
from slingdrone_server.core.safety import arena_box
from slingdrone_server.core.snapshot import Mode, Transition
from slingdrone_server.core.vehicle import EmergencyStop, FlyTrajectory, GoTo, HoverAt, Telemetry
from slingdrone_server.resources import shipped_config
from slingdrone_server.sim.closed_loop import ClosedLoop

FLIGHT_MODES = (Mode.HOVER, Mode.SLINGSHOT, Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN)
REACH_LIMIT_S = 60.0


def fault(name: str, link: str, *modes: str) -> Callable[[Any], Any]:
    """Declares the matrix rows a test proves (read by the matrix check, not by pytest)."""
    def mark(test: Any) -> Any:
        test.fault = (name, link, modes)
        return test
    return mark


def grab_config(seed: int = 1) -> SlingDroneConfig:
    config = replace(load_config(shipped_config("demo")), "sim.scenario", "grab")
    return replace(config, "sim.seed", seed)


class Watched(ClosedLoop):
    def __init__(self, config: SlingDroneConfig) -> None:
        self.log: list[Transition] = []
        self.sent_before: list[int] = []  # len(sent) when each logged transition fired
        super().__init__(config, on_transition=lambda _loop, tr: self._logged(tr))
        self.keep_commands = True

    def _logged(self, tr: Transition) -> None:
        self.log.append(tr)
        self.sent_before.append(len(self.sent))

    def reach(self, mode: Mode) -> float:
        assert self.run_until(lambda: self.core.mode is mode, REACH_LIMIT_S), f"never reached {mode}"
        return self.t_s

    def run_for(self, duration_s: float) -> None:
        end_s = self.t_s + duration_s
        self.run_until(lambda: False, end_s)

    def sent_since(self, index: int, *kinds: type) -> list[Any]:
        return [c for c in self.sent[index:] if isinstance(c, kinds)]

    def modes_since(self, t_s: float) -> list[Mode]:
        return [tr.to_mode for tr in self.log if tr.t_s >= t_s]


def at_mode(mode: Mode) -> tuple[Watched, float, int]:
    loop = Watched(grab_config())
    t0_s = loop.reach(mode)
    return loop, t0_s, len(loop.sent)


def assert_landed_without_flying(loop: Watched, t0_s: float, why: str) -> None:
    """Held (or went straight to landing), landed, motors off; nothing flown once it saw why."""
    assert loop.core.mode is Mode.IDLE, loop.log[-3:]
    assert Mode.LANDING in loop.modes_since(t0_s)
    first = next(i for i, tr in enumerate(loop.log) if tr.t_s >= t0_s and why in tr.reason)
    assert not loop.sent_since(loop.sent_before[first], FlyTrajectory, GoTo)
    assert loop.sim.world.drone_position_m[2] < 0.01 and not loop.sim.world.motors_on


@fault("mocap loss", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_mocap_loss_holds_then_lands(mode: Mode) -> None:
    loop, t0_s, _ = at_mode(mode)
    loop.mocap_paused = True
    loop.run_for(6.0)
    assert_landed_without_flying(loop, t0_s, "mocap stale")


@fault("telemetry loss", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_telemetry_loss_holds_then_lands(mode: Mode) -> None:
    loop, t0_s, _ = at_mode(mode)
    loop.telemetry_fault = lambda _tel: None
    loop.run_for(6.0)
    assert_landed_without_flying(loop, t0_s, "telemetry stale")


@fault("low battery", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_low_battery_lands(mode: Mode) -> None:
    loop, t0_s, _ = at_mode(mode)
    loop.telemetry_fault = lambda tel: dataclasses.replace(tel, battery_v=3.0)
    loop.run_for(5.0)
    assert_landed_without_flying(loop, t0_s, "battery")


@fault("tilt", "sim", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", (Mode.SLINGSHOT, Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN), ids=lambda m: m.name)
def test_an_upset_is_an_estop_within_a_few_frames(mode: Mode) -> None:
    loop, t0_s, sent0 = at_mode(mode)
    loop.sim.world.flip(2.0)
    loop.run_until(lambda: loop.core.mode is Mode.ESTOP, t0_s + 0.1)
    assert loop.core.mode is Mode.ESTOP and "tilt" in loop.log[-1].reason
    loop.run_for(2.0)
    assert len(loop.sent_since(sent0, EmergencyStop)) == 1
    stop_at = next(i for i in range(sent0, len(loop.sent)) if isinstance(loop.sent[i], EmergencyStop))
    assert not loop.sent_since(stop_at, FlyTrajectory, GoTo, HoverAt)
    assert not loop.sim.world.motors_on and loop.sim.world.drone_position_m[2] == 0.0


def one_frame_jump(offset_m: Vec3) -> Callable[[dict[str, Pose]], dict[str, Pose]]:
    """The drone's mocap pose jumps by ``offset_m`` in exactly one frame."""
    left = [1]

    def glitch(bodies: dict[str, Pose]) -> dict[str, Pose]:
        if left and "drone" in bodies:
            left.pop()
            p, q = bodies["drone"].position_m, bodies["drone"].orientation
            bodies["drone"] = Pose((p[0] + offset_m[0], p[1] + offset_m[1], p[2] + offset_m[2]), q)
        return bodies
    return glitch


@fault("tracking flip", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_a_half_metre_jump_is_gated_for_a_frame_and_lands_when_it_stays(mode: Mode) -> None:
    loop, t0_s, sent0 = at_mode(mode)
    loop.run_for(0.2)  # not on the mode's first frame
    glitch_s = loop.t_s
    loop.sim.emitter.fault = one_frame_jump((0.6, 0.0, 0.0))
    loop.run_for(0.3)
    after = loop.modes_since(glitch_s)
    assert Mode.ESTOP not in after and Mode.LANDING not in after
    assert Mode.SLINGSHOT not in after and Mode.RELEASED not in after, loop.log[-3:]
    assert loop.core.fusion.get("drone").stats.jumped == 1
    assert loop.snapshot is not None and loop.snapshot.health.mocap_jumps == 1
    stays_s = loop.t_s
    loop.sim.emitter.fault = lambda b: {**b, "drone": Pose(
        (b["drone"].position_m[0], b["drone"].position_m[1], b["drone"].position_m[2] + 0.6),
        b["drone"].orientation)}
    loop.run_for(5.0)
    assert_landed_without_flying(loop, stays_s, "m and stayed there 10 frames")


@fault("names swapped", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_swapped_drone_and_hand_names_land(mode: Mode) -> None:
    """The hand is where the vehicle is not (or a jump away that stays): land, nothing flown."""
    loop, t0_s, _ = at_mode(mode)
    loop.sim.emitter.fault = lambda b: {**b, "drone": b["hand"], "hand": b["drone"]}
    loop.run_for(5.0)
    assert_landed_without_flying(loop, t0_s, "tracking: ")
    assert Mode.ESTOP not in loop.modes_since(t0_s)


@fault("NaN/inf telemetry", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_non_finite_telemetry_is_counted_never_fresh_and_lands(mode: Mode) -> None:
    loop, t0_s, sent0 = at_mode(mode)
    nan3 = (math.nan, math.inf, -math.inf)

    def poison(tel: Telemetry) -> Telemetry:
        return dataclasses.replace(tel, position_m=nan3, velocity_mps=nan3, battery_v=math.nan)
    loop.telemetry_fault = poison
    loop.run_for(6.0)
    assert Mode.ESTOP not in loop.modes_since(t0_s)
    for cmd in loop.sent_since(sent0):
        numbers = [v for v in dataclasses.astuple(cmd) if isinstance(v, float)]
        assert all(math.isfinite(v) for v in numbers), cmd
    assert_landed_without_flying(loop, t0_s, "telemetry stale")
    assert loop.core.counters.telemetry_nonfinite >= 500


def toward_the_wall(loop: Watched) -> tuple[float, float]:
    """Where a draft hurts most: along the throw when there is a target, else to the nearest wall."""
    target = loop.core.snapshot.target_m if loop.core.snapshot is not None else None
    if target is not None:
        n = math.hypot(target[0], target[1])
        return target[0] / n, target[1] / n
    arena = arena_box(loop.config.arena)
    p = loop.sim.world.drone_position_m
    gaps = {(-1.0, 0.0): p[0] - arena.min_m[0], (1.0, 0.0): arena.max_m[0] - p[0],
            (0.0, -1.0): p[1] - arena.min_m[1], (0.0, 1.0): arena.max_m[1] - p[1]}
    return min(gaps, key=lambda d: gaps[d])


@fault("gust toward the fence", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", FLIGHT_MODES, ids=lambda m: m.name)
def test_a_steady_draft_toward_the_wall_keeps_the_drone_in_the_arena(mode: Mode) -> None:
    loop, t0_s, _ = at_mode(mode)
    dx, dy = toward_the_wall(loop)
    loop.sim.world.gust.bias_n = (0.02 * dx, 0.02 * dy, 0.0)  # 6 % of its weight
    arena = arena_box(loop.config.arena)
    inside = True
    end_s = t0_s + 8.0
    while loop.t_s < end_s:
        loop.step()
        inside = inside and arena.shrunk(0.05).contains(loop.sim.world.drone_position_m)
    assert inside
    assert Mode.ESTOP not in loop.modes_since(t0_s)


@fault("clock jump", "sim", "HOVER", "PROJECTILE", "SEARCH")
@pytest.mark.parametrize("mode", (Mode.HOVER, Mode.PROJECTILE, Mode.SEARCH), ids=lambda m: m.name)
def test_a_forward_clock_jump_is_absorbed_inside_the_fence(mode: Mode) -> None:
    """The daemon's clock is monotonic, so a jump is forward (a suspended process, a paused VM).

    Inputs are stamped by the same clock, so nothing goes stale; a flight timer that ran out
    ends the mode early and the next plan starts from where the drone really is.
    """
    loop, t0_s, _ = at_mode(mode)
    loop.clock_offset_s = 5.0
    fence = loop.core.fence.shrunk(-0.05)
    inside = True
    end_s = t0_s + 12.0
    while loop.t_s < end_s:
        loop.step()
        inside = inside and fence.contains(loop.sim.world.drone_position_m)
    after = loop.modes_since(t0_s)
    assert inside
    assert Mode.ESTOP not in after and Mode.LANDING not in after, loop.log[-4:]
    assert loop.sim.world.motors_on


@fault("clock jump", "sim", "SLINGSHOT", "RETURN")
@pytest.mark.parametrize("mode", (Mode.SLINGSHOT, Mode.RETURN), ids=lambda m: m.name)
def test_a_backward_clock_jump_holds_then_lands(mode: Mode) -> None:
    """Ticks and input stamps 5 s behind: the rules run at the last good time, the clock check
    holds, then lands; the core's LANDING ends once the clock is past its old time again."""
    loop, t0_s, _ = at_mode(mode)
    loop.clock_offset_s = -5.0
    loop.run_for(7.0)
    since_s = t0_s - 0.1  # stamped at the last good tick
    reasons = [tr.reason for tr in loop.log if tr.t_s >= since_s]
    assert any(r.startswith("clock stale") and r.endswith("landing") for r in reasons), reasons
    assert_landed_without_flying(loop, since_s, "clock stale")
    assert loop.core.counters.bad_ticks > 100
