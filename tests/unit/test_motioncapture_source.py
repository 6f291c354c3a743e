"""The libmotioncapture adapter, driven by the motioncapture package's own "mock" system.

The mock is real libmotioncapture code (its frame loop sleeps 1/frequency in C++, releasing the
GIL like every backend), so the thread, the hand-over slot, the queue and the conversion run for
real. Only the failure test uses a Python stand-in for the system (the mock never fails); the
stand-in is the edge, the adapter is what is tested.
"""

from __future__ import annotations

import asyncio
import sys
import threading
from collections.abc import AsyncIterator

import motioncapture
import pytest

from slingdrone_server.config import MocapConfig
from slingdrone_server.core.geometry import Pose
from slingdrone_server.errors import ConfigError
from slingdrone_server.mocap.base import MocapFrame, MocapSource
from slingdrone_server.mocap.motioncapture_source import MotioncaptureSource, open_motioncapture

TIMEOUT_S = 10.0
# libmotioncapture's mock syntax is name(x,y,z,qw,qx,qy,qz): w first, unlike our (x, y, z, w).
BODIES = "drone(1.5,-0.5,1,0.8,0.6,0,0);hand(0.1,0.2,0.3,1,0,0,0);lost(nan,0,0,1,0,0,0);squashed(0,0,0,2,0,0,0)"


def mock_system(frequency_hz: int = 200) -> object:
    return motioncapture.connect("mock", {"rigid_bodies": BODIES, "frequency": str(frequency_hz)})


async def take(frames: AsyncIterator[MocapFrame], n: int) -> list[MocapFrame]:
    out: list[MocapFrame] = []
    async for frame in frames:
        out.append(frame)
        if len(out) == n:
            break
    return out


def counting_clock() -> object:
    ticks = iter(range(1000, 100000))
    return lambda: float(next(ticks))


async def test_mock_bodies_become_z_up_poses_with_the_quaternion_read_by_name() -> None:
    source = MotioncaptureSource(mock_system(), now=counting_clock())
    typed: MocapSource = source
    source.start()
    try:
        frames = await asyncio.wait_for(take(typed.frames(), 3), TIMEOUT_S)
    finally:
        await source.close()
    assert set(frames[0].bodies) == {"drone", "hand"}  # NaN position and |q| = 2: left out
    drone = frames[0].bodies["drone"]
    assert drone.position_m == (1.5, -0.5, 1.0)
    assert drone.orientation == pytest.approx((0.6, 0.0, 0.0, 0.8), abs=1e-6)  # (x, y, z, w)
    assert frames[0].bodies["hand"] == Pose(pytest.approx((0.1, 0.2, 0.3)), (0.0, 0.0, 0.0, 1.0))
    assert source.untracked_bodies == 2 * len(frames)
    numbers = [f.frame_number for f in frames]
    assert numbers == sorted(set(numbers)) and [f.t_s for f in frames] == [1000.0, 1001.0, 1002.0]
    stats = typed.stats
    assert stats.datagrams == stats.frames + stats.control + stats.dropped and stats.dropped == 0


async def test_slow_consumer_keeps_the_newest_frames() -> None:
    delivered: list[MocapFrame] = []
    ten = asyncio.Event()

    def on_frame(frame: MocapFrame) -> None:
        delivered.append(frame)
        if len(delivered) >= 10:
            ten.set()

    source = MotioncaptureSource(mock_system(), queue_size=2, on_frame=on_frame)
    source.start()
    try:
        await asyncio.wait_for(ten.wait(), TIMEOUT_S)  # nobody reads frames() meanwhile
        first, _ = await asyncio.wait_for(take(source.frames(), 2), TIMEOUT_S)
    finally:
        await source.close()
    assert first.frame_number >= delivered[8].frame_number  # the oldest were evicted
    assert source.stats.queue_overflow >= 8


class CountingSystem:
    """The real mock system, plus a count of frames its thread has produced (to wait on)."""

    def __init__(self) -> None:
        self.system = mock_system(frequency_hz=500)
        self.produced = 0
        self.changed = threading.Condition()

    def waitForNextFrame(self) -> None:  # noqa: N802 (the library's name)
        self.system.waitForNextFrame()
        with self.changed:
            self.produced += 1
            self.changed.notify_all()

    @property
    def rigidBodies(self) -> dict:  # noqa: N802
        return self.system.rigidBodies

    def wait_produced(self, n: int) -> None:
        with self.changed:
            assert self.changed.wait_for(lambda: self.produced >= n, TIMEOUT_S)


async def test_a_busy_loop_gets_only_the_newest_frame_and_the_rest_are_counted() -> None:
    system = CountingSystem()
    numbers: list[int] = []
    arrived = asyncio.Event()

    def on_frame(frame: MocapFrame) -> None:
        numbers.append(frame.frame_number)
        arrived.set()

    source = MotioncaptureSource(system, on_frame=on_frame)
    source.start()
    try:
        await asyncio.wait_for(arrived.wait(), TIMEOUT_S)
        system.wait_produced(numbers[-1] + 7)  # blocks the loop: the hand-over slot is overwritten
        target = system.produced
        while numbers[-1] < target:
            arrived.clear()
            await asyncio.wait_for(arrived.wait(), TIMEOUT_S)
    finally:
        await source.close()
    gaps = [b - a for a, b in zip(numbers, numbers[1:])]
    assert max(gaps) >= 6  # one hand-over after the busy spell carried the newest frame only
    stats = source.stats
    # each overwritten frame is counted, also those before the first hand-over (a slow start)
    assert stats.queue_overflow == numbers[0] - 1 + sum(g - 1 for g in gaps)
    assert stats.frames == numbers[-1] and stats.datagrams == stats.frames + stats.dropped


async def test_open_from_config_with_the_mock_type_and_close_stops_the_thread() -> None:
    config = MocapConfig(kind="motioncapture", motioncapture_type="mock")
    source = await open_motioncapture(config, now=lambda: 3.0)
    try:
        frames = await asyncio.wait_for(take(source.frames(), 2), TIMEOUT_S)
    finally:
        await source.close()
    assert [(f.t_s, f.bodies) for f in frames] == [(3.0, {}), (3.0, {})]
    assert not source.running
    assert await asyncio.wait_for(take(source.frames(), 1), TIMEOUT_S) == []  # ended


@pytest.mark.parametrize(
    ("kind", "pattern"),
    [("nosuch", r"motioncapture\.connect\('nosuch'.*Unknown motion capture type"), ("", "motioncapture_type")],
)
async def test_config_errors_are_clear(kind: str, pattern: str) -> None:
    with pytest.raises(ConfigError, match=pattern):
        await open_motioncapture(MocapConfig(kind="motioncapture", motioncapture_type=kind))


async def test_without_the_package_the_error_says_what_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "motioncapture", None)  # import motioncapture -> ImportError
    with pytest.raises(ConfigError, match="pip install"):
        await open_motioncapture(MocapConfig(kind="motioncapture", motioncapture_type="mock"))


class FailingSystem:
    """Stand-in for a system that drops out after three frames (the mock never does)."""

    def __init__(self) -> None:
        self.frames_left = 3

    def waitForNextFrame(self) -> None:  # noqa: N802
        if self.frames_left == 0:
            raise RuntimeError("Vicon DataStream: connection lost")
        self.frames_left -= 1

    @property
    def rigidBodies(self) -> dict:  # noqa: N802
        return {}


async def test_a_failing_system_ends_the_source_and_is_counted() -> None:
    source = MotioncaptureSource(FailingSystem())
    source.start()
    try:
        frames = await asyncio.wait_for(take(source.frames(), 10), TIMEOUT_S)
    finally:
        await source.close()
    assert len(frames) <= 3 and source.errors == 1
    assert source.stats.frames == 3  # every produced frame counted, newest-wins or not
