"""A 1S LiPo that drains slowly while the motors run, with a small sag under load.

Slow enough that a long scripted session (~20 min of flight) stays above the configured
landing voltage, yet visibly moving in the viewer's battery readout.
"""

from __future__ import annotations

FULL_V = 4.1
DRAIN_VPS = 0.0006  # open-circuit drop per second of flight: 4.1 V → 3.4 V in ~20 min
IDLE_DRAIN_VPS = 0.00002  # electronics only, motors off
LOAD_SAG_V = 0.12  # internal resistance × hover current
EMPTY_V = 3.0


class Battery:
    def __init__(self, full_v: float = FULL_V) -> None:
        self._open_circuit_v = full_v
        self._loaded = False

    def step(self, dt_s: float, motors_on: bool) -> None:
        drain = DRAIN_VPS if motors_on else IDLE_DRAIN_VPS
        self._open_circuit_v = max(EMPTY_V, self._open_circuit_v - drain * dt_s)
        self._loaded = motors_on

    @property
    def voltage_v(self) -> float:
        return self._open_circuit_v - (LOAD_SAG_V if self._loaded else 0.0)
