"""How a person holds the drone at a chosen displacement: the leash's statics, inverted.

At rest the leash force balances the controller's spring: F_leash = Kp∘D (integral at 0),
so the hand goes where the leash, stretched by |F|/k along F, ends. The direction of Kp∘D
does not change while a pull grows along a fixed D, so the hand path is a straight ramp.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..config import SlingDroneConfig
from ..core.geometry import Vec3, add, norm, scale


@dataclass(frozen=True, slots=True)
class LeashStatics:
    hover_m: Vec3
    kp_npm: Vec3
    rest_length_m: float
    stiffness_npm: float

    @staticmethod
    def from_config(config: SlingDroneConfig) -> LeashStatics:
        pid = config.pid
        return LeashStatics(
            config.slingshot.hover_m,
            (pid.xy.kp, pid.xy.kp, pid.z.kp),
            config.sim.leash_rest_length_m,
            config.sim.leash_stiffness_npm,
        )

    def force_n(self, displacement_m: Vec3) -> Vec3:
        """The leash force that holds the drone at p_des + D (D_z ≤ 0 → F_z ≤ 0)."""
        return (
            self.kp_npm[0] * displacement_m[0],
            self.kp_npm[1] * displacement_m[1],
            self.kp_npm[2] * displacement_m[2],
        )

    def direction(self, aim_m: Vec3) -> Vec3:
        """Unit vector drone → holder for every pull along ``aim_m``."""
        force = self.force_n(aim_m)
        return scale(force, 1.0 / norm(force))

    def hand_m(self, displacement_m: Vec3, direction: Vec3) -> Vec3:
        """Hand position holding the drone at p_des + D, the leash along ``direction``."""
        length_m = self.rest_length_m + norm(self.force_n(displacement_m)) / self.stiffness_npm
        return add(add(self.hover_m, displacement_m), scale(direction, length_m))
