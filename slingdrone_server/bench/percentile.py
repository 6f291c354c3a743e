"""Percentiles as the sections print them: seconds in, milliseconds or microseconds out."""

from __future__ import annotations

import math

import numpy as np


def ms(values_s: list[float], q: float) -> float:
    """The ``q``-th percentile of ``values_s`` in ms, to the µs (NaN when there are none)."""
    return round(1e3 * float(np.percentile(values_s, q)), 3) if values_s else math.nan


def us(values_s: list[float], q: float) -> float:
    """The ``q``-th percentile of ``values_s`` in µs, to 0.1 µs (NaN when there are none)."""
    return round(1e6 * float(np.percentile(values_s, q)), 1) if values_s else math.nan
