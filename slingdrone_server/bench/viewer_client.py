"""A headless viser client in its own process: stamps every position update of one scene node.

``python -m slingdrone_server.bench.viewer_client URL NODE`` connects with viser's websocket
subprotocol, prints ``ready`` once the initial scene replay is done, then records, for each
``SetPositionMessage`` of NODE, CLOCK_MONOTONIC when its websocket frame arrived (the same
clock ``time.monotonic()`` reads in the daemon's process) and the position. When its stdin
closes it prints one JSON line and exits. A process of its own, like a browser: its decoding
costs neither the daemon's CPU time nor its GIL. Sections start it with :class:`ClientProcess`.

Server frames are ``<QQ`` (msgpack size, zstd size) + zstd(msgpack) + raw array buffers that
the msgpack refers to by ``{"__binary_index", "dtype"}``; only the msgpack part is read here
(a position is a plain tuple; array-valued fields are left as placeholders).
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import struct
import sys
import time
from importlib.metadata import version
from typing import Any

import msgspec
import zstandard
from websockets import Subprotocol
from websockets.asyncio.client import ClientConnection, connect

_FRAME_HEADER = struct.Struct("<QQ")  # msgpack size, zstd size
_READY = "ReplayDoneMessage"


def frame_messages(frame: bytes) -> list[dict[str, Any]]:
    """The messages of one server → client frame (array buffers unresolved)."""
    inner_size, zstd_size = _FRAME_HEADER.unpack_from(frame, 0)
    start = _FRAME_HEADER.size
    inner = zstandard.ZstdDecompressor().decompress(frame[start : start + zstd_size], max_output_size=inner_size)
    messages: list[dict[str, Any]] = msgspec.msgpack.decode(inner)["messages"]
    return messages


class ClientProcess:
    """This client in a child process, for a bench section: ``async with`` starts it and waits
    until it is connected with the scene replayed; ``await report()`` closes its stdin and
    returns its JSON; leaving the block kills it if it is still running (only on a failure)."""

    def __init__(self, url: str, node: str) -> None:
        self.url = url
        self.node = node
        self._proc: asyncio.subprocess.Process | None = None

    async def __aenter__(self) -> ClientProcess:
        self._proc = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "slingdrone_server.bench.viewer_client", self.url, self.node,
            stdin=asyncio.subprocess.PIPE, stdout=asyncio.subprocess.PIPE)
        assert self._proc.stdout is not None
        ready = await asyncio.wait_for(self._proc.stdout.readline(), 60.0)
        if ready.strip() != b"ready":
            await self._kill()
            raise RuntimeError(f"the viewer client did not connect to {self.url}")
        return self

    async def report(self) -> dict[str, Any]:
        assert self._proc is not None
        out, _ = await asyncio.wait_for(self._proc.communicate(b""), 60.0)  # EOF: report
        result: dict[str, Any] = json.loads(out.decode().strip().splitlines()[-1])
        return result

    async def __aexit__(self, *exc_info: object) -> None:
        await self._kill()

    async def _kill(self) -> None:
        if self._proc is not None and self._proc.returncode is None:
            self._proc.kill()  # the client exits by itself on EOF
            await self._proc.wait()


async def _record(ws: ClientConnection, node: str, ready: asyncio.Event, out: dict[str, Any]) -> None:
    async for frame in ws:
        t_s = time.monotonic()
        assert isinstance(frame, bytes)
        out["frames"] += 1
        out["bytes"] += len(frame)
        for m in frame_messages(frame):
            if m["type"] == _READY:
                ready.set()
            elif ready.is_set() and m["type"] == "SetPositionMessage" and m["name"] == node:
                out["positions"].append([t_s, *(float(v) for v in m["position"])])


async def main(url: str, node: str) -> None:
    subprotocol = Subprotocol(f"viser-v{version('viser')}")
    out: dict[str, Any] = {"frames": 0, "bytes": 0, "positions": []}
    ready = asyncio.Event()
    async with connect(url.replace("http://", "ws://"), subprotocols=[subprotocol], max_size=None) as ws:
        task = asyncio.create_task(_record(ws, node, ready, out))
        await asyncio.wait_for(ready.wait(), 60.0)
        print("ready", flush=True)
        await asyncio.to_thread(sys.stdin.read)  # until the parent closes our stdin
        task.cancel()
        with contextlib.suppress(asyncio.CancelledError):
            await task
    print(json.dumps(out), flush=True)


if __name__ == "__main__":
    asyncio.run(main(sys.argv[1], sys.argv[2]))
