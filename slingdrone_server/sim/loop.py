"""The simulator as the daemon's master loop sees it: one object stepped on a virtual clock.

``step_to(t_s)`` runs fixed physics sub-steps (``sim.physics_rate_hz``); mocap frames
(``mocap.rate_hz``) and telemetry (``drone.telemetry_rate_hz``) are sampled at their own
instants (the first sub-step at or after each) and buffered until drained, so a caller stepping in
coarse increments still gets every frame, each showing the world at its own time.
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
        self.firmware = SimFirmware(self.world)
        self.user = user if user is not None else make_user(config)
        self._emitter = ViconEmitter(config.mocap, random.Random(f"{config.sim.seed}:mocap"))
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
        while (self._frames + 1) * self._mocap_period_s <= now_s + _EPS_S:
            self._frames += 1
            frame_number = self._frames & 0xFFFFFFFF
            self._datagrams.extend(self._emitter.datagrams(frame_number, self.bodies()))
        while (self._telemetry_samples + 1) * self._telemetry_period_s <= now_s + _EPS_S:
            self._telemetry_samples += 1
            self._telemetry.append(self.telemetry_now())

    def telemetry_now(self) -> Telemetry:
        """The drone's onboard state estimate at the current sim time (a protocol peer's log data)."""
        w = self.world
        return Telemetry(
            self.t_s, w.drone_position_m, w.drone_velocity_mps, w.drone_orientation,
            w.battery.voltage_v, armed=w.motors_on,
        )
