"""The simulator's side of the demo: steps the sim world on a virtual clock and talks to the
daemon only through its normal edges — real Vicon UDP datagrams to the mocap receiver on
127.0.0.1 and telemetry through the sim DroneLink — so the daemon cannot tell it is a sim.

Lockstep: each 10 ms mocap period the master steps physics, sends the datagrams, waits until
the receiver has taken them, hands telemetry to the link, then advances the daemon's ticks.
``speed=None`` runs as fast as the CPU allows (headless tests, deterministic); a number paces
the loop to that multiple of wall-clock time (1.0 for the interactive demo).
"""

from __future__ import annotations

import asyncio
import socket
from dataclasses import dataclass, field

from .core.geometry import norm, sub
from .core.requests import TakeOffRequest
from .core.snapshot import Mode
from .daemon import Daemon
from .drones.sim import SimLink
from .sim.loop import SimWorld

TAKEOFF_AFTER_S = 0.5  # let mocap and fusion settle before asking for a takeoff
RECEIVE_TIMEOUT_S = 2.0
YIELD_EVERY_STEPS = 3  # at max speed, let the viewer/feed tasks run this often


@dataclass(slots=True)
class SimRunStats:
    sim_t_s: float = 0.0
    datagrams_sent: int = 0
    datagrams_lost: int = 0
    predicted_vs_actual_end_m: list[float] = field(default_factory=list)


class SimMaster:
    def __init__(
        self, sim: SimWorld, daemon: Daemon, link: SimLink, mocap_port: int, speed: float | None
    ) -> None:
        self.sim = sim
        self.daemon = daemon
        self.link = link
        self.speed = speed
        self.t_s = 0.0
        self.stats = SimRunStats()
        self._port = mocap_port
        self._received = 0
        self._arrived = asyncio.Event()
        self._takeoff_requested = False
        self._flying_to: tuple[float, float, float] | None = None

    def now(self) -> float:
        """The virtual clock every part of the demo is stamped with."""
        return self.t_s

    def on_datagram(self, _t_s: float, _sender: str, _data: bytes) -> None:
        self._received += 1
        self._arrived.set()

    async def run(self, duration_s: float | None, stop: asyncio.Event) -> None:
        loop = asyncio.get_running_loop()
        period_s = 1.0 / self.sim.config.mocap.rate_hz
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            sock.connect(("127.0.0.1", self._port))
            sock.setblocking(False)
            wall0 = loop.time()
            step = 0
            while not stop.is_set() and (duration_s is None or self.t_s < duration_s):
                step += 1
                self.t_s = step * period_s
                await self._send_mocap(sock)
                for tel in self.sim.telemetry(self.t_s):
                    self.link.push_telemetry(tel)
                await self._let_link_drain()
                self._maybe_take_off()
                await self.daemon.advance_to(self.t_s, wait_for_link=True)
                self._watch_flight()
                if self.speed is not None:
                    await asyncio.sleep(max(0.0, wall0 + self.t_s / self.speed - loop.time()))
                elif step % YIELD_EVERY_STEPS == 0:
                    await asyncio.sleep(0)
        self.stats.sim_t_s = self.t_s

    async def _send_mocap(self, sock: socket.socket) -> None:
        datagrams = self.sim.mocap_datagrams(self.t_s)
        expected = self._received + len(datagrams)
        for data in datagrams:
            sock.send(data)
        self.stats.datagrams_sent += len(datagrams)
        while self._received < expected:
            self._arrived.clear()
            try:
                await asyncio.wait_for(self._arrived.wait(), RECEIVE_TIMEOUT_S)
            except TimeoutError:
                self.stats.datagrams_lost += expected - self._received
                self._received = expected
                return

    async def _let_link_drain(self) -> None:
        while self.link.pending_telemetry:
            await asyncio.sleep(0)

    def _maybe_take_off(self) -> None:
        snapshot = self.daemon.last_snapshot
        if self._takeoff_requested or not self.sim.wants_takeoff or self.t_s < TAKEOFF_AFTER_S:
            return
        if snapshot is not None and snapshot.mode is Mode.IDLE:
            self._takeoff_requested = self.daemon.request(TakeOffRequest()) is None

    def _watch_flight(self) -> None:
        """Predicted-vs-actual end: where the frozen trajectory ended vs where the drone got."""
        snapshot = self.daemon.last_snapshot
        if snapshot is None:
            return
        if snapshot.mode is Mode.PROJECTILE and snapshot.target_m is not None:
            self._flying_to = snapshot.target_m
        elif self._flying_to is not None and snapshot.mode is not Mode.PROJECTILE:
            drone = self.sim.world.drone_position_m
            err = norm(sub((drone[0], drone[1], 0.0), (self._flying_to[0], self._flying_to[1], 0.0)))
            self.stats.predicted_vs_actual_end_m.append(round(err, 4))
            self._flying_to = None
