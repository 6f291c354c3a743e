"""Smooth point-to-point motion shared by the firmware's manoeuvres and the scripted hand.

A septic smoothstep (zero velocity, acceleration and jerk at both ends) so neither the
drone's set-point nor a simulated hand ever jerks, like the Crazyflie's planned takeoff.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.geometry import Vec3, add, scale, sub

ZERO: Vec3 = (0.0, 0.0, 0.0)


def smoothstep7(tau: float) -> tuple[float, float, float]:
    """s, ds/dτ, d²s/dτ² of 35τ⁴ − 84τ⁵ + 70τ⁶ − 20τ⁷, τ clamped to [0, 1]."""
    if tau <= 0.0:
        return 0.0, 0.0, 0.0
    if tau >= 1.0:
        return 1.0, 0.0, 0.0
    t2 = tau * tau
    t3 = t2 * tau
    s = t3 * tau * (35.0 - 84.0 * tau + 70.0 * t2 - 20.0 * t3)
    ds = t3 * (140.0 - 420.0 * tau + 420.0 * t2 - 140.0 * t3)
    dds = t2 * (420.0 - 1680.0 * tau + 2100.0 * t2 - 840.0 * t3)
    return s, ds, dds


PEAK_SPEED_FACTOR = 35.0 / 16.0  # max ds/dτ of smoothstep7 (at τ = ½)


@dataclass(frozen=True, slots=True)
class SmoothMove:
    """From ``start_m`` at ``t0_s`` to ``end_m`` at ``t0_s + duration_s``, then stay."""

    start_m: Vec3
    end_m: Vec3
    t0_s: float
    duration_s: float

    def at(self, t_s: float) -> tuple[Vec3, Vec3, Vec3]:
        """(position_m, velocity_mps, accel_mps2) at ``t_s``."""
        s, ds, dds = smoothstep7((t_s - self.t0_s) / self.duration_s)
        delta = sub(self.end_m, self.start_m)
        return (
            add(self.start_m, scale(delta, s)),
            scale(delta, ds / self.duration_s),
            scale(delta, dds / self.duration_s**2),
        )

    def done(self, t_s: float) -> bool:
        return t_s >= self.t0_s + self.duration_s
