"""Two guards around cflib's memory module, whose write lock can be left held forever, and a
close that does not race cflib's ping thread.

cflib's ``Memory`` (0.1.x, ``cflib/crazyflie/mem/__init__.py``) takes ``_write_requests_lock``
in ``_handle_chan_write`` on cflib's packet thread, then:

1. ``wreq = self._write_requests[id][0]`` for every write ack of a memory that ever had a write.
   A duplicate ack after the write finished (cflib resends a chunk unanswered for 1 s, then both
   answers arrive) finds the list empty: IndexError with the lock held. cflib's packet thread
   logs and swallows the exception, and the lock is never released: every later upload, and
   the ``disconnected`` handler, wait for it forever.
2. sends the next chunk under the lock; if that send fails (the radio or socket just closed),
   the driver's link-error callback runs ``disconnected`` on the same thread, whose memory
   handler takes the same (non-reentrant) lock: the packet thread deadlocks, and so does
   ``close_link``, which calls ``disconnected`` too.

Guard 1 drops a write ack for a memory with no pending write before cflib sees it (counted).
Guard 2 detaches the memory module's ``disconnected`` handler: it only fails pending writes and
resets the memory list, and the link does both itself (``TrajectoryUpload.interrupt`` on loss
and close; a new ``Crazyflie`` on every connect). Both read cflib's private memory state;
``tests/integration/test_crazyflie_cflib_hazards.py`` drives each hazard through real cflib,
so a cflib release that renames it fails there, not on a vehicle.

The close: cflib's link statistics ping every 0.1 s on their own thread. ``close_link`` closes
the driver's socket while that thread runs; its next ping fails, the link-error callback runs
``disconnected`` on the ping thread, whose handler joins the ping thread: RuntimeError, a
traceback in the operator's terminal at every shutdown (seen under load). :func:`close_link`
stops the statistics first.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from cflib.crazyflie import Crazyflie

CHAN_WRITE = 2  # cflib.crazyflie.mem: the memory port's write channel


def guard_memory(cf: Crazyflie, on_stray_ack: Callable[[], None]) -> None:
    """Install both guards on a fresh ``Crazyflie`` (before ``open_link``)."""
    from cflib.crtp.crtpstack import CRTPPort

    mem = cf.mem
    pending: dict[int, list[Any]] = mem._write_requests
    handle = mem._new_packet_cb

    def screened(packet: Any) -> None:
        data = packet.data
        if packet.channel == CHAN_WRITE and data and not pending.get(data[0]):
            on_stray_ack()
            return
        handle(packet)

    cf.remove_port_callback(CRTPPort.MEM, handle)
    cf.add_port_callback(CRTPPort.MEM, screened)
    cf.disconnected.remove_callback(mem._disconnected)


def close_link(cf: Crazyflie) -> None:
    """``cf.close_link()`` after the ping thread has stopped (blocking: run on the bridge)."""
    cf.link_statistics.stop()  # joins the ping thread; the close's own stop() is then a no-op
    cf.close_link()
