"""The demo scenario behind MAVLink: sim ↔ MAVLink peer ↔ pymavlink (MavlinkLink) ↔ daemon.

The simulator is the vehicle inside the ArduPilot-flavoured MAVLink peer
(tests/peers/sim_vehicle.py as its provider and sink); the daemon reaches it only through
MavlinkLink → pymavlink → UDP 127.0.0.1, and sees it only through real Vicon datagrams and
LOCAL_POSITION_NED/ATTITUDE. The peer and the link keep wall-clock timers, so the master is
paced at speed 1.0. Assertions are on the MAVLink messages the peer received and on what the
core did; times are the daemon's clock or the messages' own stamps, never a deadline.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
from collections.abc import AsyncIterator, Awaitable, Sequence
from typing import TypeVar

import numpy as np
import pytest
from pymavlink.dialects.v20 import ardupilotmega as mav2

from slingdrone_server.core.flightplan.plans import evaluate
from slingdrone_server.core.geometry import norm, sub
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import (
    EmergencyStop, ExternalPose, FlyTrajectory, Grip, HoverAt, Land, TakeOff,
)
from slingdrone_server.sim.loop import SimWorld
from tests.peers.mavlink_peer import MavlinkPeer, Received, ned, world
from tests.peers.scenario_watch import WAIT_S, Mark
from tests.peers.hw_stack import (
    LANDING_FAULTS,
    HwStack,
    grab_config,
    hw_stack,
    inject_landing_fault,
    entering,
    paced_config,
)
from tests.peers.sim_vehicle import SimVehicle

SEED = 4  # grab scenario: the first throw is released early (≈ 8 s) and delivered by ≈ 16 s
T = TypeVar("T")
NEAR_M = 0.05  # the core's "at p_des"
FLIGHT_MODES = ("SLINGSHOT", "RELEASED", "PROJECTILE", "SEARCH", "RETURN", "DELIVER", "HOVER")
# an aim that ended without a flight (a let-go the detector missed, or a release timeout);
# rare, but a loaded machine jitters the wall-clock stamps the release detector differentiates
NO_FLIGHT = (("SLINGSHOT", "HOVER"), ("SLINGSHOT", "RELEASED", "HOVER"))
SETPOINT, POSE = "SET_POSITION_TARGET_LOCAL_NED", "VISION_POSITION_ESTIMATE"
MOVING_MASK, HOLD_MASK = 2048, 2552  # type_mask: position + velocity + accel + yaw; position + yaw
ON_PLAN_M = 2e-3  # time_boot_ms is rounded to 1 ms: ≤ 0.5 ms × 1 m/s, plus float32
ARM, SET_MODE, TAKEOFF_CMD = mav2.MAV_CMD_COMPONENT_ARM_DISARM, mav2.MAV_CMD_DO_SET_MODE, mav2.MAV_CMD_NAV_TAKEOFF
FORCE_DISARM, COPTER_GUIDED = 21196, 4  # ARM_DISARM param2 "even in flight"; ArduCopter's GUIDED


def after(stack: HwStack, mark: Mark, kind: str | None = None) -> list[Received]:
    """What the peer received since ``mark``'s tick (of one message type, if given)."""
    return [m for m in stack.peer.received[mark.n_packets:] if kind is None or m.type == kind]


@contextlib.asynccontextmanager
async def mavlink_stack(speed: float = 1.0, autopilot: str = "ardupilot", **more: object) -> AsyncIterator[HwStack]:
    """Sim inside the MAVLink peer (an ``autopilot`` flavour), MavlinkLink to it, daemon, Vicon
    receiver, master paced at ``speed`` × wall clock (the peer's and the link's own timers stay
    wall-clock); ``more``: more dotted config keys."""
    # link_timeout_s as in configs/mavlink.toml (one lost 1 Hz HEARTBEAT is tolerated), a wall-clock
    # timer: stretched with the telemetry limit, so a silent peer lands before its link is lost
    settings = {"sim.seed": SEED, "drone.link": "mavlink", "drone.link_timeout_s": 2.5 * speed, **more}
    cfg = paced_config(grab_config(**settings), speed)
    sim = SimWorld(cfg)
    vehicle = SimVehicle(sim)
    peer = MavlinkPeer(vehicle, vehicle, autopilot=autopilot)
    await peer.start()
    async with hw_stack(cfg, sim, vehicle, peer, lambda: len(peer.received), speed) as stack:
        yield stack


async def within(waiting: Awaitable[T]) -> T:
    return await asyncio.wait_for(waiting, WAIT_S)



# ----- reading the peer's messages -----

def ned_of(m: Received, prefix: str = "") -> np.ndarray:
    return np.array([m.fields[prefix + "x"], m.fields[prefix + "y"], m.fields[prefix + "z"]])


def commands_long(messages: Sequence[Received]) -> list[Received]:
    """COMMAND_LONGs other than the stream-rate requests, in arrival order."""
    return [m for m in messages if m.type == "COMMAND_LONG"
            and m.fields["command"] != mav2.MAV_CMD_SET_MESSAGE_INTERVAL]


def is_force_disarm(m: Received) -> bool:
    f = m.fields
    return f["command"] == ARM and f["param1"] == 0 and int(f["param2"]) == FORCE_DISARM


def _starts(cmd: HoverAt | FlyTrajectory, m: Received) -> bool:
    """``m`` is the first sample the link streams for ``cmd``."""
    if isinstance(cmd, HoverAt):
        return m.fields["type_mask"] == HOLD_MASK and np.allclose(ned_of(m), ned(cmd.position_m), atol=1e-5)
    start_m = evaluate(cmd.plan, 0.0)[0]
    return m.fields["type_mask"] == MOVING_MASK and np.allclose(ned_of(m), ned(start_m), atol=1e-5)


def _on(cmd: HoverAt | FlyTrajectory, m: Received, elapsed_s: float) -> bool:
    """``m`` is ``cmd`` sampled ``elapsed_s`` after its first sample (NED, time from the stamps)."""
    if isinstance(cmd, HoverAt):
        return _starts(cmd, m)
    plan_s = elapsed_s / cmd.time_scale
    pos, vel, _acc = evaluate(cmd.plan, min(plan_s, cmd.plan.duration_s))
    if plan_s > cmd.plan.duration_s + 2e-3:  # over: the link holds the end
        return m.fields["type_mask"] == HOLD_MASK and np.allclose(ned_of(m), ned(pos), atol=ON_PLAN_M)
    return (np.allclose(ned_of(m), ned(pos), atol=ON_PLAN_M)
            and np.allclose(ned_of(m, "v"), ned(vel) / cmd.time_scale, atol=1e-2))


def attribute_setpoints(
    setpoints: Sequence[Received], motions: Sequence[HoverAt | FlyTrajectory]
) -> list[list[Received]]:
    """The streamed setpoints of each motion the daemon sent, in order.

    Every setpoint must be the current motion sampled at the time its stamp says, or else
    the first sample of a later one; anything else (a setpoint nobody commanded, off the
    plan, out of order) fails here. Only a hold where the vehicle was already held (the same
    HoverAt twice) may be skipped: its samples cannot be told apart from the one before.
    """
    streamed: list[list[Received]] = [[] for _ in motions]
    k, t0_ms = -1, 0
    for i, m in enumerate(setpoints):
        if k >= 0 and _on(motions[k], m, (m.fields["time_boot_ms"] - t0_ms) / 1000.0):
            streamed[k].append(m)
            continue
        j = next((j for j in range(k + 1, len(motions)) if _starts(motions[j], m)), None)
        assert j is not None, (i, m, k)
        skipped = motions[k + 1:j]
        assert (i > 0 or not skipped) and all(
            isinstance(c, HoverAt) and _starts(c, setpoints[i - 1]) for c in skipped), (i, m, k)
        k, t0_ms = j, m.fields["time_boot_ms"]
        streamed[k].append(m)
    return streamed


def span_s(samples: Sequence[Received]) -> float:
    """How far into its motion the link got: last sample time − first, by their own stamps."""
    boot_ms = [m.fields["time_boot_ms"] for m in samples]
    # in order; not one per millisecond: the samples of a later hold at the same point (DELIVER's,
    # then HOVER's: not told apart) begin with one sent at once, in the stream's last millisecond
    assert boot_ms == sorted(boot_ms)
    return (boot_ms[-1] - boot_ms[0]) / 1000.0


def assert_one_grab_cycle(modes: Sequence[str]) -> None:
    """TAKEOFF, HOVER, aims that flew nothing (if any), then one grab flight back to HOVER."""
    assert tuple(modes[:2]) == ("TAKEOFF", "HOVER") and tuple(modes[-len(FLIGHT_MODES):]) == FLIGHT_MODES, modes
    rest = tuple(modes[2:-len(FLIGHT_MODES)])
    while rest:
        aborted = next((a for a in NO_FLIGHT if rest[:len(a)] == a), None)
        assert aborted is not None, modes
        rest = rest[len(aborted):]


# ----- the scenario -----

async def test_grab_scenario_flies_through_pymavlink_and_the_mavlink_peer() -> None:
    async with mavlink_stack() as stack:
        deliver = await stack.watch.reach(Mode.DELIVER)
        taken = await stack.watch.reach(Mode.HOVER, since=stack.watch.marks.index(deliver))
        await stack.halt()
        await within(stack.peer.wait_until(lambda: len(stack.peer.messages(POSE)) >= stack.link.stats.poses_sent))
    assert_one_grab_cycle(stack.watch.modes())
    n_poses = assert_poses_at_the_mocap_rate(stack)
    assert_guided_arm_takeoff(stack)
    counts = assert_setpoints_follow_the_plans(stack)
    assert_grip_and_delivery(stack, deliver, taken)
    peer = stack.peer
    print(f"\nmavlink scenario: {stack.master.stats.sim_t_s:.1f} s sim; received {len(peer.received)} messages: "
          f"{n_poses} {POSE}, {sum(counts)} {SETPOINT} (per motion {counts}), "
          f"{len(commands_long(peer.received))} COMMAND_LONG, {len(peer.messages('HEARTBEAT'))} HEARTBEAT")


def assert_poses_at_the_mocap_rate(stack: HwStack) -> int:
    """Mocap → VISION_POSITION_ESTIMATE, one per forwarded frame, counted against sim time."""
    poses = stack.peer.messages(POSE)
    stamps_s = [m.fields["usec"] / 1e6 for m in poses]
    superseded = stack.daemon.sender.stats.poses_superseded  # a burst of frames: only the newest goes
    assert len(poses) == stack.link.stats.poses_sent == stack.daemon.stats.mocap_frames - superseded
    assert stamps_s == sorted(set(stamps_s))
    assert len(poses) / stack.master.stats.sim_t_s == pytest.approx(stack.sim.config.mocap.rate_hz, rel=0.05)
    return len(poses)


def assert_guided_arm_takeoff(stack: HwStack) -> None:
    """ArduPilot take-off: GUIDED, arm, NAV_TAKEOFF by the climb — ACKed and executed by the sim."""
    set_mode, arm, takeoff = commands_long(stack.peer.received)[:3]
    assert (set_mode.fields["command"], set_mode.fields["param2"]) == (SET_MODE, COPTER_GUIDED)
    assert (arm.fields["command"], arm.fields["param1"]) == (ARM, 1)
    assert takeoff.fields["command"] == TAKEOFF_CMD
    assert takeoff.fields["param7"] == pytest.approx(stack.sim.config.slingshot.hover_m[2], abs=0.02)
    assert len(stack.peer.commands(TAKEOFF_CMD)) == 1 and stack.link.flight_mode == "GUIDED"
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, TakeOff)]


def assert_setpoints_follow_the_plans(stack: HwStack) -> list[int]:
    """Every SET_POSITION_TARGET_LOCAL_NED samples what the daemon sent; the return ends at p_des."""
    motions = [cmd for _, cmd in stack.sent if isinstance(cmd, (HoverAt, FlyTrajectory))]
    setpoints = stack.peer.messages(SETPOINT)
    streamed = attribute_setpoints(setpoints, motions)
    assert sum(map(len, streamed)) == len(setpoints) == stack.link.stats.setpoints_sent
    assert all(m.fields["target_system"] == 1 and m.fields["coordinate_frame"] == mav2.MAV_FRAME_LOCAL_NED
               for m in setpoints)
    flights = [(cmd, s) for cmd, s in zip(motions, streamed, strict=True) if isinstance(cmd, FlyTrajectory)]
    assert len(flights) == 3 and all(s for _, s in flights)  # projectile, search square, return
    (projectile, flown), _search, (back, returned) = flights
    for cmd, samples in ((projectile, flown), (back, returned)):  # the core gave each its duration
        assert span_s(samples) > 0.5 * cmd.plan.duration_s
    ret = next(m for m in stack.watch.marks if m.transition.to_mode is Mode.RETURN)
    p_des = stack.sim.config.slingshot.hover_m
    assert evaluate(back.plan, back.plan.duration_s)[0] == pytest.approx(p_des, abs=1e-4)
    assert ret.snapshot.drone is not None
    assert back.plan.start_m == pytest.approx(ret.snapshot.drone.position_m, abs=1e-4)  # from where it was
    assert world(ned_of(setpoints[-1])) == pytest.approx(p_des, abs=1e-5)  # delivered: held at p_des
    return [len(s) for s in streamed]


def assert_grip_and_delivery(stack: HwStack, deliver: Mark, taken: Mark) -> None:
    """DO_GRIPPER grab entering SEARCH, release once taken; the sim's truth: delivered at p_des."""
    grips = stack.peer.commands(mav2.MAV_CMD_DO_GRIPPER)
    assert [int(m.fields["param2"]) for m in grips][:2] == [mav2.GRIPPER_ACTION_GRAB, mav2.GRIPPER_ACTION_RELEASE]
    search = next(m for m in stack.watch.marks if m.transition.to_mode is Mode.SEARCH)
    assert grips[0] in after(stack, search) and grips[1] in after(stack, taken)
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, Grip)][0] == Grip(closed=True)
    attempt = stack.sim.user.attempts[-1]
    assert attempt.target is not None and deliver.holding == attempt.target
    assert norm(sub(deliver.drone_m, stack.sim.config.slingshot.hover_m)) < NEAR_M
    assert attempt.outcome == "success" and taken.transition.reason.startswith("deliver: object taken")
    assert stack.vehicle.log.rejected == []


# ----- faults -----

async def test_silent_peer_holds_then_tries_nav_land_until_the_link_is_lost() -> None:
    async with entering(mavlink_stack, Mode.PROJECTILE) as (stack, fly):
        watch, peer = stack.watch, stack.peer
        await within(peer.wait_until(
            lambda: [m for m in after(stack, fly, SETPOINT) if m.fields["type_mask"] == MOVING_MASK]))
        peer.silent = True  # a dead radio: no HEARTBEAT, no telemetry, nothing executed or ACKed
        hold = await watch.reach(Mode.HOVER, since=watch.marks.index(fly))
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hold))
        await watch.until(lambda: stack.daemon.stats.link_lost or None)
        lost_s = stack.master.now()  # the daemon's clock, at or after the loss
        await watch.tick_at(lost_s + 0.5)
    limit_s = stack.sim.config.safety.telemetry_stale_s
    assert hold.transition.reason.startswith("telemetry stale") and hold.transition.reason.endswith("holding")
    assert land.transition.reason.startswith("telemetry stale") and "landing" in land.transition.reason
    assert hold.previous is not None and hold.previous.health.telemetry_age_s <= limit_s
    # hold: position-only setpoints at where mocap last saw the drone
    assert hold.snapshot.drone is not None
    nav_land = peer.commands(mav2.MAV_CMD_NAV_LAND)
    assert nav_land and nav_land[0] in after(stack, land)
    read = [m for m in after(stack, hold, SETPOINT) if m.t_s < nav_land[0].t_s]
    first_hold_ms = next(m.fields["time_boot_ms"] for m in read if m.fields["type_mask"] == HOLD_MASK)
    # by their own stamps: a moving set-point the peer read only after the mark was sampled before
    holds = [m for m in read if m.fields["time_boot_ms"] >= first_hold_ms]
    assert holds and all(m.fields["type_mask"] == HOLD_MASK for m in holds)
    assert all(world(ned_of(m)) == pytest.approx(hold.snapshot.drone.position_m, abs=1e-5) for m in holds)
    # land: NAV_LAND while the link still counted as up (stale telemetry 4 × 0.5 s comes before
    # 2.5 s without HEARTBEAT), resent unanswered until LinkLost ended it: Land never went through
    assert [m.fields["confirmation"] for m in nav_land] == list(range(len(nav_land)))
    assert [m for m in after(stack, hold, SETPOINT) if m.t_s > nav_land[0].t_s] == []
    assert stack.daemon.stats.link_lost and stack.daemon.sender.stats.failed > 0
    assert not any(isinstance(cmd, Land) for _, cmd in stack.sent)
    # lost: not one mocap frame stamped after the loss was forwarded
    assert [m for m in peer.messages(POSE) if m.fields["usec"] / 1e6 > lost_s] == []


async def test_mocap_blackout_holds_then_lands_with_nav_land() -> None:
    async with entering(mavlink_stack, Mode.PROJECTILE) as (stack, fly):
        watch = stack.watch
        stack.master.mocap_paused = True
        hold = await watch.reach(Mode.HOVER, since=watch.marks.index(fly))
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hold))
        nav_land = await within(stack.peer.wait_until(lambda: stack.peer.commands(mav2.MAV_CMD_NAV_LAND)))
    assert hold.transition.reason.startswith("mocap stale") and hold.transition.reason.endswith("holding")
    assert land.transition.reason.startswith("mocap stale") and "landing" in land.transition.reason
    # hold = position setpoints at the last mocap position, then NAV_LAND, then no setpoints
    assert hold.snapshot.drone is not None
    before_land = [m for m in after(stack, hold, SETPOINT) if m.t_s < nav_land[0].t_s]
    # The 50 Hz trajectory stream may still put out a sample or two between the hold tick and
    # the link taking the HoverAt from the command queue; from the first hold on, only holds.
    first_hold = next(i for i, m in enumerate(before_land) if m.fields["type_mask"] == HOLD_MASK)
    assert first_hold <= 2
    setpoints_held = before_land[first_hold:]
    assert all(m.fields["type_mask"] == HOLD_MASK for m in setpoints_held)
    assert all(world(ned_of(m)) == pytest.approx(hold.snapshot.drone.position_m, abs=1e-5)
               for m in setpoints_held)
    assert [m for m in after(stack, hold, SETPOINT) if m.t_s > nav_land[0].t_s] == []
    assert len(nav_land) == 1 and not after(stack, hold, POSE)  # no mocap, no vision pose
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, Land)]  # executed
    assert stack.master.stats.datagrams_withheld > 0


@pytest.mark.parametrize("mode", [Mode.HOVER, Mode.SLINGSHOT])
async def test_seventy_degree_roll_is_a_force_disarm_with_no_setpoint_after(mode: Mode) -> None:
    async with entering(mavlink_stack, mode) as (stack, _):
        watch = stack.watch
        stack.peer.roll_override_deg = 70.0
        estop = await watch.reach(Mode.ESTOP)
        disarms = await within(stack.peer.wait_until(
            lambda: [m for m in stack.peer.messages("COMMAND_LONG") if is_force_disarm(m)]))
        await watch.tick_at(estop.transition.t_s + 1.0)  # 30 more ticks: nothing else may fly it
    assert estop.transition.from_mode is mode
    assert estop.transition.reason.startswith(f"e-stop: telemetry tilt {math.radians(70.0):.2f} rad")
    after = stack.peer.received[stack.peer.received.index(disarms[0]):]
    assert [m for m in after if m.type == SETPOINT] == []
    later_commands = commands_long(after)
    assert all(map(is_force_disarm, later_commands)) and len(later_commands) == 3  # sent, then 2 repeats
    assert [m.fields["confirmation"] for m in later_commands] == [0, 1, 2]
    flight = [cmd for _, cmd in stack.sent if not isinstance(cmd, ExternalPose)]
    assert isinstance(flight[-1], EmergencyStop)
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, EmergencyStop)]
    assert stack.sim.firmware.estop_latched and not stack.sim.world.motors_on


@pytest.mark.parametrize("fault", LANDING_FAULTS)
async def test_in_hover_a_low_battery_or_a_mocap_blackout_lands_with_one_nav_land(fault: str) -> None:
    """In HOVER there is nothing to hold: straight to LANDING, one NAV_LAND, no set-point after it."""
    async with entering(mavlink_stack, Mode.HOVER) as (stack, hover):
        watch = stack.watch
        reason = inject_landing_fault(stack, fault)
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hover))
        nav_land = await within(stack.peer.wait_until(lambda: stack.peer.commands(mav2.MAV_CMD_NAV_LAND)))
        await watch.tick_at(land.transition.t_s + 0.5)  # the link's set-point stream had time to go on
    assert land.transition.from_mode is Mode.HOVER and land.transition.reason.startswith(reason)
    assert land.transition.reason.endswith("landing")
    assert len(nav_land) == 1 and nav_land[0] in after(stack, land)
    assert [m for m in after(stack, land, SETPOINT) if m.t_s > nav_land[0].t_s] == []
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, Land)]  # executed


async def test_silent_peer_in_hover_lands_by_the_stale_telemetry_rule_until_the_link_is_lost() -> None:
    """In HOVER nothing is held: 4 × 0.5 s of silence → LANDING; NAV_LAND goes unanswered."""
    async with entering(mavlink_stack, Mode.HOVER) as (stack, hover):
        watch, peer = stack.watch, stack.peer
        peer.silent = True
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hover))
        await watch.until(lambda: stack.daemon.stats.link_lost or None)
    assert land.transition.from_mode is Mode.HOVER
    assert land.transition.reason.startswith("telemetry stale") and land.transition.reason.endswith("landing")
    nav_land = peer.commands(mav2.MAV_CMD_NAV_LAND)
    assert nav_land and nav_land[0] in after(stack, land)
    assert [m for m in after(stack, land, SETPOINT) if m.t_s > nav_land[0].t_s] == []
    assert stack.daemon.stats.link_lost and not any(isinstance(cmd, Land) for _, cmd in stack.sent)
