"""The demo scenario behind the real Crazyflie protocol: sim ↔ CRTP peer ↔ cflib ↔ daemon.

The simulator is the vehicle inside the CRTP peer (tests/peers/sim_vehicle.py); the daemon
talks to it only through CrazyflieLink → cflib's udp:// driver → 127.0.0.1, and sees it only
through real Vicon datagrams and cflib log blocks. cflib runs in real time, so the master is
paced at speed 1.0 on the wall clock. Assertions are on the packets the peer received and on
what the core did; times are compared with the daemon's own clock, never with a deadline.
"""

from __future__ import annotations

import contextlib
from collections.abc import AsyncIterator, Sequence

import pytest

from slingdrone_server.core.geometry import norm, sub
from slingdrone_server.core.slingshot.rules import NEAR_M  # the core's "at p_des"
from slingdrone_server.core.slingshot.rules import STALE_LAND_FACTOR
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import (
    EmergencyStop,
    ExternalPose,
    FlightPlan,
    FlyTrajectory,
    GoTo,
    Land,
    TakeOff,
)
from slingdrone_server.sim.loop import SimWorld
from tests.peers import crtp_codec as c
from tests.peers.crtp_peer import ReceivedPacket, start_peer
from tests.peers.crtp_testing import is_hl
from tests.peers.crtp_vehicle import plan_end_m
from tests.peers.scenario_watch import WAIT_S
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

SEED = 4  # grab scenario: the first throw is released at 8.1 s and delivered by 15.2 s
FLIGHT_MODES = ("TAKEOFF", "HOVER", "SLINGSHOT", "RELEASED", "PROJECTILE", "SEARCH", "RETURN", "DELIVER")


@contextlib.asynccontextmanager
async def crazyflie_stack(speed: float = 1.0, **settings: object) -> AsyncIterator[HwStack]:
    """Sim inside the CRTP peer, CrazyflieLink to it, daemon, Vicon receiver, paced master running
    at ``speed`` × the wall clock (see :func:`hw_stack`); ``settings``: more dotted config keys."""
    cfg = paced_config(grab_config(**{"sim.seed": SEED, "drone.link": "crazyflie", **settings}), speed)
    sim = SimWorld(cfg)
    vehicle = SimVehicle(sim)
    peer = await start_peer(provider=vehicle, sink=vehicle)
    async with hw_stack(cfg, sim, vehicle, peer, lambda: len(peer.packets), speed) as stack:
        yield stack


# ----- reading the peer's packets -----

def is_extpos(p: ReceivedPacket) -> bool:
    return (p.port, p.channel, p.data[:1]) == (c.PORT_LOCALIZATION, c.LOC_CH_GENERIC, bytes([c.LOC_EXT_POSE]))


def is_notify(p: ReceivedPacket) -> bool:
    return p.port == c.PORT_COMMANDER_GENERIC and p.channel == c.GENERIC_CH_META


def hl_commands(packets: Sequence[ReceivedPacket]) -> list[object]:
    return [c.decode_hl(p.data) for p in packets if p.port == c.PORT_SETPOINT_HL]


def uploads(packets: Sequence[ReceivedPacket]) -> list[bytes]:
    """Trajectory memory as each define_trajectory found it, rebuilt from the MEM writes."""
    memory = bytearray(4096)
    out = []
    for p in packets:
        if p.port == c.PORT_MEM and p.channel == 2:
            _mem_id, addr = c.MEM_ADDR.unpack_from(p.data)
            chunk = p.data[c.MEM_ADDR.size:]
            memory[addr:addr + len(chunk)] = chunk
        elif is_hl(c.HL_DEFINE_TRAJECTORY)(p):
            define = c.decode_hl(p.data)
            assert isinstance(define, c.DefineTrajectory)
            out.append(bytes(memory[define.offset:define.offset + define.n_pieces * c.POLY4D.size]))
    return out


def packed(plan: FlightPlan) -> bytes:
    """The plan as the firmware's Poly4D layout (the peer's codec, not cflib's)."""
    return b"".join(c.POLY4D.pack(*p.x, *p.y, *p.z, *p.yaw, p.duration_s) for p in plan.pieces)


def decoded(blob: bytes) -> FlightPlan:
    size = c.POLY4D.size
    pieces = tuple(c.decode_poly4d(blob[i:i + size]) for i in range(0, len(blob), size))
    return FlightPlan(pieces, (pieces[0].x[0], pieces[0].y[0], pieces[0].z[0]))


def assert_notify_before_every_hl(packets: Sequence[ReceivedPacket]) -> None:
    """Each HL command follows a notify-setpoint-stop; a start follows its define."""
    seq = [p for p in packets if is_notify(p) or p.port == c.PORT_SETPOINT_HL]
    for i, p in enumerate(seq):
        if p.port != c.PORT_SETPOINT_HL:
            continue
        before = seq[i - 1] if i > 0 else None
        if p.data[0] == c.HL_START_TRAJECTORY_2:
            assert before is not None and is_hl(c.HL_DEFINE_TRAJECTORY)(before), i
        else:
            assert before is not None and is_notify(before), (i, c.decode_hl(p.data))


def flown(stack: HwStack) -> list[tuple[float, FlyTrajectory]]:
    return [(t, cmd) for t, cmd in stack.sent if isinstance(cmd, FlyTrajectory)]


# ----- the scenario -----

async def test_grab_scenario_flies_through_cflib_and_the_crtp_peer() -> None:
    async with crazyflie_stack() as stack:
        deliver = await stack.watch.reach(Mode.DELIVER)
        taken = await stack.watch.reach(Mode.HOVER, since=stack.watch.marks.index(deliver))
        await stack.halt()
        n_sent = stack.link.stats.extpose_sent
        await stack.peer.wait_for(is_extpos, count=n_sent, timeout_s=WAIT_S)  # every pose arrived
    packets, watch, sim = stack.peer.packets, stack.watch, stack.sim
    sim_s = stack.master.stats.sim_t_s
    n_extpos = sum(map(is_extpos, packets))

    # mocap → extpos at the mocap rate, counted against simulated time: every frame reached the
    # daemon, and each one's pose was sent (and arrived) unless a newer one overtook it in the lane
    frames = stack.daemon.stats.mocap_frames
    assert frames == round(sim_s * sim.config.mocap.rate_hz) and stack.master.stats.datagrams_lost == 0
    assert n_extpos == n_sent == frames - stack.daemon.sender.stats.poses_superseded
    assert n_extpos / sim_s == pytest.approx(sim.config.mocap.rate_hz, rel=0.15)

    # the whole cycle, in order, and the take-off as one HL takeoff packet
    assert watch.modes()[:len(FLIGHT_MODES) + 1] == [*FLIGHT_MODES, "HOVER"]
    hl = hl_commands(packets)
    takeoff = TakeOff(sim.config.slingshot.hover_m[2], sim.config.drone.takeoff_duration_s)
    assert hl[0] == takeoff and [cmd for cmd in hl if isinstance(cmd, TakeOff)] == [takeoff]
    assert_notify_before_every_hl(packets)

    # every FlyTrajectory the daemon sent is in trajectory memory byte for byte, then define + start
    trajectories = flown(stack)
    blobs = uploads(packets)
    assert len(trajectories) == len(blobs) >= 3  # projectile, search square, return
    for (_t, cmd), blob in zip(trajectories, blobs, strict=True):
        assert blob == packed(cmd.plan)
    starts = [cmd for cmd in hl if isinstance(cmd, c.StartTrajectory)]
    defines = [cmd for cmd in hl if isinstance(cmd, c.DefineTrajectory)]
    assert defines == [c.DefineTrajectory(1, 0, len(cmd.plan.pieces), 0) for _, cmd in trajectories]
    assert starts == [c.StartTrajectory(1, 1.0, False, False)] * len(trajectories)

    # the return trajectory: sent on entering RETURN, from where the drone was, ending at p_des.
    # Stamps are delivery times (after the upload): the search square, submitted on entering
    # SEARCH, may be delivered after RETURN began (a grab at its first corner), so the return
    # plan is found by order: the one after the search square (the sender keeps the order).
    search = next(m for m in watch.marks if m.transition.to_mode is Mode.SEARCH)
    ret = next(m for m in watch.marks if m.transition.to_mode is Mode.RETURN)
    i_search = next(i for i, (t, _cmd) in enumerate(trajectories) if t >= search.transition.t_s)
    ret_plan = decoded(blobs[i_search + 1])
    p_des = sim.config.slingshot.hover_m
    assert plan_end_m(ret_plan) == pytest.approx(p_des, abs=1e-4)
    assert ret.snapshot.drone is not None
    assert ret_plan.start_m == pytest.approx(ret.snapshot.drone.position_m, abs=1e-4)

    # outcome, from the sim's truth: back at p_des holding the object it was thrown at
    attempt = sim.user.attempts[0]
    assert attempt.target is not None and deliver.holding == attempt.target
    assert norm(sub(deliver.drone_m, p_des)) < NEAR_M
    assert attempt.outcome == "success" and taken.transition.reason.startswith("deliver: object taken")
    assert stack.vehicle.log.rejected == []


# ----- faults -----

async def test_silent_peer_holds_then_lands_by_the_stale_telemetry_rule() -> None:
    async with entering(crazyflie_stack, Mode.PROJECTILE) as (stack, fly):
        watch = stack.watch
        # in flight: silence mid-upload would stall the command lane for the upload's 5 s timeout
        await stack.peer.wait_for(is_hl(c.HL_START_TRAJECTORY_2), since=fly.n_packets, timeout_s=WAIT_S)
        mark = len(stack.peer.packets)
        stack.peer.silent = True  # a dead radio: nothing answered, nothing executed
        hold = await watch.reach(Mode.HOVER, since=watch.marks.index(fly))
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hold))
    limit_s = stack.sim.config.safety.telemetry_stale_s
    assert hold.transition.reason.startswith("telemetry stale") and hold.transition.reason.endswith("holding")
    assert land.transition.reason.startswith("telemetry stale") and "landing" in land.transition.reason
    assert hold.previous is not None and hold.previous.health.telemetry_age_s <= limit_s
    assert stack.daemon.stats.link_lost
    # hold: a go_to to where mocap last saw the drone left before cflib's link was declared lost
    after = stack.peer.packets[mark:]
    hl_after = hl_commands(after)
    assert hold.snapshot.drone is not None
    assert len(hl_after) == 1 and isinstance(hl_after[0], GoTo)
    assert hl_after[0].position_m == pytest.approx(hold.snapshot.drone.position_m, abs=1e-5)
    assert_notify_before_every_hl(after)
    # land: the core commanded it, but over a lost link CrazyflieLink refuses every command
    assert not any(isinstance(cmd, Land) for _, cmd in stack.sent)
    late = stack.peer.packets[land.n_packets:]
    assert not [p for p in late if p.port == c.PORT_SETPOINT_HL or is_extpos(p)]
    assert stack.daemon.sender.stats.failed > 0


async def test_silent_peer_in_hover_lands_by_the_stale_telemetry_rule() -> None:
    """In HOVER nothing is held: cflib's link is lost after 1 s, LANDING comes at 4 × 0.5 s."""
    async with entering(crazyflie_stack, Mode.HOVER) as (stack, hover):
        watch = stack.watch
        stack.peer.silent = True
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hover))
    assert land.transition.from_mode is Mode.HOVER
    assert land.transition.reason.startswith("telemetry stale") and land.transition.reason.endswith("landing")
    assert stack.daemon.stats.link_lost and stack.daemon.sender.stats.failed > 0
    assert not any(isinstance(cmd, Land) for _, cmd in stack.sent)  # refused over the lost link
    late = stack.peer.packets[land.n_packets:]
    assert not [p for p in late if p.port == c.PORT_SETPOINT_HL or is_extpos(p)]


async def test_mocap_blackout_holds_then_lands_with_the_packets_to_prove_it() -> None:
    async with entering(crazyflie_stack, Mode.PROJECTILE) as (stack, fly):
        watch = stack.watch
        stack.master.mocap_paused = True
        hold = await watch.reach(Mode.HOVER, since=watch.marks.index(fly))
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hold))
        await stack.peer.wait_for_command(Land, timeout_s=WAIT_S)
    limit_s = stack.sim.config.safety.mocap_stale_s
    # each rule fired at the first tick past its limit (on the daemon's clock)
    assert hold.transition.reason.startswith("mocap stale") and hold.transition.reason.endswith("holding")
    assert hold.previous is not None
    assert hold.previous.health.mocap_age_s <= limit_s < hold.snapshot.health.mocap_age_s
    assert land.transition.reason.startswith("mocap stale") and "landing" in land.transition.reason
    assert land.previous is not None
    assert land.previous.health.mocap_age_s <= STALE_LAND_FACTOR * limit_s < land.snapshot.health.mocap_age_s
    # the packets: hold = go_to the last mocap position, then land; no extpos without mocap
    goto, land_cmd = hl_commands(stack.peer.packets[hold.n_packets:])[:2]
    assert hold.snapshot.drone is not None and isinstance(goto, GoTo)
    assert goto.position_m == pytest.approx(hold.snapshot.drone.position_m, abs=1e-5)
    assert land_cmd == Land(stack.sim.config.drone.land_duration_s)
    assert_notify_before_every_hl(stack.peer.packets)
    assert not any(map(is_extpos, stack.peer.packets[hold.n_packets:]))
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, Land)] == [land_cmd]  # executed
    assert stack.master.stats.datagrams_withheld > 0


@pytest.mark.parametrize("mode", [Mode.HOVER, Mode.SLINGSHOT])
async def test_seventy_degree_roll_in_telemetry_is_an_estop_packet_with_no_hl_after(mode: Mode) -> None:
    async with entering(crazyflie_stack, mode) as (stack, _):
        watch = stack.watch
        stack.peer.roll_override_deg = 70.0
        estop = await watch.reach(Mode.ESTOP)
        got = await stack.peer.wait_for(lambda p: p.port == c.PORT_SUPERVISOR, timeout_s=WAIT_S)
        await watch.tick_at(estop.transition.t_s + 1.0)  # 30 more ticks: nothing else may fly it
    assert estop.transition.from_mode is mode
    assert estop.transition.reason.startswith("e-stop: telemetry tilt 1.22 rad")
    assert (got[0].channel, got[0].data) == (c.SUPERVISOR_CH_COMMAND, bytes([c.SUPERVISOR_EMERGENCY_STOP]))
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, EmergencyStop)]
    i_estop = stack.peer.packets.index(got[0])
    assert not [p for p in stack.peer.packets[i_estop:] if p.port == c.PORT_SETPOINT_HL]
    flight = [cmd for _, cmd in stack.sent if not isinstance(cmd, ExternalPose)]
    assert isinstance(flight[-1], EmergencyStop)
    assert stack.sim.firmware.estop_latched and not stack.sim.world.motors_on


@pytest.mark.parametrize("fault", LANDING_FAULTS)
async def test_in_hover_a_low_battery_or_a_mocap_blackout_lands_with_an_hl_land(fault: str) -> None:
    """In HOVER there is nothing to hold: straight to LANDING, one HL land, no motion after it."""
    async with entering(crazyflie_stack, Mode.HOVER) as (stack, hover):
        watch = stack.watch
        reason = inject_landing_fault(stack, fault)
        land = await watch.reach(Mode.LANDING, since=watch.marks.index(hover))
        await stack.peer.wait_for_command(Land, timeout_s=WAIT_S)
    assert land.transition.from_mode is Mode.HOVER and land.transition.reason.startswith(reason)
    assert land.transition.reason.endswith("landing")
    land_cmd = Land(stack.sim.config.drone.land_duration_s)
    assert hl_commands(stack.peer.packets[land.n_packets:]) == [land_cmd]
    assert [cmd for _, cmd in stack.vehicle.log.applied if isinstance(cmd, Land)] == [land_cmd]  # executed
