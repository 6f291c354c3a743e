"""The leash: a pull-only spring that never lifts the drone."""

from __future__ import annotations

import math

import pytest

from slingdrone_server.core.geometry import norm
from slingdrone_server.sim.leash import leash_force_n

REST_M = 0.10
K_NPM = 8.0
DRONE = (0.0, 0.0, 1.0)


@pytest.mark.parametrize("holder", [(0.0, 0.0, 0.95), (0.0, 0.0, 0.9), (0.07, 0.0, 0.93), DRONE])
def test_slack_when_not_longer_than_rest(holder: tuple[float, float, float]) -> None:
    assert leash_force_n(DRONE, holder, REST_M, K_NPM) == (0.0, 0.0, 0.0)


def test_force_is_k_times_stretch_toward_the_holder() -> None:
    holder = (0.09, -0.05, 0.92)  # below and to the side, 0.1175 m away
    length_m = math.dist(DRONE, holder)
    force = leash_force_n(DRONE, holder, REST_M, K_NPM)
    assert norm(force) == pytest.approx(K_NPM * (length_m - REST_M), rel=1e-12)
    direction = tuple((h - d) / length_m for h, d in zip(holder, DRONE))
    assert all(f / norm(force) == pytest.approx(u, abs=1e-12) for f, u in zip(force, direction))


def test_straight_down_pull() -> None:
    force = leash_force_n(DRONE, (0.0, 0.0, 0.85), REST_M, K_NPM)
    assert force == pytest.approx((0.0, 0.0, -K_NPM * 0.05))


def test_never_pulls_up() -> None:
    above = leash_force_n(DRONE, (0.0, 0.0, 1.3), REST_M, K_NPM)
    assert above == (0.0, 0.0, 0.0)
    diagonal = leash_force_n(DRONE, (0.2, 0.0, 1.2), REST_M, K_NPM)
    stretch_m = math.dist(DRONE, (0.2, 0.0, 1.2)) - REST_M
    assert diagonal[2] == 0.0
    assert diagonal[0] == pytest.approx(K_NPM * stretch_m * 0.2 / math.dist(DRONE, (0.2, 0.0, 1.2)))
    assert diagonal[1] == 0.0
