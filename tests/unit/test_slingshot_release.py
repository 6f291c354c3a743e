"""Release detection: fires on a let-go, not on tremor, slow re-aiming, bumps or glitches."""

from __future__ import annotations

import math
from collections.abc import Callable

import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.fusion import BodyTracker
from slingdrone_server.core.geometry import Pose, norm, sub
from slingdrone_server.core.release import AimSample, ReleaseDetector
from slingdrone_server.core.snapshot import Mode
from tests.unit.slingshot_driver import Driver, pull_and_release, ramp

DV = 0.3  # default release_speed_mps
EXIT_M = 0.015  # deadband − hysteresis


def spring(a_m: float, t0_s: float, omega: float = 25.0, zeta: float = 0.35) -> Callable[[float], float]:
    wd = omega * math.sqrt(1 - zeta * zeta)
    return lambda t: a_m * math.exp(-zeta * omega * (t - t0_s)) * math.cos(wd * (t - t0_s))


def run_profile(
    norm_of_t: Callable[[float], float], end_s: float, aim_start_s: float = 0.0,
    samples: int = 2, min_aim_s: float = 0.3,
) -> tuple[ReleaseDetector, float]:
    """Feed |D|(t) along +x through a real BodyTracker at 100 Hz; returns (detector, max speed in)."""
    tracker = BodyTracker()
    det = ReleaseDetector(DV, samples, min_aim_s, EXIT_M)
    det.start(aim_start_s)
    fastest = 0.0
    for k in range(int(end_s * 100) + 1):
        t = k / 100
        x = norm_of_t(t)
        tracker.update(t, Pose((x, 0.0, 1.0)))
        approach = -tracker.velocity_mps[0] if x > 0 else 0.0
        fastest = max(fastest, approach)
        det.feed(AimSample(t, (x, 0.0, 0.0), abs(x), approach, (x, 0.0, 1.0)))
    return det, fastest


def hold_then_release(a_m: float, let_go_s: float) -> Callable[[float], float]:
    back = spring(a_m, let_go_s)
    return lambda t: a_m if t < let_go_s else back(t)


def test_release_fires_with_speed_reason_and_onset() -> None:
    det, _ = run_profile(hold_then_release(0.10, 1.0), 1.3)
    rel = det.fired
    assert rel is not None
    assert 1.0 < rel.t_s < 1.1
    assert rel.approach_mps > DV and rel.fast_samples >= 2
    assert rel.onset.norm_m == pytest.approx(0.10, abs=0.01)
    assert rel.onset.t_s <= 1.03  # the last slow sample, within the filter lag of the let-go
    assert rel.reason(DV).startswith(f"release: v={rel.approach_mps:.2f} m/s > δv=0.30")


@pytest.mark.parametrize(
    ("center_m", "amplitude_m", "freq_hz"),
    [(0.06, 0.008, 10.0), (0.04, 0.006, 12.0), (0.12, 0.015, 6.0), (0.10, 0.02, 8.0)],
)
def test_tremor_does_not_fire_even_when_faster_than_dv(
    center_m: float, amplitude_m: float, freq_hz: float
) -> None:
    tremor = lambda t: center_m + amplitude_m * math.sin(2 * math.pi * freq_hz * t)  # noqa: E731
    det, fastest = run_profile(tremor, 4.0)
    assert fastest > DV  # the speed rule alone would have fired
    assert det.fired is None


def test_slow_inward_re_aim_does_not_fire() -> None:
    det, fastest = run_profile(lambda t: ramp((0.12, 0, 0), (0.02, 0, 0), 0.5, 1.0, t)[0], 2.0)
    assert fastest == pytest.approx(0.1, abs=0.01)
    assert det.fired is None


def test_a_bump_is_not_an_aim() -> None:
    profile = hold_then_release(0.10, 1.0)
    assert run_profile(profile, 1.3, aim_start_s=0.8)[0].fired is None  # held 0.2 s < 0.3 s
    assert run_profile(profile, 1.3, aim_start_s=0.6)[0].fired is not None


def test_one_glitched_sample_does_not_fire() -> None:
    det, _ = run_profile(lambda t: 0.04 if abs(t - 1.0) < 1e-9 else 0.10, 2.0, samples=2)
    assert det.fired is None


def test_release_samples_is_respected() -> None:
    # A gentle let-go reaches δv for only a few samples: 2 suffice, 20 do not.
    profile = lambda t: 0.05 if t < 1.0 else spring(0.05, 1.0, omega=14.0, zeta=0.6)(t)  # noqa: E731
    assert run_profile(profile, 1.5, samples=2)[0].fired is not None
    assert run_profile(profile, 1.5, samples=20)[0].fired is None


def test_release_latches_and_tracks_the_smallest_pull_after_it() -> None:
    det, _ = run_profile(hold_then_release(0.10, 1.0), 1.5)
    first = det.fired
    assert det.min_norm_since_release_m < 0.005  # the spring went through p_des
    det.feed(AimSample(2.0, (0.2, 0, 0), 0.2, 5.0, (0.2, 0, 1)))
    assert det.fired is first
    det.start(3.0)
    assert det.fired is None and det.min_norm_since_release_m == math.inf


# ----- through the core -----


D_PULL = (0.06, 0.02, -0.03)


def aiming_driver() -> Driver:
    d = Driver().take_off()
    return d


def test_core_release_freezes_the_trajectory_shown_at_the_onset() -> None:
    d = aiming_driver()
    t0 = d.t_s
    d.pull = pull_and_release(D_PULL, t0, out_s=0.4, hold_s=0.6)
    d.run_until_mode(Mode.RELEASED, 3.0)
    released = d.snapshots[-1]
    held = [s for s in d.snapshots if s.mode is Mode.SLINGSHOT and t0 + 0.5 < s.t_s < t0 + 1.0]
    assert held and all(s.trajectory == held[0].trajectory for s in held)
    assert released.trajectory_frozen
    assert released.trajectory == held[0].trajectory  # the one shown while the pull was held
    assert released.trajectory.v0_mps == pytest.approx(tuple(-95.0 * v for v in D_PULL))
    last_live = d.snapshots[-2]
    assert last_live.mode is Mode.SLINGSHOT
    rel = d.log[-1]
    assert rel.from_mode is Mode.SLINGSHOT and rel.reason.startswith("release: v=")
    assert float(rel.reason.split("v=")[1].split(" ")[0]) > 0.3
    assert released.displacement_norm_m < norm(D_PULL)  # detected while springing back


def test_core_tremor_keeps_aiming() -> None:
    d = aiming_driver()
    t0 = d.t_s
    base = pull_and_release(D_PULL, t0, out_s=0.4, hold_s=10.0)
    unit = tuple(v / norm(D_PULL) for v in D_PULL)
    d.pull = lambda t: tuple(b + 0.01 * math.sin(2 * math.pi * 10 * t) * u
                             for b, u in zip(base(t), unit))
    d.run(t0 + 4.0)
    assert d.mode is Mode.SLINGSHOT
    assert Mode.RELEASED not in d.modes()
    tracker = BodyTracker()  # the same samples through a tracker: tremor is faster than δv
    fastest = 0.0
    p_des = d.core.p_des
    for t, p in d.drone_samples:
        tracker.update(t, Pose(p))
        dd = sub(p, p_des)
        if norm(dd) < 0.02:
            continue
        fastest = max(fastest, -sum(a * b for a, b in zip(tracker.velocity_mps, dd)) / norm(dd))
    assert fastest > 0.3


def test_core_slow_re_aim_then_slow_return_never_releases() -> None:
    """Inward moves at half of δv (however far) are re-aiming, not a release."""
    d = aiming_driver()
    t0 = d.t_s
    slow_mps = 0.5 * SlingDroneConfig().slingshot.release_speed_mps
    far, near = (0.12, 0.0, -0.02), (0.04, 0.0, -0.01)
    in_s, back_s = norm(sub(far, near)) / slow_mps, norm(near) / slow_mps
    d.pull = lambda t: (ramp((0, 0, 0), far, t0, 0.5, t) if t < t0 + 1.0
                        else ramp(far, near, t0 + 1.0, in_s, t) if t < t0 + 1.5 + in_s
                        else ramp(near, (0, 0, 0), t0 + 1.5 + in_s, back_s, t))
    d.run(t0 + 2.5 + in_s + back_s)
    assert d.modes()[-2:] == [Mode.SLINGSHOT, Mode.HOVER]
    assert d.log[-1].reason.startswith("pull ended: |D|=")
    assert Mode.RELEASED not in d.modes()
