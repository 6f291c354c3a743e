"""Per-body state from raw mocap poses: latest pose, filtered velocity, rate and age.

Velocity is the least-squares slope of position over a short time window (default 50 ms,
about 5 samples at 100 Hz). Why a windowed fit rather than an alpha-beta filter:

- it uses each sample's real timestamp, so dropped frames and arrival jitter (the daemon
  stamps frames on arrival) only change the weights, never bias the estimate;
- its lag is fixed and easy to state (half the window, 25 ms) and it forgets old data
  completely after one window, so a release shows up in the speed within ~2 samples;
- it has no state to diverge or tune beyond one number, and is bit-for-bit deterministic.

Rejected samples are counted, never raised: non-finite poses, duplicates (same timestamp or
same frame number), out-of-order samples (older timestamp or older frame number) and, for a
body with a :class:`JumpGate` (the drone), jumps: a sample farther from the last accepted one
than the drone can have flown is held back unless that track persists for the gate's frame
count (then it is accepted, the velocity fit restarts, and ``relocated_m`` says by how much).
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass

from .geometry import Pose, Vec3

ZERO_VEC: Vec3 = (0.0, 0.0, 0.0)
# A frame number this far below the last one is a source restart, not a reordered datagram.
FRAME_RESTART_GAP = 10_000


@dataclass(slots=True)
class TrackerStats:
    """What happened to the samples fed to one tracker (mutable counters)."""

    accepted: int = 0
    nonfinite: int = 0
    duplicate: int = 0
    out_of_order: int = 0
    jumped: int = 0  # held back by the jump gate (not fused)
    relocated: int = 0  # jumps that persisted and were then accepted

    @property
    def rejected(self) -> int:
        return self.nonfinite + self.duplicate + self.out_of_order + self.jumped


@dataclass(frozen=True, slots=True)
class JumpGate:
    """A step no drone can fly is a tracking flip or a swapped body, not motion (not fused),
    unless the new track persists for ``confirm_frames`` samples of the body.

    A step is too far when it is ``limit_m`` or more, or more than ``noise_m`` plus
    ``speed_mps`` times the time it had (at least ``frame_period_s``: two frames read at once
    after a stall still stand for one frame of motion). The defaults gate by distance alone."""

    limit_m: float
    confirm_frames: int
    speed_mps: float = math.inf
    noise_m: float = 0.0
    frame_period_s: float = 0.0

    def reach_m(self, t_s: float, frame: int | None, since_t_s: float, since_frame: int | None) -> float:
        """How far the drone can have moved between two samples: farther is a jump. The time
        between them is mocap's own, by frame numbers when both have one (arrival stamps
        stretch with any stall of the reader, and a stretched gap would let a swapped body in
        as motion), else by arrival."""
        if self.speed_mps == math.inf:
            return self.limit_m
        if self.frame_period_s > 0.0 and frame is not None and since_frame is not None and (
                0 < frame - since_frame < FRAME_RESTART_GAP):
            dt_s = (frame - since_frame) * self.frame_period_s
        else:
            dt_s = t_s - since_t_s
        return min(self.limit_m, self.noise_m + self.speed_mps * max(dt_s, self.frame_period_s))


def least_squares_velocity(times_s: Sequence[float], positions_m: Sequence[Vec3]) -> Vec3:
    """Slope of position against time, per axis (needs ≥ 2 distinct timestamps).

    Centred on the mean time (no cancellation at large t), and summed left to right in this
    order: the same bits as every earlier replay, so recordings keep replaying identically.
    """
    return _slope(list(zip(times_s, positions_m)))


def _slope(samples: Sequence[tuple[float, Vec3]]) -> Vec3:
    """:func:`least_squares_velocity` of (t_s, position_m) pairs, one loop per pass (no
    per-axis lists): the drone's fit runs on most ticks and aiming samples. Every sum is the
    same left-to-right sum, so the bits are those of the plain formula (tested)."""
    n = len(samples)
    t_sum = 0.0
    for t, _ in samples:
        t_sum += t
    t_mean = t_sum / n
    denom = sum_x = sum_y = sum_z = 0.0
    for t, (x, y, z) in samples:
        dt = t - t_mean
        denom += dt * dt
        sum_x += x
        sum_y += y
        sum_z += z
    if denom <= 0.0:
        return ZERO_VEC
    mean_x, mean_y, mean_z = sum_x / n, sum_y / n, sum_z / n
    sx = sy = sz = 0.0
    for t, (x, y, z) in samples:
        dt = t - t_mean
        sx += dt * (x - mean_x)
        sy += dt * (y - mean_y)
        sz += dt * (z - mean_z)
    return (sx / denom, sy / denom, sz / denom)


def _dist_sq(a: Vec3, b: Vec3) -> float:
    dx, dy, dz = a[0] - b[0], a[1] - b[1], a[2] - b[2]
    return dx * dx + dy * dy + dz * dz


class BodyTracker:
    """One rigid body's filtered state; feed it every mocap sample of that body.

    The velocity is fitted when first asked for after a sample, not on every sample: only the
    drone's is ever read, and the objects and the hand need just their latest pose.
    """

    def __init__(
        self, window_s: float = 0.05, max_gap_s: float = 0.25, rate_window_s: float = 1.0,
        jump_gate: JumpGate | None = None,
    ) -> None:
        self.window_s = window_s
        self.max_gap_s = max_gap_s  # a longer gap restarts the velocity estimate (and the gate)
        self.rate_window_s = rate_window_s
        self.jump_gate = jump_gate
        self.relocated_m = 0.0  # > 0 only right after a persisting jump was accepted
        # held back: (position, frames, jump, t_s, frame number)
        self._pending: tuple[Vec3, int, float, float, int | None] | None = None
        self.stats = TrackerStats()
        self._window: deque[tuple[float, Vec3]] = deque()  # (t_s, position_m), oldest first
        self._times: deque[float] = deque()  # strictly increasing: accepted samples only
        self._pose: Pose | None = None
        self._last_t_s = -math.inf
        self._last_frame: int | None = None
        self._velocity: tuple[Vec3, bool] | None = (ZERO_VEC, False)  # None: fit on demand

    def update(self, t_s: float, pose: Pose, frame_number: int | None = None) -> bool:
        """Take one sample; False (and counted) when it was rejected.

        Runs for every body of every frame (replay: ~600 a recorded second), so the checks
        are written out, the in-order case first. Finiteness: a sum of finite terms that is
        finite proves every term finite (one NaN or inf makes it NaN or inf); only a sum that
        is not (a bad value, or an overflow) is checked value by value.
        """
        p, q = pose.position_m, pose.orientation
        isfinite = math.isfinite
        if not isfinite(t_s + p[0] + p[1] + p[2] + q[0] + q[1] + q[2] + q[3]) and not (
            isfinite(t_s) and all(map(isfinite, p)) and all(map(isfinite, q))
        ):
            self.stats.nonfinite += 1
            return False
        last_t_s, last_frame = self._last_t_s, self._last_frame
        if not (
            (t_s > last_t_s and (frame_number is None or last_frame is None or frame_number > last_frame))
            or self._accept_order(t_s, frame_number)
        ):
            return False
        self.relocated_m = 0.0
        if self.jump_gate is not None and self._jumped(t_s, p, frame_number):
            return False
        window = self._window
        if t_s - last_t_s > self.max_gap_s:
            window.clear()
        self._last_t_s = t_s
        if frame_number is not None:
            self._last_frame = frame_number
        self._pose = pose
        window.append((t_s, p))
        times = self._times
        times.append(t_s)
        # Trim, keeping one sample older than the window: the 2-sample fallback after drops.
        start_s = t_s - self.window_s
        while len(window) > 2 and window[1][0] < start_s:
            window.popleft()
        rate_start_s = t_s - self.rate_window_s
        while times and times[0] < rate_start_s:
            times.popleft()
        self._velocity = None
        self.stats.accepted += 1
        return True

    def _jumped(self, t_s: float, p: Vec3, frame: int | None) -> bool:
        """True: hold this sample back as a jump. A sample that continues the held-back track
        (nearer to it than to the last fused pose, and within its reach) counts toward its
        persisting; a persisting jump is accepted (False) with the velocity window restarted,
        so the step is never read as a speed."""
        gate, last, pending = self.jump_gate, self._pose, self._pending
        if last is None or (pending is None and t_s - self._last_t_s > self.max_gap_s):
            return False  # first sight, or back after a gap: nothing to compare with
        from_last_sq = _dist_sq(p, last.position_m)
        frames, jump_m = 1, math.sqrt(from_last_sq)
        if pending is not None:
            from_pending_sq = _dist_sq(p, pending[0])
            reach_m = gate.reach_m(t_s, frame, pending[3], pending[4])
            if from_pending_sq < from_last_sq and from_pending_sq < reach_m * reach_m:
                frames, jump_m = pending[1] + 1, pending[2]
        reach_m = gate.reach_m(t_s, frame, self._last_t_s, self._last_frame)
        if frames == 1 and from_last_sq < reach_m * reach_m:
            self._pending = None  # a glitch of some frames, over
            return False
        if frames >= gate.confirm_frames:
            self._pending = None
            self._window.clear()
            self.relocated_m = jump_m
            self.stats.relocated += 1
            return False
        self._pending = (p, frames, jump_m, t_s, frame)
        self.stats.jumped += 1
        return True

    @property
    def pending_jump_m(self) -> float:
        """The jump being held back right now (0 when none)."""
        return self._pending[2] if self._pending is not None else 0.0

    def _accept_order(self, t_s: float, frame_number: int | None) -> bool:
        if t_s == self._last_t_s or (
            frame_number is not None and frame_number == self._last_frame
        ):
            self.stats.duplicate += 1
            return False
        older_frame = (
            frame_number is not None
            and self._last_frame is not None
            and 0 < self._last_frame - frame_number < FRAME_RESTART_GAP
        )
        if t_s < self._last_t_s or older_frame:
            self.stats.out_of_order += 1
            return False
        return True

    def _estimate(self) -> tuple[Vec3, bool]:
        start = self._last_t_s - self.window_s
        recent = [s for s in self._window if s[0] >= start]
        if len(recent) < 2:
            recent = list(self._window)[-2:]
        if len(recent) < 2:
            return ZERO_VEC, False
        return _slope(recent), True

    def _fitted(self) -> tuple[Vec3, bool]:
        if self._velocity is None:
            self._velocity = self._estimate()
        return self._velocity

    @property
    def pose(self) -> Pose | None:
        return self._pose

    @property
    def last_t_s(self) -> float:
        """Timestamp of the newest accepted sample (-inf before the first)."""
        return self._last_t_s

    @property
    def velocity_mps(self) -> Vec3:
        """Filtered velocity; (0, 0, 0) until two samples within ``max_gap_s`` arrived."""
        return self._fitted()[0]

    @property
    def velocity_valid(self) -> bool:
        return self._fitted()[1]

    def age_s(self, now_t_s: float) -> float:
        """How old the newest sample is at ``now_t_s`` (inf before the first, never < 0)."""
        return max(0.0, now_t_s - self._last_t_s)

    def rate_hz(self, now_t_s: float) -> float:
        """Samples per second over the last ``rate_window_s``; decays to 0 when they stop."""
        times = self._times
        first = bisect_right(times, now_t_s - self.rate_window_s)  # the first t > lo
        count = bisect_right(times, now_t_s) - first  # those with t <= now_t_s
        if count < 2:
            return 0.0
        span_s = now_t_s - times[first]
        return (count - 1) / span_s if span_s > 0.0 else 0.0


class Fusion:
    """Trackers by body name, created on first sight (insertion order is deterministic).

    ``gates`` names the bodies whose jumps are gated (the drone: its pose is what the rules act
    on); other bodies take every finite, in-order sample.
    """

    def __init__(
        self, window_s: float = 0.05, max_gap_s: float = 0.25,
        gates: dict[str, JumpGate] | None = None,
    ) -> None:
        self.window_s = window_s
        self.max_gap_s = max_gap_s
        self.gates = dict(gates or {})
        self._trackers: dict[str, BodyTracker] = {}

    def update(self, t_s: float, name: str, pose: Pose, frame_number: int | None = None) -> bool:
        return self.tracker(name).update(t_s, pose, frame_number)

    def tracker(self, name: str) -> BodyTracker:
        """The body's tracker, created on first sight (the core feeds each frame through it)."""
        tracker = self._trackers.get(name)
        if tracker is None:
            tracker = self._trackers[name] = BodyTracker(
                self.window_s, self.max_gap_s, jump_gate=self.gates.get(name))
        return tracker

    def get(self, name: str) -> BodyTracker | None:
        return self._trackers.get(name)

    def pose(self, name: str) -> Pose | None:
        tracker = self._trackers.get(name)
        return tracker.pose if tracker is not None else None

    def names(self) -> list[str]:
        return list(self._trackers)

    def trackers(self) -> list[tuple[str, BodyTracker]]:
        """(name, tracker) in first-sight order."""
        return list(self._trackers.items())

    def rejected(self) -> int:
        """Samples dropped over all bodies (for health counters)."""
        return sum(t.stats.rejected for t in self._trackers.values())
