"""The one interface every output implements; the daemon calls these on its own loop."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol

from ..core.requests import OperatorRequest
from ..core.snapshot import Snapshot, Transition

# Outputs that take input (viewer buttons, feed services) hand requests back through this.
# It is always called on the daemon's loop thread (outputs with their own thread marshal with
# loop.call_soon_threadsafe first). Returns None when accepted, else a reason it was refused.
RequestSink = Callable[[OperatorRequest], str | None]


class Output(Protocol):
    async def start(self) -> None: ...

    def publish(self, snapshot: Snapshot, transitions: Sequence[Transition]) -> None:
        """Called once per tick with the newest snapshot; must not block the loop."""
        ...

    async def stop(self) -> None: ...
