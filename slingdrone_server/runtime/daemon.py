"""The daemon: the one module that knows every part and wires them on one asyncio loop.

Data flow: mocap frames and telemetry are fed to the pure core as they arrive (stamped with
the daemon's clock); ``advance_to(t_s)`` runs every tick due up to ``t_s`` — core.tick →
commands to the drone link → outputs. In live mode a timer calls ``run_live_ticks_to(loop.time())``,
which after a stall runs only the latest due tick; the simulator and replay drive
``advance_to`` from a virtual clock instead, which makes headless runs deterministic and
faster than real time.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable, Coroutine, Sequence
from dataclasses import dataclass, field

from ..config import SlingDroneConfig
from ..core.requests import LandRequest, OperatorRequest
from ..core.slingshot.machine import SlingshotCore
from ..core.slingshot.table import FLYING_MODES
from ..core.snapshot import Mode, Snapshot, Transition
from ..core.vehicle import DroneCommand, ExternalPose, Telemetry
from ..drones.base import DroneLink
from ..errors import LinkLost
from ..mocap.base import MocapFrame, MocapSource
from ..outputs.base import Observer, Output
from .command_sender import CommandSender

log = logging.getLogger(__name__)
GROUNDED = (Mode.IDLE, Mode.ESTOP)
SHUTDOWN_POLL_S = 0.05  # wall time between looks at the mode while a shutdown waits for the landing
# Live loop: more than this many tick periods behind (0.1 s at 30 Hz) is a stall (process
# suspended, VM paused, loop starved), not jitter: a loaded 2-core machine wakes the 30 Hz timer
# up to a period or two late, and 0.1 s is still under the core's 0.25 s mocap-stale limit, so
# the catch-up ticks below it see the inputs they would have seen on time.
STALL_PERIODS = 3


@dataclass(slots=True)
class DaemonStats:
    ticks: int = 0
    mocap_frames: int = 0
    telemetry_samples: int = 0
    ticks_skipped: int = 0  # live loop: ticks due during a stall, not run (only the latest is)
    stalls: int = 0
    link_lost: bool = False
    transitions: list[Transition] = field(default_factory=list)


class Daemon:
    """Core + link + outputs + observers. All methods run on the daemon's loop thread.

    ``outputs`` and ``observers`` are lists the stack builder fills before ``start()``.
    """

    def __init__(
        self,
        config: SlingDroneConfig,
        link: DroneLink,
        outputs: Sequence[Output] = (),
        now: Callable[[], float] | None = None,
        observers: Sequence[Observer] = (),
    ) -> None:
        self.config = config
        self.core = SlingshotCore(config)
        self.link = link
        self.outputs = list(outputs)
        self.observers = list(observers)
        self._now = now
        self._period_s = 1.0 / config.loop.tick_rate_hz
        self._next_tick_s: float | None = None
        self._live = False  # ticked by the live loop: a stall skips ticks (run_live_ticks_to)
        self.sender = CommandSender(link, on_sent=self._command_sent)
        self.stats = DaemonStats()
        self.last_snapshot: Snapshot | None = None
        self._tasks: list[asyncio.Task[None]] = []

    # ----- clock -----
    def now(self) -> float:
        return self._now() if self._now is not None else asyncio.get_running_loop().time()

    # ----- inputs -----
    def on_datagram(self, t_s: float, sender: str, port: int, data: bytes) -> None:
        """A raw mocap datagram, before it is decoded: only observers (the recorder) see it."""
        self._tick_after_stall(t_s)
        for obs in self.observers:
            obs.on_datagram(t_s, sender, port, data)

    def on_mocap_frame(self, frame: MocapFrame) -> None:
        self._tick_after_stall(frame.t_s)
        self.stats.mocap_frames += 1
        for obs in self.observers:
            obs.on_frame(frame)
        self.core.feed_mocap(frame.t_s, frame.bodies, frame_number=frame.frame_number)
        drone = frame.bodies.get(self.config.mocap.drone_body)
        if drone is not None and self.core.pose_for_vehicle:  # no gated jump, no doubted track
            self.sender.submit(ExternalPose(frame.t_s, drone))
        self._send_commands()  # a tilt e-stop, a release's launch: fired on the sample, sent now

    def on_telemetry(self, tel: Telemetry) -> None:
        self._tick_after_stall(tel.t_s)
        self.stats.telemetry_samples += 1
        for obs in self.observers:
            obs.on_telemetry(tel)
        self.core.feed_telemetry(tel)
        self._send_commands()

    def request(self, req: OperatorRequest, t_s: float | None = None) -> str | None:
        """Operator request from an output (viewer button, feed service); None = accepted.

        Stamped ``t_s`` when given (replay: the recorded time), else the daemon's clock.
        """
        t_s = self.now() if t_s is None else t_s
        refusal = self.core.request(t_s, req)
        for obs in self.observers:
            obs.on_request(t_s, req, refusal)
        return refusal

    # ----- the tick -----
    async def advance_to(self, t_s: float, *, wait_for_link: bool = False) -> None:
        """Run every tick due up to ``t_s``; with ``wait_for_link``, until the link took them."""
        self.run_ticks_to(t_s)
        if wait_for_link:
            await self.sender.flush()

    def tick_due(self, t_s: float) -> bool:
        """Would ``advance_to(t_s)`` run a tick?"""
        return self._next_tick_s is None or self._next_tick_s <= t_s

    def run_ticks_to(self, t_s: float) -> None:
        """The ticks of ``advance_to`` alone (replay calls it ~120 times per recorded second)."""
        if self._next_tick_s is None:
            self._next_tick_s = t_s
        while self._next_tick_s <= t_s:
            self._tick(self._next_tick_s)
            self._next_tick_s += self._period_s

    def run_live_ticks_to(self, t_s: float) -> None:
        """The live loop's ticks: after a stall only the latest due tick runs, at ``t_s``.

        The ticks missed while the process was not running had no inputs (the datagrams and the
        link's data wait in their sockets), so replaying them would run the core's timers on
        nothing: mocap stale, HOVER → LANDING → IDLE "landed" in a few ms while the drone still
        flies. Replay and the simulator keep ``run_ticks_to``: every tick, bit for bit.
        """
        self._live = True
        if not self._tick_after_stall(t_s):
            self.run_ticks_to(t_s)

    def _tick_after_stall(self, t_s: float) -> bool:
        """Live only: if a stall left ticks due, count them and run one at ``t_s``; True if so.

        Inputs call it too, before they are fed: whichever callback the resumed loop runs first,
        the one tick sees what the core knew when the stall began (its mocap 5 s old: the rules
        hold or land as if the ticks had run on time, not on data that sat 5 s in a socket),
        and a recording holds that tick before the input, so it replays the same.
        """
        due_s = self._next_tick_s
        if not self._live or due_s is None or t_s - due_s <= STALL_PERIODS * self._period_s:
            return False
        skipped = int((t_s - due_s) / self._period_s)  # the due ticks are these + the one run
        self.stats.ticks_skipped += skipped
        self.stats.stalls += 1
        log.warning("loop stalled %.2f s (process suspended or starved): %d ticks skipped, one run at %.3f",
                    t_s - due_s, skipped, t_s)
        self.tick_at(t_s)
        return True

    def tick_at(self, t_s: float) -> None:
        """Run one tick at exactly ``t_s``: replay reproduces a recording's tick times bit for bit."""
        self._tick(t_s)
        self._next_tick_s = t_s + self._period_s

    def _tick(self, t_s: float) -> None:
        snapshot = self.core.tick(t_s)
        self._send_commands()
        transitions = self.core.transitions()
        for tr in transitions:
            log.info("%.3f %s -> %s: %s", tr.t_s, tr.from_mode.value, tr.to_mode.value, tr.reason)
        self.stats.transitions.extend(transitions)
        self.stats.ticks += 1
        self.last_snapshot = snapshot
        for out in self.outputs:
            try:
                out.publish(snapshot, transitions)
            except Exception:  # an output bug must not stop flight control
                log.exception("output %s failed to publish", type(out).__name__)

    def _send_commands(self) -> None:
        for cmd in self.core.commands_to_send():
            self.sender.submit(cmd)

    def _command_sent(self, cmd: DroneCommand) -> None:
        if self.observers:
            t_s = self.now()
            for obs in self.observers:
                obs.on_command(t_s, cmd)

    # ----- lifecycle -----
    async def start(self) -> None:
        self.sender.start()
        for out in self.outputs:
            await out.start()

    async def stop(self) -> None:
        for task in self._tasks:
            task.cancel()
        await asyncio.gather(*self._tasks, return_exceptions=True)
        await self.sender.flush()
        await self.sender.stop()
        for out in reversed(self.outputs):
            await out.stop()

    async def land_and_wait(self, grace_s: float) -> bool:
        """Shutdown: land a flying drone (every flying mode takes the request, TAKEOFF too)
        and wait until it is down (IDLE, or ESTOP), at most ``drone.land_duration_s + grace_s``
        on the daemon's clock; True if it is down. Something else keeps ticking meanwhile (the
        live timer, or the sim); an autoland already under way is simply waited for.
        """
        deadline_s = self.now() + self.config.drone.land_duration_s + grace_s
        if self.core.mode in FLYING_MODES:
            self.request(LandRequest())
        while self.core.mode not in GROUNDED:
            if self.now() >= deadline_s:
                return False
            await asyncio.sleep(SHUTDOWN_POLL_S)
        return True

    def spawn(self, coro: Coroutine[object, object, None], name: str) -> None:
        self._tasks.append(asyncio.get_running_loop().create_task(coro, name=name))

    async def consume_mocap(self, source: MocapSource) -> None:
        async for frame in source.frames():
            self.on_mocap_frame(frame)

    async def consume_telemetry(self) -> None:
        try:
            async for tel in self.link.telemetry():
                self.on_telemetry(tel)
        except LinkLost as exc:
            self.stats.link_lost = True
            log.error("drone link lost: %s — the core's stale-telemetry rule takes over", exc)

    async def tick_forever(self) -> None:
        """Live mode: tick at the configured rate on the loop's monotonic clock (a stall skips)."""
        loop = asyncio.get_running_loop()
        next_t = loop.time()
        while True:
            self.run_live_ticks_to(self.now())
            next_t = max(next_t + self._period_s, loop.time())  # after a stall: no burst of wake-ups
            await asyncio.sleep(next_t - loop.time())
