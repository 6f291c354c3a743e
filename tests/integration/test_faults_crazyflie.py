"""Faults on the Crazyflie link, in the mode they hit: sim ↔ CRTP peer ↔ cflib udp:// ↔ daemon.

The stack is test_hw_crazyflie_scenario.py's (the simulator inside the CRTP peer, the real
CrazyflieLink and cflib), run at ``SPEED`` × the wall clock so deep modes are reached in seconds.
Each test flies the grab scenario to the mode under test, injects one fault where a real
Crazyflie would show it (mocap withheld, a silent radio, log values, a mocap frame) and checks
what ``docs/safety.md`` promises on the packets the peer received and on the core's transitions,
whose times are the daemon's clock. cflib's own timers (the 1 s link timeout) stay wall-clock.
``@fault(name, link, *modes)`` is what the fault matrix is checked against.
"""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import functools
import math
import signal
from collections.abc import AsyncIterator, Awaitable, Callable
from pathlib import Path

import pytest

from slingdrone_server.core.flightplan.plans import evaluate
from slingdrone_server.core.geometry import Pose
from slingdrone_server.core.slingshot.rules import STALE_LAND_FACTOR
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.safety import geofence
from slingdrone_server.core.vehicle import EmergencyStop, ExternalPose, FlyTrajectory, GoTo, Land, Stop, Telemetry
from slingdrone_server.sim.loop import SimWorld
from tests.integration.test_faults_signals import SIGNAL_IN_EVERY_MODE, serve_signalled
from tests.integration.test_faults_sim import fault, one_frame_jump
from tests.integration.test_hw_crazyflie_scenario import (
    assert_notify_before_every_hl,
    crazyflie_stack,
    hl_commands,
    is_extpos,
)
from tests.peers import crtp_codec as c
from tests.peers.crtp_peer import CrtpPeer, ReceivedPacket
from tests.peers.hw_stack import (
    HwStack,
    entering,
    estop_of_a_swapped_take_off,
    fly_to_deliver_in_a_draft,
    swap_drone_and_hand,
)
from tests.peers.scenario_watch import WAIT_S, Mark
from tests.peers.sim_vehicle import SimVehicle

SPEED = 2.0  # at 2.5× or 3× a loaded 2-core machine starves the loop: spurious mocap/telemetry-stale holds
PLAN_MODES = (Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN)  # flying an uploaded plan
HOLDING = (Mode.SLINGSHOT, *PLAN_MODES)
CYCLE = (Mode.HOVER, *HOLDING)
NORMAL = ["TAKEOFF", "HOVER", "SLINGSHOT", "RELEASED", "PROJECTILE", "SEARCH", "RETURN", "DELIVER", "HOVER"]
NAN3 = (math.nan, math.inf, -math.inf)
modes = functools.partial(pytest.mark.parametrize, "mode", ids=lambda m: m.name)


@contextlib.asynccontextmanager
async def flying(mode: Mode) -> AsyncIterator[tuple[HwStack, int]]:
    """The stack as it enters ``mode`` (its plan, if any, being uploaded): (stack, next mark).
    A run spoilt before (a loaded machine's stall) starts afresh."""
    async with entering(lambda: crazyflie_stack(SPEED), mode) as (stack, entered):
        yield stack, stack.watch.marks.index(entered) + 1


def motion_after(stack: HwStack, mark: Mark) -> list[object]:
    """HL commands after ``mark`` other than the land itself and the motors-off stop."""
    return [cmd for cmd in hl_commands(stack.peer.packets[mark.n_packets:]) if not isinstance(cmd, (Land, Stop))]


def assert_held_then_landed(
    stack: HwStack, since: int, mode: Mode, why: str, limit_s: float, radio: bool = True,
) -> tuple[Mark, Mark]:
    """Hold (→ HOVER) at the first tick past ``limit_s``, LANDING at the first past 4 × it (ages
    on the daemon's clock), nothing else after. The hold comes from ``mode``, or from where the
    flight got on mocap before the limit (a search that picks its object at once: RETURN). With
    a working ``radio`` the hold sends no HL packet while aiming (the set-point is p_des
    already) and a go_to to the last mocap position while flying."""
    marks = stack.watch.marks
    i = next(k for k in range(since, len(marks)) if marks[k].transition.reason.startswith(why))
    went_on = [m.transition.to_mode for m in marks[since:i]]
    assert set(went_on) <= set(PLAN_MODES), stack.watch.reasons()[since - 1:]
    hold, land = marks[i], marks[i + 1]
    assert (hold.transition.from_mode, hold.transition.to_mode) == ((went_on or [mode])[-1], Mode.HOVER)
    assert hold.transition.reason.endswith("holding")
    assert land.transition.to_mode is Mode.LANDING and land.transition.reason.startswith(why)
    assert "(> 4× limit): landing" in land.transition.reason
    age = (lambda s: s.health.mocap_age_s) if why == "mocap stale" else (lambda s: s.health.telemetry_age_s)
    assert hold.previous is not None and land.previous is not None
    assert age(hold.previous) <= limit_s < age(hold.snapshot)
    assert age(land.previous) <= STALE_LAND_FACTOR * limit_s < age(land.snapshot)
    held = motion_after(stack, hold)
    if not radio:
        return hold, land
    if mode is Mode.SLINGSHOT:
        assert held == []
        return hold, land
    # the hold's go_to (at most one) is to the last mocap position. A plan whose upload was under
    # way when the hold fired still starts first: only a land or a stop supersedes it in the
    # command sender, and if the upload outlasts the hold the land supersedes the go_to instead
    assert hold.snapshot.drone is not None
    assert [type(cmd) for cmd in held] in (
        [GoTo], [c.DefineTrajectory, c.StartTrajectory, GoTo], [c.DefineTrajectory, c.StartTrajectory], []), held
    gotos = [cmd for cmd in held if isinstance(cmd, GoTo)]
    assert gotos or stack.daemon.sender.stats.motion_superseded > 0, held
    for goto in gotos:
        assert goto.position_m == pytest.approx(hold.snapshot.drone.position_m, abs=1e-5)
    return hold, land


def landed_by_hl_land(stack: HwStack, land: Mark) -> None:
    """One HL land once the landing began and nothing that moves after it; the vehicle executed
    it. Before it may come only the start of a plan whose upload ended as the landing began
    (the mark counts packets at the tick that published it, after the sample that fired it)."""
    land_cmd = Land(stack.sim.config.drone.land_duration_s)
    after = hl_commands(stack.peer.packets[land.n_packets:])
    assert land_cmd in after, after
    i = after.index(land_cmd)
    assert [type(cmd) for cmd in after[:i]] in ([], [c.StartTrajectory], [c.DefineTrajectory, c.StartTrajectory]), after
    assert [cmd for cmd in after[i + 1:] if not isinstance(cmd, (Land, Stop))] == []
    assert land_cmd in [cmd for _, cmd in stack.vehicle.log.applied]
    assert_notify_before_every_hl(stack.peer.packets)


# ----- mocap loss -----

@fault("mocap loss", "crazyflie", "SLINGSHOT", "SEARCH", "RETURN")
@modes((Mode.SLINGSHOT, Mode.SEARCH, Mode.RETURN))
async def test_mocap_loss_holds_then_lands_with_no_extpos_once_stale(mode: Mode) -> None:
    async with flying(mode) as (stack, since):
        stack.master.mocap_paused = True
        await stack.watch.reach(Mode.LANDING, since)
        await stack.peer.wait_for_command(Land, timeout_s=WAIT_S)
    hold, land = assert_held_then_landed(stack, since, mode, "mocap stale", stack.sim.config.safety.mocap_stale_s)
    landed_by_hl_land(stack, land)
    assert not any(map(is_extpos, stack.peer.packets[hold.n_packets:]))
    assert stack.master.stats.datagrams_withheld > 0


# ----- a silent radio: telemetry loss, then cflib's link loss -----

@dataclasses.dataclass(frozen=True, slots=True)
class SilentRun:
    stack: HwStack
    since: int
    n_lost: int  # packets received by 0.1 s after the first tick that saw the link lost


@functools.cache
def silent_flight(mode: Mode) -> SilentRun:
    """One flight per mode, read by the telemetry-loss and the link-loss test alike."""
    return asyncio.run(_silent_flight(mode))


async def _silent_flight(mode: Mode) -> SilentRun:
    async with flying(mode) as (stack, since):
        stack.peer.silent = True  # a dead radio: nothing answered, nothing executed
        await stack.watch.reach(Mode.LANDING, since)
        seen = await stack.watch.until(lambda: stack.daemon.last_snapshot if stack.daemon.stats.link_lost else None)
        await stack.watch.tick_at(seen.t_s + 0.1)  # a datagram cflib sent before it gave up has arrived
        n_lost = len(stack.peer.packets)
        await stack.watch.tick_at(seen.t_s + 1.0)  # 30 more ticks: nothing may go out
    return SilentRun(stack, since, n_lost)


@fault("telemetry loss", "crazyflie", "SLINGSHOT", "SEARCH", "RETURN")
@modes((Mode.SLINGSHOT, Mode.SEARCH, Mode.RETURN))
def test_a_silent_radio_holds_then_lands_by_the_stale_telemetry_rule(mode: Mode) -> None:
    run = silent_flight(mode)
    stack = run.stack
    _hold, land = assert_held_then_landed(
        stack, run.since, mode, "telemetry stale", stack.sim.config.safety.telemetry_stale_s, radio=False)
    # the link was lost (1 s, wall) before the land (4 × the limit): nothing that moves goes after it
    assert motion_after(stack, land) == []
    assert Mode.ESTOP not in [m.transition.to_mode for m in stack.watch.marks[run.since:]]


@fault("link loss", "crazyflie", "SLINGSHOT", "SEARCH", "RETURN")
@modes((Mode.SLINGSHOT, Mode.SEARCH, Mode.RETURN))
def test_cflib_declares_the_silent_link_lost_and_nothing_is_sent_after(mode: Mode) -> None:
    run = silent_flight(mode)
    stack = run.stack
    assert stack.daemon.stats.link_lost and stack.daemon.sender.stats.failed > 0
    late = stack.peer.packets[run.n_lost:]
    assert not [p for p in late if p.port == c.PORT_SETPOINT_HL or is_extpos(p)]
    # the core's own rule, not the link, lands it
    assert [m for m in stack.watch.marks[run.since:] if m.transition.to_mode is Mode.LANDING][0].transition.reason.startswith("telemetry stale")


# ----- the vehicle's own reports: low battery, NaN/inf, tilt -----

@fault("low battery", "crazyflie", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@modes(HOLDING)
async def test_low_battery_in_the_log_block_lands_with_one_hl_land(mode: Mode) -> None:
    async with flying(mode) as (stack, since):
        stack.vehicle.battery_override_v = stack.sim.config.safety.battery_land_v - 0.1
        land = await stack.watch.reach(Mode.LANDING, since)
        await stack.peer.wait_for_command(Land, timeout_s=WAIT_S)
    assert stack.watch.marks.index(land) == since, stack.watch.modes(since - 1)  # straight to it
    assert land.transition.from_mode is mode and land.transition.reason.startswith("battery low")
    landed_by_hl_land(stack, land)


def finite(cmd: object) -> bool:
    numbers = [v for v in dataclasses.astuple(cmd) if isinstance(v, float)] if dataclasses.is_dataclass(cmd) else []
    return all(math.isfinite(v) for v in numbers)


def nonfinite(tel: Telemetry) -> Telemetry:
    return dataclasses.replace(tel, position_m=NAN3, velocity_mps=NAN3, battery_v=math.nan)


@fault("NaN/inf telemetry", "crazyflie", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@modes(CYCLE)
async def test_nan_log_values_are_handed_on_counted_never_fresh_and_land(mode: Mode) -> None:
    async with flying(mode) as (stack, since):
        poisoned = len(stack.peer.packets)
        stack.vehicle.state_fault = nonfinite  # the log blocks carry NaN/±inf floats from now on
        land = await stack.watch.reach(Mode.LANDING, since)
        await stack.peer.wait_for_command(Land, timeout_s=WAIT_S)
    limit_s = stack.sim.config.safety.telemetry_stale_s
    if mode is Mode.HOVER:  # nothing to hold: straight to LANDING after 4 × 0.5 s
        assert stack.watch.marks.index(land) == since and land.transition.from_mode is mode
        assert land.previous is not None
        assert land.previous.health.telemetry_age_s <= STALE_LAND_FACTOR * limit_s < land.snapshot.health.telemetry_age_s
    else:
        assert_held_then_landed(stack, since, mode, "telemetry stale", limit_s)
    assert "not finite" in land.transition.reason and land.snapshot.health.telemetry_nonfinite > 0
    landed_by_hl_land(stack, land)
    after = stack.peer.packets[poisoned:]
    assert all(map(finite, hl_commands(after)))
    assert all(math.isfinite(v) for p in after if is_extpos(p) for v in c.EXT_POSE.unpack(p.data)[1:])
    assert Mode.ESTOP not in [m.transition.to_mode for m in stack.watch.marks[since:]]


def is_supervisor_stop(p: ReceivedPacket) -> bool:
    return (p.port, p.channel, p.data) == (c.PORT_SUPERVISOR, c.SUPERVISOR_CH_COMMAND, bytes([c.SUPERVISOR_EMERGENCY_STOP]))


@fault("tilt", "crazyflie", "PROJECTILE", "SEARCH", "RETURN")
@modes(PLAN_MODES)
async def test_seventy_degree_roll_while_flying_a_plan_is_an_estop_packet_with_no_hl_after(mode: Mode) -> None:
    """Even with the plan's upload under way: the e-stop does not wait for it, nothing follows it."""
    async with flying(mode) as (stack, since):
        stack.peer.roll_override_deg = 70.0
        estop = await stack.watch.reach(Mode.ESTOP, since)
        got = await stack.peer.wait_for(is_supervisor_stop, timeout_s=WAIT_S)
        await stack.watch.tick_at(estop.transition.t_s + 1.0)  # 30 more ticks: nothing else may fly it
    assert stack.watch.marks.index(estop) == since and estop.transition.from_mode is mode
    assert estop.transition.reason.startswith("e-stop: telemetry tilt 1.22 rad")
    assert len(got) == 1
    assert not [p for p in stack.peer.packets[stack.peer.packets.index(got[0]):] if p.port == c.PORT_SETPOINT_HL]
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, EmergencyStop)]
    flight = [cmd for _, cmd in stack.sent if not isinstance(cmd, ExternalPose)]
    assert isinstance(flight[-1], EmergencyStop)
    assert stack.sim.firmware.estop_latched and not stack.sim.world.motors_on


# ----- a fault that passes: one flight through every mode, a one-frame glitch in each -----

async def once_in_every_mode(stack: HwStack, inject: Callable[[Mode], Awaitable[None]]) -> list[Mode]:
    """``inject`` 0.1 s into each mode of the cycle, then back in HOVER with the object: the
    mode each injection began in (the daemon's, at its tick)."""
    began = []
    for mode in CYCLE:
        entered = await stack.watch.reach(mode)
        now = await stack.watch.tick_at(entered.transition.t_s + 0.1)
        began.append(now.mode)
        await inject(mode)
    delivered = await stack.watch.reach(Mode.DELIVER)
    await stack.watch.reach(Mode.HOVER, stack.watch.marks.index(delivered))
    return began


def extpos_jumps(packets: list[ReceivedPacket], limit_m: float) -> list[tuple[int, float]]:
    """(packet index, step) of each extpos packet more than ``limit_m`` from the one before."""
    at = [(i, c.EXT_POSE.unpack(p.data)[1:4]) for i, p in enumerate(packets) if is_extpos(p)]
    steps = [(i, math.dist(a, b)) for (_, a), (i, b) in zip(at, at[1:])]
    return [(i, round(step, 1)) for i, step in steps if step > limit_m]


Fault = Callable[[dict[str, Pose]], dict[str, Pose]]
JUMP_M = 0.6


def recording(fault: Fault, jumped_m: list[tuple[float, float, float]]) -> Fault:
    """``fault``, keeping every drone position it made (the poses that must not reach the vehicle)."""
    def wrapped(bodies: dict[str, Pose]) -> dict[str, Pose]:
        before = bodies.get("drone")
        out = fault(bodies)
        after = out.get("drone")
        if after is not None and (before is None or after.position_m != before.position_m):
            jumped_m.append(after.position_m)
        return out
    return wrapped


def extpos_from(jumped_m: list[tuple[float, float, float]], packets: list[ReceivedPacket]) -> list[int]:
    """Indices of the extpos packets that carry one of ``jumped_m`` (to 0.1 mm: the packet's
    float32, through the Vicon codec's millimetres)."""
    return [i for i, p in enumerate(packets) if is_extpos(p)
            and any(math.dist(c.EXT_POSE.unpack(p.data)[1:4], j) < 1e-4 for j in jumped_m)]


@fault("tracking flip", "crazyflie", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
async def test_a_half_metre_jump_is_gated_in_every_mode_never_sent_as_extpos_and_lands_when_it_stays() -> None:
    jumped_m: list[tuple[float, float, float]] = []
    async with crazyflie_stack(SPEED) as stack:
        async def jump(_mode: Mode) -> None:
            stack.sim.emitter.fault = recording(one_frame_jump((JUMP_M, 0.0, 0.0)), jumped_m)
        began = await once_in_every_mode(stack, jump)
        assert stack.daemon.last_snapshot is not None
        jumps = stack.daemon.last_snapshot.health.mocap_jumps
        since = len(stack.watch.marks)
        stack.sim.emitter.fault = recording(lambda b: {**b, "drone": Pose(
            (b["drone"].position_m[0], b["drone"].position_m[1], b["drone"].position_m[2] + JUMP_M),
            b["drone"].orientation)}, jumped_m)
        land = await stack.watch.reach(Mode.LANDING, since)
        await stack.peer.wait_for_command(Land, timeout_s=WAIT_S)
        down = await stack.watch.reach(Mode.IDLE, stack.watch.marks.index(land))
        await stack.peer.wait_for(is_extpos, since=down.n_packets, timeout_s=WAIT_S)
    # gated: counted once per mode, and nothing else happened (no aim, release, landing, e-stop)
    reasons = stack.watch.reasons()
    assert began == list(CYCLE) and jumps == len(CYCLE), reasons
    assert stack.watch.modes()[:since] == NORMAL, reasons
    # F2: a gated frame never reaches the vehicle: no extpos carries a pose the fault made, and
    # none steps by half the jump (a stall of the loop or link moves the drone ~8 cm between
    # two extpos, which a 5 cm step check took for a jump: 2 of 7 runs alone); the jump that
    # stayed is accepted with the landing, which the vehicle flies on its own estimate (F13: no
    # extpos until it is down); on the ground it is what extpos tells the vehicle
    assert len(jumped_m) > len(CYCLE)  # each mode's frame, then the one that stayed
    assert extpos_from(jumped_m, stack.peer.packets[:down.n_packets]) == []
    assert extpos_jumps(stack.peer.packets[:down.n_packets], JUMP_M / 2) == []
    on_ground = next(p for p in stack.peer.packets[down.n_packets:] if is_extpos(p))
    assert c.EXT_POSE.unpack(on_ground.data)[3] - down.drone_m[2] == pytest.approx(JUMP_M, abs=0.05)
    # a jump that stays 10 frames: accepted, then land, nothing flown after
    assert land.transition.from_mode is Mode.HOVER and "stayed there 10 frames" in land.transition.reason
    landed_by_hl_land(stack, land)


# ----- names swapped, on a vehicle that fuses what it is sent -----

@fault("names swapped", "crazyflie", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@modes(CYCLE)
async def test_swapped_names_are_gated_never_fused_by_the_vehicle_and_land_where_it_is(mode: Mode) -> None:
    """The vehicle's estimator fuses every extpos (as a Crazyflie's Kalman filter does), so its
    telemetry would agree with whatever body it is sent: only the jump gate can tell. The hand
    is 7–13 cm away (SLINGSHOT, PROJECTILE) to 1.3 m (SEARCH, RETURN): each a step no drone can
    fly in one frame. Land, with no extpos from the swap until on the ground (F13)."""
    fused = functools.partial(crazyflie_stack, SPEED, **{"sim.fuse_extpos": True})
    async with entering(fused, mode) as (stack, entered):
        since = stack.watch.marks.index(entered) + 1
        here_m = stack.sim.world.drone_position_m
        swapped_n = len(stack.peer.packets)
        stack.sim.emitter.fault = swap_drone_and_hand
        offsets: list[float] = []

        def idle() -> Mark | None:
            assert stack.sim.firmware.fused is not None
            offsets.append(math.hypot(*stack.sim.firmware.fused.offset_m))
            return next((m for m in stack.watch.marks[since:] if m.transition.to_mode is Mode.IDLE), None)
        down = await stack.watch.until(idle)
    land = next(m for m in stack.watch.marks[since:] if m.transition.to_mode is Mode.LANDING)
    reasons = stack.watch.reasons()
    assert land.transition.reason.startswith("tracking: mocap of the drone jumped"), reasons
    assert Mode.ESTOP.value not in stack.watch.modes(since), reasons
    landed_by_hl_land(stack, land)
    # the swapped body never reached the estimator: from the last extpos before the swap to the
    # ground, no extpos steps (poses of frames taken before the swap may still arrive after it)
    before = max(i for i, p in enumerate(stack.peer.packets[:swapped_n]) if is_extpos(p))
    assert extpos_jumps(stack.peer.packets[before:down.n_packets], 0.05) == [], reasons
    assert max(offsets) < 0.01, max(offsets)  # the estimate stayed on the drone
    # so the land came down where the drone was (it drifts while the plan's last go_to holds)
    floor_m = stack.sim.world.drone_position_m
    assert floor_m[2] < 0.05 and math.dist(floor_m[:2], here_m[:2]) < 0.5, (here_m, floor_m)


async def test_names_swapped_before_take_off_on_a_fusing_vehicle_are_an_estop_when_the_body_does_not_rise() -> None:
    """Swapped from the start, the estimate converges onto the hand and the take-off guard's F1
    check agrees: the vehicle climbs on and on, flying the hand's position. Mocap of the
    `drone` body (the hand) does not rise: e-stop when the core ends the take-off (F14)."""
    async with crazyflie_stack(SPEED, **{"sim.fuse_extpos": True}) as stack:
        estop, top_m = await estop_of_a_swapped_take_off(stack)
        got = await stack.peer.wait_for(is_supervisor_stop, timeout_s=WAIT_S)
        await stack.watch.tick_at(estop.transition.t_s + 1.0)
    assert top_m > 0.3, top_m  # the vehicle climbed past p_des' 0.35 m above the hand...
    assert len(got) == 1 and not [p for p in stack.peer.packets[stack.peer.packets.index(got[0]):]
                                  if p.port == c.PORT_SETPOINT_HL]  # ...and then nothing flew it
    assert stack.sim.firmware.estop_latched and not stack.sim.world.motors_on


# ----- a draft toward the fence -----

@fault("gust toward the fence", "crazyflie", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
async def test_a_steady_draft_through_a_whole_flight_keeps_the_crazyflie_in_the_arena() -> None:
    """A 0.02 N draft toward the scene's first object, from HOVER to DELIVER: every go_to the
    link sent (holds, the return's start) and every plan the core uploaded inside the geofence."""
    async with flying(Mode.HOVER) as (stack, _):
        assert await fly_to_deliver_in_a_draft(stack) == []
    fence = geofence(stack.sim.config.arena).shrunk(-1e-5)
    go_tos = [cmd for cmd in hl_commands(stack.peer.packets) if isinstance(cmd, GoTo)]
    assert go_tos and all(fence.contains(cmd.position_m) for cmd in go_tos)
    plans = [cmd.plan for _, cmd in stack.sent if isinstance(cmd, FlyTrajectory)]
    assert len(plans) == 3 and all(
        fence.contains(evaluate(plan, plan.duration_s * k / 20)[0]) for plan in plans for k in range(21))


# ----- SIGINT/SIGTERM: the real `slingdrone serve` flying the simulator inside the CRTP peer -----

@fault("SIGINT/SIGTERM mid-flight", "crazyflie", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("sig, mode", SIGNAL_IN_EVERY_MODE)
def test_a_signal_makes_serve_land_the_crazyflie_with_one_hl_land_close_and_exit_128_plus_n(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, sig: signal.Signals, mode: str,
) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))  # serve's cflib TOC cache, not the home one
    asyncio.run(serve_signalled(tmp_path, sig, mode, "crazyflie", one_hl_land_flown))  # sync: serve runs in its own process


def one_hl_land_flown(sim: SimWorld, vehicle: SimVehicle, peer: CrtpPeer) -> None:
    """One HL land over cflib, after a notify-setpoint-stop, nothing that moves after it (a plan
    being flown is overridden); executed: on the floor."""
    land_cmd = Land(sim.config.drone.land_duration_s)
    hl = hl_commands(peer.packets)
    assert hl.count(land_cmd) == 1 and not [cmd for cmd in hl[hl.index(land_cmd):] if not isinstance(cmd, (Land, Stop))]
    assert_notify_before_every_hl(peer.packets)
    assert land_cmd in [cmd for _, cmd in vehicle.log.applied]
    assert sim.world.drone_position_m[2] < 0.05
