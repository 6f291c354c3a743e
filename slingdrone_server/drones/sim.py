"""The in-process DroneLink to the simulator: commands go straight into its firmware.

There is no radio, so nothing can be lost in transit; telemetry is pushed by whoever steps
the simulator (the daemon's master loop), stamped by the same virtual clock as the mocap
frames, and read back through the same async iterator every other backend offers.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass
from typing import Any

from ..core.vehicle import DroneCommand, EmergencyStop, Telemetry
from ..errors import CommandRejected, LinkError
from ..sim.firmware import SimFirmware
from ..sim.loop import SimWorld

TELEMETRY_QUEUE_SAMPLES = 256  # a reader this far behind gets the newest samples, not a backlog
_CLOSED = object()


@dataclass(slots=True)
class SimLinkStats:
    commands: int = 0
    rejected: int = 0
    telemetry: int = 0
    telemetry_dropped: int = 0


class SimLink:
    """``send(cmd)`` → ``firmware.apply(now(), cmd)``; ``push_telemetry`` feeds ``telemetry()``."""

    def __init__(self, firmware: SimFirmware, now: Callable[[], float]) -> None:
        self._firmware = firmware
        self._now = now
        self._queue: asyncio.Queue[object] = asyncio.Queue(maxsize=TELEMETRY_QUEUE_SAMPLES)
        self._connected = False
        self._closed = False
        self.stats = SimLinkStats()

    async def connect(self) -> None:
        if self._closed:
            raise LinkError("sim link: connect() after close()")
        self._connected = True

    async def send(self, cmd: DroneCommand) -> None:
        """Apply ``cmd`` now; raises CommandRejected as the firmware does (never for EmergencyStop)."""
        if isinstance(cmd, EmergencyStop):
            self._firmware.apply(self._now(), cmd)  # even on a closed link: it is in-process
            self.stats.commands += 1
            return
        if not self._connected or self._closed:
            raise LinkError("sim link: send() while not connected")
        try:
            self._firmware.apply(self._now(), cmd)
        except CommandRejected:
            self.stats.rejected += 1
            raise
        self.stats.commands += 1

    @property
    def pending_telemetry(self) -> int:
        """Samples pushed but not yet read (the lockstep master waits for 0)."""
        return self._queue.qsize()

    def push_telemetry(self, tel: Telemetry) -> None:
        """One sample from the simulator (e.g. ``SimWorld.telemetry(t)``); drops the oldest if full."""
        if self._closed or not self._connected:
            return
        self.stats.telemetry += 1
        self._put(tel)

    def _put(self, item: object) -> None:
        if self._queue.full():
            self._queue.get_nowait()
            self.stats.telemetry_dropped += 1
        self._queue.put_nowait(item)

    async def telemetry(self) -> AsyncIterator[Telemetry]:
        """Pushed samples in order; ends when the link is closed."""
        if not self._connected:
            raise LinkError("sim link: telemetry() before connect()")
        while True:
            item = await self._queue.get()
            if item is _CLOSED:
                return
            assert isinstance(item, Telemetry)
            yield item

    async def close(self) -> None:
        if not self._closed:
            self._closed = True
            while not self._queue.empty():
                self._queue.get_nowait()
            self._queue.put_nowait(_CLOSED)


def make_link(
    config: Any, *, world: SimWorld, now: Callable[[], float], firmware: SimFirmware | None = None
) -> SimLink:
    """Registry factory ``"sim"``: a link to ``world``'s firmware (or the one given)."""
    return SimLink(firmware if firmware is not None else world.firmware, now)
