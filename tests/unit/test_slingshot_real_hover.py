"""Aim only on a real pull: a real drone's hover (tests/unit/real_hover.py) through the core.

Pure core tests on explicit 100 Hz clocks: the synthetic drone hovers like a real Crazyflie
(coloured noise at the measured levels, a settle after every 0.5 m set-point move), a still
hand and the hanging holder are tracked like the demo's bodies; a pull is added on top.
"""

from __future__ import annotations

import math
import random
import statistics
from collections.abc import Callable

from slingdrone_server.core.geometry import Pose, Vec3, add, norm, scale, sub
from slingdrone_server.core.snapshot import Mode
from tests.unit.real_hover import RATE_HZ, RealHover, levels
from tests.unit.slingshot_driver import ZERO, Driver, config, leash_holder, pull_and_release

HAND_BELOW_M = (0.0, 0.0, -0.12)
# The model's set-point move is a step in D (the drone starts move_m from a set-point that
# moved): mocap of a real drone does not step then, so the jump gate (which would read it
# as a tracking flip) is out of these aim tests. Its own tests: test_safety_findings.py (F2).
NO_JUMP_GATE = config(safety={"jump_limit_m": 100.0, "jump_speed_mps": 100.0})


def noisy_driver(seed: int, pull: Callable[[float], Vec3] = lambda _t: ZERO, move_m: float = 0.5) -> Driver:
    """Hovering, then from now on D = real hover noise + ``pull(t − now)``."""
    d = Driver(NO_JUMP_GATE).take_off()
    t0 = d.t_s
    hover = RealHover(random.Random(seed), move_m=move_m)
    samples: list[Vec3] = []

    def displacement(t_s: float) -> Vec3:
        k = round((t_s - t0) * RATE_HZ)
        while len(samples) <= k:
            samples.append(hover.next())
        return add(samples[k], pull(t_s - t0)) if k >= 0 else ZERO

    d.pull = displacement
    return d


def still_hand_below(d: Driver) -> None:
    """A hand held still 12 cm below p_des, the holder hanging from the drone on its leash."""
    hand = Pose(add(d.core.p_des, HAND_BELOW_M))
    rest_m = d.cfg.slingshot.leash_rest_length_m
    d.bodies = lambda _t, drone_m: {"hand": hand, "holder": Pose(sub(drone_m, (0.0, 0.0, rest_m)))}


def aims(d: Driver) -> list[str]:
    return [tr.reason for tr in d.log if tr.to_mode is Mode.SLINGSHOT]


def test_the_synthetic_hover_matches_the_hardware_figures() -> None:
    hover = RealHover(random.Random(7), move_m=0.0)
    got = levels([hover.next() for _ in range(10 * 60 * RATE_HZ)])
    assert all(0.005 <= sd <= 0.016 for sd in got.sd_m), got
    assert 0.01 <= got.offset_m <= 0.03, got
    assert 0.01 <= got.speed_typical_mps <= 0.03, got
    assert 0.04 <= got.speed_peak_mps <= 0.09, got


def test_ten_minutes_of_real_hover_with_a_still_hand_below_never_aim() -> None:
    d = noisy_driver(seed=11)
    still_hand_below(d)
    t0 = d.t_s
    d.run(t0 + 600.0)
    assert aims(d) == [] and d.mode is Mode.HOVER
    gates = [s.aim_gate for s in d.snapshots if s.t_s > t0 + 5.0]
    assert statistics.median(g.deadband_m for g in gates) > 2 * d.cfg.slingshot.deadband_m
    assert max(norm(g.offset_m) for g in gates) > 0.01  # the rest offset is measured
    assert sum(bool(g.hand_near) for g in gates) > 0.5 * len(gates)  # the hand was at the leash
    assert all(g.leash_slack for g in gates)
    far = [s for s in d.snapshots if s.t_s > t0 + 5.0 and s.displacement_norm_m > 0.03]
    assert len(far) > 0.1 * len(gates)  # the fixed 20 mm deadband would have aimed, often


def test_the_deadband_alone_holds_when_no_hand_is_tracked() -> None:
    d = noisy_driver(seed=12)
    d.run(d.t_s + 300.0)
    assert aims(d) == []


PULL_D: Vec3 = (0.09, 0.0, -0.03)


def test_a_real_pull_on_a_noisy_drone_still_aims_and_releases() -> None:
    """Pulled out over 1 s from t = 10 s, held 3 s, let go: the paper's gains bring it back."""
    pull = pull_and_release(PULL_D, 10.0, out_s=1.0, hold_s=3.0, omega_radps=3.4, zeta=0.86)
    d = noisy_driver(seed=13, pull=pull, move_m=0.0)
    t0 = d.t_s
    d.bodies = leash_holder(d.cfg, held=lambda t: t < t0 + 14.0)
    d.run(t0 + 13.9)
    assert d.mode is Mode.SLINGSHOT, d.log[-1].reason
    assert len(aims(d)) == 1 and "jitter" in aims(d)[0]
    gate = d.snapshots[-1].aim_gate
    assert gate.deadband_m > d.cfg.slingshot.deadband_m and gate.hand_near and not gate.leash_slack
    assert d.snapshots[-1].trajectory is not None
    d.run_until_mode(Mode.PROJECTILE, 2.0)
    assert d.log[-2].reason.startswith("release: leash slack")


def drift(d_m: Vec3) -> Callable[[float], Vec3]:
    """A slow drift out to ``d_m`` over 3 s from t = 6 s, staying there (no one pulling)."""
    return lambda t: scale(d_m, 0.5 - 0.5 * math.cos(math.pi * min(max(t - 6.0, 0.0) / 3.0, 1.0)))


def test_a_drone_drifting_with_no_hand_near_never_aims() -> None:
    away = noisy_driver(seed=14, pull=drift(PULL_D), move_m=0.0)
    t0 = away.t_s
    away.bodies = leash_holder(away.cfg, held=lambda _t: False)  # hand 0.5 m off, holder hanging
    away.run(t0 + 15.0)
    assert aims(away) == []
    held = noisy_driver(seed=14, pull=drift(PULL_D), move_m=0.0)
    held.bodies = leash_holder(held.cfg, held=lambda _t: True)  # the same drift, hand on the leash
    held.run(held.t_s + 15.0)
    assert len(aims(held)) == 1


def test_a_slow_pull_on_a_calm_drone_aims_long_after_the_window_filled() -> None:
    """The demo's leash drags the drone out over ~3 s (slower than δv): once those held samples
    fill the window they would be the rest offset itself, unless the offset is plausible for
    a drone this still (0.3 mm noise: a 32 mm offset is not its own)."""
    rng = random.Random(15)
    ramp_s, pull_m = 3.0, (0.032, 0.0, 0.0)
    d = Driver().take_off()
    t0 = d.t_s
    d.pull = lambda t: add(scale(pull_m, min(max(t - t0 - 6.0, 0.0) / ramp_s, 1.0)),
                           tuple(rng.gauss(0.0, 0.0003) for _ in range(3)))  # type: ignore[arg-type]
    d.bodies = leash_holder(d.cfg, held=lambda _t: True)
    d.run(t0 + 6.0)
    assert d.snapshots[-1].aim_gate.jitter_m < 0.002 and aims(d) == []
    d.run(t0 + 6.0 + ramp_s + 6.0)  # held well past a full window of the held pull
    assert len(aims(d)) == 1 and d.mode is Mode.SLINGSHOT, d.log[-1].reason
