"""Bench section ``daemon``: what the viewer costs a daemon tick, and how old the drone is that
the operator sees.

One run of the demo's "grab" scenario in real time (``SimMaster``, speed 1.0, lockstep): the
simulator's Vicon datagrams over 127.0.0.1 UDP into the real receiver, a real ``Daemon`` with
the real ``ViewerOutput``, and a viser websocket client in a child process (so, like a
browser, its CPU time and GIL are its own) stamping every ``/drone`` position it receives.
The run ends after the scripted person's first aim (quick) or second aim (full).

Tick: every daemon tick (core → link → viewer publish) is timed, and right before it a
shadow ``Daemon`` without outputs, fed the very same frames, telemetry and requests, ticks at
the same ``t_s``: the baseline is the same ticks with no outputs, interleaved tick by tick so
the shared machine's load hits both alike. The shadow goes first so that viser's thread,
which wakes to send what a publish queued, never runs inside a baseline tick. Only SLINGSHOT
ticks count: the trajectory is recomputed and redrawn on each of them.

Latency: each datagram is stamped (``time.monotonic``, one system-wide clock in every
process) as the sim hands it to the socket; the receiver's datagram callback stamps its arrival
in the daemon (the baseline: receiver only); the client stamps each ``/drone`` position as its
websocket frame arrives, matched to its frame by the exact position (the sim's mocap noise
makes every frame's position unique). The viewer moves the drone on each frame (an observer of
the daemon, ahead of this bench's probes) and a tick re-sends nothing already there;
"published" is when the viewer had queued the frame's position. The shadow's work (its
handling of every frame, telemetry sample and request, and its ticks) holds the daemon's
thread and the GIL, so a frame in flight meanwhile (a datagram waiting behind a shadow tick,
or queued but not yet sent by viser's thread) is late by the shadow's busy time inside its
span, which a real daemon never spends: that overlap is subtracted. ``*_shadow_ticks_kept``
subtracts only the shadow's handling of inputs, not its ticks (close to this section's rule
before 2026-12-17, which took out the shadow's handling of the frame itself): the tail a
frame waiting behind the shadow's tick adds.

Floor: before the run, :mod:`.viser_floor` sends stamped datagrams from another process to a
bare viser server that moves one node per datagram, read by the same client: viser's own path
with no daemon (``viser_floor_ms_*``), and the daemon's figures as ratios of it
(``mocap_to_viewer_vs_floor_*``).
"""

from __future__ import annotations

import asyncio
import bisect
import contextlib
import functools
import math
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..config import SlingDroneConfig, replace
from ..core.geometry import Vec3
from ..core.requests import OperatorRequest
from ..core.snapshot import Mode
from ..core.vehicle import Telemetry
from ..drones.base import DroneLink
from ..drones.sim import SimLink
from ..mocap.base import MocapFrame
from ..outputs.base import NullObserver
from ..recording.replay import ReplayLink
from ..runtime.clock import SimClock
from ..runtime.daemon import Daemon
from ..runtime.stack import OutputChoice, SimStack
from ..sim.loop import SimWorld
from . import viser_floor
from .percentile import ms, us
from .viewer_client import ClientProcess

MAX_SIM_S = 40.0  # a scenario that never finishes its aims still ends
_SETTLE_S = 0.3  # lets the last tick's viewer messages reach the client before it stops
_NODE = "/drone"
FLOOR_S, FLOOR_S_QUICK = 6.0, 1.0  # the bare-viser baseline (viser_floor), before the run


class _StampedSim(SimWorld):
    """The sim world, stamping each datagram the moment the master takes it to send."""

    def __init__(self, config: SlingDroneConfig) -> None:
        super().__init__(config)
        self.sent_s: dict[bytes, float] = {}

    def mocap_datagrams(self, t_s: float) -> list[bytes]:
        datagrams = super().mocap_datagrams(t_s)
        sent_s = time.monotonic()
        for data in datagrams:
            self.sent_s[data] = sent_s
        return datagrams


@dataclass(frozen=True, slots=True)
class _Tick:
    mode: Mode
    shadow_s: float  # the same tick, no outputs
    tick_s: float  # core → link → viewer publish
    same: bool  # the shadow's snapshot equals the daemon's


class _TimedDaemon(Daemon):
    """The demo's Daemon with every tick timed, its no-output shadow ticked (and timed) first."""

    def __init__(self, config: SlingDroneConfig, link: DroneLink, *, now: Callable[[], float],
                 shadow: Daemon, on_aim_end: Callable[[int], None],
                 published_s: dict[Vec3, float], busy: _Busy) -> None:
        super().__init__(config, link, now=now)
        self.shadow = shadow
        self.ticks: list[_Tick] = []
        self.published_s = published_s  # shared with the frame probe (_Frames)
        self.busy = busy  # shared with _Shadow
        self._on_aim_end = on_aim_end
        self._aims = 0

    def _tick(self, t_s: float) -> None:
        with self.busy.span(tick=True):
            t0_s = time.perf_counter()
            self.shadow.tick_at(t_s)
            t1_s = time.perf_counter()
        super()._tick(t_s)
        t2_s = time.perf_counter()
        published_s = time.monotonic()
        snapshot, twin = self.last_snapshot, self.shadow.last_snapshot
        assert snapshot is not None and twin is not None
        if snapshot.drone is not None:
            self.published_s.setdefault(snapshot.drone.position_m, published_s)
        if self.ticks and self.ticks[-1].mode is Mode.SLINGSHOT and snapshot.mode is not Mode.SLINGSHOT:
            self._aims += 1
            self._on_aim_end(self._aims)
        self.ticks.append(_Tick(snapshot.mode, t1_s - t0_s, t2_s - t1_s, snapshot == twin))


class _Busy:
    """When the shadow held the daemon's thread (``time.monotonic`` spans, in order): time a
    real daemon never spends, taken out of every latency whose span it falls in."""

    def __init__(self) -> None:
        self.starts_s: list[float] = []
        self.ends_s: list[float] = []
        self.tick: list[bool] = []  # the span is a shadow tick (not an input's handling)

    @contextlib.contextmanager
    def span(self, *, tick: bool) -> Iterator[None]:
        start_s = time.monotonic()
        try:
            yield
        finally:
            self.starts_s.append(start_s)
            self.ends_s.append(time.monotonic())
            self.tick.append(tick)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return np.asarray(self.starts_s), np.asarray(self.ends_s), np.asarray(self.tick, dtype=bool)


def overlap_s(starts_s: np.ndarray, ends_s: np.ndarray, a_s: float, b_s: float) -> float:
    """Total time of the disjoint, ordered spans [starts, ends) inside [a_s, b_s]."""
    lo, hi = int(np.searchsorted(ends_s, a_s)), int(np.searchsorted(starts_s, b_s))
    if hi <= lo:
        return 0.0
    inside = np.minimum(ends_s[lo:hi], b_s) - np.maximum(starts_s[lo:hi], a_s)
    return float(np.clip(inside, 0.0, None).sum())


class _Shadow(NullObserver):
    """Hands the shadow daemon every input the real one gets, at the same moment, same clock;
    its busy time is recorded (``_Busy``)."""

    def __init__(self, daemon: Daemon, busy: _Busy) -> None:
        self.daemon = daemon
        self.busy = busy

    def on_frame(self, frame: MocapFrame) -> None:
        with self.busy.span(tick=False):
            self.daemon.on_mocap_frame(frame)

    def on_telemetry(self, tel: Telemetry) -> None:
        with self.busy.span(tick=False):
            self.daemon.on_telemetry(tel)

    def on_request(self, t_s: float, req: OperatorRequest, refusal: str | None) -> None:
        with self.busy.span(tick=False):
            self.daemon.request(req, t_s)  # the shadow decides as the daemon did


class _Frames(NullObserver):
    """Datagram send stamps carried to the frames they became."""

    def __init__(self, sent_s: dict[bytes, float], drone_body: str) -> None:
        self.sent_s = sent_s
        self.drone_body = drone_body
        self.datagram_sent_s = math.nan  # of the datagram being decoded right now
        self.to_daemon_s: list[float] = []
        self.drone_sent_s: dict[Vec3, float] = {}  # drone position → datagram sent
        self.published_s: dict[Vec3, float] = {}  # drone position → when the viewer had queued it

    def on_datagram(self, t_s: float, sender: str, port: int, data: bytes) -> None:
        self.datagram_sent_s = self.sent_s.pop(data, math.nan)
        self.to_daemon_s.append(time.monotonic() - self.datagram_sent_s)  # before any observer's frame

    def on_frame(self, frame: MocapFrame) -> None:
        drone = frame.bodies.get(self.drone_body)
        if drone is not None:
            self.drone_sent_s.setdefault(drone.position_m, self.datagram_sent_s)
            self.published_s.setdefault(drone.position_m, time.monotonic())  # the viewer ran first


class _Rig:
    """The demo's stack (sim, UDP receiver, daemon, viewer) plus the probes above."""

    def __init__(self, config: SlingDroneConfig, aims: int) -> None:
        self.aims = aims
        self.stop = asyncio.Event()
        sim = _StampedSim(config)
        clock = SimClock(1.0)
        self.frames = _Frames(sim.sent_s, config.mocap.drone_body)
        self.shadow = Daemon(config, ReplayLink(), now=clock.now)
        self.busy = _Busy()
        timed = functools.partial(_TimedDaemon, shadow=self.shadow, on_aim_end=self._aim_ended,
                                  published_s=self.frames.published_s, busy=self.busy)
        self.stack = SimStack(config, sim, clock, SimLink(sim.firmware, now=clock.now), OutputChoice(viewer=True),
                              observers=[self.frames, _Shadow(self.shadow, self.busy)],
                              make_daemon=timed)
        assert isinstance(self.stack.daemon, _TimedDaemon) and self.stack.out.viewer is not None
        self.daemon, self.viewer = self.stack.daemon, self.stack.out.viewer

    def _aim_ended(self, aims: int) -> None:
        if aims >= self.aims:
            self.stop.set()

    async def start(self) -> None:
        await self.shadow.start()
        await self.stack.start()

    async def close(self) -> None:
        await self.stack.close()
        await self.shadow.stop()


async def _measure(aims: int) -> dict[str, Any]:
    config = replace(replace(SlingDroneConfig(), "sim.scenario", "grab"), "viewer.port", 0)
    config = replace(config, "mocap.port", 0)  # ephemeral: a running demo or suite may hold 51001
    rig = _Rig(config, aims)
    try:
        await rig.start()
        async with ClientProcess(rig.viewer.url, _NODE) as viewer_client:
            wall0_s = time.monotonic()
            await rig.stack.run(MAX_SIM_S, rig.stop)
            wall_s = time.monotonic() - wall0_s
            await asyncio.sleep(_SETTLE_S)
            client = await viewer_client.report()
    finally:
        await rig.close()
    return {**_tick_figures(rig.daemon.ticks), **_latency_figures(rig, client),
            "sim_time_s": round(rig.stack.master.stats.sim_t_s, 2), "wall_time_s": round(wall_s, 2),
            "aims": aims, "viewer_frames": client["frames"], "viewer_bytes": client["bytes"]}


def _tick_figures(ticks: list[_Tick]) -> dict[str, Any]:
    aiming = [t for t in ticks if t.mode is Mode.SLINGSHOT]
    full, core = [t.tick_s for t in aiming], [t.shadow_s for t in aiming]
    added = [t.tick_s - t.shadow_s for t in aiming]
    result = {
        "tick_us_p50": us(full, 50), "tick_us_p99": us(full, 99),
        "tick_core_only_us_p50": us(core, 50), "tick_core_only_us_p99": us(core, 99),
        "tick_outputs_us_p50": us(added, 50),
        "aim_ticks": len(aiming), "ticks": len(ticks),
        "baseline_same_ticks": all(t.same for t in ticks),
    }
    result["tick_ratio"] = round(result["tick_us_p50"] / result["tick_core_only_us_p50"], 2)
    result["tick_ratio_p99"] = round(result["tick_us_p99"] / result["tick_core_only_us_p99"], 2)
    return result


def superseded(sent_s: dict[Vec3, float], arrived_s: dict[Vec3, float]) -> list[tuple[float, float]]:
    """(sent, shown) of each frame whose drone position never reached the client, between the
    first and the last that did. viser replaces a position still in its buffer with a newer one
    of the same node, so the operator first saw that frame's drone, or a newer one, when the
    next position that got through arrived. Its latency runs until then: left out, it would
    flatter the tail."""
    received = sorted((sent_s[key], t_s) for key, t_s in arrived_s.items() if key in sent_s)
    if not received:
        return []
    sent_order = [s for s, _ in received]
    return [(s, received[bisect.bisect_right(sent_order, s)][1])
            for key, s in sorted(sent_s.items(), key=lambda kv: kv[1])
            if key not in arrived_s and sent_order[0] < s < sent_order[-1]]


def _latency_figures(rig: _Rig, client: dict[str, Any]) -> dict[str, Any]:
    """Each /drone update the client got, against its frame's datagram and its tick's publish;
    a frame whose update was superseded counts until the next update arrived."""
    sent, published = rig.frames.drone_sent_s, rig.daemon.published_s
    starts, ends, is_tick = rig.busy.arrays()
    handling = (starts[~is_tick], ends[~is_tick])
    to_viewer, to_publish, publish_to_viewer, ticks_kept, unmatched = [], [], [], [], 0
    for t_s, *position in client["positions"]:
        key = tuple(position)
        if key not in sent or key not in published:
            unmatched += 1
            continue
        sent_s, published_s = sent[key], published[key]
        to_viewer.append(t_s - sent_s - overlap_s(starts, ends, sent_s, t_s))
        to_publish.append(published_s - sent_s - overlap_s(starts, ends, sent_s, published_s))
        publish_to_viewer.append(t_s - published_s - overlap_s(starts, ends, published_s, t_s))
        ticks_kept.append(t_s - sent_s - overlap_s(*handling, sent_s, t_s))
    late = superseded(sent, {tuple(p): t_s for t_s, *p in client["positions"]})
    for sent_s, shown_s in late:
        to_viewer.append(shown_s - sent_s - overlap_s(starts, ends, sent_s, shown_s))
        ticks_kept.append(shown_s - sent_s - overlap_s(*handling, sent_s, shown_s))
    to_daemon = [s for s in rig.frames.to_daemon_s if math.isfinite(s)]
    result = {
        "mocap_to_viewer_ms_p50": ms(to_viewer, 50), "mocap_to_viewer_ms_p99": ms(to_viewer, 99),
        "mocap_to_viewer_ms_p50_shadow_ticks_kept": ms(ticks_kept, 50),
        "mocap_to_viewer_ms_p99_shadow_ticks_kept": ms(ticks_kept, 99),
        "mocap_to_daemon_ms_p50": ms(to_daemon, 50), "mocap_to_daemon_ms_p99": ms(to_daemon, 99),
        "mocap_to_publish_ms_p50": ms(to_publish, 50),
        "publish_to_viewer_ms_p50": ms(publish_to_viewer, 50),
        "publish_to_viewer_ms_p99": ms(publish_to_viewer, 99),
        "samples": len(to_viewer), "unmatched_updates": unmatched, "mocap_frames": len(to_daemon),
        "superseded_updates": len(late),
    }
    result["latency_ratio"] = round(result["mocap_to_viewer_ms_p50"] / result["mocap_to_daemon_ms_p50"], 1)
    return result


def run(quick: bool) -> dict[str, Any]:
    with contextlib.redirect_stdout(sys.stderr):  # viser's banner would spoil `bench --json`
        floor = asyncio.run(viser_floor.measure(FLOOR_S_QUICK if quick else FLOOR_S))
        result = asyncio.run(_measure(aims=1 if quick else 2))
    result.update(floor)
    result["mocap_to_viewer_vs_floor_p50"] = round(result["mocap_to_viewer_ms_p50"] / floor["viser_floor_ms_p50"], 2)
    result["mocap_to_viewer_vs_floor_p99"] = round(result["mocap_to_viewer_ms_p99"] / floor["viser_floor_ms_p99"], 2)
    return result


def describe(result: dict[str, Any]) -> list[str]:
    r = result
    return [
        f"grab scenario in real time with the viewer and 1 websocket client: {r['sim_time_s']} s sim "
        f"in {r['wall_time_s']} s, {r['aims']} aim(s), {r['aim_ticks']} aiming ticks of {r['ticks']}",
        f"tick while aiming: p50 {r['tick_us_p50']} us, p99 {r['tick_us_p99']} us vs core only (same "
        f"ticks, no outputs) p50 {r['tick_core_only_us_p50']} us, p99 {r['tick_core_only_us_p99']} us: "
        f"x{r['tick_ratio']} (p99 x{r['tick_ratio_p99']}); outputs add {r['tick_outputs_us_p50']} us "
        f"(baseline saw the same ticks: {r['baseline_same_ticks']})",
        f"mocap datagram → viewer client /drone update: p50 {r['mocap_to_viewer_ms_p50']} ms, p99 "
        f"{r['mocap_to_viewer_ms_p99']} ms ({r['samples']} updates, {r['unmatched_updates']} unmatched, "
        f"{r['superseded_updates']} superseded: counted until the next one arrived) "
        f"vs → daemon (datagram in) p50 {r['mocap_to_daemon_ms_p50']} ms, p99 "
        f"{r['mocap_to_daemon_ms_p99']} ms: x{r['latency_ratio']}",
        f"of which datagram → published p50 {r['mocap_to_publish_ms_p50']} ms, published → client "
        f"p50 {r['publish_to_viewer_ms_p50']} ms, p99 {r['publish_to_viewer_ms_p99']} ms; with the "
        f"shadow's ticks left in: p50 {r['mocap_to_viewer_ms_p50_shadow_ticks_kept']} ms, p99 "
        f"{r['mocap_to_viewer_ms_p99_shadow_ticks_kept']} ms",
        f"floor (a bare viser server moving one node per datagram from another process, no daemon): p50 "
        f"{r['viser_floor_ms_p50']} ms, p99 {r['viser_floor_ms_p99']} ms ({r['viser_floor_samples']} of "
        f"{r['viser_floor_sent']} updates); the daemon's viewer: x{r['mocap_to_viewer_vs_floor_p50']} at p50, "
        f"x{r['mocap_to_viewer_vs_floor_p99']} at p99",
    ]
