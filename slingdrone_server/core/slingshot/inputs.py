"""Are the core's inputs usable? Shape checks at the API boundary, freshness for the rules.

Malformed values are refused (and counted) before they reach the state; NaN inside a
well-formed pose passes here and is counted by the fusion tracker.
"""

from __future__ import annotations

import math
from typing import NamedTuple, TypeGuard

from ..geometry import Pose, Vec3, norm
from ..safety import Check, battery_low, is_stale, pose_mismatch
from ..vehicle import Telemetry
from .state import CoreState

MISMATCH_SYNC_S = 0.1  # compare mocap with telemetry only this close in time (10 samples at 100 Hz)

def real(value: object) -> TypeGuard[int | float]:
    """An int or float, not a bool (a plain float, the common case, is told first)."""
    return type(value) is float or (isinstance(value, (int, float)) and not isinstance(value, bool))


def finite_time(t_s: object) -> TypeGuard[int | float]:
    """A real, finite timestamp (the only kind the rules see)."""
    return real(t_s) and math.isfinite(t_s)


def _floats(position_m: object, orientation: object) -> bool:
    """Exact tuples of three and four plain floats: what the decoders and links make."""
    if type(position_m) is tuple and type(orientation) is tuple and len(position_m) == 3 \
            and len(orientation) == 4:
        f = float
        x, y, z = position_m
        qx, qy, qz, qw = orientation
        return type(x) is f and type(y) is f and type(z) is f and \
            type(qx) is f and type(qy) is f and type(qz) is f and type(qw) is f
    return False


def _vectors_ok(position_m: object, orientation: object) -> bool:
    """A 3-vector and a quaternion of real numbers (NaN allowed: checked later, counted).

    Every body of every frame comes here: plain floats are checked written out
    (:func:`_floats`), anything else value by value.
    """
    if _floats(position_m, orientation):
        return True
    if not (
        isinstance(position_m, tuple) and len(position_m) == 3
        and isinstance(orientation, tuple) and len(orientation) == 4
    ):
        return False
    return all(map(real, position_m + orientation))


def well_formed(pose: object) -> bool:
    """A :class:`Pose` of real numbers (an exact Pose of plain floats is told first)."""
    if type(pose) is Pose and _floats(pose.position_m, pose.orientation):
        return True
    return isinstance(pose, Pose) and _vectors_ok(pose.position_m, pose.orientation)


def telemetry_ok(tel: object, last_t_s: float) -> bool:
    """Well-formed, finite time, newer than the last sample (NaN battery = not reported).

    NaN/inf in the position or orientation passes here: the core counts such a sample and
    does not take it as fresh telemetry (``SlingshotCore.feed_telemetry``)."""
    return (
        isinstance(tel, Telemetry)
        and finite_time(tel.t_s) and tel.t_s > last_t_s
        and _vectors_ok(tel.position_m, tel.orientation) and real(tel.battery_v)
    )


class StaleInput(NamedTuple):
    """One input too old to act on: the verdict, its limit, how old it is, and which input."""

    check: Check
    limit_s: float
    age_s: float
    source: str  # "mocap", "telemetry" or "clock"


def stale_inputs(st: CoreState, t_s: float) -> list[StaleInput]:
    """Every input too old at ``t_s`` (empty: all fresh): mocap of the drone, telemetry once
    it reported (NaN samples only age it), and the clock while its ticks go backwards or NaN
    (the rules then run at the last good time, at which nothing else can age: this check does).

    Asked on every tick and aiming sample: the ages are compared first and a sentence is
    built only for an input that is stale.
    """
    safety = st.config.safety
    out: list[StaleInput] = []
    tracker = st.drone_tracker()
    last_s = tracker.last_t_s if tracker else None
    if last_s is None or not math.isfinite(last_s) or t_s - last_s > safety.mocap_stale_s:
        age_s = tracker.age_s(t_s) if tracker else math.inf
        out.append(StaleInput(is_stale(last_s, t_s, safety.mocap_stale_s, "mocap"),
                              safety.mocap_stale_s, age_s, "mocap"))
    since_s = st.telemetry_since_s()  # a link that never reported (inf) is not "stale"
    if math.isfinite(since_s) and t_s - since_s > safety.telemetry_stale_s:
        tel = is_stale(since_s, t_s, safety.telemetry_stale_s, "telemetry")
        if st.telemetry_in_t_s > st.telemetry_t_s:  # it talks, but not in numbers
            nan = st.counters.telemetry_nonfinite
            tel = Check(True, f"{tel.reason}, newer samples not finite ({nan} NaN/inf so far)")
        out.append(StaleInput(tel, safety.telemetry_stale_s, t_s - since_s, "telemetry"))
    stuck_s = st.clock_stuck_s
    if stuck_s > safety.mocap_stale_s:
        clock = Check(True, f"clock stale: {stuck_s:.2f} s of backwards/NaN ticks")
        out.append(StaleInput(clock, safety.mocap_stale_s, stuck_s, "clock"))
    return out


def battery_low_now(st: CoreState) -> Check | None:
    """``battery_low`` when it fires (None otherwise): its sentence only then, not every tick."""
    voltage_v, limit_v = st.battery_v(), st.config.safety.battery_land_v
    if not voltage_v < limit_v:  # the common case (and NaN: not reported)
        return None
    low = battery_low(voltage_v, limit_v)
    return low if low else None  # -inf: unknown, not low


def _mismatch_inputs(st: CoreState, t_s: float) -> tuple[Vec3, Vec3, float] | None:
    """(mocap position, telemetry position, allowed distance) when they are comparable."""
    here_m = st.fresh_position(st.config.mocap.drone_body, t_s)
    tel, tracker = st.telemetry, st.drone_tracker()
    if here_m is None or tel is None or tracker is None:
        return None
    apart_s = abs(tracker.last_t_s - tel.t_s)
    if apart_s > MISMATCH_SYNC_S or t_s - tel.t_s > st.config.safety.telemetry_stale_s:
        return None
    moved_m = norm(tracker.velocity_mps) * apart_s
    allowed_m = st.config.safety.pose_mismatch_m + moved_m
    return here_m, tel.position_m, allowed_m


def mismatch_check(st: CoreState, t_s: float) -> Check | None:
    """Mocap of the drone against the vehicle's telemetry position, when both are fresh and
    taken within ``MISMATCH_SYNC_S`` of each other (else None); the distance the drone could
    have moved between the two samples, at its mocap speed, is not held against it."""
    compared = _mismatch_inputs(st, t_s)
    return pose_mismatch(*compared) if compared is not None else None


def mismatch_m(st: CoreState, t_s: float) -> tuple[float, float] | None:
    """(distance, allowed) of :func:`mismatch_check` without its sentence (every tick)."""
    compared = _mismatch_inputs(st, t_s)
    if compared is None:
        return None
    here_m, estimate_m, allowed_m = compared
    return math.dist(here_m, estimate_m), allowed_m
