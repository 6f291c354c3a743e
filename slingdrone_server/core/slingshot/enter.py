"""Every mode's entry action (``ENTER``): what the core commands the moment a mode begins.

``rules.fire`` runs ``ENTER[new]`` after each transition. Entry actions only command and set
up state; they never change the mode themselves (that is the tick and sample rules' job in
``rules.py``). RELEASED plans the frozen trajectory here, so that the launch, on the mocap
sample that brings |D| back inside δd, only has to send it.
"""

from __future__ import annotations

from collections.abc import Callable

from ..flightplan.plans import PlanError, plan_goto, plan_trajectory
from ..geometry import Box, norm, sub
from ..safety import wall_excess_m
from ..snapshot import Mode
from ..trajectory_types import EndKind, Trajectory
from ..vehicle import EmergencyStop, FlyTrajectory, HoverAt, Land, Stop, TakeOff
from . import pull
from . import table as ev
from .flying import fly, limits, search
from .state import CoreState

NEAR_M = 0.05  # "at p_des" for take-off and return, "on the floor" for landing
HOLD_WHERE_IT_IS = frozenset({Mode.PROJECTILE, Mode.SEARCH, Mode.RETURN})

EnterRule = Callable[[CoreState, Mode, float, ev.Event], None]  # (state, old mode, t_s, event)


def _enter_idle(st: CoreState, old: Mode, _t_s: float, _event: ev.Event) -> None:
    if old is Mode.LANDING:
        st.send(Stop())
    st.open_gripper()
    st.tracking_doubt = None  # on the ground: the vehicle may fuse mocap again (F13)


def _enter_takeoff(st: CoreState, _old: Mode, _t_s: float, _event: ev.Event) -> None:
    st.mismatch_since_s = st.fence_out_since_s = None  # dwells start afresh with the flight
    drone = st.drone_pose()  # the take-off guard made sure there is one, fresh
    st.takeoff_from_z_m = drone.position_m[2] if drone is not None else st.p_des[2]
    st.send(TakeOff(st.p_des[2], st.config.drone.takeoff_duration_s))


def _enter_hover(st: CoreState, old: Mode, _t_s: float, event: ev.Event) -> None:
    """The hold goes out first (a gripper command waits for its ACK on some links). A hold in
    flight keeps the gripper as it is: a carried object is not dropped mid-air."""
    hold_m = st.p_des
    in_flight = isinstance(event, ev.InputStale) and old in HOLD_WHERE_IT_IS
    if in_flight:
        hold_m = st.current_position()
    st.off_spot = norm(sub(hold_m, st.p_des)) > NEAR_M
    pull.reset_hover(st)
    st.send(HoverAt(hold_m))
    if not in_flight:
        st.open_gripper()


def _enter_slingshot(st: CoreState, _old: Mode, t_s: float, _event: ev.Event) -> None:
    st.detector.start(t_s, st.deadband.deadband_m - st.config.slingshot.hysteresis_m)
    st.history.clear()
    st.live = None
    st.send(HoverAt(st.p_des, reset_integral=True))


def _enter_released(st: CoreState, _old: Mode, _t_s: float, _event: ev.Event) -> None:
    """Nothing to command (the drone keeps hovering at p_des): plan the frozen trajectory.

    Planning takes milliseconds; done now, the launch costs none of them. The end object's
    height is the one mocap shows at the release (it lies still until it is picked). The plan
    is clipped to ``plan_fence`` (the geofence less the vehicle's tracking allowance), and
    the launch says so when the throw would have left it.
    """
    st.launch_plan, st.launch_refusal, st.launch_clip = None, "", ""
    traj = st.frozen
    if traj is None or st.options.ball_mode:  # nothing the drone could fly
        return
    end_height_m = None
    st.end_object = traj.hit_object if traj.end is EndKind.OBJECT else None
    if st.end_object is not None:
        obj = st.fusion.pose(st.end_object)
        st.end_object_z_m = obj.position_m[2] if obj else traj.end_m[2]
        end_height_m = st.end_object_z_m + st.config.grab.pick_height_m
    speed, accel, _ = limits(st)
    try:
        st.launch_plan = plan_trajectory(traj, speed, accel, st.plan_fence, end_height_m=end_height_m)
    except PlanError as exc:
        st.counters.plan_errors += 1
        st.launch_refusal = str(exc)
        return
    st.launch_clip = _clip_note(traj, st.plan_fence, st.config.safety.fence_plan_margin_m)


def _clip_note(traj: Trajectory, box: Box, margin_m: float) -> str:
    """Where the throw leaves the plan fence's walls or ceiling ("" when it does not)."""
    for p in traj.points_m:
        if wall_excess_m(p, box) > 0.0:
            return (f"clipped {margin_m:.2f} m inside the geofence, which the throw leaves at "
                    f"({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f})")
    return ""


def _enter_projectile(st: CoreState, _old: Mode, _t_s: float, _event: ev.Event) -> None:
    if st.flight.plan is not None:  # planned at RELEASED entry, timed by the launch rule
        st.send(FlyTrajectory(st.flight.plan))


def _enter_search(st: CoreState, _old: Mode, t_s: float, _event: ev.Event) -> None:
    st.close_gripper()
    st.flight = search(st, t_s)  # around the tracked object (flying.search, mission.py)


def _enter_return(st: CoreState, _old: Mode, t_s: float, _event: ev.Event) -> None:
    st.flight = fly(st, t_s, lambda: plan_goto(st.current_position(), st.p_des, *limits(st)))
    if st.flight.plan is None:
        st.send(HoverAt(st.p_des))


def _enter_deliver(st: CoreState, _old: Mode, _t_s: float, _event: ev.Event) -> None:
    st.send(HoverAt(st.p_des))


def _enter_landing(st: CoreState, _old: Mode, _t_s: float, _event: ev.Event) -> None:
    st.send(Land(st.config.drone.land_duration_s))


def _enter_estop(st: CoreState, _old: Mode, _t_s: float, event: ev.Event) -> None:
    st.send(EmergencyStop(event.reason))


ENTER: dict[Mode, EnterRule] = {
    Mode.IDLE: _enter_idle,
    Mode.TAKEOFF: _enter_takeoff,
    Mode.HOVER: _enter_hover,
    Mode.SLINGSHOT: _enter_slingshot,
    Mode.RELEASED: _enter_released,
    Mode.PROJECTILE: _enter_projectile,
    Mode.SEARCH: _enter_search,
    Mode.RETURN: _enter_return,
    Mode.DELIVER: _enter_deliver,
    Mode.LANDING: _enter_landing,
    Mode.ESTOP: _enter_estop,
}
