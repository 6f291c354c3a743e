"""F14 on the whole MAVLink stack with PX4's take-off, at 1× the wall clock (PX4's warm-up is).

PX4 wants > 1 s of set-points before OFFBOARD, so its climb starts more than 1.2 s after the
core commands the take-off: the core's check that mocap sees the `drone` body rise must not
stop it. With the names swapped from the start and an EKF that fuses the vision pose it is
sent (``sim.fuse_extpos``), the vehicle climbs on the hand's pose: that take-off is stopped.
"""

from __future__ import annotations

from slingdrone_server.core.snapshot import Mode
from tests.integration.test_hw_mavlink_scenario import commands_long, is_force_disarm, mavlink_stack
from tests.peers.hw_stack import estop_of_a_swapped_take_off


async def test_a_px4_take_off_that_climbs_after_its_offboard_warm_up_is_not_stopped() -> None:
    async with mavlink_stack(1.0, autopilot="px4") as stack:
        hover = await stack.watch.reach(Mode.HOVER)
        await stack.watch.tick_at(hover.transition.t_s + 1.0)
    reasons = stack.watch.reasons()
    assert stack.watch.modes() == ["TAKEOFF", "HOVER"], reasons
    takeoff = stack.watch.marks[0]
    assert hover.transition.t_s - takeoff.transition.t_s > 2.0, reasons  # later than the ramp alone
    assert hover.drone_m[2] > 0.5 * stack.sim.config.slingshot.hover_m[2]


async def test_names_swapped_before_a_px4_take_off_on_a_fusing_ekf_are_an_estop() -> None:
    async with mavlink_stack(1.0, autopilot="px4", **{"sim.fuse_extpos": True}) as stack:
        _, top_m = await estop_of_a_swapped_take_off(stack)
        await stack.peer.wait_until(lambda: any(map(is_force_disarm, commands_long(stack.peer.received))))
    assert top_m > 0.3, top_m  # the vehicle had climbed on the hand's pose
