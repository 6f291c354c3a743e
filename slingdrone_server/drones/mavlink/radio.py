"""The open pymavlink connection on the asyncio loop: reading, our GCS HEARTBEAT, the watchdog.

No threads: pymavlink's sockets (and pyserial with ``timeout=0``) are non-blocking, so the
connection's fd is polled by the loop (``loop.add_reader``) and every message is fed to the
:class:`VehicleView` on the loop thread; sends happen there too. Only opening the connection
(which can block for tcp:/serial) runs in an executor. The watchdog fires when the vehicle's
HEARTBEAT has been missing for ``silence_s``; when it ran far past its deadline the process
was not running (``drones/watchdog.py``), so it re-arms once instead.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any

from ...errors import LinkLost
from ..watchdog import SilenceWatch
from . import wire
from .view import Event, VehicleView
from .wire import mav2

HEARTBEAT_PERIOD_S = 1.0
_MAX_MESSAGES_PER_WAKE = 64

OnEvent = Callable[[Event, Any], None]  # (what the message was, the pymavlink message)
OnLost = Callable[[LinkLost], None]


class Radio:
    """One connection from open to close; the link learns what arrives through ``on_event``."""

    def __init__(
        self, conn: Any, uri: str, view: VehicleView, now: Callable[[], float], silence_s: float,
        on_event: OnEvent, on_lost: OnLost,
    ) -> None:
        self._loop = asyncio.get_running_loop()
        self._conn = conn
        self._uri = uri
        self._view = view
        self._now = now
        self._silence_s = silence_s
        self._on_event = on_event
        self._on_lost = on_lost
        self._watchdog: asyncio.TimerHandle | None = None
        self._silence = SilenceWatch(uri)
        self.watchdog_overslept = 0  # the watchdog ran late (process suspended): re-armed, not lost
        self._lost = False  # reported once; reading goes on (the fd must be drained)
        self._closed = False
        self._loop.add_reader(conn.fd, self._on_readable)
        self._heartbeat = self._loop.create_task(self._heartbeat_forever())

    @classmethod
    async def open(
        cls, uri: str, source: tuple[int, int], view: VehicleView, now: Callable[[], float] | None,
        silence_s: float, on_event: OnEvent, on_lost: OnLost,
    ) -> Radio:
        loop = asyncio.get_running_loop()
        conn = await loop.run_in_executor(None, wire.open_connection, uri, *source)
        return cls(conn, uri, view, now or loop.time, silence_s, on_event, on_lost)

    @property
    def mav(self) -> Any:
        """pymavlink's MAVLink codec: its ``*_send`` methods write to the connection."""
        return self._conn.mav

    async def close(self) -> None:
        self._closed = self._lost = True  # no more watchdog, no more callbacks
        if self._watchdog is not None:
            self._watchdog.cancel()
        self._heartbeat.cancel()
        await asyncio.gather(self._heartbeat, return_exceptions=True)
        self._loop.remove_reader(self._conn.fd)
        self._conn.close()

    async def _heartbeat_forever(self) -> None:
        """Our GCS HEARTBEAT at 1 Hz: the vehicle's GCS-link-loss failsafe watches it."""
        while True:
            self.mav.heartbeat_send(mav2.MAV_TYPE_GCS, mav2.MAV_AUTOPILOT_INVALID, 0, 0, mav2.MAV_STATE_ACTIVE)
            self._view.stats.heartbeats_sent += 1
            await asyncio.sleep(HEARTBEAT_PERIOD_S)

    def _on_readable(self) -> None:
        for _ in range(_MAX_MESSAGES_PER_WAKE):
            if self._closed:  # a wake scheduled by call_soon before close()
                return
            try:
                msg = self._conn.recv_msg()
            except OSError as exc:
                self._lose(LinkLost(f"{self._uri}: receive failed: {exc}"))
                return
            except mav2.MAVError:  # robust parsing turns most garbage into BAD_DATA, not all
                self._view.stats.bad_data += 1
                continue
            if msg is None:
                return
            event = self._view.feed(self._now(), msg)
            if event is Event.HEARTBEAT:
                self._kick_watchdog()
            self._on_event(event, msg)
        self._loop.call_soon(self._on_readable)  # more may sit in pymavlink's buffer

    def _kick_watchdog(self) -> None:
        if self._lost:
            return
        self._silence.heard()
        self._arm_watchdog()

    def _arm_watchdog(self) -> None:
        if self._watchdog is not None:
            self._watchdog.cancel()
        self._watchdog = self._loop.call_later(self._silence_s, self._on_silence)

    def _on_silence(self) -> None:
        assert self._watchdog is not None  # the handle that just ran
        if not self._silence.proven(self._watchdog.when(), self._loop.time()):
            self.watchdog_overslept += 1
            self._arm_watchdog()
            return
        vehicle = self._view.vehicle
        system = f"system {vehicle.system}" if vehicle is not None else "the vehicle"
        self._lose(LinkLost(f"{self._uri}: no HEARTBEAT from {system} for {self._silence_s} s"))

    def _lose(self, exc: LinkLost) -> None:
        if not self._lost:
            self._lost = True
            if self._watchdog is not None:
                self._watchdog.cancel()
            self._on_lost(exc)
