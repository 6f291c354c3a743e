"""SIGINT and SIGTERM mid-flight: land, wait for it, close the recording and the link, exit 128+N.

Real processes get real signals in the mode under test (read from their ``-v`` transition
log): `slingdrone demo` (sim link, at twice real time so the runs stay short), and
`slingdrone serve` flying the simulator inside a MAVLink peer that runs in this test's loop
or a CRTP peer that runs in this test's loop (its Vicon datagrams sent to serve's mocap port,
the take-off asked for through the feed).
A second signal forces the exit at once. What they promise is read from the process's
output, its exit status, the packets the peer received and the recording (replayed).
"""

from __future__ import annotations

import asyncio
import contextlib
import itertools
import json
import os
import queue
import re
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import AsyncIterator, Callable
from pathlib import Path
from typing import Any

import pytest
import websockets
from pymavlink.dialects.v20 import ardupilotmega as mav2

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import Land
from slingdrone_server.recording.replay import ReplayOptions, replay_file
from slingdrone_server.sim.loop import SimWorld
from tests.integration.replay_cli import ROOT, demo_command
from tests.integration.test_faults_sim import fault
from tests.peers.crtp_peer import start_peer
from tests.peers.hw_stack import grab_config, paced_config, spoils, unspoilt_run
from tests.peers.mavlink_peer import MavlinkPeer
from tests.peers.sim_vehicle import SimVehicle

LINE_TIMEOUT_S = 60.0
EXIT_TIMEOUT_S = 30.0
_TRANSITION = re.compile(r" (\w+) -> (\w+): (.*)$")


class Process:
    """A `slingdrone` process with stdout+stderr read line by line as they come."""

    def __init__(self, cmd: list[str]) -> None:
        self.proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     env={**os.environ, "PYTHONUNBUFFERED": "1"})
        self.lines: list[str] = []
        self._new: queue.Queue[str | None] = queue.Queue()
        threading.Thread(target=self._pump, daemon=True).start()

    def _pump(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            self._new.put(line)
        self._new.put(None)

    def wait_for(self, pattern: str) -> re.Match[str]:
        """The first line (from now on) that matches ``pattern``."""
        deadline = time.monotonic() + LINE_TIMEOUT_S
        while True:
            try:
                line = self._new.get(timeout=max(0.01, deadline - time.monotonic()))
            except queue.Empty:
                raise AssertionError(f"no {pattern!r} in {LINE_TIMEOUT_S:g} s:\n{''.join(self.lines)}") from None
            if line is None:
                raise AssertionError(f"exited before {pattern!r}:\n{''.join(self.lines)}")
            self.lines.append(line)
            if match := re.search(pattern, line):
                return match

    def finish(self) -> int:
        code = self.proc.wait(EXIT_TIMEOUT_S)
        while (line := self._new.get(timeout=EXIT_TIMEOUT_S)) is not None:
            self.lines.append(line)
        return code

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()

    def transitions(self) -> list[tuple[str, str, str]]:
        return [m.groups() for line in self.lines if (m := _TRANSITION.search(line))]

    def entered_unspoilt(self, mode: str) -> bool | None:
        """Waits for the transition into ``mode``: True, or None if one that spoils the flight
        came first (``hw_stack.spoils``: a loaded machine starved a real-time run into a hold)."""
        while True:
            from_mode, to_mode, reason = self.wait_for(_TRANSITION.pattern).groups()
            if to_mode == mode:
                return True
            if spoils(Mode(from_mode), Mode(to_mode), reason):
                return None


def signalled_demo(tmp_path: Path, speed: str = "4") -> Process:
    """The grab scenario, paced (a virtual clock: the same modes at any pace) ``speed``× real time."""
    return Process(demo_command("--scenario", "grab", "--seed", "4", "--speed", speed, "--duration", "60", "-v",
                                "--record", str(tmp_path / "run.mcap"), "--summary", str(tmp_path / "s.json")))


@fault("SIGINT/SIGTERM mid-flight", "sim", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("sig, mode", [
    (signal.SIGTERM, "HOVER"), (signal.SIGINT, "SLINGSHOT"), (signal.SIGINT, "PROJECTILE"),
    (signal.SIGTERM, "SEARCH"), (signal.SIGINT, "RETURN"),
])
def test_a_signal_mid_flight_lands_closes_the_recording_and_exits_128_plus_n(
    tmp_path: Path, sig: signal.Signals, mode: str,
) -> None:
    demo = signalled_demo(tmp_path)
    try:
        demo.wait_for(rf" -> {mode}: ")
        demo.proc.send_signal(sig)
        code = demo.finish()
    finally:
        demo.kill()
    out = "".join(demo.lines)
    assert code == 128 + sig and "Traceback" not in out, out
    assert f"{sig.name}: landing and shutting down" in out
    # landed from the mode it was signalled in, on the operator's land request, then motors off
    landing = demo.transitions()[-2:]
    assert landing[0][:2] == (mode, "LANDING") and landing[0][2].startswith("land: requested"), landing
    assert landing[1][:2] == ("LANDING", "IDLE") and landing[1][2].startswith("landed"), landing
    assert re.search(rf"demo stopped \({sig.name}\): drone landed \(was {mode}, now IDLE\); "
                     r"recording closed: .*run\.mcap \(\d+ records\); exit " + str(128 + sig), out), out
    # the recording was closed (a footer), holds the landing, and replays to the same transitions
    replayed = asyncio.run(replay_file(tmp_path / "run.mcap", ReplayOptions())).summary()
    assert not replayed["source"]["truncated"] and replayed["decode_errors"] == 0
    assert replayed["recording"]["transitions_match"] and replayed["recording"]["flight_commands_match"]
    recorded = [(tr["from"], tr["to"]) for tr in replayed["recording"]["transitions"]]
    assert recorded[-2:] == [(mode, "LANDING"), ("LANDING", "IDLE")]


def test_a_second_signal_forces_the_exit_at_once(tmp_path: Path) -> None:
    demo = signalled_demo(tmp_path, speed="2")  # the landing outlasts the second signal
    try:
        demo.wait_for(r" -> HOVER: ")
        demo.proc.send_signal(signal.SIGINT)
        demo.wait_for(r"SIGINT: landing and shutting down")
        demo.proc.send_signal(signal.SIGTERM)
        code = demo.finish()
    finally:
        demo.kill()
    out = "".join(demo.lines)
    assert code == 128 + signal.SIGTERM and "second signal (SIGTERM): forcing exit now" in out, out
    assert "demo stopped" not in out and "Traceback" not in out  # no landing wait, no clean close
    assert ("LANDING", "IDLE") not in [t[:2] for t in demo.transitions()]
    # as after a kill -9: no footer, but every whole flush replays
    replayed = asyncio.run(replay_file(tmp_path / "run.mcap", ReplayOptions())).summary()
    assert replayed["source"]["truncated"] and replayed["recording"]["transitions_match"]
    assert "TAKEOFF" in replayed["modes_visited"]


# ----- serve: the real CLI against the simulator inside a MAVLink or CRTP peer (in this process) -----

SERVE_TOKEN = "signal-test"
LINK_SETTINGS = {"mavlink": {"drone.link_timeout_s": 2.5}, "crazyflie": {}}  # 2.5 s: configs/mavlink.toml


def serve_config(link: str) -> str:
    """serve's TOML: the link, ephemeral ports, and the staleness limits real-time flights on
    this shared machine get in-process too (``hw_stack.paced_config`` at 1×)."""
    drone = "".join(f"{key.removeprefix('drone.')} = {value}\n" for key, value in LINK_SETTINGS[link].items())
    safety = paced_config(SlingDroneConfig(), 1.0).safety
    return (f'[drone]\nlink = "{link}"\n{drone}[mocap]\nport = 0\n[feed]\nport = 0\n'
            f"[safety]\nmocap_stale_s = {safety.mocap_stale_s!r}\ntelemetry_stale_s = {safety.telemetry_stale_s!r}\n")


async def fly_the_sim(sim: SimWorld, mocap_port: int) -> None:
    """The vehicle's world in real time: physics stepped, its Vicon datagrams sent to serve."""
    loop = asyncio.get_running_loop()
    period_s = 1.0 / sim.config.mocap.rate_hz
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.connect(("127.0.0.1", mocap_port))
        t0_s = loop.time()
        while True:
            t_s = loop.time() - t0_s
            for data in sim.mocap_datagrams(t_s):
                sock.send(data)
            sim.telemetry(t_s)  # drained: the peer reports the state itself
            await asyncio.sleep(period_s)


async def take_off_through_the_feed(feed_url: str) -> None:
    """The operator's take-off, as a headset asks for it (refused until mocap is fresh)."""
    async with websockets.connect(feed_url) as ws:
        for attempt in itertools.count():
            await ws.send(json.dumps({"op": "call_service", "service": "/slingdrone/takeoff",
                                      "args": {"token": SERVE_TOKEN}, "id": attempt}))
            reply = json.loads(await ws.recv())
            if reply.get("values", {}).get("message") == "accepted":
                return
            await asyncio.sleep(0.2)


# A signal in each mode, SIGINT and SIGTERM taking turns (both reach the same handler).
SIGNAL_IN_EVERY_MODE = [(signal.SIGTERM, "HOVER"), (signal.SIGINT, "SLINGSHOT"), (signal.SIGINT, "PROJECTILE"),
                        (signal.SIGTERM, "SEARCH"), (signal.SIGTERM, "RETURN")]


@fault("SIGINT/SIGTERM mid-flight", "mavlink", "HOVER", "SLINGSHOT", "PROJECTILE", "SEARCH", "RETURN")
@pytest.mark.parametrize("sig, mode", SIGNAL_IN_EVERY_MODE)
def test_a_signal_makes_serve_land_the_vehicle_close_and_exit_128_plus_n(
    tmp_path: Path, sig: signal.Signals, mode: str,
) -> None:
    asyncio.run(serve_signalled(tmp_path, sig, mode, "mavlink", assert_one_nav_land_flown))  # sync: the matrix check reads plain defs


@contextlib.asynccontextmanager
async def serving(tmp_path: Path, link: str = "mavlink") -> AsyncIterator[tuple[Process, SimWorld, SimVehicle, Any]]:
    """serve flying the grab scenario's sim inside a MAVLink (or CRTP) peer, taken off through
    the feed: (serve, the sim, the vehicle, its peer)."""
    sim = SimWorld(grab_config(**{"sim.seed": 4, "drone.link": link, **LINK_SETTINGS[link]}))
    vehicle = SimVehicle(sim)
    peer: Any
    if link == "mavlink":
        peer = MavlinkPeer(vehicle, vehicle, autopilot="ardupilot")
        await peer.start()
    else:
        peer = await start_peer(provider=vehicle, sink=vehicle)
    (tmp_path / "serve.toml").write_text(serve_config(link))
    serve = Process([sys.executable, "-m", "slingdrone_server", "serve", "--config", str(tmp_path / "serve.toml"),
                     "--uri", peer.uri, "--no-viewer", "--token", SERVE_TOKEN, "-v",
                     "--record", str(tmp_path / "serve.mcap")])
    flying: asyncio.Task[None] | None = None
    try:
        feed = await asyncio.to_thread(serve.wait_for, r"feed:\s+(ws://\S+)")
        mocap = await asyncio.to_thread(serve.wait_for, r"mocap:\s+vicon on [\d.]+:(\d+)")
        flying = asyncio.get_running_loop().create_task(fly_the_sim(sim, int(mocap.group(1))))
        await asyncio.wait_for(take_off_through_the_feed(feed.group(1)), LINE_TIMEOUT_S)
        yield serve, sim, vehicle, peer
    finally:
        serve.kill()
        if flying is not None:
            flying.cancel()
        await peer.close()


def assert_one_nav_land_flown(sim: SimWorld, vehicle: SimVehicle, peer: MavlinkPeer) -> None:
    """The vehicle was told to land, over MAVLink, once, and did: on the floor, disarmed by its
    autopilot; from the NAV_LAND on, no set-point (the stream of the hold or the plan stopped)."""
    nav_land = peer.commands(mav2.MAV_CMD_NAV_LAND)
    assert len(nav_land) == 1
    rest = peer.received[peer.received.index(nav_land[0]):]
    assert [m for m in rest if m.type == "SET_POSITION_TARGET_LOCAL_NED"] == []
    assert [cmd for _, cmd in vehicle.log.applied if isinstance(cmd, Land)]
    assert sim.world.drone_position_m[2] < 0.05


async def serve_signalled(
    tmp_path: Path, sig: signal.Signals, mode: str, link: str,
    landed: Callable[[SimWorld, SimVehicle, Any], None],
) -> None:
    """serve flies the grab scenario over ``link`` (real time: serve's clock is the loop's) until
    ``mode``, is signalled, lands (``landed`` checks what the peer got), closes and exits. A run
    spoilt before ``mode`` is flown afresh in a folder of its own (``hw_stack.unspoilt_run``)."""
    folders: list[Path] = []

    def fresh_serving() -> contextlib.AbstractAsyncContextManager[tuple[Process, SimWorld, SimVehicle, Any]]:
        folders.append(folder := tmp_path / f"run{len(folders)}")
        folder.mkdir()
        return serving(folder, link)

    async with unspoilt_run(fresh_serving, lambda run: asyncio.to_thread(run[0].entered_unspoilt, mode),
                            lambda run: run[0].transitions()) as ((serve, sim, vehicle, peer), _):
        serve.proc.send_signal(sig)
        code = await asyncio.to_thread(serve.finish)
    out = "".join(serve.lines)
    assert code == 128 + sig and "Traceback" not in out, out
    stopped = re.search(rf"serve stopped \({sig.name}\): drone landed \(was (\w+), now IDLE\); recording closed: "
                        rf".*serve\.mcap \(\d+ records\); link closed; exit {128 + sig}", out)
    assert stopped, out
    was = stopped.group(1)  # ``mode``, unless the flight moved on before the signal was handled
    trs = [t[:2] for t in serve.transitions()]
    between = trs[trs.index(next(t for t in trs if t[1] == mode)) + 1:-2]
    assert [t[0] for t in between] == [mode, *[t[1] for t in between]][:len(between)] and (
        was == (between[-1][1] if between else mode)), (mode, was, trs)  # one path on, no landing in it
    landing = serve.transitions()[-2:]
    assert landing[0][:2] == (was, "LANDING") and landing[0][2].startswith("land: requested"), landing
    assert landing[1][:2] == ("LANDING", "IDLE"), landing
    landed(sim, vehicle, peer)
    replayed = (await replay_file(folders[-1] / "serve.mcap", ReplayOptions())).summary()
    assert not replayed["source"]["truncated"] and replayed["recording"]["transitions_match"]
    assert [(t["from"], t["to"]) for t in replayed["recording"]["transitions"]][-2:] == [
        (was, "LANDING"), ("LANDING", "IDLE")]

