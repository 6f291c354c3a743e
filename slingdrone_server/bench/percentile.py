"""Latency percentiles as the sections print them: seconds in, milliseconds out."""

from __future__ import annotations

import math

import numpy as np


def ms(values_s: list[float], q: float) -> float:
    """The ``q``-th percentile of ``values_s`` in ms, to the µs (NaN when there are none)."""
    return round(1e3 * float(np.percentile(values_s, q)), 3) if values_s else math.nan
