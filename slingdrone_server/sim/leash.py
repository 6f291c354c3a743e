"""The elastic leash between the drone's underside and the holder the person grasps.

Paper: a 100 mm elastic cord that only transmits pulls in X–Y and downward. It is a spring
when stretched beyond its rest length, slack when shorter, and never pulls the drone up
(a cord hanging from a flying drone cannot push, and a holder above it just lets it sag).
"""

from __future__ import annotations

from ..core.geometry import Vec3, norm, scale, sub
from .profile import ZERO


def leash_force_n(drone_m: Vec3, holder_m: Vec3, rest_length_m: float, stiffness_npm: float) -> Vec3:
    """Force of the leash on the drone: k·stretch toward the holder, z clamped to ≤ 0."""
    toward = sub(holder_m, drone_m)
    length_m = norm(toward)
    stretch_m = length_m - rest_length_m
    if stretch_m <= 0.0 or length_m == 0.0:
        return ZERO
    fx, fy, fz = scale(toward, stiffness_npm * stretch_m / length_m)
    return (fx, fy, min(fz, 0.0))

