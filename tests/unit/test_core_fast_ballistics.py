"""The end search's fast parts against the plain ones: the same bits, not just close."""

from __future__ import annotations

import dataclasses
import random

import numpy as np

from slingdrone_server.config import BallisticsConfig
from slingdrone_server.core.ballistics.closed_form import quadratic_flight
from slingdrone_server.core.ballistics.ode import drag_per_m
from slingdrone_server.core.ballistics.path import finish, point_barrier, volume_barrier
from slingdrone_server.core.ballistics.throw import _quadratic_path, v0_from_displacement
from slingdrone_server.core.geometry import Box, Sphere


def test_position_at_has_the_bits_of_a_one_element_positions() -> None:
    rng = random.Random(3)
    for _ in range(1000):
        start = (rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(0, 3))
        w0 = rng.choice([rng.uniform(-8, 8), 0.0, rng.uniform(0, 9)])
        v0 = (rng.uniform(-8, 8), rng.choice([rng.uniform(-8, 8), 0.0]), w0)
        flight = quadratic_flight(start, v0, rng.choice([2.46e-4, 0.05, 0.3, 1e-9]),
                                  rng.choice([9.81, 9.81, 0.0]))
        for t in (rng.uniform(0, 3), flight.t_up_s, rng.uniform(0, 0.01), 0.0):
            assert flight.position_at(t) == tuple(flight.positions(np.array([t]))[0].tolist())


def test_sphere_barrier_is_numpys_norm() -> None:
    rng = np.random.default_rng(1)
    points = rng.normal(size=(500, 3)) * rng.choice([1e-3, 1.0, 1e3], size=(500, 1))
    sphere = Sphere("s", (0.1, -0.2, 0.3), 0.05)
    expected = np.linalg.norm(points - np.array(sphere.center_m), axis=-1) - 0.05
    assert np.array_equal(volume_barrier(sphere)(points), expected)


def test_point_barrier_has_the_bits_of_a_one_row_volume_barrier() -> None:
    rng = random.Random(5)
    for _ in range(20000):
        center = (rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 3))
        p = (rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 3))
        size = tuple(rng.choice([rng.uniform(0, 0.5), 0.0, 1e-6]) for _ in range(3))
        for obj in (Sphere("s", center, size[0]), Box("b", tuple(c - s for c, s in zip(center, size)),
                                                          tuple(c + 2 * s for c, s in zip(center, size)))):
            assert point_barrier(obj)(p) == float(volume_barrier(obj)(np.array([p]))[0]), obj


def test_end_search_with_and_without_the_scalar_path_agree() -> None:
    """``finish`` on a Path with ``position_at`` (the root finder's shortcut) and without it."""
    rng = random.Random(17)
    cfg = BallisticsConfig()
    arena = Box("arena", (-2.5, -2.5, 0.0), (2.5, 2.5, 3.0))
    hits = crates = 0
    for _ in range(150):
        start = (rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(0.6, 1.5))
        v0 = v0_from_displacement((rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1),
                                   rng.uniform(-0.1, 0.05)), 95.0)
        fast_path = _quadratic_path(start, v0, cfg)
        t_land = rng.uniform(0.3, 1.0) * min(fast_path.floor_time_s, 2.0)
        on_path = fast_path.positions(np.array([t_land]))[0]  # an object where it flies past
        crate_at = fast_path.positions(np.array([rng.uniform(0.2, 1.0) * t_land]))[0]
        half = rng.uniform(0.03, 0.2)
        crate = Box("crate", tuple(crate_at - half + rng.gauss(0, 0.03)), tuple(crate_at + half))
        objects = (Sphere("target", tuple(on_path + np.array([rng.gauss(0, 0.05) for _ in range(3)])),
                          rng.uniform(0.05, 0.3)),) + (crate,) * (rng.random() < 0.5) + tuple(
            Sphere(f"o{i}", (rng.uniform(-2.4, 2.4), rng.uniform(-2.4, 2.4), rng.uniform(0.0, 1.0)),
                   rng.uniform(0.05, 0.4)) for i in range(rng.randint(0, 3)))
        assert fast_path.position_at is not None
        plain_path = dataclasses.replace(fast_path, position_at=None)
        fast = finish("quadratic", start, v0, fast_path, cfg, arena, objects)
        plain = finish("quadratic", start, v0, plain_path, cfg, arena, objects)
        assert fast == plain
        assert (fast.end, fast.end_m, fast.flight_time_s, fast.hit_object) == (
            plain.end, plain.end_m, plain.flight_time_s, plain.hit_object)
        hits += fast.hit_object is not None
        crates += fast.hit_object == "crate"
    assert hits > 40 and crates > 10 and drag_per_m(cfg) > 0.0  # the root finder ran on both kinds
