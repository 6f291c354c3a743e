"""The embedded demo's composition root: simulator + daemon + outputs on one loop.

The daemon gets the same parts it gets in `slingdrone serve` — a UDP mocap receiver, a
DroneLink, outputs — only the link is the in-process sim link and the mocap comes from the
simulator's Vicon emitter over 127.0.0.1.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import signal
import time
from dataclasses import dataclass
from typing import Any

from .config import SlingDroneConfig
from .daemon import Daemon
from .daemon_sim import SimMaster
from .drones.sim import SimLink
from .mocap.decoder import MocapDecoder
from .mocap.receiver import UdpMocapReceiver
from .outputs.base import Output
from .sim.loop import SimWorld
from .sim.scripted import ScriptedUser
from .sim.users import InteractiveUser
from .summary import run_summary

log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class DemoOptions:
    headless: bool = False
    duration_s: float | None = None
    speed: float | None = 1.0  # None = as fast as possible
    record_path: str | None = None


class DemoStack:
    """Everything the demo runs; build with :func:`build`, then ``await run()``."""

    def __init__(self, config: SlingDroneConfig, options: DemoOptions) -> None:
        self.config = config
        self.options = options
        self.sim = SimWorld(config)
        self.master: SimMaster | None = None
        self.receiver: UdpMocapReceiver | None = None
        self.daemon: Daemon | None = None
        self.viewer: Any = None
        self.feed: Any = None
        self.recorder: Any = None
        self.stop_event = asyncio.Event()
        self.ready = asyncio.Event()
        self.wall_s = 0.0

    async def start(self) -> None:
        cfg = self.config
        link = SimLink(self.sim.firmware, now=lambda: self._now())
        await link.connect()
        outputs = self._make_outputs()
        self.daemon = Daemon(cfg, link, outputs, now=self._now, **self._recorder_hooks())
        decoder = MocapDecoder(cfg.mocap.kind, allowlist=cfg.mocap.allowlist,  # type: ignore[arg-type]
                               max_datagram_bytes=cfg.mocap.max_datagram_bytes)
        self.receiver = UdpMocapReceiver(
            decoder, host=cfg.mocap.host, port=cfg.mocap.port, now=self._now, queue_size=0,
            on_frame=self.daemon.on_mocap_frame, on_datagram=self._on_datagram,
        )
        await self.receiver.start()
        self.master = SimMaster(self.sim, self.daemon, link, self.receiver.port, self.options.speed)
        await self.daemon.start()
        self.daemon.spawn(self.daemon.consume_telemetry(), "telemetry")
        self.ready.set()

    def _now(self) -> float:
        return self.master.now() if self.master is not None else 0.0

    def _on_datagram(self, t_s: float, sender: str, data: bytes) -> None:
        if self.recorder is not None:
            self.recorder.record_datagram(t_s, sender, self.config.mocap.port, data)
        assert self.master is not None
        self.master.on_datagram(t_s, sender, data)

    def _recorder_hooks(self) -> dict[str, Any]:
        if self.recorder is None:
            return {}
        return {"on_command": self.recorder.record_command, "on_telemetry": self.recorder.record_telemetry}

    def _make_outputs(self) -> list[Output]:
        cfg = self.config
        outputs: list[Output] = []
        if self.options.record_path:
            from .outputs.recorder import Recorder

            self.recorder = Recorder(self.options.record_path, cfg)
            outputs.append(self.recorder)
        if cfg.viewer.enabled and not self.options.headless:
            from .outputs.viewer import ViewerOutput

            hand = self.sim.user.set_hand_target if isinstance(self.sim.user, InteractiveUser) else None
            self.viewer = ViewerOutput(cfg, self._request, hand_control=hand)
            outputs.append(self.viewer)
        if cfg.feed.enabled:
            from .outputs.feed import FeedOutput

            self.feed = FeedOutput(cfg, self._request)
            outputs.append(self.feed)
        return outputs

    def _request(self, req: Any) -> str | None:
        assert self.daemon is not None
        return self.daemon.request(req)

    async def run(self) -> None:
        assert self.master is not None
        wall0 = time.perf_counter()
        try:
            await self.master.run(self.options.duration_s, self.stop_event)
        finally:
            self.wall_s = time.perf_counter() - wall0

    async def close(self) -> None:
        if self.receiver is not None:
            await self.receiver.close()
        if self.daemon is not None:
            await self.daemon.stop()
        if self.master is not None:
            await self.master.link.close()

    def summary(self) -> dict[str, Any]:
        assert self.daemon is not None and self.receiver is not None and self.master is not None
        d = self.daemon.stats
        out = run_summary(d.ticks, d.mocap_frames, d.transitions, self.receiver.stats)
        user = self.sim.user
        attempts = user.attempts if isinstance(user, ScriptedUser) else []
        released = [a for a in attempts if a.release_t_s is not None]
        out["grabs"] = {
            "attempts": len(released),
            "successes": sum(a.outcome == "success" for a in released),
            "outcomes": user.summary() if isinstance(user, ScriptedUser) else {},
        }
        out["predicted_vs_actual_end_m"] = self.master.stats.predicted_vs_actual_end_m
        out["scenario"] = self.config.sim.scenario
        out["sim_time_s"] = round(self.master.stats.sim_t_s, 3)
        out["wall_time_s"] = round(self.wall_s, 3)
        out["datagrams_lost"] = self.master.stats.datagrams_lost
        return out


async def run_demo(config: SlingDroneConfig, options: DemoOptions, announce: bool = True) -> DemoStack:
    stack = DemoStack(config, options)
    loop = asyncio.get_running_loop()
    with contextlib.suppress(NotImplementedError, RuntimeError):
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.add_signal_handler(sig, stack.stop_event.set)
    try:
        await stack.start()
        if announce:
            _announce(stack)
        await stack.run()
    finally:
        await stack.close()
        with contextlib.suppress(NotImplementedError, RuntimeError):
            for sig in (signal.SIGINT, signal.SIGTERM):
                loop.remove_signal_handler(sig)
    return stack


def _announce(stack: DemoStack) -> None:
    lines = [f"SlingDrone demo ({stack.config.sim.scenario} scenario)"]
    if stack.viewer is not None:
        lines.append(f"  viewer:  {stack.viewer.url}")
    if stack.feed is not None:
        lines.append(f"  feed:    ws://{stack.feed.host}:{stack.feed.port}  (rosbridge v2)")
        lines.append(f"  headset: http://{stack.feed.host}:{stack.feed.port}/headset/")
    assert stack.receiver is not None
    lines.append(f"  mocap:   Vicon UDP on 127.0.0.1:{stack.receiver.port}")
    lines.append("  Ctrl-C to stop.")
    print("\n".join(lines), flush=True)
