"""Bench section ``trajectory``: the closed-form quadratic model against ``solve_ivp``.

Both sides build the same 60-sample :class:`Trajectory` to the floor for every pull on a grid
(|D| 21–100 mm, directions spread over the whole sphere: up, sideways and downward pulls).
The baseline is ``reference_quadratic`` (RK45, rtol = atol = 1e-6, floor event), timed in the
same run, interleaved with the fast path repeat by repeat so load changes hit both alike.
Reported: median (and best) time per trajectory, their ratio, and the largest landing
difference. ``landing_*`` repeats the race for the landing point alone (no 60 samples).
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from ..config import BallisticsConfig, SlingshotConfig
from ..core.ballistics import (
    OPEN_ARENA, drag_per_m, predict, quadratic_flight, reference_quadratic, v0_from_displacement,
)
from ..core.ballistics_ode import integrate, quadratic_rhs
from ..core.geometry import Vec3

Pull = tuple[float, float, float]


def _grid(quick: bool) -> list[Pull]:
    """Pull magnitudes × Fibonacci-sphere directions (even coverage, includes D_z < 0 and > 0)."""
    n_dirs = 16 if quick else 48
    pulls = []
    for magnitude in np.linspace(0.021, 0.100, 3 if quick else 6):
        for i in range(n_dirs):
            cos_polar = 1.0 - 2.0 * (i + 0.5) / n_dirs
            sin_polar, azimuth = math.sqrt(1.0 - cos_polar**2), math.pi * (1 + math.sqrt(5)) * i
            pulls.append((float(magnitude * sin_polar * math.cos(azimuth)),
                          float(magnitude * sin_polar * math.sin(azimuth)), float(magnitude * cos_polar)))
    return pulls


def _per_call_us(fn: Callable[[Pull], object], pulls: list[Pull]) -> float:
    start = time.perf_counter()
    for pull in pulls:
        fn(pull)
    return 1e6 * (time.perf_counter() - start) / len(pulls)


def _race(fast: Callable[[Pull], object], slow: Callable[[Pull], object], pulls: list[Pull],
          repeats: int) -> dict[str, float]:
    fast_us, slow_us = [], []
    for _ in range(repeats):
        fast_us.append(_per_call_us(fast, pulls))
        slow_us.append(_per_call_us(slow, pulls))
    fast_med, slow_med = statistics.median(fast_us), statistics.median(slow_us)
    return {"reference_us": slow_med, "fast_us": fast_med, "speedup": slow_med / fast_med,
            "reference_us_min": min(slow_us), "fast_us_min": min(fast_us),
            "speedup_min": min(slow_us) / min(fast_us)}


def run(quick: bool) -> dict[str, Any]:
    cfg, gain_k = BallisticsConfig(), SlingshotConfig().gain_k
    start: Vec3 = SlingshotConfig().hover_m
    pulls = _grid(quick)
    c, g = drag_per_m(cfg), cfg.gravity_mps2

    def fast(pull: Pull) -> Vec3:
        return predict(start, pull, cfg, gain_k, OPEN_ARENA).end_m

    def slow(pull: Pull) -> Vec3:
        return reference_quadratic(start, pull, cfg, gain_k).end_m

    def fast_landing(pull: Pull) -> np.ndarray:
        flight = quadratic_flight(start, v0_from_displacement(pull, gain_k), c, g)
        return flight.positions([flight.descent_time_s(0.0)])[0]

    def slow_landing(pull: Pull) -> np.ndarray:
        flight = integrate(quadratic_rhs(cfg), start, v0_from_displacement(pull, gain_k), cfg.max_flight_time_s)
        return flight.positions([flight.floor_time_s])[0]

    error_m = max(math.dist(fast(p), slow(p)) for p in pulls)
    result: dict[str, Any] = {**_race(fast, slow, pulls, 3 if quick else 7),
                              "max_landing_error_m": error_m, "trajectories": len(pulls),
                              "sample_points": cfg.sample_points}
    landing = _race(fast_landing, slow_landing, pulls, 3 if quick else 7)
    result.update({f"landing_{key}": value for key, value in landing.items()})
    return result


def describe(result: dict[str, Any]) -> list[str]:
    return [
        f"{result['trajectories']} pulls, {result['sample_points']}-sample trajectories to the floor:",
        f"closed form {result['fast_us']:.1f} us vs solve_ivp RK45 {result['reference_us']:.0f} us "
        f"per trajectory: {result['speedup']:.1f}x (best-of: {result['speedup_min']:.1f}x)",
        f"landing point only: {result['landing_fast_us']:.1f} us vs {result['landing_reference_us']:.0f} us: "
        f"{result['landing_speedup']:.1f}x",
        f"max landing difference {1000 * result['max_landing_error_m']:.3f} mm",
    ]
