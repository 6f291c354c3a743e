"""Inverse ballistics: which pull D makes the quadratic-drag throw land on a target.

The leash only pulls sideways and down (D_z ≤ 0), so v0 = −k·D never points down. Per-axis
drag keeps z independent of x-y, which makes a horizontal pull exactly invertible: the fall
time T to the target height does not depend on the horizontal speed, and the speed that
covers distance d in T is expm1(c·d)/(c·T). Only when a horizontal pull at ``max_pull_m``
falls short (or the target is above the start) is the throw tilted upward: then |D| =
``max_pull_m`` and the flattest elevation that reaches is solved for (continuous with the
horizontal pull at the boundary).

Targets nearer than the shortest horizontal throw (|D| just above the deadband) are
reported unreachable: a steep lob could reach them, but its height is not worth the risk
indoors, and :func:`reachable_range_m` tells a caller where targets can be placed.
"""

from __future__ import annotations

import math

from scipy.optimize import brentq, minimize_scalar

from ..config import BallisticsConfig
from .ballistics_closed import drag_v0_times_t, quadratic_flight
from .ballistics_ode import drag_per_m
from .ballistics_path import finite_vec3
from .geometry import Vec3

_ANGLE_XTOL_RAD = 1e-13


def _check_gain_and_pulls(gain_k: float, deadband_m: float, max_pull_m: float) -> None:
    for name, value in (("gain_k", gain_k), ("deadband_m", deadband_m), ("max_pull_m", max_pull_m)):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0.0):
            raise ValueError(f"{name} must be a finite number ≥ 0, got {value!r}")
    if gain_k == 0.0:
        raise ValueError("gain_k must be > 0: with k = 0 no pull throws anything")


def _range_m(cfg: BallisticsConfig, z0_m: float, speed_mps: float, angle_rad: float, z_m: float) -> float:
    """Horizontal distance travelled when the throw passes height ``z_m`` going down (−1 if never)."""
    flight = quadratic_flight((0.0, 0.0, z0_m), (speed_mps * math.cos(angle_rad), 0.0,
                              speed_mps * math.sin(angle_rad)), drag_per_m(cfg), cfg.gravity_mps2)
    t_s = flight.descent_time_s(z_m)
    if not math.isfinite(t_s):
        return -1.0
    return float(flight.positions([t_s])[0, 0])


def _horizontal_speed_mps(cfg: BallisticsConfig, z0_m: float, z_m: float, distance_m: float) -> float | None:
    """Horizontal launch speed landing ``distance_m`` away at height ``z_m`` (None: cannot descend)."""
    fall_s = quadratic_flight((0.0, 0.0, z0_m), (0.0, 0.0, 0.0), drag_per_m(cfg),
                              cfg.gravity_mps2).descent_time_s(z_m)
    if not math.isfinite(fall_s) or fall_s == 0.0:
        return None
    return drag_v0_times_t(distance_m, drag_per_m(cfg)) / fall_s


def _lowest_rising_angle_rad(cfg: BallisticsConfig, speed_mps: float, rise_m: float) -> float | None:
    """Smallest elevation whose apex climbs ``rise_m`` (0 when the target is not above the start)."""
    if rise_m <= 0.0:
        return 0.0
    c, g = drag_per_m(cfg), cfg.gravity_mps2
    if g == 0.0:
        return None
    w_min = math.sqrt(2 * g * rise_m) if c == 0.0 else math.sqrt(g / c * math.expm1(2 * c * rise_m))
    return math.asin(w_min / speed_mps) if w_min <= speed_mps else None


def _tilted_angle_rad(cfg: BallisticsConfig, z0_m: float, z_m: float, distance_m: float,
                      speed_mps: float) -> float | None:
    """Flattest elevation at ``speed_mps`` whose range is ``distance_m`` (None: out of range)."""
    lo = _lowest_rising_angle_rad(cfg, speed_mps, z_m - z0_m)
    if lo is None:
        return None
    best = minimize_scalar(lambda a: -_range_m(cfg, z0_m, speed_mps, a, z_m),
                           bounds=(lo, math.pi / 2), method="bounded", options={"xatol": 1e-10})
    hi = float(best.x)
    if _range_m(cfg, z0_m, speed_mps, hi, z_m) < distance_m:
        return None
    return float(brentq(lambda a: _range_m(cfg, z0_m, speed_mps, a, z_m) - distance_m, lo, hi,
                        xtol=_ANGLE_XTOL_RAD))


def aim_displacement(
    start_m: Vec3, target_m: Vec3, cfg: BallisticsConfig, gain_k: float, deadband_m: float,
    max_pull_m: float = 0.1,
) -> Vec3 | None:
    """The pull D (D_z ≤ 0, deadband < |D| ≤ max_pull) whose throw lands on ``target_m``.

    "Lands" means: passes the target's height going down at the target's x-y. None when no
    such pull exists (too near, too far, or straight below the start).
    """
    start, target = finite_vec3("start_m", start_m), finite_vec3("target_m", target_m)
    _check_gain_and_pulls(gain_k, deadband_m, max_pull_m)
    dx, dy = target[0] - start[0], target[1] - start[1]
    distance_m = math.hypot(dx, dy)
    if distance_m == 0.0:
        return None
    away_x, away_y = -dx / distance_m, -dy / distance_m  # the pull points away from the target
    speed = _horizontal_speed_mps(cfg, start[2], target[2], distance_m)
    if speed is not None and speed / gain_k <= max_pull_m:
        pull_m = speed / gain_k
        return (away_x * pull_m, away_y * pull_m, 0.0) if pull_m > deadband_m else None
    if max_pull_m <= deadband_m:
        return None
    angle = _tilted_angle_rad(cfg, start[2], target[2], distance_m, gain_k * max_pull_m)
    if angle is None:
        return None
    horizontal_m = max_pull_m * math.cos(angle)
    return (away_x * horizontal_m, away_y * horizontal_m, -max_pull_m * math.sin(angle))


def reachable_range_m(
    start_m: Vec3, cfg: BallisticsConfig, gain_k: float, deadband_m: float,
    max_pull_m: float = 0.1, target_z_m: float = 0.0,
) -> tuple[float, float]:
    """(nearest, farthest) horizontal distance a horizontal pull lands at height ``target_z_m``.

    The nearest is the limit for |D| → deadband (exclusive), the farthest is |D| = max_pull.
    """
    start = finite_vec3("start_m", start_m)
    _check_gain_and_pulls(gain_k, deadband_m, max_pull_m)
    if not (math.isfinite(target_z_m) and target_z_m < start[2]):
        raise ValueError(f"target_z_m must be finite and below the start height {start[2]}, got {target_z_m!r}")
    if max_pull_m <= deadband_m:
        raise ValueError(f"max_pull_m {max_pull_m} must exceed the deadband {deadband_m}")
    near = _range_m(cfg, start[2], gain_k * deadband_m, 0.0, target_z_m)
    far = _range_m(cfg, start[2], gain_k * max_pull_m, 0.0, target_z_m)
    if far < 0.0:
        raise ValueError("with no gravity a horizontal throw never descends to the target height")
    return (near, far)
