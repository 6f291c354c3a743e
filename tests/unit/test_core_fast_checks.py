"""The core's per-sample and per-tick checks against the plain rules they shortcut."""

from __future__ import annotations

import math
import random

import numpy as np

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.geometry import Pose, tilt_rad
from slingdrone_server.core.safety import tilt_exceeded
from slingdrone_server.core.slingshot.inputs import (
    mismatch_check,
    mismatch_m,
    stale_inputs,
    telemetry_ok,
    well_formed,
)
from slingdrone_server.core.slingshot.state import CoreState
from slingdrone_server.core.vehicle import Telemetry


def plain_tilted(q: tuple[float, float, float, float], limit_rad: float) -> bool | None:
    """The tilt rule written out: None for an unknown (non-finite or zero) quaternion."""
    if not all(map(math.isfinite, q)):
        return None
    x, y, z, w = q  # summed left to right, as the core does (3.12's sum() is compensated)
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if n < 1e-9:
        return None
    return tilt_rad(tuple(v / n for v in q)) > limit_rad  # type: ignore[arg-type]


def test_tilt_shortcut_agrees_with_the_exact_angle() -> None:
    rng = random.Random(5)
    limits = [0.0, 1e-9, 1e-4, 0.3, 0.7853981633974483, 1.0, 3.0, math.pi, 4.0, -0.1, math.nan]
    for _ in range(6000):
        limit = rng.choice(limits)
        if rng.random() < 0.5 and math.isfinite(limit) and 0.0 <= limit <= math.pi:
            # right at the limit: a tilt about a random horizontal axis of limit ± a few ulps
            angle = limit + rng.choice([-1, 1]) * rng.randint(0, 4) * 1e-16
            axis = rng.uniform(0.0, 2 * math.pi)
            s = math.sin(angle / 2)
            q = (s * math.cos(axis), s * math.sin(axis), 0.0, math.cos(angle / 2))
        else:
            q = tuple(rng.gauss(0, 1) * rng.choice([1.0, 1e-6, 1e-12]) for _ in range(4))
        q = tuple(v * rng.choice([1.0, 3.0, 0.01]) for v in q)
        check = tilt_exceeded(q, limit)  # type: ignore[arg-type]
        expected = plain_tilted(q, limit)  # type: ignore[arg-type]
        assert bool(check) == bool(expected), (q, limit)
        if expected is None:
            assert check.reason in ("orientation not finite", "orientation is a zero quaternion")


def plain_real(v: object) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def plain_well_formed(pose: object) -> bool:
    if not isinstance(pose, Pose):
        return False
    p, q = pose.position_m, pose.orientation
    return (isinstance(p, tuple) and len(p) == 3 and isinstance(q, tuple) and len(q) == 4
            and all(map(plain_real, p + q)))


class Vec(tuple):  # a tuple subclass: not the exact type the shortcut takes
    pass


def test_shape_checks_agree_with_isinstance_rules() -> None:
    rng = random.Random(9)
    values = [0.5, -1.0, math.nan, 2, True, np.float64(0.25), "1", None, np.int64(3)]
    for _ in range(3000):
        p = tuple(rng.choice(values) for _ in range(rng.choice([3, 3, 3, 2, 4])))
        q = tuple(rng.choice(values) for _ in range(rng.choice([4, 4, 4, 3])))
        if rng.random() < 0.5:
            p, q = tuple(float(rng.random()) for _ in p), tuple(float(rng.random()) for _ in q)
        shape = rng.choice([tuple, tuple, Vec, list])
        pose = Pose(shape(p), shape(q))  # type: ignore[arg-type]
        assert well_formed(pose) == plain_well_formed(pose), pose
        tel = Telemetry(rng.choice([1.0, 2, math.inf, True]), shape(p), (0.0, 0.0, 0.0), shape(q),
                        rng.choice([3.9, math.nan, 4, False]))  # type: ignore[arg-type]
        expected = (plain_real(tel.t_s) and math.isfinite(tel.t_s) and tel.t_s > 0.0
                    and plain_well_formed(Pose(tel.position_m, tel.orientation))
                    and plain_real(tel.battery_v))
        assert telemetry_ok(tel, 0.0) == expected, tel
    assert not well_formed((0.0, 0.0, 0.0))


def test_stale_inputs_and_mismatch_agree_with_the_rules_written_out() -> None:
    """``stale_inputs`` names exactly the inputs older than their limits, each with its
    sentence and age; ``mismatch_m`` is mismatch_check's verdict without the sentence."""
    rng = random.Random(13)
    config = SlingDroneConfig()
    drone = config.mocap.drone_body
    for _ in range(300):
        st = CoreState.initial(config)
        t_s = 10.0
        for _ in range(rng.randint(0, 6)):
            t_s += rng.choice([0.01, 0.2, 0.3])
            st.fusion.update(t_s, drone, Pose((rng.gauss(0, 0.05), 0.0, 1.0 + rng.gauss(0, 0.1))))
        if rng.random() < 0.7:
            tel_t = t_s + rng.uniform(-0.8, 0.1)
            st.telemetry = Telemetry(tel_t, (rng.gauss(0, 0.3), 0.0, 1.0))
            st.telemetry_t_s = st.telemetry_first_t_s = st.telemetry_in_t_s = tel_t
            if rng.random() < 0.2:
                st.telemetry_in_t_s = tel_t + 0.1  # newer samples that were not finite
        st.clock_stuck_s = rng.choice([0.0, 0.0, 0.1, 0.3])
        for now in (t_s, t_s + rng.uniform(0.0, 0.6)):
            safety, tracker = config.safety, st.drone_tracker()
            since_s = st.telemetry_since_s()
            expected = [name for name, old in (
                ("mocap", tracker is None or now - tracker.last_t_s > safety.mocap_stale_s),
                ("telemetry", math.isfinite(since_s) and now - since_s > safety.telemetry_stale_s),
                ("clock", st.clock_stuck_s > safety.mocap_stale_s)) if old]
            stale = stale_inputs(st, now)
            assert [s.source for s in stale] == expected
            for s in stale:
                assert s.check and s.check.reason.startswith(s.source) and s.age_s > s.limit_s
            check, measured = mismatch_check(st, now), mismatch_m(st, now)
            assert (check is None) == (measured is None)
            if check is not None and measured is not None:
                assert check.measured == measured[0]
                assert bool(check) == (measured[0] > measured[1])
