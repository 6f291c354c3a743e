"""Writing Poly4D pieces into the Crazyflie's trajectory memory, with a wait that can end early.

cflib's ``write_data`` answers through callbacks on its threads; the link waits for them here.
The wait ends with the answer, after ``UPLOAD_TIMEOUT_S`` (LinkLost: cflib keeps a stuck write
at the head of its queue, so later uploads would hang too), or at once when :meth:`interrupt`
is called — by an emergency stop, a newer command, or the link's loss — so nothing ever waits
behind an upload that a silent Crazyflie will not answer. A timeout handled far past its
deadline proves nothing (the process was suspended: the answer may sit unread in the socket),
so it waits once more, as the link's silence watchdog does (``drones/watchdog.py``).
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import TYPE_CHECKING

from ...errors import CommandRejected, LinkError, LinkLost
from ..watchdog import SilenceWatch
from .bridge import Bridge, settle
from .convert import POLY4D_BYTES

if TYPE_CHECKING:
    from cflib.crazyflie import Crazyflie
    from cflib.crazyflie.mem import Poly4D

UPLOAD_TIMEOUT_S = 5.0


class TrajectoryUpload:
    def __init__(self, cf: Crazyflie, bridge: Bridge, uri: str) -> None:
        self._cf = cf
        self._bridge = bridge
        self._uri = uri
        self._waiting: asyncio.Future[None] | None = None

    def interrupt(self, exc: LinkError) -> None:
        """End the upload now waiting (if any) with ``exc``; its plan is never started."""
        if self._waiting is not None:
            settle(self._waiting, exc)

    async def write(self, pieces: list[Poly4D]) -> None:
        """Upload ``pieces`` at offset 0; CommandRejected if they do not fit or are refused."""
        from cflib.crazyflie.mem import MemoryElement

        mems = self._cf.mem.get_mems(MemoryElement.TYPE_TRAJ)
        if not mems:
            raise CommandRejected(f"{self._uri}: the Crazyflie reports no trajectory memory")
        mem = mems[0]
        if len(pieces) * POLY4D_BYTES > mem.size:
            raise CommandRejected(
                f"trajectory of {len(pieces)} pieces needs {len(pieces) * POLY4D_BYTES} B; "
                f"the trajectory memory holds {mem.size} B ({mem.size // POLY4D_BYTES} pieces)"
            )
        done: asyncio.Future[None] = self._bridge.loop.create_future()
        refused = CommandRejected("the Crazyflie refused the trajectory upload")

        def start_write() -> None:
            mem.trajectory = pieces
            mem.write_data(lambda *_: self._bridge.post(settle, done, None),
                           write_failed_cb=lambda *_: self._bridge.post(settle, done, refused))

        self._waiting = done
        try:
            await self._answered(start_write, done)
        finally:
            self._waiting = None
            done.cancel()  # a late answer then settles nothing

    async def _answered(self, start_write: Callable[[], None], done: asyncio.Future[None]) -> None:
        """``start_write`` (cflib may block it) then ``done``, within UPLOAD_TIMEOUT_S of silence."""
        loop = self._bridge.loop
        watch = SilenceWatch(self._uri)
        work = loop.create_task(self._start_then(start_write, done))
        deadline_s = loop.time() + UPLOAD_TIMEOUT_S
        try:
            while True:
                try:
                    return await asyncio.wait_for(asyncio.shield(work), max(0.0, deadline_s - loop.time()))
                except TimeoutError:
                    now_s = loop.time()
                    if watch.proven(deadline_s, now_s):
                        raise LinkLost(f"{self._uri}: trajectory upload unanswered for {UPLOAD_TIMEOUT_S} s") from None
                    deadline_s = now_s + UPLOAD_TIMEOUT_S
        finally:
            work.cancel()

    async def _start_then(self, start_write: Callable[[], None], done: asyncio.Future[None]) -> None:
        await self._bridge.run(start_write)
        await done
