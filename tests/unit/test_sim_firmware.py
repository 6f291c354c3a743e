"""SimFirmware executes DroneCommands like the Crazyflie high-level commander."""

from __future__ import annotations

import math

import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.flightplan.plans import evaluate, plan_goto
from slingdrone_server.core.geometry import Box, Pose, norm, sub
from slingdrone_server.core.vehicle import (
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
from slingdrone_server.errors import CommandRejected
from slingdrone_server.sim.loop import SimWorld
from slingdrone_server.sim.users import InteractiveUser

CONFIG = SlingDroneConfig()
FENCE = Box("fence", (-2.3, -2.3, 0.08), (2.3, 2.3, 4.8))


def new_sim() -> SimWorld:
    return SimWorld(CONFIG, InteractiveUser())


def flying(height_m: float = 1.0) -> SimWorld:
    sim = new_sim()
    sim.firmware.apply(0.0, TakeOff(height_m, 2.0))
    sim.step_to(4.0)
    return sim


def test_starts_on_the_floor_with_motors_off() -> None:
    sim = new_sim()
    sim.step_to(1.0)
    assert not sim.world.motors_on
    assert sim.world.drone_position_m[2] == 0.0


def test_takeoff_climbs_smoothly_to_the_height() -> None:
    sim = new_sim()
    sim.firmware.apply(0.0, TakeOff(1.2, 2.0))
    heights = []
    for i in range(1, 301):
        sim.step_to(i * 0.01)
        heights.append(sim.world.drone_position_m[2])
    assert heights[50] < 0.6  # halfway in time, not there yet: it is a climb, not a jump
    assert all(b >= a - 0.002 for a, b in zip(heights, heights[1:]))  # no bouncing
    assert heights[-1] == pytest.approx(1.2, abs=0.02)
    assert sim.world.motors_on


def test_land_descends_then_cuts_the_motors() -> None:
    sim = flying()
    sim.firmware.apply(4.0, Land(2.0))
    sim.step_to(5.0)
    assert 0.1 < sim.world.drone_position_m[2] < 0.9
    assert sim.world.motors_on
    sim.step_to(7.0)
    assert not sim.world.motors_on
    assert sim.world.drone_position_m[2] == 0.0


def test_goto_reaches_the_point_in_its_duration() -> None:
    sim = flying()
    sim.firmware.apply(4.0, GoTo((0.8, -0.5, 1.4), 3.0))
    sim.step_to(5.5)
    mid = sim.world.drone_position_m
    assert 0.1 < mid[0] < 0.7
    sim.step_to(9.0)
    assert norm(sub(sim.world.drone_position_m, (0.8, -0.5, 1.4))) < 0.02


def test_hover_at_holds_a_new_point() -> None:
    sim = flying()
    sim.firmware.apply(4.0, HoverAt((0.3, 0.2, 1.0)))
    sim.step_to(12.0)
    assert norm(sub(sim.world.drone_position_m, (0.3, 0.2, 1.0))) < 0.01


def test_fly_trajectory_follows_the_plan() -> None:
    sim = flying()
    start = sim.world.drone_position_m
    plan = plan_goto(start, (1.5, 1.0, 0.6), 1.0, 2.0, FENCE)
    sim.firmware.apply(4.0, FlyTrajectory(plan))
    worst_m = 0.0
    steps = math.ceil(plan.duration_s / 0.01)
    for i in range(1, steps + 1):
        sim.step_to(4.0 + i * 0.01)
        wanted, _, _ = evaluate(plan, min(i * 0.01, plan.duration_s))
        worst_m = max(worst_m, norm(sub(sim.world.drone_position_m, wanted)))
    assert worst_m < 0.03  # feed-forward: without it a 1 m/s flight would lag ~0.5 m
    sim.step_to(4.0 + plan.duration_s + 2.0)
    assert norm(sub(sim.world.drone_position_m, (1.5, 1.0, 0.6))) < 0.01


def test_time_scale_slows_the_flight() -> None:
    sim = flying()
    plan = plan_goto(sim.world.drone_position_m, (1.0, 0.0, 1.0), 1.0, 2.0, FENCE)
    sim.firmware.apply(4.0, FlyTrajectory(plan, time_scale=2.0))
    sim.step_to(4.0 + plan.duration_s)
    assert 0.3 < sim.world.drone_position_m[0] < 0.7  # only about halfway
    sim.step_to(4.0 + 2.0 * plan.duration_s + 2.0)
    assert sim.world.drone_position_m[0] == pytest.approx(1.0, abs=0.01)


def test_emergency_stop_is_latched_until_a_new_takeoff() -> None:
    sim = flying()
    sim.firmware.apply(4.0, EmergencyStop("test"))
    assert sim.firmware.estop_latched
    sim.step_to(6.0)
    assert not sim.world.motors_on
    assert sim.world.drone_position_m[2] == 0.0
    for cmd in (HoverAt((0.0, 0.0, 1.0)), GoTo((0.0, 0.0, 1.0), 1.0), Land(1.0)):
        with pytest.raises(CommandRejected):
            sim.firmware.apply(6.0, cmd)
    sim.step_to(7.0)
    assert not sim.world.motors_on
    sim.firmware.apply(7.0, TakeOff(1.0, 2.0))
    assert not sim.firmware.estop_latched
    sim.step_to(10.0)
    assert sim.world.drone_position_m[2] == pytest.approx(1.0, abs=0.02)


def test_stop_cuts_the_motors_without_latching() -> None:
    sim = flying(0.2)
    sim.firmware.apply(4.0, Stop())
    sim.step_to(5.0)
    assert not sim.world.motors_on
    sim.firmware.apply(5.0, HoverAt((0.0, 0.0, 0.5)))
    sim.step_to(9.0)
    assert sim.world.drone_position_m[2] == pytest.approx(0.5, abs=0.02)


def test_grip_and_external_pose() -> None:
    sim = flying()
    sim.firmware.apply(4.0, Grip(True))
    sim.firmware.apply(4.0, ExternalPose(4.0, Pose((9.0, 9.0, 9.0))))  # accepted, ignored
    sim.step_to(4.1)
    assert sim.world.grip_closed
    assert sim.world.drone_position_m[2] == pytest.approx(1.0, abs=0.02)
    sim.firmware.apply(4.1, Grip(False))
    sim.step_to(4.2)
    assert not sim.world.grip_closed


@pytest.mark.parametrize(
    "cmd",
    [
        TakeOff(float("nan"), 2.0),
        TakeOff(1.0, 0.0),
        Land(-1.0),
        HoverAt((0.0, float("inf"), 1.0)),
        GoTo((0.0, 0.0, 1.0), 0.0),
        FlyTrajectory(FlightPlan((), (0.0, 0.0, 1.0))),
    ],
)
def test_bad_commands_are_rejected_and_change_nothing(cmd: object) -> None:
    sim = flying()
    with pytest.raises(CommandRejected):
        sim.firmware.apply(4.0, cmd)  # type: ignore[arg-type]
    sim.step_to(6.0)
    assert norm(sub(sim.world.drone_position_m, (0.0, 0.0, 1.0))) < 0.01


def test_bad_time_scale_is_rejected() -> None:
    sim = flying()
    plan = plan_goto(sim.world.drone_position_m, (1.0, 0.0, 1.0), 1.0, 2.0, FENCE)
    with pytest.raises(CommandRejected):
        sim.firmware.apply(4.0, FlyTrajectory(plan, time_scale=0.0))


def test_an_estimator_fusing_extpos_follows_the_pose_it_is_sent_and_steers_by_it() -> None:
    """sim.fuse_extpos: like a Crazyflie's Kalman filter, the estimate (telemetry) follows the
    poses it is sent; the controller flies the estimate to the set-point, so a pose of another
    body 0.3 m away drives the true drone away. Off, the poses are ignored."""
    from slingdrone_server.config import replace

    fused = SimWorld(replace(CONFIG, "sim.fuse_extpos", True), InteractiveUser())
    plain = flying()
    for sim in (fused, plain):
        if sim is fused:
            sim.firmware.apply(0.0, TakeOff(1.0, 2.0))
            sim.step_to(4.0)
        here = sim.world.drone_position_m
        other = Pose((here[0] + 0.3, here[1], here[2]))
        for k in range(10):
            sim.firmware.apply(sim.t_s, ExternalPose(sim.t_s, other))
            sim.step_to(4.0 + 0.01 * (k + 1))
    assert norm(sub(fused.telemetry_now().position_m, fused.world.drone_position_m)) > 0.29
    assert plain.telemetry_now().position_m == plain.world.drone_position_m
    fused.step_to(6.0)  # the controller brings the estimate back to the set-point...
    assert abs(fused.telemetry_now().position_m[0] - plain.world.drone_position_m[0]) < 0.05
    assert fused.world.drone_position_m[0] < plain.world.drone_position_m[0] - 0.25  # ...the drone away
