"""A clock jump in a real run: `serve` suspended 5 s (SIGSTOP) in each mode, then resumed (SIGCONT).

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
from slingdrone_server.core.vehicle import ExternalPose, FlyTrajectory, Land, Stop, Telemetry
from slingdrone_server.drones.crazyflie import upload
from slingdrone_server.errors import LinkLost
from slingdrone_server.recording.replay import ReplayOptions, replay_file
from tests.integration.test_faults_signals import (
    Process,
    assert_one_nav_land_flown,
    serving,
)
from tests.integration.test_faults_sim import fault
from tests.integration.test_crazyflie_estop import PLAN, is_mem_write
from tests.integration.test_hw_crazyflie_scenario import hl_commands
from tests.peers import crtp_codec as c
from tests.peers import crtp_testing, mavlink_peer

SUSPEND_S = 5.0  # the fault itself: how long the process does not run (longer than both link timeouts)
_STALL = re.compile(r"loop stalled ([\d.]+) s .*: (\d+) ticks skipped, one run at ([\d.]+)")
TICK_HZ = SlingDroneConfig().loop.tick_rate_hz  # serve's (its config does not set it)


async def suspend_in(serve: Process, mode: str) -> None:
    """In ``mode``: SIGSTOP, ``SUSPEND_S`` of the world going on, SIGCONT; then until IDLE, SIGINT."""
    await asyncio.to_thread(serve.wait_for, rf" -> {mode}: ")
    serve.proc.send_signal(signal.SIGSTOP)
    try:
        await asyncio.sleep(SUSPEND_S)
    finally:
        serve.proc.send_signal(signal.SIGCONT)
    await asyncio.to_thread(serve.wait_for, r" -> IDLE: ")
    serve.proc.send_signal(signal.SIGINT)


def assert_one_tick_then_landed(serve: Process, code: int, mode: str) -> str:
    """One stall, its ticks skipped; the core landed on it (mocap 5 s old) from the mode it was
    in (``mode``, or where the flight had got to when the stop came), then IDLE on the floor.
    Returns that mode."""
    out = "".join(serve.lines)
    assert code == 130 and "Traceback" not in out, out
    assert "link lost" not in out and "refused" not in out, out  # the link lived through it
    stalls = _STALL.findall(out)  # a loaded machine adds short ones (a few ticks): harmless
    suspended = [s for s in stalls if float(s[0]) > SUSPEND_S - 0.5]
    assert len(suspended) == 1, stalls
    assert int(suspended[0][1]) >= (SUSPEND_S - 0.5) * TICK_HZ, stalls  # ~150 at 30 Hz, none of them run
    trs = serve.transitions()
    after = trs[[t[1] for t in trs].index(mode) + 1:]
    assert len(after) >= 2 and [t[:2] for t in after[-2:]] == [(after[-2][0], "LANDING"), ("LANDING", "IDLE")], after
    was = after[-2][0]
    moved_on = after[:-2]  # the flight's own path between the entry and the stop, if any
    assert all(t[1] not in ("LANDING", "ESTOP") and "stale" not in t[2] for t in moved_on), after
    assert f"{suspended[0][2]} {was} -> LANDING: mocap stale" in out, out  # decided on that one tick
    stale = re.match(r"mocap stale: (\d+\.\d+) s old", after[-2][2])
    assert stale and float(stale.group(1)) > SUSPEND_S - 0.5, after  # what it knew: nothing for 5 s
    assert after[-1][2].startswith("landed: z="), after  # seen on the floor, not the core's timer
    assert re.search(r"serve stopped \(SIGINT\): drone on the ground \(IDLE\); recording closed: "
                     r".*serve\.mcap \(\d+ records\); link closed; exit 130", out), out
    return was


async def assert_replays(tmp_path: Path, was: str) -> None:
    """The recording holds the stall's one tick before the input that ran it: the same transitions."""
    replayed = (await replay_file(tmp_path / "serve.mcap", ReplayOptions())).summary()
    assert not replayed["source"]["truncated"] and replayed["recording"]["transitions_match"]
    assert [(t["from"], t["to"]) for t in replayed["recording"]["transitions"]][-2:] == [
        (was, "LANDING"), ("LANDING", "IDLE")]


MODES = ("HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")


@fault("clock jump", "crazyflie", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", MODES)
def test_serve_suspended_five_seconds_lands_the_crazyflie_once_and_keeps_its_link(tmp_path: Path, mode: str) -> None:
    asyncio.run(crazyflie_suspended(tmp_path, mode))  # sync: serve runs at real time in its own process


async def crazyflie_suspended(tmp_path: Path, mode: str) -> None:
    async with serving(tmp_path, "crazyflie") as (serve, sim, vehicle, peer):
        await suspend_in(serve, mode)
        code = await asyncio.to_thread(serve.finish)
    was = assert_one_tick_then_landed(serve, code, mode)
    # the land reached the Crazyflie once (then motors off at IDLE), and it flew it down
    land_cmd = Land(sim.config.drone.land_duration_s)
    hl = hl_commands(peer.packets)
    assert hl.count(land_cmd) == 1 and hl[hl.index(land_cmd):] == [land_cmd, Stop()], hl
    assert land_cmd in [cmd for _, cmd in vehicle.log.applied]
    assert sim.world.drone_position_m[2] < 0.05
    await assert_replays(tmp_path, was)


@fault("clock jump", "mavlink", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("mode", MODES)
def test_serve_suspended_five_seconds_lands_the_mavlink_vehicle_once_and_keeps_its_link(tmp_path: Path, mode: str) -> None:
    asyncio.run(mavlink_suspended(tmp_path, mode))


async def mavlink_suspended(tmp_path: Path, mode: str) -> None:
    async with serving(tmp_path) as (serve, sim, vehicle, peer):
        await suspend_in(serve, mode)
        code = await asyncio.to_thread(serve.finish)
    was = assert_one_tick_then_landed(serve, code, mode)
    assert_one_nav_land_flown(sim, vehicle, peer)
    await assert_replays(tmp_path, was)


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


@pytest.mark.parametrize("answers", [True, False], ids=["answered-after", "silent-through"])
async def test_a_trajectory_upload_through_a_blocked_loop_waits_one_more_timeout(
    answers: bool, monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The Crazyflie holds its memory-write acks while the loop is blocked past the upload's
    timeout (`serve` suspended in RETURN, its plan being uploaded, lost the link this way): the
    late timer waits once more; answered then, the plan starts; still silent, the link is lost."""
    monkeypatch.setattr(upload, "UPLOAD_TIMEOUT_S", LINK_TIMEOUT_S)  # the same rule, 1 s instead of 5
    async with crtp_testing.peer_and_link(link_timeout_s=LINK_TIMEOUT_S) as (peer, link):
        peer.hold_mem_writes = True
        fly = asyncio.ensure_future(link.send(FlyTrajectory(PLAN)))
        await peer.wait_for(is_mem_write, timeout_s=WAIT_S)
        time.sleep(BLOCKED_S)  # noqa: ASYNC251 - the fault itself: this loop does not run (a suspended process)
        if answers:
            peer.release_mem_writes()
            await asyncio.wait_for(fly, WAIT_S)
            await peer.wait_for(crtp_testing.is_hl(c.HL_START_TRAJECTORY_2), timeout_s=WAIT_S)
            assert link.stats.uploads == 1
        else:
            with pytest.raises(LinkLost, match="trajectory upload unanswered"):
                await asyncio.wait_for(fly, WAIT_S)
