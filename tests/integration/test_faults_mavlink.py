"""Faults injected into the demo scenario behind MAVLink, in the mode they hit.

The stack is test_hw_mavlink_scenario.py's (sim inside the MAVLink peer ↔ pymavlink ↔
MavlinkLink ↔ daemon) at ``SPEED`` × wall clock, so a fault deep in a flight is reached in
seconds. What scales: the sim world and the daemon's clock. What does not: the link's and the
peer's own timers (HEARTBEAT watchdog, ACK resends, the set-point stream's sampling), so a
plan streamed by the link takes ``SPEED`` × longer on the daemon's clock than the core's
flight timer; the modes are still reached in order. Each test asserts what docs/safety.md's
row promises on the messages the peer received and on the core's transitions (times on the
daemon's clock, never a wall deadline). ``@fault`` declares the rows (tests/unit/test_fault_matrix.py).
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import AsyncIterator, Callable

import pytest
from pymavlink.dialects.v20 import ardupilotmega as mav2

from slingdrone_server.core.geometry import Pose, norm, sub
from slingdrone_server.core.safety import geofence
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import EmergencyStop, ExternalPose, FlyTrajectory, GoTo, Grip, HoverAt, Land
from tests.integration.test_faults_sim import fault, one_frame_jump
from tests.integration.test_hw_mavlink_scenario import (
    HOLD_MASK, POSE, SETPOINT, after, commands_long, is_force_disarm, mavlink_stack, ned_of, within,
)
from tests.peers.hw_stack import (
    HwStack,
    entered_unspoilt,
    fly_to_deliver_in_a_draft,
    spoilt,
    swap_drone_and_hand,
    unspoilt_run,
)
from tests.peers.mavlink_peer import world
from tests.peers.scenario_watch import Mark

SPEED = 2.0
SETTLE_S = 0.1  # daemon seconds into the mode before the fault: not on its first tick
NAV_LAND = mav2.MAV_CMD_NAV_LAND
DEEP = (Mode.SLINGSHOT, Mode.SEARCH, Mode.RETURN)
HOLD_AT_P_DES = (Mode.SLINGSHOT,)  # aiming: held at p_des; flying: held where it is
JUMP_M = 0.6


async def in_mode(stack: HwStack, mode: Mode) -> float | None:
    """The daemon's time once the core is ``SETTLE_S`` into ``mode`` with nothing spoilt; None if spoilt."""
    hit = await entered_unspoilt(stack, mode)
    if hit is not None:
        await stack.watch.tick_at(hit.transition.t_s + SETTLE_S)
    if any(map(spoilt, stack.watch.marks)) or stack.daemon.last_snapshot.mode is not mode:
        return None
    return stack.master.now()


@contextlib.asynccontextmanager
async def stack_in(*modes: Mode, each: Callable[[HwStack], None] | None = None, **settings: object,
                   ) -> AsyncIterator[tuple[HwStack, float]]:
    """A running stack ``SETTLE_S`` into the last of ``modes`` (calling ``each`` in every one
    of them, in order), and that time: where the fault starts (a spoilt run starts afresh).
    ``settings``: more dotted config keys for the stack."""
    async def reach(stack: HwStack) -> float | None:
        fault_s = None
        for mode in modes:
            fault_s = await in_mode(stack, mode)
            if fault_s is None:
                return None
            if each is not None:
                each(stack)
        return fault_s

    async with unspoilt_run(lambda: mavlink_stack(SPEED, **settings), reach) as run:
        yield run


def marks_since(stack: HwStack, t_s: float) -> list[Mark]:
    return [m for m in stack.watch.marks if m.transition.t_s >= t_s]


def first_for(stack: HwStack, t_s: float, why: str) -> Mark:
    """The first transition from ``t_s`` on whose reason begins with ``why``."""
    return next(m for m in marks_since(stack, t_s) if m.transition.reason.startswith(why))


def assert_nothing_flown_since(stack: HwStack, t_s: float) -> None:
    assert [c for s, c in stack.sent if s >= t_s and isinstance(c, (FlyTrajectory, GoTo))] == []


def assert_held(stack: HwStack, hold: Mark, mode: Mode, until_s: float) -> None:
    """From the hold on (after at most two samples the stream had in flight), only
    position-only set-points at the hold: p_des when aiming, where mocap last saw it when flying."""
    assert hold.transition.reason.endswith("holding") and hold.snapshot.drone is not None
    at_m = hold.snapshot.hover_m if mode in HOLD_AT_P_DES else hold.snapshot.drone.position_m
    held = [m for m in after(stack, hold, SETPOINT) if m.t_s < until_s]
    first = next(i for i, m in enumerate(held) if m.fields["type_mask"] == HOLD_MASK)
    assert first <= 2 and all(m.fields["type_mask"] == HOLD_MASK for m in held[first:])
    assert all(world(ned_of(m)) == pytest.approx(at_m, abs=1e-5) for m in held[first:])
    hovers = [c for s, c in stack.sent if s >= hold.transition.t_s and isinstance(c, HoverAt)]
    assert hovers and hovers[0].position_m == pytest.approx(at_m, abs=1e-9)


def assert_one_nav_land(stack: HwStack, land: Mark) -> None:
    """One NAV_LAND after the landing transition, executed by the vehicle, no set-point after it."""
    nav_land = stack.peer.commands(NAV_LAND)
    assert len(nav_land) == 1 and nav_land[0] in after(stack, land)
    assert [m for m in after(stack, land, SETPOINT) if m.t_s > nav_land[0].t_s] == []
    assert [c for _, c in stack.vehicle.log.applied if isinstance(c, Land)]


# ----- stale inputs and a low battery: (hold, then) land -----

def _mocap_loss(stack: HwStack) -> None:
    stack.master.mocap_paused = True


def _telemetry_loss(stack: HwStack) -> None:
    stack.peer.telemetry_silent = True  # HEARTBEATs and ACKs go on: the link stays up


def _low_battery(stack: HwStack) -> None:
    """The voltage drops and the autopilot reports it at once: at 5 Hz (0.4 s on the daemon's
    clock at 2×) a short throw's PROJECTILE could end before the next SYS_STATUS."""
    stack.vehicle.battery_override_v = stack.sim.config.safety.battery_land_v - 0.1
    stack.peer.status_every = 1


async def held_then_landed(mode: Mode, inject: Callable[[HwStack], None], why: str, holds: bool) -> HwStack:
    async with stack_in(mode) as (stack, fault_s):
        inject(stack)
        land = await stack.watch.reach(Mode.LANDING, since=len(stack.watch.marks) - 1)
        await within(stack.peer.wait_until(lambda: stack.peer.commands(NAV_LAND)))
        await stack.watch.tick_at(land.transition.t_s + 0.5 * SPEED)  # the stream had time to go on
    first = first_for(stack, fault_s, why)
    assert first.transition.from_mode is mode, first.transition
    assert land.transition.t_s >= first.transition.t_s and land.transition.reason.startswith(why)
    assert land.transition.reason.endswith("landing")
    if holds:
        assert_held(stack, first, mode, stack.peer.commands(NAV_LAND)[0].t_s)
    else:
        assert first is land
    assert_one_nav_land(stack, land)
    assert_nothing_flown_since(stack, first.transition.t_s)
    assert stack.vehicle.log.rejected == [] and not stack.daemon.stats.link_lost
    return stack


@fault("mocap loss", "mavlink", "SLINGSHOT", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", DEEP, ids=lambda m: m.name)
async def test_mocap_loss_holds_then_lands_with_one_nav_land(mode: Mode) -> None:
    stack = await held_then_landed(mode, _mocap_loss, "mocap stale", holds=True)
    fault_s = first_for(stack, 0.0, "mocap stale").transition.t_s
    assert [m for m in stack.peer.messages(POSE) if m.fields["usec"] / 1e6 > fault_s] == []  # no vision pose
    assert stack.master.stats.datagrams_withheld > 0


@fault("telemetry loss", "mavlink", "SLINGSHOT", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", DEEP, ids=lambda m: m.name)
async def test_telemetry_loss_holds_then_lands_with_one_nav_land(mode: Mode) -> None:
    stack = await held_then_landed(mode, _telemetry_loss, "telemetry stale", holds=True)
    assert stack.link.stats.poses_sent > 0 and stack.peer.messages(POSE)  # mocap still forwarded


@fault("low battery", "mavlink", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", (Mode.SLINGSHOT, Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN), ids=lambda m: m.name)
async def test_low_battery_lands_with_one_nav_land(mode: Mode) -> None:
    await held_then_landed(mode, _low_battery, "battery low", holds=False)


# ----- link loss: nothing answers -----

@fault("link loss", "mavlink", "SLINGSHOT", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", DEEP, ids=lambda m: m.name)
async def test_a_silent_peer_holds_tries_nav_land_and_the_link_is_lost(mode: Mode) -> None:
    """Nothing answers: hold, NAV_LAND resent unanswered until the HEARTBEAT watchdog (wall
    clock: 2.5 s × SPEED, see ``mavlink_stack``) declares the link lost. The hold goes out first; with
    the gripper closed (SEARCH, RETURN after a pick) it stays closed: no DO_GRIPPER release (a
    COMMAND_LONG that would wait 3 × 0.5 s for an ACK) before the land, no object dropped mid-air."""
    async with stack_in(mode) as (stack, fault_s):
        if mode is not Mode.SLINGSHOT:  # the entry's own Grip answered before the silence
            await within(stack.peer.wait_until(lambda: [c for _, c in stack.vehicle.log.applied if c == Grip(True)]))
        stack.peer.silent = True  # no HEARTBEAT, no telemetry, nothing executed or ACKed
        await stack.watch.until(lambda: stack.daemon.stats.link_lost or None)
        lost_s = stack.master.now()  # the daemon's clock, at or after the loss
        await stack.watch.tick_at(lost_s + 0.5 * SPEED)
    hold = first_for(stack, fault_s, "telemetry stale")
    land = next(m for m in marks_since(stack, hold.transition.t_s) if m.transition.to_mode is Mode.LANDING)
    assert hold.transition.from_mode is mode and land.transition.reason.startswith("telemetry stale")
    nav_land = stack.peer.commands(NAV_LAND)
    assert nav_land and nav_land[0] in after(stack, land)
    assert_held(stack, hold, mode, nav_land[0].t_s)
    grips = [c for s, c in stack.sent if isinstance(c, Grip) and s <= nav_land[0].t_s]
    if mode is not Mode.SLINGSHOT:
        assert grips and grips[-1].closed  # SEARCH closed it; the hold did not open it
    assert not [m for m in commands_long(after(stack, hold))
                if m.fields["command"] == mav2.MAV_CMD_DO_GRIPPER and m.t_s < nav_land[0].t_s]
    # every NAV_LAND try went unanswered, resent with confirmation + 1 (each Land: up to 3 tries)
    confirmations = [m.fields["confirmation"] for m in nav_land]
    assert confirmations[0] == 0 and all(b in (a + 1, 0) for a, b in zip(confirmations, confirmations[1:]))
    assert [m for m in after(stack, hold, SETPOINT) if m.t_s > nav_land[0].t_s] == []
    assert not any(isinstance(c, Land) for _, c in stack.sent) and stack.daemon.sender.stats.failed > 0
    assert not [c for _, c in stack.vehicle.log.applied if isinstance(c, Land)]  # nothing executed
    assert_nothing_flown_since(stack, hold.transition.t_s)
    assert [m for m in stack.peer.messages(POSE) if m.fields["usec"] / 1e6 > lost_s] == []


# ----- tilt: force disarm -----

@fault("tilt", "mavlink", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", (Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN), ids=lambda m: m.name)
async def test_seventy_degree_roll_in_flight_is_a_force_disarm_with_nothing_after(mode: Mode) -> None:
    async with stack_in(mode) as (stack, _):
        stack.peer.roll_override_deg = 70.0
        estop = await stack.watch.reach(Mode.ESTOP)
        disarms = await within(stack.peer.wait_until(
            lambda: [m for m in stack.peer.messages("COMMAND_LONG") if is_force_disarm(m)]))
        await stack.watch.tick_at(estop.transition.t_s + 1.0 * SPEED)
    assert estop.transition.from_mode is mode
    assert estop.transition.reason.startswith(f"e-stop: telemetry tilt {math.radians(70.0):.2f} rad")
    rest = stack.peer.received[stack.peer.received.index(disarms[0]):]
    assert [m for m in rest if m.type == SETPOINT] == []
    later = commands_long(rest)
    assert all(map(is_force_disarm, later)) and [m.fields["confirmation"] for m in later] == [0, 1, 2]
    flight = [c for _, c in stack.sent if not isinstance(c, ExternalPose)]
    assert isinstance(flight[-1], EmergencyStop)
    assert stack.sim.firmware.estop_latched and not stack.sim.world.motors_on


# ----- mocap that lies: swapped names, a tracking flip -----

@fault("names swapped", "mavlink", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", (Mode.HOVER, Mode.SLINGSHOT, Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN),
                         ids=lambda m: m.name)
async def test_swapped_drone_and_hand_names_land_with_one_nav_land(mode: Mode) -> None:
    """The vehicle's EKF fuses every vision pose (``sim.fuse_extpos``), so its estimate would
    agree with whatever body it is sent: the jump gate catches the swap (the hand is 7 cm to
    1.3 m away, a step no drone flies in a frame), and no vision pose of it is sent (F13)."""
    async with stack_in(mode, **{"sim.fuse_extpos": True}) as (stack, fault_s):
        swapped_usec = (stack.master.now() - 0.1) * 1e6  # poses of frames from before may still come
        stack.sim.emitter.fault = swap_drone_and_hand
        land = await stack.watch.reach(Mode.LANDING, since=len(stack.watch.marks) - 1)
        await within(stack.peer.wait_until(lambda: stack.peer.commands(NAV_LAND)))
        await stack.watch.tick_at(land.transition.t_s + 0.5 * SPEED)
    poses = [world(ned_of(m)) for m in stack.peer.messages(POSE) if m.fields["usec"] >= swapped_usec]
    assert len(poses) > 5 and max(norm(sub(b, a)) for a, b in zip(poses, poses[1:])) < 0.05
    assert stack.sim.firmware.fused is not None and norm(stack.sim.firmware.fused.offset_m) < 0.01
    first = first_for(stack, fault_s, "tracking: ")
    assert first.transition.from_mode is mode and land.transition.t_s >= first.transition.t_s
    assert Mode.ESTOP not in [m.transition.to_mode for m in marks_since(stack, fault_s)]
    assert_one_nav_land(stack, land)
    assert_nothing_flown_since(stack, first.transition.t_s)


@fault("tracking flip", "mavlink", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
async def test_a_one_frame_flip_in_every_mode_is_gated_and_a_flip_that_stays_lands() -> None:
    """One grab flight with a 0.6 m one-frame jump in each mode: each gated (counted, never sent
    as a vision pose), the flight goes on to deliver; then a jump that stays: land."""
    def jump(stack: HwStack) -> None:
        stack.sim.emitter.fault = one_frame_jump((JUMP_M, 0.0, 0.0))
    async with stack_in(Mode.HOVER, Mode.SLINGSHOT, Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN, each=jump) as (stack, _):
        delivered = await stack.watch.reach(Mode.DELIVER)
        jumps = stack.daemon.last_snapshot.health.mocap_jumps
        stays_s = stack.master.now()
        stack.sim.emitter.fault = lambda b: {**b, "drone": Pose(
            (b["drone"].position_m[0], b["drone"].position_m[1], b["drone"].position_m[2] + JUMP_M),
            b["drone"].orientation)}
        land = await stack.watch.reach(Mode.LANDING, since=stack.watch.marks.index(delivered))
        await within(stack.peer.wait_until(lambda: stack.peer.commands(NAV_LAND)))
        await stack.watch.tick_at(land.transition.t_s + 0.5 * SPEED)
    assert jumps == 5
    modes = [m.transition.to_mode for m in stack.watch.marks]
    assert modes[:2] == [Mode.TAKEOFF, Mode.HOVER] and Mode.LANDING not in modes[:modes.index(Mode.DELIVER)]
    assert Mode.ESTOP not in modes
    poses = [world(ned_of(m)) for m in stack.peer.messages(POSE) if m.fields["usec"] / 1e6 < stays_s]
    assert max(norm(sub(b, a)) for a, b in zip(poses, poses[1:])) < 0.5 * JUMP_M  # no gated frame forwarded
    assert "m and stayed there 10 frames" in first_for(stack, stays_s, "tracking: ").transition.reason
    assert_one_nav_land(stack, land)
    assert_nothing_flown_since(stack, stays_s)


# ----- a draft toward the fence -----

@fault("gust toward the fence", "mavlink", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
async def test_a_steady_draft_through_a_whole_flight_keeps_the_drone_in_the_arena() -> None:
    """A 0.02 N draft (6 % of the weight) toward the scene's first object, from HOVER to DELIVER."""
    async with stack_in(Mode.HOVER) as (stack, _):
        assert await fly_to_deliver_in_a_draft(stack) == []
    fence = geofence(stack.sim.config.arena).shrunk(-1e-5)
    assert all(fence.contains(world(ned_of(m))) for m in stack.peer.messages(SETPOINT))
