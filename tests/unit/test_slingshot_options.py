"""Pointing options: ball mode, placement mode, ground goal, linear pointing, SetOptionsRequest."""

from __future__ import annotations

import pytest

from slingdrone_server.core.aim import position_at
from slingdrone_server.core.requests import SetOptionsRequest
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.trajectory_types import EndKind
from slingdrone_server.core.vehicle import FlyTrajectory, HoverAt
from tests.unit.slingshot_driver import (
    CAUGHT_D,
    THROW_D,
    Driver,
    config,
    floor_point,
    pull_and_release,
    reach,
)

P_DES = (0.0, 0.0, 1.0)


def test_ball_mode_launches_a_virtual_ball_and_the_drone_stays() -> None:
    d = Driver().take_off()
    assert d.request(SetOptionsRequest(ball_mode=True)) is None
    d.pull = pull_and_release(THROW_D, d.t_s)
    d.run_until_mode(Mode.RELEASED, 3.0)
    frozen = d.snapshots[-1].trajectory
    d.run_until_mode(Mode.HOVER, 1.0)
    launch = d.log[-1]
    assert launch.from_mode is Mode.RELEASED and launch.reason.startswith("ball launched: |D|=")
    assert d.sent(FlyTrajectory) == []
    d.run(launch.t_s + 0.3)
    snap = d.snapshots[-1]
    assert snap.mode is Mode.HOVER and snap.ball_mode
    assert snap.trajectory is frozen and snap.trajectory_frozen
    assert snap.ball_m == pytest.approx(position_at(frozen, snap.t_s - launch.t_s))
    d.run(launch.t_s + frozen.flight_time_s + 0.1)
    assert d.snapshots[-1].ball_m is None and d.snapshots[-1].trajectory is None


def test_ball_mode_can_aim_again_while_the_ball_flies() -> None:
    d = Driver(config(slingshot={"ball_mode": True})).take_off()
    d.pull = pull_and_release(THROW_D, d.t_s)
    d.run_until_mode(Mode.RELEASED, 3.0).run_until_mode(Mode.HOVER, 1.0)
    d.run(d.t_s + 0.3)
    d.pull = pull_and_release(CAUGHT_D, d.t_s, hold_s=5.0)
    d.run_until_mode(Mode.SLINGSHOT, 1.0)
    d.run(d.t_s + 0.1)
    assert d.mode is Mode.SLINGSHOT and d.snapshots[-1].trajectory_frozen is False


def test_placement_mode_moves_the_hover_point() -> None:
    d = Driver(config(slingshot={"placement_mode": True})).take_off()
    pull = (0.06, 0.02, -0.03)
    d.pull = pull_and_release(pull, d.t_s, hold_s=0.6)
    d.run_until_mode(Mode.SLINGSHOT, 1.0)
    d.run(d.t_s + 0.4)
    aiming = d.snapshots[-1]
    assert aiming.trajectory is None  # placement shows where p_des would go, no throw
    assert aiming.target_m == pytest.approx((0.06, 0.02, 0.97))  # p_des + pull
    d.run_until_mode(Mode.HOVER, 2.0)
    placed = d.log[-1]
    assert placed.reason.startswith("placement: release: v=")
    assert placed.reason.endswith("p_des → (0.06, 0.02, 0.97)")
    new_p_des = d.core.p_des
    assert new_p_des == pytest.approx((0.06, 0.02, 0.97))
    assert d.sent(HoverAt)[-1] == HoverAt(new_p_des)
    assert d.sent(FlyTrajectory) == []
    d.pull = lambda _t: (0.0, 0.0, 0.0)
    d.run(d.t_s + 1.0)
    assert d.mode is Mode.HOVER and d.snapshots[-1].hover_m == new_p_des
    assert d.snapshots[-1].displacement_norm_m == pytest.approx(0.0)


def test_placement_is_clipped_to_the_geofence() -> None:
    d = Driver(config(slingshot={"placement_mode": True, "hover_m": (2.28, 0.0, 1.0)}),
               start_m=(2.28, 0.0, 0.02)).take_off()
    d.pull = pull_and_release((0.06, 0.0, -0.03), d.t_s)
    d.run_until_mode(Mode.SLINGSHOT, 1.0).run_until_mode(Mode.HOVER, 2.0)
    assert d.core.p_des == pytest.approx((2.3, 0.0, 0.97))
    assert "(geofence clipped x 2.340→2.300)" in d.log[-1].reason


def test_ground_goal_is_the_floor_intersection() -> None:
    d = Driver(config(slingshot={"ground_goal": True})).take_off()
    d.pull = pull_and_release(THROW_D, d.t_s, hold_s=5.0)
    d.run_until_mode(Mode.SLINGSHOT, 1.0).run(d.t_s + 0.3)
    snap = d.snapshots[-1]
    assert snap.trajectory.end is EndKind.FLOOR
    assert snap.ground_goal_m == snap.trajectory.end_m
    assert snap.ground_goal_m == pytest.approx(floor_point(d.cfg, THROW_D))


def test_no_ground_goal_when_disabled_or_not_on_the_floor() -> None:
    d = Driver().take_off()
    d.pull = pull_and_release(THROW_D, d.t_s, hold_s=5.0)
    d.run_until_mode(Mode.SLINGSHOT, 1.0).run(d.t_s + 0.3)
    assert d.snapshots[-1].ground_goal_m is None
    far = Driver(config(slingshot={"ground_goal": True})).take_off()
    far.pull = pull_and_release((0.15, 0.0, -0.05), far.t_s, hold_s=5.0)  # leaves the arena
    far.run_until_mode(Mode.SLINGSHOT, 1.0).run(far.t_s + 0.5)
    snap = far.snapshots[-1]
    assert snap.trajectory.end is EndKind.ARENA and snap.ground_goal_m is None


def test_linear_pointing_shows_the_straight_ray() -> None:
    d = Driver().take_off()
    assert d.request(SetOptionsRequest(pointing="linear")) is None
    d.pull = pull_and_release(THROW_D, d.t_s, hold_s=5.0)
    d.run_until_mode(Mode.SLINGSHOT, 1.0).run(d.t_s + 0.3)
    assert d.snapshots[-1].trajectory.model == "linear"


@pytest.mark.parametrize("mode", [Mode.IDLE, Mode.HOVER, Mode.SLINGSHOT])
def test_options_can_change_while_not_flying_a_throw(mode: Mode) -> None:
    d = reach(mode)
    assert d.request(SetOptionsRequest(placement_mode=True, ball_mode=True)) is None
    snap = d.core.tick(d.t_s + 0.01)
    assert snap.placement_mode and snap.ball_mode
    assert d.request(SetOptionsRequest(placement_mode=False)) is None  # None leaves the rest
    snap = d.core.tick(d.t_s + 0.02)
    assert not snap.placement_mode and snap.ball_mode


@pytest.mark.parametrize("mode", [Mode.TAKEOFF, Mode.RELEASED, Mode.PROJECTILE, Mode.SEARCH,
                                  Mode.RETURN, Mode.DELIVER, Mode.LANDING, Mode.ESTOP])
def test_options_refused_in_other_modes(mode: Mode) -> None:
    d = reach(mode)
    reason = d.request(SetOptionsRequest(ball_mode=True))
    assert reason == f"options can't change in mode {mode.value} (only IDLE, HOVER, SLINGSHOT)"


def test_unknown_pointing_is_refused() -> None:
    d = reach(Mode.HOVER)
    assert d.request(SetOptionsRequest(pointing="laser")) == (
        "pointing 'laser': choose one of slingshot, linear")
    assert d.request(SetOptionsRequest(ball_mode="yes")) == (  # type: ignore[arg-type]
        "placement_mode and ball_mode must be true, false or None")
    assert d.core.options.pointing == "slingshot" and not d.core.options.ball_mode
