"""The core's answers to docs/safety.md's findings F1–F4 and F7, through the public API.

F1 names swapped (mocap vs the vehicle's own position), F2 tracking flip (jump gate), F3
NaN/inf telemetry (never fresh), F4 fence (plan fence, measured position), F7 backward clock.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import pytest

from slingdrone_server.config import ArenaConfig
from slingdrone_server.core.flightplan.plans import sample
from slingdrone_server.core.fusion import BodyTracker, JumpGate
from slingdrone_server.core.geometry import Pose, Vec3, quat_from_euler_xyz, sub
from slingdrone_server.core.requests import TakeOffRequest
from slingdrone_server.core.safety import geofence, plan_fence, wall_excess_m
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import EmergencyStop, FlyTrajectory, HoverAt, Telemetry
from tests.unit.slingshot_driver import ZERO, Driver, config, pull_and_release, reach

NAN3: Vec3 = (math.nan, math.inf, -math.inf)
NAN_Q = (math.nan, 0.0, 0.0, 1.0)
TILTED = quat_from_euler_xyz(1.2, 0.0, 0.0)


def with_telemetry(d: Driver, until_s: float, tel: Callable[[float, Vec3], Telemetry]) -> Driver:
    """Run the driver to ``until_s``, one telemetry sample after every 10 ms of it."""
    while d.t_s < until_s - 1e-9:
        t = round(d.t_s + 0.01, 2)
        d.run(t)
        d.core.feed_telemetry(tel(t, d.drone_position(t)))
        d.collect(t)
    return d


def first(d: Driver, mode: Mode) -> str:
    return next(tr.reason for tr in d.log if tr.to_mode is mode)


# ----- F3: NaN/inf telemetry -----


def test_an_all_nan_telemetry_stream_is_counted_goes_stale_and_lands() -> None:
    d = reach(Mode.HOVER)
    t0 = d.t_s
    with_telemetry(d, t0 + 1.0, lambda t, _p: Telemetry(t, NAN3, battery_v=3.9))
    assert d.mode is Mode.HOVER  # HOVER needs no hold; 4 × 0.5 s lands
    health = d.core.tick(d.t_s).health
    assert health.telemetry_nonfinite == 100 and not health.link_ok
    assert d.core.counters.telemetry_nonfinite == 100
    with_telemetry(d, t0 + 2.2, lambda t, _p: Telemetry(t, NAN3))
    assert d.mode is Mode.LANDING
    reason = first(d, Mode.LANDING)
    assert reason.startswith("telemetry stale: ") and "newer samples not finite" in reason


def test_nan_after_finite_telemetry_holds_a_flight_then_lands() -> None:
    d = reach(Mode.PROJECTILE)
    with_telemetry(d, d.t_s + 0.2, lambda t, p: Telemetry(t, p))
    t_last = d.t_s
    with_telemetry(d, t_last + 2.2, lambda t, _p: Telemetry(t, NAN3))
    assert [m for m in d.modes()[-2:]] == [Mode.HOVER, Mode.LANDING]
    hold = next(tr for tr in d.log if tr.to_mode is Mode.HOVER and tr.t_s > t_last)
    assert hold.reason.startswith("telemetry stale") and t_last + 0.5 < hold.t_s < t_last + 0.6


def test_a_nan_orientation_is_never_fresh_and_leaves_the_tilt_check_to_mocap() -> None:
    d = reach(Mode.HOVER)
    with_telemetry(d, d.t_s + 0.3, lambda t, p: Telemetry(t, p, orientation=NAN_Q))
    snap = d.core.tick(d.t_s)
    assert snap.mode is Mode.HOVER and snap.health.telemetry_nonfinite == 30
    t_bad = round(d.t_s + 0.05, 2)
    d.orientation = lambda t: TILTED if abs(t - t_bad) < 1e-9 else (0.0, 0.0, 0.0, 1.0)
    d.run(t_bad)
    assert d.mode is Mode.ESTOP and "mocap tilt" in d.log[-1].reason


def test_a_nan_position_still_checks_a_finite_tilt() -> None:
    d = reach(Mode.SLINGSHOT)
    d.core.feed_telemetry(Telemetry(d.t_s, NAN3, orientation=TILTED))
    d.collect(d.t_s)
    assert d.mode is Mode.ESTOP and d.core.counters.telemetry_nonfinite == 1
    assert d.sent(EmergencyStop) == [EmergencyStop("e-stop: telemetry tilt 1.20 rad > limit 1.00 rad")]


def test_take_off_is_refused_while_telemetry_is_only_nan() -> None:
    d = Driver()
    with_telemetry(d, 0.7, lambda t, _p: Telemetry(t, NAN3))
    assert d.request(TakeOffRequest()).startswith("takeoff refused: telemetry stale")
    with_telemetry(d, 0.8, lambda t, p: Telemetry(t, p))
    assert d.request(TakeOffRequest()) is None


# ----- F2: tracking flip -----


def jump(d: Driver, offset_m: Vec3, frames: int) -> tuple[float, float]:
    """The drone's mocap (not the drone) is ``offset_m`` away for ``frames`` samples."""
    t0 = round(d.t_s + 0.05, 2)
    t1 = t0 + (frames - 0.5) / 100
    d.pull = lambda t: offset_m if t0 - 1e-9 <= t < t1 else ZERO
    return t0, t1


def test_a_one_frame_jump_is_not_fused_but_counted_and_shown() -> None:
    d = reach(Mode.HOVER)
    before = d.core.fusion.get("drone").stats.accepted
    t0, _ = jump(d, (0.6, 0.0, 0.0), frames=1)
    d.run(t0)
    assert not d.core.drone_fused  # what the daemon needs to hold the pose back from the vehicle
    tracker = d.core.fusion.get("drone")
    assert tracker.pose.position_m[0] == pytest.approx(0.0, abs=1e-9)  # still where it was
    assert tracker.stats.jumped == 1 and tracker.pending_jump_m == pytest.approx(0.6)
    assert d.core.tick(t0).health.jump_pending_m == pytest.approx(0.6)
    d.run(t0 + 0.5)
    assert d.mode is Mode.HOVER and tracker.stats.accepted > before
    assert tracker.pending_jump_m == 0.0 and d.snapshots[-1].health.mocap_jumps == 1
    assert d.core.drone_fused
    assert max(abs(v) for v in tracker.velocity_mps) < 0.01


def test_a_jump_that_persists_is_accepted_and_lands() -> None:
    d = reach(Mode.HOVER)
    t0, _ = jump(d, (0.6, 0.0, 0.0), frames=50)
    d.run(t0 + 0.2)
    assert d.mode is Mode.LANDING
    assert first(d, Mode.LANDING) == (
        "tracking: mocap of the drone jumped 0.60 m and stayed there 10 frames: landing")
    landing = next(tr for tr in d.log if tr.to_mode is Mode.LANDING)
    assert landing.t_s == pytest.approx(t0 + 0.09)
    tracker = d.core.fusion.get("drone")
    assert tracker.stats.jumped == 9 and tracker.stats.relocated == 1
    assert Mode.SLINGSHOT not in d.modes()[2:]  # the accepted step was never read as a pull


def test_a_persisting_jump_while_idle_is_accepted_without_action() -> None:
    d = Driver().run(0.2)
    t0, _ = jump(d, (0.0, 0.7, 0.0), frames=50)
    d.run(t0 + 0.2)
    assert d.mode is Mode.IDLE and d.core.fusion.pose("drone").position_m[1] == pytest.approx(0.7)


def test_the_gate_lets_a_body_back_after_a_gap_and_has_no_effect_unset() -> None:
    gated = BodyTracker(max_gap_s=0.25, jump_gate=JumpGate(0.5, 10))
    plain = BodyTracker(max_gap_s=0.25)
    for tracker in (gated, plain):
        assert tracker.update(0.0, Pose((0.0, 0.0, 1.0)))
        assert tracker.update(1.0, Pose((2.0, 0.0, 1.0)))  # seen again after a gap: at once
    assert plain.update(1.01, Pose((3.0, 0.0, 1.0)))
    assert not gated.update(1.01, Pose((3.0, 0.0, 1.0)))
    assert gated.stats.rejected == 1


def test_a_step_faster_than_the_drone_can_fly_is_a_jump_below_half_a_metre() -> None:
    """7 cm in one 100 Hz frame is 7 m/s: a body swapped with the drone's (the hand on the
    leash), not motion. It lands like a flip that stays, and no pose reaches the vehicle until
    the drone is down (F13)."""
    d = reach(Mode.HOVER)
    t0, _ = jump(d, (0.07, 0.0, 0.0), frames=400)
    d.run(t0)
    assert not d.core.pose_for_vehicle and d.core.fusion.get("drone").pending_jump_m == pytest.approx(0.07)
    d.run(t0 + 0.2)
    assert first(d, Mode.LANDING) == "tracking: mocap of the drone jumped 0.07 m and stayed there 10 frames: landing"
    assert d.core.drone_fused and not d.core.pose_for_vehicle  # fused for the core, not sent
    d.run(t0 + 3.9)
    assert d.mode is Mode.IDLE and d.core.pose_for_vehicle  # on the ground: sent again


def test_the_gate_passes_motion_the_drone_can_fly_even_when_frames_bunch() -> None:
    gate = JumpGate(0.5, 10, speed_mps=3.0, noise_m=0.02, frame_period_s=0.01)
    def reach_m(dt_s: float) -> float:  # by arrival: no frame numbers
        return gate.reach_m(dt_s, None, 0.0, None)
    assert reach_m(0.0) == pytest.approx(0.05) and reach_m(0.01) == pytest.approx(0.05)
    assert reach_m(0.1) == pytest.approx(0.32) and reach_m(1.0) == 0.5
    moving = BodyTracker(max_gap_s=0.25, jump_gate=gate)
    for k in range(100):  # 2.5 m/s, 2.5 cm a frame; every third pair read together after a stall
        t_s = k * 0.01 + (0.009 if k % 3 == 2 else 0.0)
        assert moving.update(t_s, Pose((0.025 * k, 0.0, 1.0)))
    assert moving.stats.jumped == 0
    assert not moving.update(1.0, Pose((0.025 * 99 + 0.06, 0.0, 1.0)))  # 6 cm in 10 ms: a jump


def test_the_gate_times_a_step_by_frame_numbers_not_by_a_stalled_reader() -> None:
    """The next frame read 60 ms late (a loop stall): by its arrival stamp the drone had time to
    fly 10 cm; by its frame number (one frame on) it had 10 ms. Frame numbers decide."""
    gate = JumpGate(0.5, 10, speed_mps=3.0, noise_m=0.02, frame_period_s=0.01)
    numbered, stamped = (BodyTracker(max_gap_s=0.25, jump_gate=gate) for _ in range(2))
    assert numbered.update(0.0, Pose((0.0, 0.0, 1.0)), frame_number=7)
    assert not numbered.update(0.06, Pose((0.1, 0.0, 1.0)), frame_number=8)
    assert numbered.update(0.07, Pose((0.01, 0.0, 1.0)), frame_number=10)  # 3 frames on: 1 cm
    assert stamped.update(0.0, Pose((0.0, 0.0, 1.0)))
    assert stamped.update(0.06, Pose((0.1, 0.0, 1.0)))  # without numbers, arrival is all there is


def test_a_glitch_back_to_the_track_ends_the_jump_and_a_continued_track_counts() -> None:
    gate = JumpGate(0.5, 10, speed_mps=3.0, noise_m=0.02, frame_period_s=0.01)
    tracker = BodyTracker(max_gap_s=0.25, jump_gate=gate)
    assert tracker.update(0.0, Pose((0.0, 0.0, 1.0)))
    assert not tracker.update(0.01, Pose((0.1, 0.0, 1.0)))  # the hand, 10 cm away
    assert tracker.update(0.02, Pose((0.0, 0.0, 1.0)))  # back on the drone: over
    for k in range(1, 10):  # the hand again, moving at 1 m/s: its own track, held back
        assert not tracker.update(0.02 + 0.01 * k, Pose((0.1 + 0.01 * k, 0.0, 1.0)))
    assert tracker.update(0.12, Pose((0.2, 0.0, 1.0)))  # the 10th frame of it: accepted
    assert tracker.relocated_m == pytest.approx(0.11) and tracker.stats.relocated == 1


# ----- F14: a take-off mocap does not see -----


def staying_at(d: Driver, where_m: Vec3, from_s: float = 0.0) -> None:
    """Mocap of the `drone` body stays at ``where_m`` from ``from_s``, whatever the vehicle does
    (another body under the drone's name, or a vehicle that does not climb)."""
    d.pull = lambda t: sub(where_m, d.drone.position(t)) if t >= from_s else ZERO


def test_a_take_off_the_drone_body_does_not_rise_with_is_an_estop() -> None:
    """The hand under the drone's name, 0.35 m below p_des: a vehicle fusing it climbs on and
    on. Mocap sees the body stay: e-stop when the core ends the take-off anyway (2 + 1 s)."""
    d = Driver(start_m=(0.3, -0.2, 0.65)).run(0.1)
    staying_at(d, (0.3, -0.2, 0.65))
    assert d.request(TakeOffRequest()) is None
    t0 = d.t_s
    d.run(t0 + 2.9)
    assert d.mode is Mode.TAKEOFF
    d.run(t0 + 3.5)
    assert d.mode is Mode.ESTOP and first(d, Mode.ESTOP) == (
        "e-stop: take-off not seen by mocap: the drone body rose 0.00 m of 0.35 m in 3.0 s "
        "(body names swapped? the vehicle did not climb?)")
    assert len(d.sent(EmergencyStop)) == 1


def test_a_take_off_that_starts_late_or_from_near_p_des_is_not_stopped() -> None:
    late = Driver().run(0.1)
    assert late.request(TakeOffRequest()) is None
    t0 = late.t_s  # the vehicle starts 1.5 s late (PX4: 1.2 s of set-points before OFFBOARD)
    late.pull = lambda t: sub(late.drone.position(max(t - 1.5, t0)), late.drone.position(t))
    late.run_until_mode(Mode.HOVER, 5.0)
    assert Mode.ESTOP not in late.modes()
    near = Driver(start_m=(0.0, 0.0, 0.97)).run(0.1)  # a take-off from 3 cm below p_des
    assert near.request(TakeOffRequest()) is None
    near.run_until_mode(Mode.HOVER, 5.0)
    assert Mode.ESTOP not in near.modes()


# ----- F1: names swapped -----


def test_take_off_is_refused_when_mocap_and_the_vehicle_disagree() -> None:
    d = Driver()
    with_telemetry(d, 0.3, lambda t, p: Telemetry(t, (p[0] + 0.4, p[1] - 0.2, p[2] + 0.9)))
    refusal = d.request(TakeOffRequest())
    assert refusal is not None and refusal.startswith("takeoff refused: mocap of the drone is 1.00 m")
    assert "body names swapped?" in refusal
    with_telemetry(d, 0.4, lambda t, p: Telemetry(t, (p[0] + 0.02, p[1], p[2])))
    assert d.request(TakeOffRequest()) is None
    assert d.core.snapshot.health.pose_mismatch_m is not None


def test_a_disagreement_in_flight_lands_after_its_dwell_only() -> None:
    d = reach(Mode.HOVER)
    t0 = d.t_s
    off: Callable[[float, Vec3], Telemetry] = lambda t, p: Telemetry(t, (p[0] + 0.5, p[1], p[2]))
    with_telemetry(d, t0 + 0.2, off)  # shorter than the 0.3 s dwell
    with_telemetry(d, t0 + 0.5, lambda t, p: Telemetry(t, p))
    assert d.mode is Mode.HOVER
    with_telemetry(d, t0 + 1.0, off)
    assert d.mode is Mode.LANDING
    reason = first(d, Mode.LANDING)
    assert reason.startswith("tracking: mocap of the drone is 0.50 m from the vehicle's own position")


# ----- F4: fence -----

WALL_HOVER: Vec3 = (1.9, 0.0, 1.0)  # 0.4 m inside the +x geofence wall (x = 2.3)


def near_the_wall() -> Driver:
    return Driver(config(slingshot={"hover_m": WALL_HOVER}), start_m=(1.9, 0.0, 0.02)).take_off()


def test_a_throw_toward_the_wall_is_planned_inside_the_plan_fence_and_says_so() -> None:
    d = near_the_wall()
    d.pull = pull_and_release((-0.03, 0.0, -0.012), d.t_s)  # thrown toward +x: the wall
    d.run_until_mode(Mode.PROJECTILE, 5.0)
    reason = first(d, Mode.PROJECTILE)
    assert "clipped 0.05 m inside the geofence, which the throw leaves at (2.2" in reason
    plan = d.sent(FlyTrajectory)[-1].plan
    assert sample(plan, 400)[:, 0].max() <= 2.25 + 1e-4


PUSH_MPS = 1.5  # with a plan's ≤ 1 m/s on top, motion the jump gate (3 m/s) lets through


def push_to(d: Driver, x_m: float, from_s: float) -> float:
    """Mocap (and the follower's true position) pushed on from where the last push left it,
    at ``PUSH_MPS``, to hold the drone at ``x_m``: when it gets there."""
    before = d.pull
    push_s = max(abs(x_m - d.drone_position(from_s)[0]) / PUSH_MPS, 0.01)

    def pull(t: float) -> Vec3:
        f = min(max((t - from_s) / push_s, 0.0), 1.0)
        return ((1.0 - f) * before(t)[0] + f * (x_m - d.drone.position(t)[0]), 0.0, 0.0)
    d.pull = pull
    return from_s + push_s


def test_measured_beyond_the_fence_while_flying_a_plan_lands() -> None:
    d = near_the_wall()
    d.pull = pull_and_release((-0.03, 0.0, -0.012), d.t_s)
    d.run_until_mode(Mode.PROJECTILE, 5.0)
    d.run(push_to(d, 2.36, d.t_s + 0.01) + 0.04)
    assert d.mode is Mode.LANDING
    reason = first(d, Mode.LANDING)  # at the first sample past 0.05 m, pushed on at 1.5 m/s
    assert reason.startswith("fence: drone 0.0") and reason.endswith(
        " m outside the geofence (> 0.05 m) flying a plan: landing"), reason
    assert float(reason.split()[2]) <= 0.06


def test_beyond_the_fence_at_p_des_lands_after_its_dwell_and_far_beyond_e_stops() -> None:
    d = near_the_wall()
    t0 = d.t_s
    there_s = push_to(d, 2.37, t0)
    d.run(t0 + 0.9)
    assert Mode.LANDING not in d.modes()  # held out by a pull: SLINGSHOT, still at p_des
    assert d.snapshots[-1].health.fence_excess_m == pytest.approx(0.07)
    d.run(there_s + 1.05)
    assert d.mode is Mode.LANDING and first(d, Mode.LANDING).startswith(
        "fence: drone 0.07 m outside the geofence (> 0.05 m) for 1.0")
    d.run(push_to(d, 2.46, d.t_s) + 0.04)
    assert d.mode is Mode.ESTOP
    assert d.sent(EmergencyStop) == [EmergencyStop("e-stop: drone 0.16 m outside the geofence (> 0.15 m)")]


def test_take_off_outside_the_fence_walls_is_refused() -> None:
    d = Driver(start_m=(2.4, 0.0, 0.02)).run(0.1)
    assert d.request(TakeOffRequest()) == (
        "takeoff refused: drone 0.10 m outside the geofence (> 0.05 m)")


def test_the_plan_fence_keeps_the_floor_and_the_wall_excess_ignores_it() -> None:
    fence = geofence(ArenaConfig())
    box = plan_fence(fence, 0.05)
    assert box.min_m == pytest.approx((-2.25, -2.25, 0.08)) and box.max_m == pytest.approx((2.25, 2.25, 4.75))
    assert wall_excess_m((0.0, 0.0, 0.0), fence) == 0.0  # on the floor, below the fence floor
    assert wall_excess_m((2.4, 0.0, 1.0), fence) == pytest.approx(0.1)
    assert wall_excess_m((0.0, 0.0, 4.9), fence) == pytest.approx(0.1)
    squeezed = plan_fence(fence, 5.0)
    assert squeezed.min_m[0] == squeezed.max_m[0] == pytest.approx(0.0)  # collapsed, not inverted


# ----- F7: backward clock -----


def test_a_clock_stuck_behind_holds_a_flight_then_lands() -> None:
    d = reach(Mode.PROJECTILE)
    last_s = d.core.snapshot.t_s
    for j in range(1, 40):  # the clock jumped 10 s back; the inputs it stamps are old too
        d.core.tick(last_s - 10.0 + j / 30)
        d.collect(last_s)
    modes = [tr.to_mode for tr in d.log[-2:]]
    assert modes == [Mode.HOVER, Mode.LANDING]
    assert d.log[-2].reason == "clock stale: 0.27 s of backwards/NaN ticks: holding"
    assert d.log[-1].reason.startswith("clock stale: 1.03 s") and d.log[-1].reason.endswith("landing")
    assert isinstance(d.commands[-2][1], HoverAt) and d.core.counters.bad_ticks == 39
