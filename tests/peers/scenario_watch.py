"""An Output for the hardware-scenario tests: records each transition with the sim's truth and
how many packets the protocol peer had received by then, and lets a test await modes.

It also observes the daemon's mocap frames: a transition a frame fired (a release, a launch,
a tilt e-stop: stamped with the frame's time, before the tick that publishes it) counts the
packets from before that frame, so the packets it caused are all after its mark."""

from __future__ import annotations

import asyncio
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TypeVar

from slingdrone_server.core.geometry import Vec3
from slingdrone_server.core.snapshot import Mode, Snapshot, Transition
from slingdrone_server.mocap.base import MocapFrame
from slingdrone_server.outputs.base import NullObserver
from slingdrone_server.sim.loop import SimWorld

T = TypeVar("T")
WAIT_S = 60.0


@dataclass(frozen=True, slots=True)
class Mark:
    """A transition with what held at its tick: the snapshot, the sim's truth, and the packet
    count when it happened (at its tick, or before the frame that fired it)."""

    transition: Transition
    snapshot: Snapshot
    previous: Snapshot | None  # the tick before
    holding: str | None
    drone_m: Vec3
    n_packets: int


class ModeWatch(NullObserver):
    def __init__(self, sim: SimWorld, packets_received: Callable[[], int]) -> None:
        self._sim, self._packets_received = sim, packets_received
        self.marks: list[Mark] = []
        self._last: Snapshot | None = None
        self._ticked = asyncio.Event()
        self._before_frame: dict[float, int] = {}  # frame t_s → packets, since the last tick

    def on_frame(self, frame: MocapFrame) -> None:
        self._before_frame.setdefault(frame.t_s, self._packets_received())

    async def start(self) -> None: ...

    async def stop(self) -> None: ...

    def publish(self, snapshot: Snapshot, transitions: Sequence[Transition]) -> None:
        world = self._sim.world
        for tr in transitions:
            n_packets = self._before_frame.get(tr.t_s, self._packets_received())
            self.marks.append(Mark(tr, snapshot, self._last, world.holding, world.drone_position_m, n_packets))
        self._before_frame.clear()
        self._last = snapshot
        self._ticked.set()

    async def until(self, found: Callable[[], T | None]) -> T:
        """Re-check after every tick until ``found()`` gives something (waits for it); if it
        never comes, fail with every transition and its reason: what the flight did instead."""
        try:
            async with asyncio.timeout(WAIT_S):
                while (hit := found()) is None:
                    self._ticked.clear()
                    await self._ticked.wait()
                return hit
        except TimeoutError:
            raise AssertionError(f"not within {WAIT_S} s; the flight did: {self.reasons()}") from None

    async def reach(self, mode: Mode, since: int = 0) -> Mark:
        """The first transition into ``mode`` from mark index ``since`` on (waits for it)."""
        return await self.until(
            lambda: next((m for m in self.marks[since:] if m.transition.to_mode is mode), None))

    async def tick_at(self, t_s: float) -> Snapshot:
        """The first snapshot the daemon ticked at ``t_s`` (its clock) or later (waits for it)."""
        return await self.until(lambda: self._last if self._last and self._last.t_s >= t_s else None)

    def reasons(self) -> list[tuple[float, str, str]]:
        """Every transition: (daemon time, mode entered, why)."""
        return [(round(m.transition.t_s, 2), m.transition.to_mode.name, m.transition.reason) for m in self.marks]

    def modes(self, since: int = 0) -> list[str]:
        return [m.transition.to_mode.value for m in self.marks[since:]]
