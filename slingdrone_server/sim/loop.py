"""The simulator as the daemon's master loop sees it: one object stepped on a virtual clock.

``step_to(t_s)`` runs fixed physics sub-steps (``sim.physics_rate_hz``); mocap frames
(``mocap.rate_hz``) and telemetry (``drone.telemetry_rate_hz``) are sampled at their own
instants (the first sub-step at or after each) and buffered until drained, so a caller stepping in
coarse increments still gets every frame.

Mocap is as rough as a real Vicon: a frame delivered at its instant shows the world
``sim.mocap_latency_s`` ± ``mocap_jitter_s`` earlier (to the physics step); a share
``mocap_drop_rate`` of frames never arrives (occlusion) and ``mocap_late_rate`` arrives after
the next frame (the decoder counts those as stale). Timing noise has its own seeded stream.
"""

from __future__ import annotations

import random

from ..config import SlingDroneConfig
from ..core.geometry import IDENTITY_QUAT, Pose
from ..core.vehicle import Telemetry
from .emitter import ViconEmitter
from .firmware import SimFirmware
from .users import InteractiveUser, ScriptedUser, make_user
from .world import World

_EPS_S = 1e-9


class SimWorld:
    def __init__(
        self, config: SlingDroneConfig, user: ScriptedUser | InteractiveUser | None = None
    ) -> None:
        self.config = config
        self.world = World(config)
        self.firmware = SimFirmware(self.world, config.sim.fuse_extpos)
        self.user = user if user is not None else make_user(config)
        sim = config.sim
        self.emitter = ViconEmitter(config.mocap, random.Random(f"{sim.seed}:mocap"), sim.mocap_noise_m)
        self._timing = random.Random(f"{sim.seed}:mocap-timing")
        self._latency_s, self._jitter_s = sim.mocap_latency_s, sim.mocap_jitter_s
        self._drop_rate, self._late_rate = sim.mocap_drop_rate, sim.mocap_late_rate
        self._lead_s = self._next_lead_s()
        self._captured: dict[str, Pose] | None = None  # the next frame, as the cameras saw it
        self._late: list[bytes] = []  # a frame held back until after the next one
        self.frames_dropped = 0
        self.frames_late = 0
        self._step_s = 1.0 / config.sim.physics_rate_hz
        self._mocap_period_s = 1.0 / config.mocap.rate_hz
        self._telemetry_period_s = 1.0 / config.drone.telemetry_rate_hz
        self._steps = 0
        self._frames = 0
        self._telemetry_samples = 0
        self._datagrams: list[bytes] = []
        self._telemetry: list[Telemetry] = []

    @property
    def t_s(self) -> float:
        return self._steps * self._step_s

    @property
    def wants_takeoff(self) -> bool:
        return self.user.wants_takeoff

    def step_to(self, t_s: float) -> None:
        """Advance the physics to ``t_s`` (never backwards), sampling sensors on the way."""
        while (self._steps + 1) * self._step_s <= t_s + _EPS_S:
            now_s = self.t_s
            self.user.update(now_s, self.world)
            self.world.step(self._step_s, self.firmware.setpoint(now_s))
            self._steps += 1
            self._sample_sensors()

    def mocap_datagrams(self, t_s: float) -> list[bytes]:
        """Vicon datagrams of every frame up to ``t_s`` not yet drained (steps there first)."""
        self.step_to(t_s)
        out, self._datagrams = self._datagrams, []
        return out

    def telemetry(self, t_s: float) -> list[Telemetry]:
        """Telemetry samples up to ``t_s`` not yet drained (steps there first)."""
        self.step_to(t_s)
        out, self._telemetry = self._telemetry, []
        return out

    def bodies(self) -> dict[str, Pose]:
        """True poses of everything mocap tracks, keyed by role (drone, hand, holder) or object name."""
        w = self.world
        bodies = {
            "drone": Pose(w.drone_position_m, w.drone_orientation),
            "hand": Pose(w.hand_m, IDENTITY_QUAT),
            "holder": Pose(w.holder_m, IDENTITY_QUAT),
        }
        bodies.update({name: Pose(p, IDENTITY_QUAT) for name, p in w.objects.items()})
        return bodies

    def _sample_sensors(self) -> None:
        now_s = self.t_s
        next_frame_s = (self._frames + 1) * self._mocap_period_s
        if self._captured is None and next_frame_s - self._lead_s <= now_s + _EPS_S:
            self._captured = self.bodies()
        while next_frame_s <= now_s + _EPS_S:
            self._frames += 1
            bodies = self._captured if self._captured is not None else self.bodies()
            self._captured, self._lead_s = None, self._next_lead_s()
            self._deliver(self.emitter.datagrams(self._frames & 0xFFFFFFFF, bodies))
            next_frame_s = (self._frames + 1) * self._mocap_period_s
        while (self._telemetry_samples + 1) * self._telemetry_period_s <= now_s + _EPS_S:
            self._telemetry_samples += 1
            self._telemetry.append(self.telemetry_now())

    def _next_lead_s(self) -> float:
        """How long before its delivery the next frame is exposed (latency with jitter)."""
        return max(0.0, self._latency_s + self._timing.uniform(-self._jitter_s, self._jitter_s))

    def _deliver(self, datagrams: list[bytes]) -> None:
        roll = self._timing.random()
        if roll < self._drop_rate:
            self.frames_dropped += 1
            return
        if roll < self._drop_rate + self._late_rate and not self._late:
            self.frames_late += 1
            self._late = datagrams
            return
        self._datagrams.extend(datagrams)
        self._datagrams.extend(self._late)
        self._late = []

    def telemetry_now(self) -> Telemetry:
        """The drone's onboard state estimate at the current sim time (a protocol peer's log data)."""
        w = self.world
        return Telemetry(
            self.t_s, self.firmware.estimate_m, w.drone_velocity_mps, w.drone_orientation,
            w.battery.voltage_v, armed=w.motors_on,
        )
