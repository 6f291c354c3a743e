"""The operator's mode-changing requests: take-off (with its guard), land and reset.

Each goes through ``rules.fire`` like every other transition; the take-off guard refuses with
a reason when the drone is not safe to lift (stale or tilted mocap, low battery, stale
telemetry or clock, mocap and vehicle disagreeing, outside the fence). The e-stop, which is
never refused, is ``rules.emergency_stop``.
"""

from __future__ import annotations

from ..safety import battery_low, is_stale, outside_fence, tilt_exceeded
from . import table as ev
from .inputs import mismatch_check, stale_inputs
from .rules import fire
from .state import CoreState
from .table import next_mode


def take_off(st: CoreState, t_s: float) -> str | None:
    """The take-off guard: fresh, level mocap of the drone and a good battery, else a reason."""
    event = ev.TakeOffRequested("takeoff: requested by operator")
    next_mode(st.mode, event)  # refuse an impossible request before other checks
    tracker = st.drone_tracker()
    pose = st.drone_pose()
    safety = st.config.safety
    stale = is_stale(tracker.last_t_s if tracker else None, t_s, safety.mocap_stale_s,
                     "mocap of the drone")
    if stale or pose is None:
        return f"takeoff refused: {stale.reason}"
    tilted = tilt_exceeded(pose.orientation, safety.tilt_limit_rad)
    low = battery_low(st.battery_v(), safety.battery_land_v)
    other_stale = [s.check for s in stale_inputs(st, t_s) if s.source != "mocap"]  # telemetry, clock
    out = outside_fence(pose.position_m, st.fence, safety.fence_hold_m)
    why = tilted or low or (other_stale[0] if other_stale else None) or mismatch_check(st, t_s) or out
    if why:
        return f"takeoff refused: {why.reason}"
    fire(st, t_s, event)
    return None


def land(st: CoreState, t_s: float) -> None:
    fire(st, t_s, ev.LandRequested("land: requested by operator"))


def reset(st: CoreState, t_s: float) -> None:
    fire(st, t_s, ev.ResetRequested("reset by operator"))
