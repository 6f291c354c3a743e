"""The floor under P2b (bench ``daemon``): a mocap-sized datagram → a bare viser server → the
same websocket client, with no daemon at all.

A sender process (like a mocap system) sends ``mocap_send.STAMP`` (its ``time.monotonic()``,
the datagram's number) to 127.0.0.1 at 100 Hz. This process receives each datagram on an
asyncio endpoint and moves one scene node to ``(sent_s, seq, 1.0)`` in one atomic window, the
way the viewer moves the drone (the fast write, the zero message window). The client
(``bench/viewer_client.py``) stamps each ``SetPositionMessage`` as it arrives, so the latency
is its stamp minus the position's first coordinate. Nothing else runs here: no decode, core,
tick, shadow or simulator. What is left is viser's thread waking, its msgpack + zstd, the
websocket and the client's receive: the lowest datagram → viewer latency any daemon's viewer
could have on this machine, and the baseline the daemon's figure is a ratio of.

The sender is :mod:`.mocap_send` with KIND ``stamped``.
"""

from __future__ import annotations

import asyncio
import json
import sys
from typing import Any

import viser

from ..outputs.viewer.wire import fast_writes, send_at_once, set_position
from .mocap_send import STAMP
from .percentile import ms
from .viewer_client import ClientProcess

NODE = "/floor"
RATE_HZ = 100.0
WARM_UP_S = 0.5  # the first updates meet a cold client (its replay, first allocations): not counted
_SETTLE_S = 0.3


class _Mover(asyncio.DatagramProtocol):
    """Each stamped datagram moves the node, one atomic window (viser's thread sends it)."""

    def __init__(self, server: viser.ViserServer, handle: viser.SceneNodeHandle) -> None:
        self.server = server
        self.handle = handle
        self.fast = fast_writes(handle)
        self.flushes = not send_at_once(server)
        self.received = 0
        self.malformed = 0

    def datagram_received(self, data: bytes, addr: Any) -> None:
        if len(data) != STAMP.size:
            self.malformed += 1
            return
        sent_s, seq = STAMP.unpack(data)
        self.received += 1
        with self.server.atomic():
            set_position(self.handle, (sent_s, seq, 1.0), self.fast)
        if self.flushes:
            self.server.flush()


async def measure(seconds: float) -> dict[str, Any]:
    """The floor's p50/p99 over ``seconds`` of 100 Hz datagrams (after the warm-up)."""
    loop = asyncio.get_running_loop()
    server = await loop.run_in_executor(None, lambda: viser.ViserServer(host="127.0.0.1", port=0, verbose=False))
    sender = None
    try:
        handle = server.scene.add_icosphere(NODE, radius=0.05)
        transport, mover = await loop.create_datagram_endpoint(
            lambda: _Mover(server, handle), local_addr=("127.0.0.1", 0))
        port = transport.get_extra_info("sockname")[1]
        async with ClientProcess(f"http://127.0.0.1:{server.get_port()}", NODE) as viewer_client:
            sender = await asyncio.create_subprocess_exec(
                sys.executable, "-m", "slingdrone_server.bench.mocap_send", "stamped", str(RATE_HZ),
                str(WARM_UP_S + seconds), str(port), stdout=asyncio.subprocess.PIPE)
            sent_out, _ = await asyncio.wait_for(sender.communicate(), WARM_UP_S + seconds + 60.0)
            await asyncio.sleep(_SETTLE_S)
            client = await viewer_client.report()
        transport.close()
    finally:
        if sender is not None and sender.returncode is None:
            sender.kill()  # only on a failure: it exits by itself
            await sender.wait()
        server.stop()
    warm_up = round(WARM_UP_S * RATE_HZ)
    latency_s = [t_s - sent_s for t_s, sent_s, seq, _ in client["positions"] if seq > warm_up]
    return {
        "viser_floor_ms_p50": ms(latency_s, 50), "viser_floor_ms_p99": ms(latency_s, 99),
        "viser_floor_samples": len(latency_s), "viser_floor_sent": json.loads(sent_out.splitlines()[-1])["sent"] - warm_up,
        "viser_floor_received": mover.received, "viser_floor_malformed": mover.malformed,
    }

