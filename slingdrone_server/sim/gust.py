"""Indoor air: a slowly wandering force on the drone (propeller wash off walls, drafts).

An Ornstein–Uhlenbeck process per axis: without it the simulated hover would be perfect to
the micrometre and the controller's integral term would never have anything to do.
"""

from __future__ import annotations

import math
import random

from ..core.geometry import Vec3
from .profile import ZERO

GUST_SIGMA_N = 0.00025  # ~0.75 % of a Crazyflie's weight: ~1 mm of hover wander
GUST_TIME_CONSTANT_S = 0.5


class Gust:
    def __init__(self, rng: random.Random, sigma_n: float = GUST_SIGMA_N) -> None:
        self._rng = rng
        self._sigma_n = sigma_n
        self.force_n: Vec3 = ZERO

    def step(self, dt_s: float) -> Vec3:
        decay = math.exp(-dt_s / GUST_TIME_CONSTANT_S)
        kick = self._sigma_n * math.sqrt(1.0 - decay * decay)
        gauss = self._rng.gauss
        fx, fy, fz = self.force_n
        self.force_n = (decay * fx + kick * gauss(0.0, 1.0), decay * fy + kick * gauss(0.0, 1.0),
                        decay * fz + kick * gauss(0.0, 1.0))
        return self.force_n
