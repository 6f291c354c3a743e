"""Release detection: telling "the person let go" from tremor and from slow re-aiming.

Fed one :class:`AimSample` per drone mocap sample while aiming. A release fires when all hold:

1. the aim was held ≥ ``min_aim_s`` before the onset (a bump is not an aim);
2. the drone's filtered speed toward p_des (−d|D|/dt) exceeded δv for ``release_samples``
   consecutive samples (slow inward re-aiming never gets there);
3. during the current inward *stroke* |D| fell by at least ``RELEASE_DROP_FRACTION`` of the
   room between the onset |D| and the aim-exit threshold (δd − h).

A stroke is a run of samples faster than ``STROKE_SPEED_FRACTION``·δv toward p_des; its
*onset* is the last sample before the run, i.e. where the drone was let go. Tremor reverses
every half cycle, so each stroke ends after a swing of twice its amplitude: even a fast tremor
(filtered speed above δv) cannot reach rule 3 unless its swing is ~40 % of the pull.
A release from a critically damped return reaches 40 % of the drop while still at ~94 % of
its peak speed, so rule 3 costs little latency (and the flown trajectory is the onset's
anyway, not the one at detection).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .geometry import Vec3

RELEASE_DROP_FRACTION = 0.4
STROKE_SPEED_FRACTION = 0.5


@dataclass(frozen=True, slots=True)
class AimSample:
    """One drone mocap sample seen as an aim: D = p − p_des and the speed toward p_des."""

    t_s: float
    displacement_m: Vec3
    norm_m: float
    approach_mps: float
    position_m: Vec3


@dataclass(frozen=True, slots=True)
class Release:
    t_s: float
    approach_mps: float
    onset: AimSample
    norm_m: float  # |D| when the release was detected
    fast_samples: int

    def reason(self, release_speed_mps: float) -> str:
        return (
            f"release: v={self.approach_mps:.2f} m/s > δv={release_speed_mps:.2f}"
            f" for {self.fast_samples} samples, |D| {self.onset.norm_m:.3f}→{self.norm_m:.3f} m"
        )


class ReleaseDetector:
    """Per-aim state of the release rules above; ``start`` at every SLINGSHOT entry."""

    def __init__(
        self, release_speed_mps: float, release_samples: int, min_aim_s: float, exit_norm_m: float
    ) -> None:
        self.release_speed_mps = release_speed_mps
        self.release_samples = release_samples
        self.min_aim_s = min_aim_s
        self.exit_norm_m = exit_norm_m  # |D| at which aiming ends without a release
        self._aim_start_s = 0.0
        self._onset: AimSample | None = None
        self._fast = 0
        self._fired: Release | None = None
        self._min_norm_m = math.inf

    def start(self, t_s: float) -> None:
        self._aim_start_s = t_s
        self._onset = None
        self._fast = 0
        self._fired = None
        self._min_norm_m = math.inf

    @property
    def fired(self) -> Release | None:
        """The release, latched until the next ``start``."""
        return self._fired

    @property
    def onset(self) -> AimSample | None:
        return self._onset

    @property
    def min_norm_since_release_m(self) -> float:
        """Smallest |D| from the release on (inf before): a 30 Hz tick can miss the moment a
        fast spring-back crosses the 20 mm deadband, a 100 Hz mocap sample cannot."""
        return self._min_norm_m

    def feed(self, sample: AimSample) -> Release | None:
        if self._fired is not None:
            self._min_norm_m = min(self._min_norm_m, sample.norm_m)
            return self._fired
        if sample.approach_mps <= STROKE_SPEED_FRACTION * self.release_speed_mps:
            self._onset = sample
            self._fast = 0
            return None
        onset = self._onset or sample  # fast from the first sample: the best onset we have
        self._onset = onset
        self._fast = self._fast + 1 if sample.approach_mps > self.release_speed_mps else 0
        if self._is_release(onset, sample):
            self._fired = Release(sample.t_s, sample.approach_mps, onset, sample.norm_m, self._fast)
            self._min_norm_m = sample.norm_m
        return self._fired

    def _is_release(self, onset: AimSample, sample: AimSample) -> bool:
        held = onset.t_s - self._aim_start_s >= self.min_aim_s
        room_m = onset.norm_m - self.exit_norm_m
        dropped = onset.norm_m - sample.norm_m >= RELEASE_DROP_FRACTION * room_m
        return held and self._fast >= self.release_samples and dropped
