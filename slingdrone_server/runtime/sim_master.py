"""The simulator's side of the demo: steps the sim world on a virtual clock and talks to the
daemon only through its normal edges — real Vicon UDP datagrams to the mocap receiver on
127.0.0.1 and telemetry through the sim DroneLink — so the daemon cannot tell it is a sim.

Lockstep: each 10 ms mocap period the master steps physics, sends the datagrams, waits until
the receiver has taken them (it observes the daemon's datagrams), hands telemetry to the link,
then advances the daemon's ticks (at the demo's pace, a quarter period after the frame). The
pace is the :class:`~.clock.SimClock`'s: ``speed=None`` runs as fast as the CPU allows
(headless tests, deterministic); a number paces the loop to that multiple of wall-clock time
(1.0 for the interactive demo).

Behind a real vehicle protocol (a CRTP or MAVLink peer wrapping this sim, reached through
cflib or pymavlink) two things change: ``push_telemetry=False`` (the vehicle reports over its
own protocol; the daemon reads ``link.telemetry()`` as in serve) and a ``SimClock`` with
``wall_clock=True`` (those libraries run their own threads in real time, so every stamp —
mocap frames, telemetry, ticks — is the paced wall time since ``run()`` began, the sim is
stepped up to it but never ahead, and ticks do not wait for the link: a slow trajectory
upload must not freeze the world the mocap shows).
"""

from __future__ import annotations

import asyncio
import socket
from dataclasses import dataclass, field

from ..core.geometry import norm, sub
from ..core.requests import TakeOffRequest
from ..core.snapshot import Mode
from ..drones.base import DroneLink
from ..drones.sim import SimLink
from ..outputs.base import NullObserver
from ..sim.loop import SimWorld
from .clock import SimClock
from .daemon import Daemon

TAKEOFF_AFTER_S = 0.5  # let mocap and fusion settle before asking for a takeoff
RECEIVE_TIMEOUT_S = 2.0
YIELD_EVERY_STEPS = 3  # at max speed, let the viewer/feed tasks run this often
TICK_AFTER_FRAME_PERIODS = 0.25  # paced: past the frame's send, and a 3.4 ms tick p99 still ends 4 ms early


@dataclass(slots=True)
class SimRunStats:
    sim_t_s: float = 0.0
    datagrams_sent: int = 0
    datagrams_lost: int = 0
    datagrams_withheld: int = 0  # sampled while ``mocap_paused``: never sent
    predicted_vs_actual_end_m: list[float] = field(default_factory=list)


class SimMaster(NullObserver):
    """Steps the sim on ``clock``; an :class:`Observer` of the daemon, to see datagrams arrive."""

    def __init__(
        self, sim: SimWorld, daemon: Daemon, link: DroneLink, clock: SimClock,
        *, push_telemetry: bool = True,
    ) -> None:
        sim_link = link if isinstance(link, SimLink) else None
        if push_telemetry and sim_link is None:
            raise TypeError(f"push_telemetry needs the in-process SimLink, not {type(link).__name__}")
        self.sim = sim
        self.daemon = daemon
        self.link = link
        self.clock = clock
        self.mocap_paused = False  # fault injection: a dead Vicon (frames sampled, none sent)
        self._pushed_to = sim_link if push_telemetry else None
        self.stats = SimRunStats()
        self._received = 0
        self._arrived = asyncio.Event()
        self._takeoff_requested = False
        self._flying_to: tuple[float, float, float] | None = None

    @property
    def t_s(self) -> float:
        """The simulated time stepped to so far."""
        return self.clock.t_s

    def now(self) -> float:
        """The clock every part is stamped with: virtual ``t_s``, or the paced wall time."""
        return self.clock.now()

    def on_datagram(self, t_s: float, sender: str, port: int, data: bytes) -> None:
        self._received += 1
        self._arrived.set()

    async def run(self, mocap_port: int, duration_s: float | None, stop: asyncio.Event) -> None:
        """Step until ``duration_s`` of sim time (None: until ``stop``), sending to ``mocap_port``."""
        clock = self.clock
        period_s = 1.0 / self.sim.config.mocap.rate_hz
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            sock.connect(("127.0.0.1", mocap_port))
            sock.setblocking(False)
            clock.start()
            step = 0
            while not stop.is_set() and (duration_s is None or clock.t_s < duration_s):
                step += 1
                clock.t_s = step * period_s
                if clock.wall_clock:
                    await clock.sleep_until(clock.t_s)  # the sim never runs ahead of the stamps
                await self._step(sock)
                if clock.speed is None and step % YIELD_EVERY_STEPS == 0:
                    await asyncio.sleep(0)
                elif clock.speed is not None and not clock.wall_clock:
                    await clock.sleep_until(clock.t_s)
        self.stats.sim_t_s = clock.t_s

    async def _step(self, sock: socket.socket) -> None:
        await self._send_mocap(sock)
        samples = self.sim.telemetry(self.t_s)  # drained either way: the buffer must not grow
        if self._pushed_to is not None:
            for tel in samples:
                self._pushed_to.push_telemetry(tel)
            await self._let_link_drain()
        self._maybe_take_off()
        await self._between_frames()
        await self.daemon.advance_to(self.now(), wait_for_link=not self.clock.wall_clock)
        self._watch_flight()

    async def _between_frames(self) -> None:
        """At the demo's pace (virtual time, real time or slower), with a tick due: wait a
        quarter mocap period first, so the tick runs in the gap before the next frame. An
        aiming tick holds the daemon's thread (and the GIL) ~2 ms; right after a frame it holds
        back viser's send of that frame (bench ``daemon``: datagram → viewer p99 3.0 → 2.1 ms).
        Virtual time does not move while it waits, so the ticks, and every stamp, are the same
        as without it. Faster paces have too little room left in a step, and behind a real
        protocol (``wall_clock``) a late step bunches the next frames: both stay as they were."""
        clock = self.clock
        if clock.speed is None or clock.speed > 1.0 or clock.wall_clock or not self.daemon.tick_due(self.now()):
            return
        await clock.sleep_until(self.t_s + TICK_AFTER_FRAME_PERIODS / self.sim.config.mocap.rate_hz)

    async def _send_mocap(self, sock: socket.socket) -> None:
        datagrams = self.sim.mocap_datagrams(self.t_s)
        if self.mocap_paused:
            self.stats.datagrams_withheld += len(datagrams)
            return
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
        assert self._pushed_to is not None
        while self._pushed_to.pending_telemetry:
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
