"""Behaviour through the public API: take-off, aiming, throw, grab mission, landing."""

from __future__ import annotations

import math

import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.flightplan.plans import plan_trajectory, sample
from slingdrone_server.core.geometry import Pose, norm, quat_from_euler_xyz, sub
from slingdrone_server.core.requests import LandRequest, TakeOffRequest
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.trajectory_types import EndKind
from slingdrone_server.core.vehicle import FlyTrajectory, Grip, HoverAt, Land, Stop, TakeOff
from tests.unit.slingshot_driver import (
    CAUGHT_D,
    THROW_D,
    ZERO,
    Driver,
    config,
    mission_driver,
    pull_and_release,
    ramp,
    reach,
)

P_DES = (0.0, 0.0, 1.0)


def noisy_pull(norm_m: float, noise_m: float, t0: float):
    """|D| = norm_m ± noise_m along x: a pull sitting at one distance, wandering at 0.5 Hz.

    (A fast wobble of several mm is indistinguishable from a release at the paper's soft
    gains — the leash low-passes a real hand's tremor to well under a millimetre.)
    """
    return lambda t: (norm_m + noise_m * math.sin(2 * math.pi * 0.5 * (t - t0)), 0.0, 0.0)


# ----- take-off -----


def test_takeoff_needs_fresh_mocap_of_the_drone() -> None:
    d = Driver()
    reason = d.request(TakeOffRequest())
    assert reason == "takeoff refused: mocap of the drone: never received"
    d.run(0.05)
    d.mocap_ok = lambda _t: False
    d.run(0.5)
    assert d.request(TakeOffRequest()).startswith("takeoff refused: mocap of the drone stale:")
    assert d.mode is Mode.IDLE and d.commands == []
    assert d.core.counters.refused == 2


def test_takeoff_refused_when_tilted() -> None:
    d = Driver()
    d.orientation = lambda _t: quat_from_euler_xyz(1.3, 0.0, 0.0)
    d.run(0.1)
    assert d.mode is Mode.IDLE  # a tilted drone on the bench is not an e-stop
    assert d.request(TakeOffRequest()).startswith("takeoff refused: tilt 1.30 rad")


def test_takeoff_reaches_p_des_and_hovers() -> None:
    d = Driver().take_off()
    assert [c for _, c in d.commands] == [TakeOff(1.0, 2.0), HoverAt(P_DES)]
    assert d.log[0].reason == "takeoff: requested by operator"
    assert d.log[1].reason.startswith("takeoff: at p_des (0.0")
    assert d.request(TakeOffRequest()) == "can't handle TakeOffRequested in mode HOVER"


def test_takeoff_timeout_still_hovers_but_does_not_aim_until_settled() -> None:
    d = Driver()
    d.pull = lambda t: ramp((0.3, 0.0, 0.0), ZERO, 4.9, 0.3, t)  # 0.3 m off until t = 4.9, back at 1 m/s
    d.run(0.05)
    d.request(TakeOffRequest())
    d.run_until_mode(Mode.HOVER, 5.0)
    assert d.log[-1].reason == "takeoff: timeout after 3.0 s, 0.30 m from p_des"
    d.run(4.9)
    assert d.mode is Mode.HOVER  # |D| = 0.3 m, but it never settled at p_des: no aim
    d.run(6.5)  # back, and past the settle's 1 s hold-off
    t0 = d.t_s
    d.pull = pull_and_release(CAUGHT_D, t0, hold_s=5.0)
    d.run(t0 + 0.5)
    assert d.mode is Mode.SLINGSHOT


# ----- hover ⇄ slingshot -----


def test_hysteresis_no_flicker_at_the_deadband() -> None:
    d = Driver().take_off()
    t0 = d.t_s
    d.pull = noisy_pull(0.020, 0.004, t0)
    d.run(t0 + 2.0)
    assert d.mode is Mode.HOVER and d.modes() == [Mode.TAKEOFF, Mode.HOVER]
    d.pull = lambda t: (0.040, 0.0, 0.0)
    d.run(t0 + 2.5)
    assert d.mode is Mode.SLINGSHOT
    assert d.log[-1].reason == "pull: |D|=0.040 m > δd+h=0.025 m"
    slow_mps = 0.5 * SlingDroneConfig().slingshot.release_speed_mps
    in_s = 0.020 / slow_mps
    d.pull = lambda t: (0.040 - slow_mps * (t - t0 - 2.5), 0.0, 0.0)  # slowly in to 20 mm
    d.run(t0 + 2.5 + in_s)
    d.pull = noisy_pull(0.020, 0.004, t0 + 2.5 + in_s)  # continues from where the move ended
    t1 = t0 + 4.5 + in_s
    d.run(t1)
    assert d.mode is Mode.SLINGSHOT and len(d.log) == 3  # stays aiming, no flicker
    assert d.sent(HoverAt)[-1] == HoverAt(P_DES, reset_integral=True)
    assert d.sent(HoverAt).count(HoverAt(P_DES, reset_integral=True)) == 1  # once on entry
    start = d.pull(t1)
    d.pull = lambda t: (start[0] + (0.010 - start[0]) * min(1.0, t - t1), 0.0, 0.0)
    d.run(t1 + 1.1)
    assert d.modes()[-1] is Mode.HOVER
    assert d.log[-1].reason.startswith("pull ended: |D|=0.01")
    assert d.log[-1].reason.endswith(" m < δd−h=0.015 m")
    assert d.log[-1].t_s > t1
    assert d.sent(HoverAt)[-1] == HoverAt(P_DES)  # integral terms back on


def test_slingshot_shows_a_live_trajectory_and_pull_force() -> None:
    d = Driver().take_off()
    t0 = d.t_s
    pull = (0.05, -0.02, -0.03)
    d.pull = lambda t: ramp(ZERO, pull, t0, 0.1, t)  # pulled out in 0.1 s, then held
    d.run(t0 + 0.3)
    snap = d.snapshots[-1]
    assert snap.mode is Mode.SLINGSHOT and not snap.trajectory_frozen
    assert snap.trajectory.start_m == P_DES
    assert snap.trajectory.v0_mps == pytest.approx((-4.75, 1.9, 2.85))
    assert snap.target_m == snap.trajectory.end_m
    assert snap.displacement_m == pytest.approx(pull)
    assert snap.pull_force_n == pytest.approx(math.hypot(0.4 * 0.05, 0.4 * 0.02, 1.25 * 0.03))


# ----- the throw -----


def test_floor_throw_flies_the_frozen_trajectory_and_returns() -> None:
    d = Driver().take_off()
    d.pull = pull_and_release(THROW_D, d.t_s)
    d.run_until_mode(Mode.PROJECTILE, 3.0)
    frozen = d.snapshots[-1].trajectory
    assert d.snapshots[-1].trajectory_frozen
    assert d.log[-1].reason.startswith("launch: |D|=0.0")
    fly = d.sent(FlyTrajectory)[-1]
    cfg = d.cfg
    assert fly.plan == plan_trajectory(frozen, cfg.drone.max_speed_mps, cfg.drone.max_accel_mps2,
                                       d.core.fence, None)
    d.run_until_mode(Mode.RETURN, 10.0)
    assert d.log[-1].reason == "projectile: flight over, no object to pick: returning"
    d.run_until_mode(Mode.HOVER, 10.0)
    assert d.log[-1].reason.startswith("return: at p_des (")
    assert d.log[-1].reason.endswith("nothing held")
    assert d.modes() == [Mode.TAKEOFF, Mode.HOVER, Mode.SLINGSHOT, Mode.RELEASED,
                         Mode.PROJECTILE, Mode.RETURN, Mode.HOVER]
    assert d.sent(Grip) == []


def test_grab_mission_search_pick_return_deliver() -> None:
    d = mission_driver()
    d.pull = pull_and_release(THROW_D, d.t_s)
    d.run_until_mode(Mode.PROJECTILE, 3.0)
    frozen = d.snapshots[-1].trajectory
    assert frozen.end is EndKind.OBJECT and frozen.hit_object == "cube"
    assert d.snapshots[-1].target_object == "cube"
    cube_z = 0.05
    plan = d.sent(FlyTrajectory)[-1].plan
    cfg = d.cfg
    assert plan == plan_trajectory(frozen, cfg.drone.max_speed_mps, cfg.drone.max_accel_mps2,
                                   d.core.fence, cube_z + cfg.grab.pick_height_m)
    cube_m = d.scene.objects["cube"]
    d.run_until_mode(Mode.SEARCH, 10.0)
    assert d.log[-1].reason == "projectile: flight over, searching for cube"
    grip, search = (c for _, c in d.commands[-2:])
    assert grip == Grip(closed=True) and isinstance(search, FlyTrajectory)
    first_dip = min(sample(search.plan, 4000).tolist(), key=lambda p: p[2])
    pick_m = (cube_m[0], cube_m[1], cube_z + cfg.grab.pick_height_m)
    assert first_dip == pytest.approx(pick_m, abs=1e-3)  # onto the tracked cube, not the end
    assert norm(sub(frozen.end_m, cube_m)) > 0.02  # which lies on its bounding sphere
    d.run_until_mode(Mode.RETURN, 5.0)
    assert d.log[-1].reason == "search: picked cube, returning"
    d.run_until_mode(Mode.DELIVER, 10.0)
    assert d.log[-1].reason.endswith("delivering cube")
    d.run(d.t_s + 0.5)
    assert d.mode is Mode.DELIVER and d.snapshots[-1].holding == "cube"
    assert d.sent(HoverAt)[-1] == HoverAt(P_DES)
    d.scene.grip(False)  # a person takes the cube
    d.scene.objects["cube"] = (0.5, 0.5, 1.0)
    d.run_until_mode(Mode.HOVER, 1.0)
    assert d.log[-1].reason == "deliver: object taken off the gripper"
    assert d.sent(Grip)[-1] == Grip(closed=False)
    assert d.snapshots[-1].holding is None


def test_holding_is_tracked_through_the_mission() -> None:
    d = mission_driver()
    d.pull = pull_and_release(THROW_D, d.t_s)
    d.run_until_mode(Mode.DELIVER, 20.0)
    carrying = [s for s in d.snapshots if s.mode in (Mode.RETURN, Mode.DELIVER)]
    assert carrying and all(s.holding == "cube" for s in carrying)
    assert all(s.holding is None for s in d.snapshots if s.mode in (Mode.PROJECTILE, Mode.HOVER))


def test_search_that_picks_nothing_returns_empty() -> None:
    d = reach(Mode.SEARCH)
    d.scene.objects["cube"] = (2.0, 2.0, 0.05)  # kicked away before the magnet got there
    d.run_until_mode(Mode.RETURN, 15.0)
    assert d.log[-1].reason.startswith("search: nothing picked (cube never within 0.030 m")
    assert d.sent(Grip)[-1] == Grip(closed=False)
    d.run_until_mode(Mode.HOVER, 10.0)
    assert d.log[-1].reason.endswith("nothing held")


def test_object_dropped_on_the_way_back_means_hover_not_deliver() -> None:
    d = reach(Mode.RETURN)
    assert d.core.snapshot.holding == "cube" or d.run(d.t_s + 0.1).snapshots[-1].holding == "cube"
    d.scene.grip(False)
    d.scene.objects["cube"] = (-1.0, 0.0, 0.05)
    d.run_until_mode(Mode.HOVER, 10.0)
    assert d.log[-1].reason.endswith("nothing held")
    assert d.sent(Grip)[-1] == Grip(closed=False)


def test_release_timeout_goes_back_to_hover() -> None:
    d = reach(Mode.RELEASED)
    assert d.snapshots[-1].trajectory_frozen
    t_rel = d.log[-1].t_s
    d.run_until_mode(Mode.HOVER, 2.0)
    assert d.log[-1].t_s == pytest.approx(t_rel + 1.0, abs=0.04)
    assert d.log[-1].reason.startswith("release timeout: |D| stayed ≥ δd=0.020 m for 1.0 s")
    assert d.sent(FlyTrajectory) == []


def test_no_trajectory_means_no_launch() -> None:
    d = Driver(config(slingshot={"gain_k": 0.0})).take_off()  # ballistics refuses k = 0
    d.pull = pull_and_release(THROW_D, d.t_s)
    d.run_until_mode(Mode.RELEASED, 3.0)
    assert d.snapshots[-1].trajectory is None and d.core.counters.predict_errors > 0
    d.run_until_mode(Mode.HOVER, 1.0)
    assert d.log[-1].reason.endswith("but no trajectory to fly")
    assert d.sent(FlyTrajectory) == []


# ----- landing -----


FLYING = [Mode.TAKEOFF, Mode.HOVER, Mode.SLINGSHOT, Mode.RELEASED, Mode.PROJECTILE,
          Mode.SEARCH, Mode.RETURN, Mode.DELIVER]


@pytest.mark.parametrize("mode", FLYING)
def test_land_from_every_flying_mode(mode: Mode) -> None:
    d = reach(mode)
    assert d.request(LandRequest()) is None
    assert d.mode is Mode.LANDING
    assert d.log[-1].reason == "land: requested by operator"
    assert d.commands[-1][1] == Land(2.0)
    d.pull = lambda t: (0.0, 0.0, 0.0)
    d.run_until_mode(Mode.IDLE, 4.0)
    assert d.log[-1].reason.startswith("landed: z=")
    assert Stop() in d.sent(Stop) and isinstance(d.commands[-1][1], (Stop, Grip))


@pytest.mark.parametrize("mode", [Mode.IDLE, Mode.LANDING, Mode.ESTOP])
def test_land_refused_when_not_flying(mode: Mode) -> None:
    d = reach(mode)
    assert d.request(LandRequest()) == f"can't handle LandRequested in mode {mode.value}"


def test_landing_ends_after_its_duration_even_without_reaching_the_floor() -> None:
    d = Driver().take_off()
    d.request(LandRequest())
    t0 = d.t_s
    d.pull = lambda t: (0.0, 0.0, 0.5)  # mocap says it is still up
    d.run_until_mode(Mode.IDLE, 4.0)
    assert d.log[-1].reason == "landed: 3.0 s passed"
    assert d.log[-1].t_s == pytest.approx(t0 + 3.0, abs=0.04)


def test_drone_position_and_velocity_in_the_snapshot() -> None:
    d = Driver().take_off()
    snap = d.snapshots[-1]
    assert snap.drone == Pose(P_DES) and norm(sub(snap.drone.position_m, snap.hover_m)) == 0.0
    assert snap.drone_velocity_mps == (0.0, 0.0, 0.0)
    assert snap.health.mocap_ok and snap.health.mocap_rate_hz == pytest.approx(100.0, rel=0.05)


def test_the_first_aiming_snapshot_already_has_a_trajectory() -> None:
    d = Driver().take_off()
    t0 = d.t_s
    d.pull = lambda t: ramp(ZERO, (0.05, 0.0, -0.02), t0, 0.1, t)
    d.run_until_mode(Mode.SLINGSHOT, 1.0)
    assert d.snapshots[-1].mode is Mode.SLINGSHOT and d.snapshots[-1].trajectory is not None
