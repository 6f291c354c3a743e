"""A clock jump in a real run: `serve` suspended 5 s (SIGSTOP) in HOVER, then resumed (SIGCONT).

`serve` flies the simulator inside a vehicle peer in this test's loop (the CRTP peer over
cflib udp://, or the MAVLink peer), which goes on flying, sending mocap and telemetry while
serve is stopped. On resume the daemon runs one tick, not the ~150 missed ones: it sees what
it knew when it stopped (mocap 5 s old) and lands; the link is not declared lost (its watchdog
overslept with the process, it did not hear silence), so the land reaches the vehicle, which
is on the floor when the core says IDLE. Asserted on serve's transition log (the daemon's
clock), the packets the peer received, the vehicle and the recording (replayed).

Below them, each link alone in this test's loop, the loop blocked for 2 s (what a suspended
process looks like from inside): a talking radio is kept, a radio silent through it is still
lost, one watchdog timeout after the loop runs again.
"""

from __future__ import annotations

import asyncio
import contextlib
import re
import signal
import time
from collections.abc import AsyncIterator, Awaitable, Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.geometry import Pose
from slingdrone_server.core.vehicle import ExternalPose, Land, Stop, Telemetry
from slingdrone_server.errors import LinkLost
from slingdrone_server.recording.replay import ReplayOptions, replay_file
from tests.integration.test_faults_signals import (
    Process,
    assert_one_nav_land_flown,
    serving,
)
from tests.integration.test_faults_sim import fault
from tests.integration.test_hw_crazyflie_scenario import hl_commands
from tests.peers import crtp_testing, mavlink_peer

SUSPEND_S = 5.0  # the fault itself: how long the process does not run (longer than both link timeouts)
_STALL = re.compile(r"loop stalled ([\d.]+) s .*: (\d+) ticks skipped, one run at ([\d.]+)")
TICK_HZ = SlingDroneConfig().loop.tick_rate_hz  # serve's (its config does not set it)


async def suspend_in_hover(serve: Process) -> None:
    """In HOVER: SIGSTOP, ``SUSPEND_S`` of the world going on, SIGCONT; then until IDLE, SIGINT."""
    await asyncio.to_thread(serve.wait_for, r" TAKEOFF -> HOVER: ")
    serve.proc.send_signal(signal.SIGSTOP)
    try:
        await asyncio.sleep(SUSPEND_S)
    finally:
        serve.proc.send_signal(signal.SIGCONT)
    await asyncio.to_thread(serve.wait_for, r" -> IDLE: ")
    serve.proc.send_signal(signal.SIGINT)


def assert_one_tick_then_landed(serve: Process, code: int) -> None:
    """One stall, its ticks skipped; the core landed on it (mocap 5 s old), then IDLE on the floor."""
    out = "".join(serve.lines)
    assert code == 130 and "Traceback" not in out, out
    assert "link lost" not in out and "refused" not in out, out  # the link lived through it
    stalls = _STALL.findall(out)  # a loaded machine adds short ones (a few ticks): harmless
    suspended = [s for s in stalls if float(s[0]) > SUSPEND_S - 0.5]
    assert len(suspended) == 1, stalls
    assert int(suspended[0][1]) >= (SUSPEND_S - 0.5) * TICK_HZ, stalls  # ~150 at 30 Hz, none of them run
    assert f"{suspended[0][2]} HOVER -> LANDING: mocap stale" in out, out  # decided on that one tick
    after = serve.transitions()[[t[:2] for t in serve.transitions()].index(("TAKEOFF", "HOVER")) + 1:]
    assert [t[:2] for t in after] == [("HOVER", "LANDING"), ("LANDING", "IDLE")], after
    stale = re.match(r"mocap stale: (\d+\.\d+) s old", after[0][2])
    assert stale and float(stale.group(1)) > SUSPEND_S - 0.5, after  # what it knew: nothing for 5 s
    assert after[1][2].startswith("landed: z="), after  # seen on the floor, not the core's timer
    assert re.search(r"serve stopped \(SIGINT\): drone on the ground \(IDLE\); recording closed: "
                     r".*serve\.mcap \(\d+ records\); link closed; exit 130", out), out


async def assert_replays(tmp_path: Path) -> None:
    """The recording holds the stall's one tick before the input that ran it: the same transitions."""
    replayed = (await replay_file(tmp_path / "serve.mcap", ReplayOptions())).summary()
    assert not replayed["source"]["truncated"] and replayed["recording"]["transitions_match"]
    assert [(t["from"], t["to"]) for t in replayed["recording"]["transitions"]][-2:] == [
        ("HOVER", "LANDING"), ("LANDING", "IDLE")]


@fault("clock jump", "crazyflie", "HOVER")
def test_serve_suspended_five_seconds_lands_the_crazyflie_once_and_keeps_its_link(tmp_path: Path) -> None:
    asyncio.run(crazyflie_suspended(tmp_path))  # sync: serve runs at real time in its own process


async def crazyflie_suspended(tmp_path: Path) -> None:
    async with serving(tmp_path, "crazyflie") as (serve, sim, vehicle, peer):
        await suspend_in_hover(serve)
        code = await asyncio.to_thread(serve.finish)
    assert_one_tick_then_landed(serve, code)
    # the land reached the Crazyflie once (then motors off at IDLE), and it flew it down
    land_cmd = Land(sim.config.drone.land_duration_s)
    hl = hl_commands(peer.packets)
    assert hl.count(land_cmd) == 1 and hl[hl.index(land_cmd):] == [land_cmd, Stop()], hl
    assert land_cmd in [cmd for _, cmd in vehicle.log.applied]
    assert sim.world.drone_position_m[2] < 0.05
    await assert_replays(tmp_path)


@fault("clock jump", "mavlink", "HOVER")
def test_serve_suspended_five_seconds_lands_the_mavlink_vehicle_once_and_keeps_its_link(tmp_path: Path) -> None:
    asyncio.run(mavlink_suspended(tmp_path))


async def mavlink_suspended(tmp_path: Path) -> None:
    async with serving(tmp_path) as (serve, sim, vehicle, peer):
        await suspend_in_hover(serve)
        code = await asyncio.to_thread(serve.finish)
    assert_one_tick_then_landed(serve, code)
    assert_one_nav_land_flown(sim, vehicle, peer)
    await assert_replays(tmp_path)


# ----- each link alone: its watchdog and a loop that did not run -----

LINK_TIMEOUT_S = 1.0
BLOCKED_S = 2.0  # the watchdog's deadline passes ~1 s before the loop can run it (> OVERSLEPT_S late)
SAMPLES_AFTER = 20
WAIT_S = 20.0


@dataclass
class LinkRig:
    peer: Any
    link: Any
    first_telemetry: Callable[[Any, Callable[[Telemetry], bool]], Awaitable[Telemetry]]
    overslept: Callable[[], int]  # the link's watchdog_overslept


@contextlib.asynccontextmanager
async def crazyflie_link() -> AsyncIterator[LinkRig]:
    async with crtp_testing.peer_and_link(link_timeout_s=LINK_TIMEOUT_S) as (peer, link):
        yield LinkRig(peer, link, crtp_testing.first_telemetry, lambda: link.stats.watchdog_overslept)


@contextlib.asynccontextmanager
async def mavlink_link() -> AsyncIterator[LinkRig]:
    async with mavlink_peer.peer_and_link(link_timeout_s=LINK_TIMEOUT_S) as (peer, link):
        assert link._session is not None  # the counter is the radio's (MavlinkLinkStats is in wire.py)
        radio = link._session.radio
        yield LinkRig(peer, link, mavlink_peer.first_telemetry, lambda: radio.watchdog_overslept)


LINKS = {"crazyflie": crazyflie_link, "mavlink": mavlink_link}


async def read_after_a_blocked_loop(rig: LinkRig, n: int) -> asyncio.Task[Telemetry]:
    """A reader waiting in ``telemetry()``, then the loop blocked ``BLOCKED_S``; the reader's task."""
    seen = []

    def nth(tel: Telemetry) -> bool:
        seen.append(tel)
        return len(seen) >= n

    reader = asyncio.ensure_future(rig.first_telemetry(rig.link, nth))
    for _ in range(3):
        await asyncio.sleep(0)  # the reader is waiting for a sample, its watchdog armed
    time.sleep(BLOCKED_S)  # noqa: ASYNC251 - the fault itself: this loop does not run (a suspended process)
    return reader


@pytest.mark.parametrize("name", LINKS)
async def test_a_talking_radio_is_kept_through_a_blocked_loop(name: str) -> None:
    async with LINKS[name]() as rig:
        reader = await read_after_a_blocked_loop(rig, SAMPLES_AFTER)
        await asyncio.wait_for(reader, WAIT_S)  # samples went on: no LinkLost
        await rig.link.send(ExternalPose(0.0, Pose((0.0, 0.0, 1.0))))  # not refused: the link is up
        assert rig.overslept() == 1  # the watchdog ran late once and waited again


@pytest.mark.parametrize("name", LINKS)
async def test_a_radio_silent_through_a_blocked_loop_is_still_lost(name: str) -> None:
    async with LINKS[name]() as rig:
        rig.peer.silent = True
        reader = await read_after_a_blocked_loop(rig, 1)
        with pytest.raises(LinkLost):
            await asyncio.wait_for(reader, WAIT_S)
        assert rig.overslept() == 1  # re-armed once, then the silence was proven
