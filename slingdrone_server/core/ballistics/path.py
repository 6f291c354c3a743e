"""Where a flight ends: the floor, the first object it enters, or the arena boundary.

Every model (closed form, ODE, straight ray) reduces to a :class:`Path`: a vectorised
position function plus its floor and apex times. The end search is model-independent:

- arena: each coordinate of a flight is monotone in time, except z, which rises to the apex
  and then falls. Sampling the apex as well therefore catches every exit, including a
  graze of the ceiling, and within a bracket the exit is the single root of a barrier.
- objects: sampled on a fine grid (spacing a quarter of the smallest object size), then the
  entry time is refined by Brent's method on the barrier (signed distance) so the end
  point lies on the surface. A graze shallower than ~size/128 between samples can be missed,
  and the grid is capped at MAX_FINE_SAMPLES, so on a 10 m flight objects under ~1 cm may be.
  Brent's steps evaluate the barrier of one point in floats (:func:`point_barrier`).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ...config import BallisticsConfig
from ..geometry import Box, Sphere, Vec3, ordered_sum
from ..trajectory_types import EndKind, Samples, Trajectory

Positions = Callable[[np.ndarray], np.ndarray]
Barrier = Callable[[np.ndarray], np.ndarray]  # positions (n, 3) -> (n,), ≤ 0 means "hit"

MAX_FINE_SAMPLES = 4096  # caps the object search grid (a 20 m flight still gets 5 mm spacing)
ROOT_XTOL_S = 1e-12


@dataclass(frozen=True, slots=True)
class Path:
    """A flight from t = 0: positions(t) for t ≥ 0 plus the floor (z = 0) and apex times."""

    positions: Positions
    floor_time_s: float  # inf: never reaches the floor
    apex_time_s: float  # time of the highest point; 0 if it never rises, inf if still rising
    position_at: Callable[[float], Vec3] | None = None  # positions([t])[0], the same bits, faster


def finite_vec3(name: str, value: Sequence[float]) -> Vec3:
    """``value`` as a Vec3, or a ValueError naming it (wrong length, NaN, inf, not a number)."""
    try:
        x, y, z = value
        vec = (float(x), float(y), float(z))
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be three numbers, got {value!r}") from None
    if not (math.isfinite(vec[0]) and math.isfinite(vec[1]) and math.isfinite(vec[2])):
        raise ValueError(f"{name} must be three finite numbers, got {value!r}")
    return vec


def check_scene(start_m: Vec3, arena: Box, objects: Sequence[Sphere | Box]) -> None:
    """Reject a scene the end search cannot answer honestly."""
    lo, hi = finite_vec3("arena.min_m", arena.min_m), finite_vec3("arena.max_m", arena.max_m)
    if not (lo[0] < hi[0] and lo[1] < hi[1] and lo[2] < hi[2]):
        raise ValueError(f"arena {arena.name!r} is empty: min {lo} is not below max {hi}")
    if start_m[2] < 0.0:
        raise ValueError(f"start {start_m} is below the floor (z = 0)")
    if not within(lo, hi, start_m):
        raise ValueError(f"start {start_m} is outside the arena {lo}..{hi}")
    for obj in objects:
        if isinstance(obj, Sphere):
            finite_vec3(f"object {obj.name!r} center_m", obj.center_m)
            if not (math.isfinite(obj.radius_m) and obj.radius_m >= 0.0):
                raise ValueError(f"object {obj.name!r} radius_m must be finite and ≥ 0")
        elif isinstance(obj, Box):
            a, b = finite_vec3(f"object {obj.name!r} min_m", obj.min_m), finite_vec3(
                f"object {obj.name!r} max_m", obj.max_m)
            if any(x > y for x, y in zip(a, b)):
                raise ValueError(f"object {obj.name!r}: min_m {a} is above max_m {b}")
        else:
            raise ValueError(f"objects must be Sphere or Box, got {type(obj).__name__}")


def volume_barrier(obj: Sphere | Box) -> Barrier:
    """Signed distance-like function: < 0 inside, 0 exactly on the surface, > 0 outside."""
    if isinstance(obj, Sphere):
        center, radius = np.array(obj.center_m), obj.radius_m
        # np.linalg.norm(d, axis=-1) of a real array is sqrt(add.reduce(d·d, axis)) (its
        # own special case): the same operations without its Python-level dispatch
        return lambda p: _row_norms(p - center) - radius
    lo, hi = np.array(obj.min_m), np.array(obj.max_m)
    mid, half = (lo + hi) / 2, (hi - lo) / 2
    return lambda p: np.max(np.abs(p - mid) - half, axis=-1)


def point_barrier(obj: Sphere | Box) -> Callable[[Vec3], float]:
    """:func:`volume_barrier` of one point, in floats: the same IEEE operations in the same
    order (numpy sums a row of three left to right), so the same bits (tested). The root
    finder asks for one point per step, and a 1-row array costs several numpy calls."""
    if isinstance(obj, Sphere):
        (cx, cy, cz), radius = obj.center_m, obj.radius_m

        def sphere(p: Vec3) -> float:
            dx, dy, dz = p[0] - cx, p[1] - cy, p[2] - cz
            return math.sqrt(dx * dx + dy * dy + dz * dz) - radius

        return sphere
    (ax, ay, az), (bx, by, bz) = obj.min_m, obj.max_m
    mx, my, mz = (ax + bx) / 2, (ay + by) / 2, (az + bz) / 2
    hx, hy, hz = (bx - ax) / 2, (by - ay) / 2, (bz - az) / 2
    return lambda p: max(abs(p[0] - mx) - hx, abs(p[1] - my) - hy, abs(p[2] - mz) - hz)


def _row_norms(d: np.ndarray) -> np.ndarray:
    return np.sqrt(np.add.reduce(d * d, axis=-1))


def _arena_barrier(arena: Box) -> Barrier:
    """≥ 0 inside the arena (distance to the nearest face), < 0 outside."""
    lo, hi = np.array(arena.min_m), np.array(arena.max_m)
    return lambda p: np.minimum(np.min(p - lo, axis=-1), np.min(hi - p, axis=-1))


def _volume_size_m(obj: Sphere | Box) -> float:
    if isinstance(obj, Sphere):
        return obj.radius_m
    return min(b - a for a, b in zip(obj.min_m, obj.max_m)) / 2


def _root_s(path: Path, barrier: Barrier, t_in_s: float, t_out_s: float,
            point: Callable[[Vec3], float] | None = None) -> float:
    """The time in [t_in, t_out] where ``barrier`` crosses 0 (≥ 0 at t_in, ≤ 0 at t_out);
    ``point`` is the same barrier for one point (:func:`point_barrier`)."""
    at = path.position_at
    if at is not None and point is not None:
        def f(t_s: float) -> float:
            return point(at(t_s))
    elif at is not None:
        def f(t_s: float) -> float:
            return float(barrier(np.array([at(t_s)]))[0])  # (1, 3) C order, as positions gives
    else:
        def f(t_s: float) -> float:
            return float(barrier(path.positions(np.array([t_s])))[0])

    return float(brentq(f, t_in_s, t_out_s, xtol=ROOT_XTOL_S))


@functools.lru_cache(maxsize=16)
def _unit_grid(n: int) -> np.ndarray:
    """0 … 1 in n steps, plus a spare slot (for the apex time)."""
    grid = np.append(np.linspace(0.0, 1.0, n), 0.0)
    grid.flags.writeable = False
    return grid


def _times(n: int, t_end_s: float, t_apex_s: float) -> np.ndarray:
    """n uniform sample times over [0, t_end], then the apex time as an (n+1)-th entry."""
    out = _unit_grid(n) * t_end_s
    out[n] = t_apex_s
    return out


def within(lo: Sequence[float], hi: Sequence[float], p: Sequence[float]) -> bool:
    """lo ≤ p ≤ hi on every axis (a point on a face is inside)."""
    return lo[0] <= p[0] <= hi[0] and lo[1] <= p[1] <= hi[1] and lo[2] <= p[2] <= hi[2]


def clear_of(objects: Sequence[Sphere | Box], lo: Vec3, hi: Vec3) -> bool:
    """True when no object reaches into the box lo..hi (a flight inside it cannot hit one)."""
    for obj in objects:
        if isinstance(obj, Sphere):
            p, r = obj.center_m, obj.radius_m
            gap2 = ordered_sum(max(a - v, 0.0, v - b) ** 2 for a, v, b in zip(lo, p, hi))
            if gap2 <= r * r:
                return False
        elif all(a <= ob and oa <= b for a, b, oa, ob in zip(lo, hi, obj.min_m, obj.max_m)):
            return False
    return True


def _arena_exit_s(path: Path, arena: Box, n: int, t_max_s: float, t_apex_s: float) -> float:
    """First time the path leaves the arena (it does, before ``t_max_s``): bracket, then refine."""
    times = np.linspace(0.0, t_max_s, n)
    if 0.0 < t_apex_s < t_max_s:
        times = np.insert(times, int(np.searchsorted(times, t_apex_s)), t_apex_s)
    barrier = _arena_barrier(arena)
    i = int(np.argmax(barrier(path.positions(times)) < 0.0))
    return _root_s(path, barrier, float(times[i - 1]), float(times[i]))


def _object_hit(
    path: Path, objects: Sequence[Sphere | Box], points: np.ndarray, t_end_s: float
) -> tuple[float, str] | None:
    """(entry time, name) of the first object entered before ``t_end_s``, if any.

    Objects that contain the start are skipped (the flight leaves them, it cannot hit them);
    objects farther from every coarse sample than the coarse spacing cannot be reached.
    """
    step_m = float(np.max(_row_norms(np.diff(points, axis=0)), initial=0.0))
    near = []
    for obj in objects:
        d = volume_barrier(obj)(points)
        if d[0] > 0.0 and float(d.min()) <= step_m:
            near.append(obj)
    if not near:
        return None
    spacing_m = max(min(_volume_size_m(o) for o in near) / 4, 1e-9)
    n = min(MAX_FINE_SAMPLES, max(2, math.ceil(step_m * (len(points) - 1) / spacing_m) + 1))
    times = np.linspace(0.0, t_end_s, n)
    fine = path.positions(times)
    best: tuple[float, str] | None = None
    for obj in near:
        barrier = volume_barrier(obj)
        hits = np.flatnonzero(barrier(fine) <= 0.0)
        if hits.size and (best is None or times[hits[0] - 1] < best[0]):
            t_in_s, t_out_s = float(times[hits[0] - 1]), float(times[hits[0]])
            t_hit = _root_s(path, barrier, t_in_s, t_out_s, point_barrier(obj))
            if best is None or t_hit < best[0]:
                best = (t_hit, obj.name)
    return best


def finish(
    model: str, start_m: Vec3, v0_mps: Vec3, path: Path, cfg: BallisticsConfig,
    arena: Box, objects: Sequence[Sphere | Box],
) -> Trajectory:
    """Find the end of ``path`` and sample it into a :class:`Trajectory`.

    Fast path: x and y are monotone and z peaks once, so a flight whose end point and apex
    are inside the arena stays inside it: one vectorised evaluation of n + 1 points.
    """
    n = cfg.sample_points
    t_max = min(path.floor_time_s, cfg.max_flight_time_s)
    end = EndKind.FLOOR if path.floor_time_s <= cfg.max_flight_time_s else EndKind.ARENA
    t_apex = min(max(path.apex_time_s, 0.0), t_max)
    times = _times(n, t_max, t_apex)
    points = path.positions(times)
    if end is EndKind.FLOOR:
        points[n - 1, 2] = 0.0  # the closed form/event puts it there to rounding; say so exactly
    t_end, hit = t_max, None
    end_point, apex_point = points[n - 1 :].tolist()
    lo, hi = arena.min_m, arena.max_m
    if not (within(lo, hi, end_point) and within(lo, hi, apex_point)):
        t_end, end = _arena_exit_s(path, arena, n, t_max, t_apex), EndKind.ARENA
    found = _object_hit(path, objects, points[:n], t_end) if objects else None
    if found is not None:
        (t_end, hit), end = found, EndKind.OBJECT
    if t_end != t_max:
        times = _times(n, t_end, min(t_apex, t_end))
        points = path.positions(times)
        apex_point = points[n].tolist()
    return sampled_trajectory(model, start_m, v0_mps, points[:n], times[:n], end, float(t_end),
                              tuple(apex_point), hit)  # type: ignore[arg-type]


def sampled_trajectory(
    model: str, start_m: Vec3, v0_mps: Vec3, points_m: np.ndarray, times_s: np.ndarray, end: EndKind,
    flight_time_s: float, apex_m: Vec3, hit: str | None,
) -> Trajectory:
    """The :class:`Trajectory` of samples ``points_m`` (n, 3) at ``times_s`` (n,), kept as arrays."""
    points = Samples(points_m)
    end_m: Vec3 = tuple(points_m[-1].tolist())  # type: ignore[assignment]
    return Trajectory(model, start_m, v0_mps, Samples(times_s), points, end,  # type: ignore[arg-type]
                      end_m, flight_time_s, apex_m, hit)  # positional: measurably faster on the hot path
