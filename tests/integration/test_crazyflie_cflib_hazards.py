"""The two ways cflib's memory module can leave its write lock held, and its ping thread racing
a close, driven through real cflib.

The first two hung a CI run: the upload and ``close()`` waited forever, and the process could
not exit (see ``drones/crazyflie/cflib_guards.py``). Each test ends with a bounded ``close()``
and checks that cflib's lock is free, so a hazard that comes back fails here within seconds.
The ping race printed a traceback at a `serve` shutdown on a loaded machine.
"""

from __future__ import annotations

import asyncio
import contextlib
import socket
import threading
from collections.abc import Callable, Iterator
from typing import Any

import pytest

from slingdrone_server.core.vehicle import FlyTrajectory
from slingdrone_server.drones.crazyflie.link import CLOSE_TIMEOUT_S, CrazyflieLink
from slingdrone_server.errors import LinkError
from tests.integration.test_crazyflie_estop import PLAN, is_mem_write
from tests.peers import crtp_codec as c
from tests.peers.crtp_testing import is_hl, peer_and_link

WAIT_S = 10.0


def write_lock_is_free(link: CrazyflieLink) -> bool:
    assert link._up is not None
    lock = link._up.cf.mem._write_requests_lock
    if not lock.acquire(timeout=1.0):
        return False
    lock.release()
    return True


async def closes_in_time(link: CrazyflieLink) -> bool:
    await asyncio.wait_for(link.close(), CLOSE_TIMEOUT_S + 2.0)
    return link.stats.close_timeouts == 0


async def test_a_duplicate_write_ack_after_an_upload_is_dropped_and_the_next_upload_works() -> None:
    async with peer_and_link() as (peer, link):
        await asyncio.wait_for(link.send(FlyTrajectory(PLAN)), WAIT_S)
        peer.repeat_last_mem_ack()  # the answer to a resend, after the write already finished
        await asyncio.sleep(0.5)  # cflib handles it before the next upload starts (no race)
        await asyncio.wait_for(link.send(FlyTrajectory(PLAN)), WAIT_S)  # not a held lock
        starts = await peer.wait_for(is_hl(c.HL_START_TRAJECTORY_2), timeout_s=WAIT_S)
        assert len(starts) >= 1 and write_lock_is_free(link)
        assert link.stats.stray_mem_acks == 1 and link.stats.uploads == 2
        assert await closes_in_time(link)


async def test_a_radio_that_fails_mid_upload_loses_the_link_without_a_deadlock() -> None:
    async with peer_and_link() as (peer, link):
        peer.hold_mem_writes = True
        fly = asyncio.create_task(link.send(FlyTrajectory(PLAN)))
        await peer.wait_for(is_mem_write, timeout_s=WAIT_S)
        assert link._up is not None
        # the radio can no longer send; cflib's packet thread finds out when it sends the next
        # chunk, under the memory lock, on the ack released below
        link._up.cf.link.socket.shutdown(socket.SHUT_WR)
        peer.release_mem_writes()
        with pytest.raises(LinkError):
            await asyncio.wait_for(fly, WAIT_S)
        assert write_lock_is_free(link)
        assert await closes_in_time(link)


@contextlib.contextmanager
def thread_deaths() -> Iterator[list[type[BaseException]]]:
    """Exceptions that end a thread (cflib's threads print them and die) while the block runs."""
    died: list[type[BaseException]] = []
    previous = threading.excepthook
    threading.excepthook = lambda args: died.append(args.exc_type)
    try:
        yield died
    finally:
        threading.excepthook = previous


def ping_thread(link: CrazyflieLink) -> Callable[[], threading.Thread | None]:
    """cflib's ping thread of the link's ``Crazyflie``, looked up when called."""
    assert link._up is not None
    latency = link._up.cf.link_statistics.latency
    return lambda: latency._ping_thread_instance


async def test_a_socket_closed_under_cflibs_ping_thread_kills_it_and_the_link_closes_it_first() -> None:
    """cflib pings every 0.1 s on its own thread. The hazard, bare: the driver's socket closes
    under it, the next ping fails and runs ``disconnected`` on the ping thread, which joins
    itself (RuntimeError). The link's close stops that thread before the driver closes."""
    with thread_deaths() as died:
        async with peer_and_link() as (_peer, link):
            ping = ping_thread(link)()
            assert ping is not None and ping.is_alive()
            assert link._up is not None
            driver = link._up.cf.link
            # the udp driver's close, held open between its two steps (a loaded machine's
            # preemption): receiver stopped, socket closed, its error callback still set
            driver._thread.stop()
            driver.socket.close()
            await asyncio.to_thread(ping.join, 2.0)
        assert RuntimeError in died  # this cflib still has the race: the guard is needed
    with thread_deaths() as died:
        async with peer_and_link() as (_peer, link):
            assert link._up is not None
            driver = link._up.cf.link
            pinging_at_close: list[bool] = []
            close, pinger = driver.close, ping_thread(link)

            def spied_close(*args: Any) -> None:
                ping = pinger()
                pinging_at_close.append(ping is not None and ping.is_alive())
                close(*args)
            driver.close = spied_close
            assert await closes_in_time(link)
        assert pinging_at_close == [False] and died == []
