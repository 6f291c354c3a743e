"""The hardware-scenario stack, protocol-neutral: the simulator inside a protocol peer, the real
backend link to it, the daemon with its Vicon receiver, and the SimMaster paced at real time (or a
multiple of it).

The test file starts its peer (CRTP or MAVLink) around a :class:`SimVehicle` and hands it in;
the stack itself is the demo's :class:`SimStack`, on a wall-clock :class:`SimClock`.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import AbstractAsyncContextManager
from dataclasses import dataclass, field
from typing import Any, TypeVar

from slingdrone_server.config import SlingDroneConfig, replace
from slingdrone_server.core.geometry import Pose, Vec3
from slingdrone_server.core.safety import arena_box
from slingdrone_server.core.slingshot.rules import TIMEOUT_GRACE_S
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import DroneCommand
from slingdrone_server.drones.base import make_link
from slingdrone_server.outputs.base import NullObserver
from slingdrone_server.runtime.clock import SimClock
from slingdrone_server.runtime.daemon import Daemon
from slingdrone_server.runtime.sim_master import SimMaster
from slingdrone_server.runtime.stack import SimStack
from slingdrone_server.sim.loop import SimWorld
from tests.peers.scenario_watch import Mark, ModeWatch
from tests.peers.sim_vehicle import SimVehicle


class SentCommands(NullObserver):
    """Every command the link took, with the daemon's time."""

    def __init__(self) -> None:
        self.sent: list[tuple[float, DroneCommand]] = []

    def on_command(self, t_s: float, cmd: DroneCommand) -> None:
        self.sent.append((t_s, cmd))


@dataclass(slots=True)
class HwStack:
    sim: SimWorld
    vehicle: SimVehicle
    peer: Any  # a CRTP or a MAVLink peer: the tests read their own protocol's records
    link: Any  # CrazyflieLink or MavlinkLink: the tests read their backend's stats
    daemon: Daemon
    master: SimMaster
    watch: ModeWatch
    sent: list[tuple[float, DroneCommand]]
    stop: asyncio.Event = field(default_factory=asyncio.Event)
    run: asyncio.Task[None] | None = None

    async def halt(self) -> None:
        """Stop the master and let the daemon hand the link what it still had."""
        self.stop.set()
        if self.run is not None:
            await self.run
        await self.daemon.sender.flush()


def grab_config(**settings: object) -> SlingDroneConfig:
    """Defaults + the grab scenario on an ephemeral mocap port + the given dotted keys.

    The simulated mocap loses no frames here: these tests count packets end to end through a
    protocol peer (frame loss has its own tests in test_faults_sim.py and test_sim_emitter.py)."""
    cfg = SlingDroneConfig()
    lossless = {"sim.mocap_drop_rate": 0.0, "sim.mocap_late_rate": 0.0}
    for key, value in {"sim.scenario": "grab", "mocap.port": 0, **lossless, **settings}.items():
        cfg = replace(cfg, key, value)
    return cfg


LOAD_HEADROOM = 2.0  # a shared 2-core CI machine (Chromium in the other worker) stalls the loop


def paced_config(cfg: SlingDroneConfig, speed: float) -> SlingDroneConfig:
    """``cfg`` with its staleness limits stretched by ``speed``, mocap's by :data:`LOAD_HEADROOM`
    more.

    A limit is a wall-clock promise (0.25 s without a frame holds): at ``speed`` × the wall
    clock one loop stall ages an input ``speed`` times as much, and a loaded CI machine stalls
    more than a lab PC, so unscaled limits hold flights that no fault touched. Stretched by
    ``speed`` the telemetry limit keeps its production order against the links' wall-clock
    timeouts (Crazyflie: hold 0.5 s, link lost 1 s, land 2 s). Tests that check the stale
    rules read the limits back from the config."""
    safety = cfg.safety
    cfg = replace(cfg, "safety.mocap_stale_s", safety.mocap_stale_s * speed * LOAD_HEADROOM)
    return replace(cfg, "safety.telemetry_stale_s", safety.telemetry_stale_s * speed)


@contextlib.asynccontextmanager
async def hw_stack(
    cfg: SlingDroneConfig, sim: SimWorld, vehicle: SimVehicle, peer: Any,
    packets_received: Callable[[], int], speed: float = 1.0,
) -> AsyncIterator[HwStack]:
    """Runs until the block ends; ``peer`` is started (and closed here), speaking ``peer.uri``.

    ``speed`` > 1 runs the vehicle's world (and the daemon's clock) that many times faster than
    the wall clock, so a fault deep in a flight is reached in seconds; the protocol libraries'
    own wall-clock timers (cflib's 1 s link timeout, resends) do not scale with it."""
    clock = SimClock(speed, wall_clock=True)
    link = make_link(cfg.drone.link, cfg, uri=peer.uri, now=clock.now)
    watch, sent = ModeWatch(sim, packets_received), SentCommands()
    stack = SimStack(cfg, sim, clock, link, push_telemetry=False, outputs=[watch], observers=[sent, watch])
    hw: HwStack | None = None
    try:
        await stack.start()
        hw = HwStack(sim, vehicle, peer, link, stack.daemon, stack.master, watch, sent.sent)
        hw.run = asyncio.get_running_loop().create_task(stack.run(None, hw.stop))
        yield hw
    finally:
        if hw is not None:
            await hw.halt()
        await stack.close()
        await peer.close()


LANDING_FAULTS = ("low battery", "mocap blackout")  # in HOVER both land at once (nothing to hold)


def inject_landing_fault(stack: HwStack, fault: str) -> str:
    """Start ``fault`` on the running stack; how the core's landing reason begins."""
    if fault == "low battery":
        stack.vehicle.battery_override_v = stack.sim.config.safety.battery_land_v - 0.1
        return "battery low"
    stack.master.mocap_paused = True
    return "mocap stale"


T = TypeVar("T")
ATTEMPTS = 3
NO_AIM_FLIGHT = (Mode.SLINGSHOT, Mode.RELEASED)  # back to HOVER from these: an aim that flew nothing


def spoils(from_mode: Mode, to_mode: Mode, reason: str) -> bool:
    """A transition no fault under test caused that ends the flight under test (a take-off timed
    out by slow ACKs is not one: HOVER's set-point brings the vehicle to p_des)."""
    return (to_mode in (Mode.LANDING, Mode.ESTOP) or "stale" in reason
            or (to_mode is Mode.HOVER and from_mode in NO_AIM_FLIGHT))


def spoilt(m: Mark) -> bool:
    tr = m.transition
    return spoils(tr.from_mode, tr.to_mode, tr.reason)


async def entered_unspoilt(stack: HwStack, mode: Mode) -> Mark | None:
    """The transition into ``mode`` (waits for it); None if the flight was spoilt before it."""
    hit = await stack.watch.until(
        lambda: next((m for m in stack.watch.marks if m.transition.to_mode is mode or spoilt(m)), None))
    return None if spoilt(hit) else hit


S = TypeVar("S")


def _reasons(stack: HwStack) -> object:
    return stack.watch.reasons()


@contextlib.asynccontextmanager
async def unspoilt_run(
    make_stack: Callable[[], AbstractAsyncContextManager[S]],
    reach: Callable[[S], Awaitable[T | None]],
    describe: Callable[[S], object] = _reasons,  # type: ignore[assignment]  # S is HwStack unless given
) -> AsyncIterator[tuple[S, T]]:
    """A running stack on which ``reach`` got where the fault starts (what it gave: not None).

    Even with the limits stretched (:func:`paced_config`) a loaded machine can stall the loop
    long enough to make the core hold or land. A run spoilt so before the fault is not the one
    under test and starts afresh (at most ATTEMPTS runs); the fault phase, the body of the
    ``async with``, is never repeated. ``describe``: what a spoilt run did, for the failure."""
    tried = []
    for _ in range(ATTEMPTS):
        async with make_stack() as stack:
            got = await reach(stack)
            if got is not None:
                yield stack, got
                return
        tried.append(describe(stack))
    raise AssertionError(f"spoilt before the fault in {ATTEMPTS} runs: {tried}")


@contextlib.asynccontextmanager
async def entering(
    make_stack: Callable[[], AbstractAsyncContextManager[HwStack]], mode: Mode,
) -> AsyncIterator[tuple[HwStack, Mark]]:
    """A stack as its flight enters ``mode`` unspoilt, and that transition (see :func:`unspoilt_run`)."""
    async with unspoilt_run(make_stack, lambda stack: entered_unspoilt(stack, mode)) as run:
        yield run


DRAFT_N = 0.02  # 6 % of the 34 g drone's weight: a draft the controller can fight, not a storm
FLIGHT_MODES_IN_DRAFT = {Mode.SLINGSHOT, Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN}


async def fly_to_deliver_in_a_draft(stack: HwStack) -> list[Vec3]:
    """From now (HOVER) to DELIVER with a steady draft toward the scene's first object; the
    drone's true positions that came within 5 cm of the arena's walls (none, if it held)."""
    p_des = stack.sim.config.slingshot.hover_m
    ball = next(iter(stack.sim.world.objects.values()))
    dx, dy = ball[0] - p_des[0], ball[1] - p_des[1]
    n = math.hypot(dx, dy)
    stack.sim.world.gust.bias_n = (DRAFT_N * dx / n, DRAFT_N * dy / n, 0.0)
    inside = arena_box(stack.sim.config.arena).shrunk(0.05)
    out: list[Vec3] = []

    def outside_or_done() -> bool | None:
        p = stack.sim.world.drone_position_m
        if not inside.contains(p):
            out.append(p)
        return stack.daemon.last_snapshot is not None and stack.daemon.last_snapshot.mode is Mode.DELIVER or None
    await stack.watch.until(outside_or_done)
    modes = {m.transition.to_mode for m in stack.watch.marks}
    assert FLIGHT_MODES_IN_DRAFT <= modes and Mode.ESTOP not in modes, stack.watch.reasons()
    return out


def swap_drone_and_hand(bodies: dict[str, Pose]) -> dict[str, Pose]:
    """Mocap with the `drone` and `hand` names swapped (docs/safety.md F1, F13, F14)."""
    return {**bodies, "drone": bodies["hand"], "hand": bodies["drone"]}


async def estop_of_a_swapped_take_off(stack: HwStack) -> tuple[Mark, float]:
    """Names swapped from the start on a vehicle that fuses the pose it is sent: the e-stop
    the take-off check fires when the core ends the take-off (F14; waits for it and checks it),
    and the highest the vehicle truly climbed by then, on the hand's pose."""
    stack.sim.emitter.fault = swap_drone_and_hand
    top = [0.0]

    def stopped() -> Mark | None:
        top[0] = max(top[0], stack.sim.world.drone_position_m[2])
        return next((m for m in stack.watch.marks if m.transition.to_mode is Mode.ESTOP), None)
    estop = await stack.watch.until(stopped)
    reasons = stack.watch.reasons()
    assert stack.watch.modes() == ["TAKEOFF", "ESTOP"], reasons
    assert estop.transition.reason.startswith("e-stop: take-off not seen by mocap: the drone body rose 0.0"), reasons
    limit_s = stack.sim.config.drone.takeoff_duration_s + TIMEOUT_GRACE_S
    assert limit_s <= estop.transition.t_s - stack.watch.marks[0].transition.t_s < limit_s + 0.1
    assert stack.sim.firmware.fused is not None and stack.sim.firmware.fused.poses_fused > 50  # it flew the hand
    return estop, top[0]
