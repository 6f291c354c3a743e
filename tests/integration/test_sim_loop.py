"""The whole loop in one process, no sockets: sim → Vicon → decoder → core → SimLink → firmware.

This is the daemon's simulated master loop in miniature: one virtual clock, mocap decoded
from the very datagrams the emitter would send, telemetry through the link's iterator, the
core ticked at 30 Hz and its commands applied through ``DroneLink.send``.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass, field

from slingdrone_server.config import SlingDroneConfig, replace
from slingdrone_server.core.requests import TakeOffRequest
from slingdrone_server.core.slingshot.machine import SlingshotCore
from slingdrone_server.core.snapshot import Mode, Snapshot, Transition
from slingdrone_server.core.vehicle import DroneCommand, EmergencyStop, Telemetry
from slingdrone_server.drones.base import make_link
from slingdrone_server.drones.sim import SimLink
from slingdrone_server.mocap.decoder import MocapDecoder
from slingdrone_server.sim.loop import SimWorld
from slingdrone_server.sim.scripted import ScriptedUser

FRAME_S = 0.01  # the master loop's step: one mocap frame
TIMEOUT_S = 10.0
# δv measured in this simulator (tests/unit/test_sim_users.py and the report): a hand held
# still moves the drone toward p_des at ≤ 0.010 m/s (mocap-filtered), a release at ≥ 0.053 m/s.
SIM_RELEASE_SPEED_MPS = 0.025


@dataclass
class ClosedLoop:
    config: SlingDroneConfig
    sim: SimWorld = field(init=False)
    core: SlingshotCore = field(init=False)
    link: SimLink = field(init=False)
    t_s: float = 0.0
    transitions: list[Transition] = field(default_factory=list)
    commands: list[DroneCommand] = field(default_factory=list)
    snapshot: Snapshot | None = None

    def __post_init__(self) -> None:
        self.sim = SimWorld(self.config)
        self.core = SlingshotCore(self.config)
        link = make_link("sim", self.config, world=self.sim, now=lambda: self.t_s)
        assert isinstance(link, SimLink)
        self.link = link
        self._decoder = MocapDecoder("vicon")
        self._frames = 0
        self._ticks = 0
        self._telemetry: AsyncIterator[Telemetry] = self.link.telemetry()

    async def start(self) -> None:
        await self.link.connect()

    async def step(self) -> None:
        self._frames += 1
        self.t_s = self._frames * FRAME_S
        for datagram in self.sim.mocap_datagrams(self.t_s):
            frame = self._decoder.feed(self.t_s, "127.0.0.1", datagram)
            if frame is not None:
                self.core.feed_mocap(self.t_s, frame.bodies, frame.frame_number)
        for tel in self.sim.telemetry(self.t_s):
            self.link.push_telemetry(tel)
            self.core.feed_telemetry(await asyncio.wait_for(anext(self._telemetry), TIMEOUT_S))
        await self._drain()  # an e-stop fired by a mocap sample goes out at once
        tick_period_s = 1.0 / self.config.loop.tick_rate_hz
        while self._ticks * tick_period_s <= self.t_s:
            self.snapshot = self.core.tick(self._ticks * tick_period_s)
            self._ticks += 1
            if self.sim.wants_takeoff and self.core.mode is Mode.IDLE and not self.transitions:
                self.core.request(self.t_s, TakeOffRequest())
            await self._drain()

    async def _drain(self) -> None:
        for cmd in self.core.commands_to_send():
            self.commands.append(cmd)
            await self.link.send(cmd)
        for transition in self.core.transitions():
            self.transitions.append(transition)
            self.on_transition(transition)

    def on_transition(self, transition: Transition) -> None:
        """Hook for tests that watch what happens at a mode change."""

    async def run_until(self, done: Callable[[], bool], limit_s: float) -> None:
        while not done():
            await self.step()
            assert self.t_s < limit_s, f"not done after {limit_s} s of sim time (mode {self.core.mode})"


def scenario(name: str, seed: int = 1) -> SlingDroneConfig:
    config = replace(SlingDroneConfig(), "sim.scenario", name)
    config = replace(config, "sim.seed", seed)
    return replace(config, "slingshot.release_speed_mps", SIM_RELEASE_SPEED_MPS)


async def test_flipping_the_drone_fires_the_tilt_emergency_stop() -> None:
    loop = ClosedLoop(scenario("interactive"))
    await loop.start()
    await loop.run_until(lambda: loop.core.mode is Mode.HOVER, limit_s=10.0)
    hover_t_s = loop.t_s
    await loop.run_until(lambda: loop.t_s >= hover_t_s + 2.0, limit_s=20.0)
    assert loop.sim.world.motors_on
    assert not any(isinstance(c, EmergencyStop) for c in loop.commands)
    loop.sim.world.flip(2.0)
    flip_t_s = loop.t_s
    await loop.run_until(lambda: loop.core.mode is Mode.ESTOP, limit_s=flip_t_s + 1.0)
    estop = loop.transitions[-1]
    assert estop.to_mode is Mode.ESTOP and "tilt" in estop.reason
    assert estop.t_s - flip_t_s < 0.1  # within a few frames of the upset
    assert [type(c) for c in loop.commands].count(EmergencyStop) == 1
    assert loop.sim.firmware.estop_latched
    await loop.step()
    assert not loop.sim.world.motors_on
    await loop.run_until(lambda: loop.t_s >= flip_t_s + 2.0, limit_s=30.0)
    assert loop.sim.world.drone_position_m[2] == 0.0  # fell and stays down
    assert not loop.sim.world.motors_on


@dataclass
class Flight:
    target: str
    predicted_end_m: tuple[float, float, float]
    predicted_object: str | None
    object_m: tuple[float, float, float]
    reached_m: tuple[float, float, float] | None = None


class GrabLoop(ClosedLoop):
    """Records, per launch, where the frozen trajectory ends and where the drone got to."""

    flights: list[Flight]

    def __post_init__(self) -> None:
        super().__post_init__()
        self.flights = []

    def on_transition(self, transition: Transition) -> None:
        user = self.sim.user
        assert isinstance(user, ScriptedUser) and self.snapshot is not None
        if transition.to_mode is Mode.PROJECTILE and user.current_target is not None:
            target = user.current_target
            end = self.snapshot.target_m
            assert end is not None
            self.flights.append(Flight(
                target, end, self.snapshot.target_object, self.sim.world.objects[target]))
        elif transition.from_mode is Mode.PROJECTILE and self.flights:
            self.flights[-1].reached_m = self.sim.world.drone_position_m


def _xy_m(a: tuple[float, float, float], b: tuple[float, float, float]) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


GRAB_ATTEMPTS = 10  # 20+ through the real daemon and UDP: test_demo_headless.py; 200: bench outcome


async def test_grab_scenario_brings_back_the_aimed_object() -> None:
    loop = GrabLoop(scenario("grab"))
    user = loop.sim.user
    assert isinstance(user, ScriptedUser)
    await loop.start()
    await loop.run_until(lambda: len(user.attempts) >= GRAB_ATTEMPTS, limit_s=60.0 * GRAB_ATTEMPTS)
    summary = user.summary()
    aim_errors = [_xy_m(f.predicted_end_m, f.object_m) for f in loop.flights]
    flight_errors = [_xy_m(f.reached_m, f.predicted_end_m) for f in loop.flights if f.reached_m]
    print(
        f"\ngrab: {summary} in {loop.t_s:.0f} s; predicted end vs object centre (xy) mean "
        f"{sum(aim_errors) / len(aim_errors):.3f} max {max(aim_errors):.3f} m; drone at the end "
        f"vs predicted end mean {sum(flight_errors) / len(flight_errors):.3f} "
        f"max {max(flight_errors):.3f} m"
    )
    assert summary["attempts"] == GRAB_ATTEMPTS
    assert summary.get("success", 0) >= 0.9 * GRAB_ATTEMPTS
    on_target = [f for f in loop.flights if f.predicted_object == f.target]
    assert len(on_target) >= 0.9 * GRAB_ATTEMPTS  # the frozen trajectory ended on the object that was aimed at
    radius_m = loop.config.grab.object_radius_m
    assert all(_xy_m(f.predicted_end_m, f.object_m) <= radius_m + 1e-6 for f in on_target)
    assert all(e < loop.config.grab.pick_radius_m for e in flight_errors)  # flew where it showed


async def test_aim_scenario_never_releases() -> None:
    loop = ClosedLoop(scenario("aim", seed=4))
    user = loop.sim.user
    assert isinstance(user, ScriptedUser)
    await loop.start()
    await loop.run_until(lambda: len(user.attempts) >= 3, limit_s=300.0)
    modes = [(t.from_mode, t.to_mode) for t in loop.transitions]
    assert modes.count((Mode.HOVER, Mode.SLINGSHOT)) == 3  # every aim was seen …
    assert modes.count((Mode.SLINGSHOT, Mode.HOVER)) == 3  # … and ended without a release
    assert not any(t.to_mode is Mode.RELEASED for t in loop.transitions)
