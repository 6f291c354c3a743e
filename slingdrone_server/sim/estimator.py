"""The onboard position estimate of a simulated vehicle that fuses the pose we send it.

A real Crazyflie's Kalman filter takes each extpos packet as a position measurement, and PX4's
EKF2 does the same with a vision pose: the estimate follows the pose it is sent, whichever
body that pose is of. ``sim.fuse_extpos`` models that as an offset between the estimate and
the true state (the IMU carries the true motion between poses): each pose removes
``EXTPOS_GAIN`` of the difference between it and the estimate. Off (the default), the
simulated estimator knows the true state and ignores the poses.
"""

from __future__ import annotations

from ..core.geometry import Vec3

# A Kalman position update with the firmware's default extpos σ of 1 cm (crazyflie-firmware
# `locSrv.extPosStdDev`, 0.01 m) against a prior of about the same σ: a gain near 0.5 a pose,
# so the estimate is on a step within ~7 poses (70 ms at 100 Hz). Our estimate of the gain.
EXTPOS_GAIN = 0.5


class FusedEstimate:
    """Estimate = true position + ``offset_m``; ``fuse`` moves the offset toward a pose."""

    def __init__(self) -> None:
        self.offset_m: Vec3 = (0.0, 0.0, 0.0)
        self.poses_fused = 0

    def fuse(self, measured_m: Vec3, true_m: Vec3) -> None:
        ox, oy, oz = self.offset_m
        self.offset_m = (
            ox + EXTPOS_GAIN * (measured_m[0] - true_m[0] - ox),
            oy + EXTPOS_GAIN * (measured_m[1] - true_m[1] - oy),
            oz + EXTPOS_GAIN * (measured_m[2] - true_m[2] - oz),
        )
        self.poses_fused += 1

    def of(self, true_m: Vec3) -> Vec3:
        """The estimate when the vehicle truly is at ``true_m``."""
        ox, oy, oz = self.offset_m
        return (true_m[0] + ox, true_m[1] + oy, true_m[2] + oz)
