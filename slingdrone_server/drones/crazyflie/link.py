"""Crazyflie backend: :class:`DroneLink` over cflib (radio://, usb://, udp:// URIs).

The parts: ``bridge`` (the loop ↔ cflib threads, and the e-stop gate), ``upload`` (trajectory
memory), ``convert`` (units and packing), ``cflib_edge`` (drivers, TOC cache, error lines).

Decisions:
- HoverAt → high-level ``go_to`` with a duration from the distance and ``max_speed_mps``; a
  repeated HoverAt to the same target is not re-sent (overlapping go_to's replan needlessly).
  ``reset_integral`` has no CRTP counterpart and is ignored.
- Every high-level command is preceded by ``commander.send_notify_setpoint_stop()``: cheap, and
  it hands control back to the high-level commander whoever sent low-level setpoints before.
- A trajectory upload in progress ends early (its plan never starts) when an e-stop, a newer
  motion command or the link's loss comes; after an e-stop nothing but poses goes out until
  the next TakeOff (``checks.EstopLatch`` on the loop, the bridge's gate on the worker thread).
- Link loss: cflib's ``connection_lost`` (radio/usb, or an ICMP-refused UDP peer), or no
  telemetry for ``link_timeout_s`` (cflib's UDP driver never notices a silent peer; a timeout
  run far past its deadline is a suspended process, not silence: ``drones/watchdog.py``).
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass
from functools import partial
from typing import TYPE_CHECKING

from ...config import SlingDroneConfig
from ...core.geometry import Vec3
from ...core.vehicle import (
    DroneCommand,
    EmergencyStop,
    ExternalPose,
    FlyTrajectory,
    GoTo,
    Grip,
    HoverAt,
    Land,
    Stop,
    TakeOff,
    Telemetry,
)
from ...errors import CommandRejected, ConfigError, LinkError, LinkLost
from ...newest_queue import NewestQueue
from ..base import link_settings
from ..checks import EstopLatch, check_trajectory
from ..watchdog import SilenceWatch
from . import cflib_edge
from .bridge import Bridge, settle
from .cflib_guards import close_link, guard_memory
from .convert import (
    ATTITUDE_BLOCK,
    ATTITUDE_VARS,
    STATE_BLOCK,
    STATE_VARS,
    hover_duration_s,
    log_period_ms,
    same_hover_target,
    telemetry_from_log,
    to_poly4d,
)
from .upload import TrajectoryUpload

if TYPE_CHECKING:
    from cflib.crazyflie import Crazyflie

log = logging.getLogger(__name__)

TRAJECTORY_ID = 1
TELEMETRY_QUEUE_SAMPLES = 256
CLOSE_TIMEOUT_S = 3.0  # close_link joins cflib's packet thread for up to 1 s itself
_MOTIONS = (TakeOff, Land, GoTo, HoverAt, FlyTrajectory, Stop)  # each one supersedes an upload


@dataclass(slots=True)
class CrazyflieLinkStats:
    """Counters so nothing the link drops is silent."""

    telemetry: int = 0
    telemetry_dropped: int = 0  # slow consumer: oldest samples evicted
    extpose_sent: int = 0
    hover_deduplicated: int = 0
    uploads: int = 0
    estop_sent: int = 0
    estop_failed: int = 0
    late_callbacks: int = 0  # cflib called back after the loop closed
    stray_mem_acks: int = 0  # memory write acks with no write pending (cflib_guards), dropped
    close_timeouts: int = 0  # close_link did not return in CLOSE_TIMEOUT_S: cflib's threads abandoned
    watchdog_overslept: int = 0  # the telemetry timeout ran late (process suspended): waited again


@dataclass(frozen=True, slots=True)
class _Connected:
    """What exists from connect() until close(), made together so none of it is ever missing."""

    cf: Crazyflie
    bridge: Bridge
    upload: TrajectoryUpload
    clock: Callable[[], float]  # telemetry stamps: the daemon's clock, else the loop's


class CrazyflieLink:
    """One Crazyflie behind cflib. Create, ``await connect()``, then telemetry()/send()/close()."""

    def __init__(
        self,
        uri: str,
        *,
        telemetry_rate_hz: float = 100.0,
        link_timeout_s: float = 1.0,
        connect_timeout_s: float = 20.0,
        max_speed_mps: float = 1.0,
        grip_param: str = "gripper.closed",
        toc_cache_dir: str | None = None,
        now: Callable[[], float] | None = None,
    ) -> None:
        if not uri:
            raise ConfigError("drone.uri is empty: e.g. radio://0/80/2M/E7E7E7E7E7, udp://127.0.0.1:19850")
        if grip_param.count(".") != 1:
            raise ConfigError(f"drone.grip_param = {grip_param!r} must be 'group.name'")
        self.uri = uri
        self._period_ms = log_period_ms(telemetry_rate_hz)
        self._link_timeout_s = link_timeout_s
        self._connect_timeout_s = connect_timeout_s
        self._max_speed_mps = max_speed_mps
        self._grip_param = grip_param
        self._toc_cache_dir = toc_cache_dir  # None: the XDG cache directory (cflib_edge)
        self._now = now
        self._up: _Connected | None = None
        self._queue: NewestQueue[Telemetry] = NewestQueue(TELEMETRY_QUEUE_SAMPLES)
        self._lost: LinkLost | None = None
        self._ready: asyncio.Future[None] | None = None  # pending connect()
        self._latest: dict[str, dict[str, float]] = {}
        self._position_m: Vec3 | None = None  # last logged estimate, for HoverAt durations
        self._hover_target: tuple[Vec3, float] | None = None
        self._upload_lock = asyncio.Lock()
        self._latch = EstopLatch()
        self._motions = 0  # motion commands sent so far
        self._silence = SilenceWatch(uri)
        self.stats = CrazyflieLinkStats()

    # ----- connect -----
    async def connect(self) -> None:
        """Open the link and wait for the full connection (TOCs, params) and both log blocks."""
        from cflib.crazyflie import Crazyflie

        if self._queue.ended:
            raise LinkError(f"{self.uri}: connect() after close()")
        loop = asyncio.get_running_loop()
        bridge = Bridge(loop, self._count_late_callback)
        cflib_edge.quiet_cflib_tracebacks()
        cache = self._toc_cache_dir or cflib_edge.writable_cache_dir(cflib_edge.toc_cache_dir())
        await bridge.run(cflib_edge.init_drivers_once)
        cf = Crazyflie(rw_cache=cache)
        guard_memory(cf, self._count_stray_ack)
        self._up = _Connected(cf, bridge, TrajectoryUpload(cf, bridge, self.uri), self._now or loop.time)
        ready = self._ready = bridge.loop.create_future()
        cf.fully_connected.add_callback(lambda uri: bridge.post(settle, ready, None))
        cf.connection_failed.add_callback(
            lambda uri, msg: bridge.post(settle, ready, cflib_edge.connect_failed(uri, msg)))
        cf.connection_lost.add_callback(
            lambda uri, msg: bridge.post(self._fail, LinkLost(f"{uri}: connection lost: {cflib_edge.gist(msg)}")))
        await bridge.run(cf.open_link, self.uri)
        try:
            async with asyncio.timeout(self._connect_timeout_s):
                await ready
                await self._start_logging(cf, bridge)
        except TimeoutError:
            await self._abort(cf, bridge)
            raise LinkError(
                f"{self.uri}: no full connection (log/param TOC, params, log blocks) "
                f"within {self._connect_timeout_s} s"
            ) from None
        except LinkError:
            await self._abort(cf, bridge)
            raise

    async def _abort(self, cf: Crazyflie, bridge: Bridge) -> None:
        """A failed connect: release cflib's threads and socket, leave the link unconnected."""
        self._up = None
        await self._close_cflib(cf, bridge)

    async def _start_logging(self, cf: Crazyflie, bridge: Bridge) -> None:
        from cflib.crazyflie.log import LogConfig

        started = []
        for name, variables in ((STATE_BLOCK, STATE_VARS), (ATTITUDE_BLOCK, ATTITUDE_VARS)):
            block = LogConfig(name=name, period_in_ms=self._period_ms)
            for var in variables:
                block.add_variable(var, "float")
            try:
                await bridge.run(cf.log.add_config, block)
            except (KeyError, AttributeError) as exc:
                raise LinkError(f"{self.uri}: log block {name}: {exc}") from None
            fut: asyncio.Future[None] = bridge.loop.create_future()
            block.started_cb.add_callback(lambda _b, ok, f=fut: bridge.post(_settle_started, f, ok))
            block.data_received_cb.add_callback(lambda _ts, data, conf: bridge.post(self._on_log, conf.name, data))
            await bridge.run(block.start)
            started.append(fut)
        await asyncio.gather(*started)

    def _count_late_callback(self) -> None:
        self.stats.late_callbacks += 1

    def _count_stray_ack(self) -> None:  # on cflib's packet thread: one int add, no loop call
        self.stats.stray_mem_acks += 1

    # ----- telemetry (loop thread) -----
    def _on_log(self, block: str, data: dict[str, float]) -> None:
        self._latest[block] = data
        if block != STATE_BLOCK or ATTITUDE_BLOCK not in self._latest or self._up is None:
            return
        tel = telemetry_from_log(self._up.clock(), data, self._latest[ATTITUDE_BLOCK])
        self._position_m = tel.position_m
        self.stats.telemetry += 1
        self.stats.telemetry_dropped += self._queue.put(tel)

    def _fail(self, exc: LinkLost) -> None:
        if self._lost is None:
            self._lost = exc
            log.error("%s", exc)
        if self._ready is not None:
            settle(self._ready, exc)  # lost while connecting: connect() fails now
        if self._up is not None:
            self._up.upload.interrupt(exc)
        self._queue.fail(exc)

    async def telemetry(self) -> AsyncIterator[Telemetry]:
        """Samples as they arrive; raises LinkLost on cflib link loss or ``link_timeout_s`` silence."""
        if self._up is None:
            raise LinkError(f"{self.uri}: telemetry() without a connected link")
        loop = asyncio.get_running_loop()
        while True:
            deadline_s = loop.time() + self._link_timeout_s
            try:
                async with asyncio.timeout_at(deadline_s):
                    tel = await anext(self._queue)
            except TimeoutError:
                if self._silence.proven(deadline_s, loop.time()):
                    self._fail(LinkLost(f"{self.uri}: no telemetry for {self._link_timeout_s} s"))
                else:
                    self.stats.watchdog_overslept += 1
                continue
            except StopAsyncIteration:
                return
            self._silence.heard()
            yield tel

    # ----- commands -----
    async def send(self, cmd: DroneCommand) -> None:
        """Send one command. EmergencyStop never raises; the rest raise CommandRejected/LinkLost."""
        if isinstance(cmd, EmergencyStop):
            await self._emergency_stop(cmd)
            return
        up = self._up
        if up is None:
            raise LinkError(f"{self.uri}: send() before connect()")
        if self._lost is not None:
            raise self._lost
        self._latch.admit(cmd)
        if isinstance(cmd, _MOTIONS):
            self._motions += 1  # a plan still to start after this (``_fly``) is superseded too
            up.upload.interrupt(CommandRejected(f"trajectory upload superseded by {type(cmd).__name__}"))
        hl = up.cf.high_level_commander
        match cmd:
            case ExternalPose():
                await self._send_extpose(up, cmd)
            case TakeOff(height_m=h, duration_s=d):
                self._latch.release()
                await self._hl(up, partial(hl.takeoff, h, d), reopen=True)
            case Land(duration_s=d):
                await self._hl(up, partial(hl.land, 0.0, d))
            case GoTo(position_m=(x, y, z), duration_s=d, yaw_rad=yaw):
                await self._hl(up, partial(hl.go_to, x, y, z, yaw, d))
            case HoverAt():
                await self._hover(up, cmd)
            case FlyTrajectory():
                await self._fly(up, cmd)
            case Stop():
                await self._hl(up, hl.stop)
            case Grip(closed=closed):
                await self._grip(up, closed)
            case _:
                raise CommandRejected(f"crazyflie link cannot send {type(cmd).__name__}")

    async def _send_extpose(self, up: _Connected, cmd: ExternalPose) -> None:
        if not cmd.pose.is_finite():
            raise CommandRejected("ExternalPose with a non-finite pose")
        (x, y, z), (qx, qy, qz, qw) = cmd.pose.position_m, cmd.pose.orientation
        await up.bridge.run(up.cf.extpos.send_extpose, x, y, z, qx, qy, qz, qw)
        self.stats.extpose_sent += 1

    async def _hl(self, up: _Connected, command: Callable[[], None], *, reopen: bool = False) -> None:
        """Notify-setpoint-stop then ``command``, through the e-stop gate (``reopen``: TakeOff)."""
        self._hover_target = None
        commander = up.cf.commander

        def notify_then() -> None:
            commander.send_notify_setpoint_stop()
            command()

        if not await up.bridge.run_flying(notify_then, reopen=reopen):
            raise CommandRejected("overtaken by an emergency stop: not sent")

    async def _hover(self, up: _Connected, cmd: HoverAt) -> None:
        target = (cmd.position_m, cmd.yaw_rad)
        if self._hover_target is not None and same_hover_target(self._hover_target, target):
            self.stats.hover_deduplicated += 1
            return
        duration_s = hover_duration_s(cmd.position_m, self._position_m, self._max_speed_mps)
        x, y, z = cmd.position_m
        await self._hl(up, partial(up.cf.high_level_commander.go_to, x, y, z, cmd.yaw_rad, duration_s))
        self._hover_target = target

    async def _fly(self, up: _Connected, cmd: FlyTrajectory) -> None:
        check_trajectory(cmd)
        pieces = [to_poly4d(p) for p in cmd.plan.pieces]
        hl = up.cf.high_level_commander
        mine = self._motions
        async with self._upload_lock:
            try:
                await up.upload.write(pieces)
            except LinkLost as exc:
                self._fail(exc)
                raise
            self.stats.uploads += 1
            if self._motions != mine:  # a newer motion came once the upload was done: its go_to
                raise CommandRejected("trajectory superseded by a newer motion command: not started")

            def define_and_start() -> None:
                hl.define_trajectory(TRAJECTORY_ID, 0, len(pieces))
                hl.start_trajectory(TRAJECTORY_ID, cmd.time_scale)

            await self._hl(up, define_and_start)

    async def _grip(self, up: _Connected, closed: bool) -> None:
        element = up.cf.param.toc.get_element_by_complete_name(self._grip_param)
        if element is None:
            raise CommandRejected(
                f"Grip: the Crazyflie has no parameter {self._grip_param!r} "
                "(flash the gripper deck driver or set drone.grip_param)"
            )
        try:
            await up.bridge.run(up.cf.param.set_value, self._grip_param, 1 if closed else 0)
        except (KeyError, AttributeError) as exc:  # cflib: not in TOC / read-only
            raise CommandRejected(f"Grip: {exc}") from None

    async def _emergency_stop(self, cmd: EmergencyStop) -> None:
        """Motors off. Never raises: an e-stop that throws is an e-stop that might not happen."""
        self._hover_target = None
        self._latch.trip()
        up = self._up
        if up is None:
            log.error("emergency stop (%s) with no connected Crazyflie", cmd.reason)
            self.stats.estop_failed += 1
            return
        up.upload.interrupt(CommandRejected("trajectory upload interrupted by an emergency stop"))
        try:
            sent = await up.bridge.stop(partial(cflib_edge.send_emergency_stop, up.cf))
        except Exception:  # outermost edge of the e-stop path: log, count, never propagate
            log.exception("emergency stop could not be sent to %s", self.uri)
            sent = False
        if sent:
            self.stats.estop_sent += 1
        else:
            log.error("emergency stop (%s): cflib has no open link to %s", cmd.reason, self.uri)
            self.stats.estop_failed += 1

    async def close(self) -> None:
        """Close the cflib link (it also sends a zero setpoint: motors stop) and end telemetry()."""
        self._queue.close()
        up, self._up = self._up, None
        if up is not None:
            up.upload.interrupt(LinkError(f"{self.uri}: link closed"))
            await self._close_cflib(up.cf, up.bridge)

    async def _close_cflib(self, cf: Crazyflie, bridge: Bridge) -> None:
        """``close_link``, waited for at most CLOSE_TIMEOUT_S: a close never hangs the daemon."""
        try:
            await asyncio.wait_for(bridge.run(close_link, cf), CLOSE_TIMEOUT_S)
        except TimeoutError:
            self.stats.close_timeouts += 1
            log.error("%s: cflib did not close the link within %s s; its threads are abandoned "
                      "(daemon threads: the process can still exit)", self.uri, CLOSE_TIMEOUT_S)
        bridge.shutdown()


def _settle_started(fut: asyncio.Future[None], ok: bool) -> None:
    settle(fut, None if ok else LinkError("the Crazyflie refused to start a log block"))


def make_link(config: SlingDroneConfig, **overrides: object) -> CrazyflieLink:
    """Registry factory ``"crazyflie"``: settings from ``config.drone``, any of them overridable."""
    drone = config.drone
    specific = {"max_speed_mps": drone.max_speed_mps, "grip_param": drone.grip_param}
    uri, settings = link_settings(config, specific, overrides)
    return CrazyflieLink(uri, **settings)
