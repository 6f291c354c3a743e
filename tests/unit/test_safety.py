"""Pure safety checks: tilt, geofence, staleness, battery."""

from __future__ import annotations

import math

import pytest

from slingdrone_server.config import ArenaConfig
from slingdrone_server.core.geometry import Box, quat_from_euler_xyz
from slingdrone_server.core.safety import (
    arena_box,
    battery_low,
    clip_to_geofence,
    geofence,
    is_stale,
    tilt_exceeded,
)


@pytest.mark.parametrize(
    ("euler", "exceeded"),
    [
        ((0.0, 0.0, 0.0), False),
        ((0.0, 0.0, 3.0), False),  # yaw is not tilt
        ((0.99, 0.0, 1.0), False),
        ((1.01, 0.0, 0.0), True),
        ((0.0, -1.01, 0.0), True),
        ((0.75, 0.75, 0.0), True),  # neither alone exceeds 1 rad; together the tilt does
        ((math.pi, 0.0, 0.0), True),  # upside down
    ],
)
def test_tilt_one_sample_is_enough(euler: tuple[float, float, float], exceeded: bool) -> None:
    check = tilt_exceeded(quat_from_euler_xyz(*euler), 1.0)
    assert bool(check) is exceeded
    if exceeded:
        assert "rad > limit 1.00 rad" in check.reason


def test_tilt_accepts_unnormalised_and_ignores_bad_quaternions() -> None:
    q = quat_from_euler_xyz(1.2, 0.0, 0.0)
    assert tilt_exceeded(tuple(2.0 * v for v in q), 1.0)
    assert not tilt_exceeded((math.nan, 0.0, 0.0, 1.0), 1.0)
    assert not tilt_exceeded((0.0, 0.0, 0.0, 0.0), 1.0)


def test_geofence_shrinks_walls_and_ceiling_floor_is_separate() -> None:
    fence = geofence(ArenaConfig(geofence_margin_m=0.2, geofence_floor_m=0.08))
    assert fence.min_m == pytest.approx((-2.3, -2.3, 0.08))
    assert fence.max_m == pytest.approx((2.3, 2.3, 4.8))
    assert arena_box(ArenaConfig()).min_m == (-2.5, -2.5, 0.0)


def test_geofence_collapses_an_axis_the_margin_would_invert() -> None:
    fence = geofence(ArenaConfig(min_m=(0.0, 0.0, 0.0), max_m=(0.3, 5.0, 5.0), geofence_margin_m=0.2))
    assert fence.min_m[0] == fence.max_m[0] == pytest.approx(0.15)


def test_clip_to_geofence_says_what_moved() -> None:
    fence = Box("g", (-1.0, -1.0, 0.1), (1.0, 1.0, 2.0))
    inside = clip_to_geofence((0.5, 0.0, 1.0), fence)
    assert inside.position_m == (0.5, 0.0, 1.0) and not inside.clipped
    out = clip_to_geofence((3.0, 0.0, 0.0), fence)
    assert out.position_m == (1.0, 0.0, 0.1) and out.clipped
    assert "x 3.000→1.000" in out.reason and "z 0.000→0.100" in out.reason and "y" not in out.reason


def test_staleness() -> None:
    assert is_stale(None, 1.0, 0.25, "mocap").reason == "mocap: never received"
    assert is_stale(-math.inf, 1.0, 0.25)
    assert not is_stale(0.8, 1.0, 0.25)
    assert not is_stale(0.75, 1.0, 0.25)  # exactly at the limit is still fresh
    check = is_stale(0.7, 1.0, 0.25, "telemetry")
    assert check and check.reason == "telemetry stale: 0.30 s old > 0.25 s"


def test_battery() -> None:
    assert not battery_low(math.nan, 3.1)  # unknown is not low
    assert not battery_low(3.7, 3.1)
    assert not battery_low(3.1, 3.1)
    low = battery_low(3.0, 3.1)
    assert low and low.reason == "battery low: 3.00 V < 3.10 V"
