"""UdpMocapReceiver over real UDP sockets on 127.0.0.1 with real NatNet and Vicon datagrams."""

from __future__ import annotations

import asyncio
import socket
from collections.abc import AsyncIterator, Iterator

import pytest

from slingdrone_server.config import MocapConfig
from slingdrone_server.core.geometry import Pose
from slingdrone_server.mocap import vicon
from slingdrone_server.mocap.base import MocapFrame, MocapSource
from slingdrone_server.mocap.decoder import MocapDecoder
from slingdrone_server.mocap.receiver import UdpMocapReceiver, open_receiver
from tests.paths import natnet_data, natnet_frames_udp

TIMEOUT_S = 10.0


class Datagrams:
    """on_datagram hook that records raw datagrams and lets a test wait for a count."""

    def __init__(self) -> None:
        self.seen: list[tuple[float, str, bytes]] = []
        self._waiters: list[tuple[int, asyncio.Future[None]]] = []

    def __call__(self, t_s: float, sender: str, data: bytes) -> None:
        self.seen.append((t_s, sender, data))
        for n, fut in self._waiters:
            if len(self.seen) >= n and not fut.done():
                fut.set_result(None)

    async def wait_for(self, n: int) -> None:
        fut = asyncio.get_running_loop().create_future()
        self._waiters.append((n, fut))
        if len(self.seen) >= n:
            fut.set_result(None)
        await asyncio.wait_for(fut, TIMEOUT_S)


@pytest.fixture
def sender() -> Iterator[socket.socket]:
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    yield sock
    sock.close()


def ticking_clock(start_s: float = 1000.0, step_s: float = 0.25):
    state = {"t": start_s - step_s}

    def now() -> float:
        state["t"] += step_s
        return state["t"]

    return now


async def take(frames: AsyncIterator[MocapFrame], n: int) -> list[MocapFrame]:
    out = []
    async for frame in frames:
        out.append(frame)
        if len(out) == n:
            break
    return out


async def test_natnet_frames_over_udp_with_names_and_injected_clock(sender: socket.socket) -> None:
    seen = Datagrams()
    receiver = UdpMocapReceiver(MocapDecoder("natnet"), port=0, now=ticking_clock(), on_datagram=seen)
    source: MocapSource = receiver
    async with receiver:
        assert receiver.port > 0
        for name in ("serverinfo_packet_v3.bin", "modeldef_packet_v3.bin"):
            sender.sendto(natnet_data(name).read_bytes(), ("127.0.0.1", receiver.port))
        payloads = [payload for _, payload in natnet_frames_udp()[:30]]
        for payload in payloads:
            sender.sendto(payload, ("127.0.0.1", receiver.port))
        frames = await asyncio.wait_for(take(source.frames(), 30), TIMEOUT_S)
    assert [f.frame_number for f in frames] == list(range(162734, 162764))
    assert all(list(f.bodies) == ["RaceQuad"] for f in frames)
    assert [f.t_s for f in frames] == [1000.0 + 0.25 * i for i in range(2, 32)]
    assert frames[0].bodies["RaceQuad"].position_m == pytest.approx((0.17444, 0.73432, 1.44713), abs=1e-4)
    assert [data for _, _, data in seen.seen[2:]] == payloads
    assert {host for _, host, _ in seen.seen} == {"127.0.0.1"}
    stats = source.stats
    assert (stats.datagrams, stats.frames, stats.control, stats.dropped) == (32, 30, 2, 0)


async def test_counters_for_unknown_sender_oversize_malformed_and_stale(sender: socket.socket) -> None:
    seen = Datagrams()
    decoder = MocapDecoder("natnet", allowlist=("127.0.0.1",), max_datagram_bytes=400)
    async with UdpMocapReceiver(decoder, on_datagram=seen) as receiver:
        target = ("127.0.0.1", receiver.port)
        frame = natnet_frames_udp()[0][1]
        stranger = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            stranger.bind(("127.0.0.2", 0))
            stranger.sendto(frame, target)
        finally:
            stranger.close()
        await seen.wait_for(1)  # keeps the stranger's datagram first
        for data in (frame + bytes(100), b"\x07\x00garbage", frame, frame):
            sender.sendto(data, target)
        await seen.wait_for(5)
        stats = receiver.stats
        counted = (stats.unknown_sender, stats.oversize, stats.malformed, stats.stale, stats.frames)
        assert counted == (1, 1, 1, 1, 1)
        assert stats.datagrams == 5 == stats.frames + stats.dropped
        assert seen.seen[0][1] == "127.0.0.2"


async def test_slow_consumer_loses_the_oldest_frames(sender: socket.socket) -> None:
    seen = Datagrams()
    receiver = UdpMocapReceiver(MocapDecoder("vicon"), queue_size=3, on_datagram=seen)
    await receiver.start()
    for n in range(10):
        raw = vicon.encode(n, {"drone": Pose((1.0, 0.0, float(n)))}, pad_to=256)
        sender.sendto(raw, ("127.0.0.1", receiver.port))
    await seen.wait_for(10)
    await receiver.close()
    frames = await asyncio.wait_for(take(receiver.frames(), 10), TIMEOUT_S)  # ends at close
    assert [f.frame_number for f in frames] == [7, 8, 9]
    assert receiver.stats.frames == 10 and receiver.stats.queue_overflow == 7
    assert await asyncio.wait_for(take(receiver.frames(), 1), TIMEOUT_S) == []  # still closed


async def test_on_frame_callback_without_a_queue(sender: socket.socket) -> None:
    got: asyncio.Queue[MocapFrame] = asyncio.Queue()
    receiver = UdpMocapReceiver(MocapDecoder("vicon"), queue_size=0, on_frame=got.put_nowait)
    async with receiver:
        bodies = {"drone": Pose((0.5, -0.5, 1.0)), "hand": None, "holder": Pose((0.0, 0.0, 1.2))}
        sender.sendto(vicon.encode(77, bodies, pad_to=256), ("127.0.0.1", receiver.port))
        frame = await asyncio.wait_for(got.get(), TIMEOUT_S)
        with pytest.raises(RuntimeError):
            await anext(receiver.frames())
    assert frame.frame_number == 77 and set(frame.bodies) == {"drone", "holder"}
    assert frame.bodies["holder"].position_m == pytest.approx((0.0, 0.0, 1.2))


async def test_open_receiver_from_config(sender: socket.socket) -> None:
    config = MocapConfig(kind="natnet", host="127.0.0.1", port=0, allowlist=("127.0.0.1",))
    receiver = await open_receiver(config, now=lambda: 5.0)
    try:
        sender.sendto(natnet_frames_udp()[0][1], ("127.0.0.1", receiver.port))
        (frame,) = await asyncio.wait_for(take(receiver.frames(), 1), TIMEOUT_S)
    finally:
        await receiver.close()
    assert (frame.t_s, frame.frame_number, list(frame.bodies)) == (5.0, 162734, ["2"])
    with pytest.raises(ValueError):
        await open_receiver(MocapConfig(kind="motioncapture"))
