"""Every mode's tick rule (``STEP``), beside ``table.TRANSITIONS`` and ``enter.ENTER``.

``fire`` is the one way the mode changes: the table picks the next mode, the transition is
recorded with its reason, then ``ENTER[new]`` runs. ``step`` is one tick: the safety rules
(battery, stale inputs, tracking and fence dwells) for every mode, then ``STEP[mode]``. The
per-sample rules (tilt e-stop, tracking jump and fence, release, launch, attachment) and the
e-stop are here too; the operator's other mode-changing requests (the take-off guard among
them) are in ``operator_rules.py``. Rules may raise :class:`IllegalTransition`; ``SlingshotCore``
turns that into a refusal or a counted internal error.

Release and launch act on the drone's mocap sample that completes them, not at the next
30 Hz tick (up to 33 ms later), but only when a tick at that time would act too: inputs
fresh and battery good; otherwise the tick's safety rules decide, as before. The tick checks
them again, so a sample skipped that way is caught up at the first tick that may act.

Hysteresis: aiming starts above δd + h and ends (without a release) below δd − h, so a pull
sitting at δd plus noise smaller than h does not flicker. After every HOVER entry, aiming is
armed only once |D| has been inside δd: a drone still settling onto p_des (after a take-off
timeout, a timed-out release or a stale-input hold) is not mistaken for a pull. δd and |D|
here are the effective ones of ``pull.py`` (measured from the drone's rest point, widened to
its jitter), frozen for the aim at its entry.
"""

from __future__ import annotations

from collections.abc import Callable

from ..aim import PLATEAU_M, BallFlight
from ..geometry import Pose, Quat, Vec3, sub
from ..mission import FlightTimer
from ..safety import (
    clip_to_geofence,
    outside_fence,
    tilt_exceeded,
    wall_excess_m,
)
from ..snapshot import Mode, Transition
from ..trajectory_types import Trajectory
from . import pull
from . import table as ev
from .enter import ENTER, HOLD_WHERE_IT_IS, NEAR_M
from .inputs import battery_low_now, mismatch_check, mismatch_m, stale_inputs
from .state import CoreState
from .table import FLYING_MODES, next_mode
from .view import aim_at

RETURN_GRACE_S = 1.0  # a return whose plan is over counts as arrived this much later anyway
TIMEOUT_GRACE_S = 1.0  # take-off/landing end this long after their commanded duration anyway
STALE_LAND_FACTOR = 4.0  # stale this many times the limit: land instead of holding
HOLD_AT_P_DES = frozenset({Mode.SLINGSHOT, Mode.RELEASED})
RUN_WHEN_STALE = frozenset({Mode.TAKEOFF, Mode.LANDING})  # their timeouts still count
NO_TILT_CHECK = frozenset({Mode.IDLE, Mode.ESTOP})  # motors off: a carried drone may tilt

StepRule = Callable[[CoreState, float], None]


def _fmt(p: Vec3) -> str:
    return f"({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f})"


def fire(st: CoreState, t_s: float, event: ev.Event) -> None:
    """Take ``event`` (IllegalTransition when the table has no such pair), then enter."""
    new = next_mode(st.mode, event)
    old = st.mode
    if new is old:
        return
    st.mode, st.mode_t0_s = new, t_s
    st.last_transition = Transition(t_s, old, new, event.reason)
    st.transitions.append(st.last_transition)
    ENTER[new](st, old, t_s, event)


# ----- tick rules -----

TAKEOFF_RISE_SHARE = 0.25  # a take-off has shown itself once the drone body rose this share...
TAKEOFF_RISE_M = 0.10  # ...of its climb, or this far (F14: 10x a hover's jitter)


def _rise(st: CoreState) -> tuple[float, float, bool]:
    """(how far mocap saw the `drone` body rise since the take-off was commanded, the climb
    commanded, whether that rise shows the take-off). A body that stays put while the vehicle
    climbs is not the drone (names swapped, and a vehicle that fuses the pose we send then
    flies the wrong body's position: F14), or the vehicle did not climb."""
    drone = st.drone_pose()
    climb_m = st.p_des[2] - st.takeoff_from_z_m
    if drone is None:
        return 0.0, climb_m, False
    rose_m = drone.position_m[2] - st.takeoff_from_z_m
    return rose_m, climb_m, rose_m >= min(TAKEOFF_RISE_SHARE * climb_m, TAKEOFF_RISE_M)


def _step_nothing(_st: CoreState, _t_s: float) -> None:
    """IDLE and ESTOP: motors off, only an operator request moves on."""


def _step_takeoff(st: CoreState, t_s: float) -> None:
    distance_m = st.distance_to_p_des()
    limit_s = st.config.drone.takeoff_duration_s + TIMEOUT_GRACE_S
    rose_m, climb_m, risen = _rise(st)
    if distance_m <= NEAR_M and risen:
        fire(st, t_s, ev.TakeOffDone(f"takeoff: at p_des ({distance_m:.3f} m)"))
    elif not risen and t_s - st.mode_t0_s >= limit_s and st.fresh_position(
            st.config.mocap.drone_body, t_s) is not None:
        emergency_stop(st, t_s, (
            f"e-stop: take-off not seen by mocap: the drone body rose {rose_m:.2f} m of {climb_m:.2f} m "
            f"in {t_s - st.mode_t0_s:.1f} s (body names swapped? the vehicle did not climb?)"))
    elif t_s - st.mode_t0_s >= limit_s:
        fire(st, t_s, ev.TakeOffDone(
            f"takeoff: timeout after {limit_s:.1f} s, {distance_m:.2f} m from p_des"))


def _step_hover(st: CoreState, t_s: float) -> None:
    drone = st.drone_pose()
    if drone is None:
        return
    if st.off_spot:
        fire(st, t_s, ev.InputRecovered("inputs fresh again after a hold: returning to p_des"))
        return
    started = pull.hover_tick(st, t_s, drone.position_m)
    if started is not None:
        fire(st, t_s, started)
        _step_slingshot(st, t_s)  # the first aiming snapshot already shows the trajectory


def _step_slingshot(st: CoreState, t_s: float) -> None:
    drone = st.drone_pose()
    if drone is None:
        return
    s = st.config.slingshot
    st.live = aim_at(st, t_s, drone.position_m)
    st.history.add(st.live)
    if _release(st, t_s):
        return
    band = st.deadband
    pull_m = band.pull_m(sub(st.live.position_m, st.p_des))
    exit_m = band.deadband_m - s.hysteresis_m
    if pull_m < exit_m:
        name, deadband = pull.labels(st, band)
        fire(st, t_s, ev.PullEnded(f"pull ended: {name}={pull_m:.3f} m < {deadband}−h={exit_m:.3f} m"))


def _release(st: CoreState, t_s: float) -> bool:
    """The detector fired: freeze the aim held at its onset (or, placement, move p_des)."""
    release = st.detector.fired
    if release is None:
        return False
    plateau_m = max(PLATEAU_M, st.deadband.jitter_m)
    onset = st.history.at_onset(release.onset.t_s, plateau_m) or st.live
    if onset is None:  # no aim shown yet: the entry tick shows one first
        return False
    reason = release.reason(st.config.slingshot.release_speed_mps)
    if st.options.placement_mode:
        clipped = clip_to_geofence(onset.position_m, st.fence)
        st.p_des = clipped.position_m
        note = f" ({clipped.reason})" if clipped.clipped else ""
        fire(st, t_s, ev.Placed(f"placement: {reason}; p_des → {_fmt(st.p_des)}{note}"))
    else:
        st.frozen = onset.trajectory
        fire(st, t_s, ev.ReleaseDetected(reason))
    return True


def _step_released(st: CoreState, t_s: float) -> None:
    s = st.config.slingshot
    if _launch_when_back(st, t_s) or t_s - st.mode_t0_s < s.release_timeout_s:
        return
    band = st.deadband
    name, deadband = pull.labels(st, band)
    fire(st, t_s, ev.ReleaseTimedOut(
        f"release timeout: {name} stayed ≥ {deadband}={band.deadband_m:.3f} m for "
        f"{s.release_timeout_s:.1f} s (min {st.detector.min_norm_since_release_m:.3f} m): back to hover"))


def _launch_when_back(st: CoreState, t_s: float) -> bool:
    """|D| came back inside δd since the release: launch (True), else wait (False)."""
    n_min = st.detector.min_norm_since_release_m
    band = st.deadband
    if n_min >= band.deadband_m:
        return False
    name, deadband = pull.labels(st, band)
    why = f"{name}={n_min:.3f} m < {deadband}={band.deadband_m:.3f} m"
    traj = st.frozen
    if traj is None:
        fire(st, t_s, ev.PlanFailed(f"launch: {why}, but no trajectory to fly"))
    elif st.options.ball_mode:
        st.ball = BallFlight(traj, t_s)
        fire(st, t_s, ev.BallLaunched(f"ball launched: {why}"))
    else:
        _launch_drone(st, t_s, traj, why)
    return True


def _launch_drone(st: CoreState, t_s: float, traj: Trajectory, why: str) -> None:
    """Fly the plan RELEASED's entry made (``enter._enter_released``), or say why not."""
    if st.launch_plan is None:
        fire(st, t_s, ev.PlanFailed(f"launch refused: {st.launch_refusal}"))
        return
    st.flight = FlightTimer(t_s, st.launch_plan)
    goal = st.end_object or f"{traj.end.value} at {_fmt(traj.end_m)}"
    clip = f" ({st.launch_clip})" if st.launch_clip else ""
    fire(st, t_s, ev.Launched(f"launch: {why}; flying the frozen trajectory to {goal}{clip}"))


def _step_projectile(st: CoreState, t_s: float) -> None:
    if not st.flight.done(t_s):
        return
    if st.end_object is not None:
        fire(st, t_s, ev.ReachedObject(f"projectile: flight over, searching for {st.end_object}"))
    else:
        fire(st, t_s, ev.ReachedEnd("projectile: flight over, no object to pick: returning"))


def _step_search(st: CoreState, t_s: float) -> None:
    held = st.holding()
    if held is not None:
        fire(st, t_s, ev.ObjectAttached(f"search: picked {held}, returning"))
    elif st.flight.done(t_s):
        why = st.attach.miss_reason(st.end_object)  # before opening the gripper forgets it
        st.open_gripper()
        fire(st, t_s, ev.SearchEnded(f"search: nothing picked ({why}); returning"))


def _step_return(st: CoreState, t_s: float) -> None:
    distance_m = st.distance_to_p_des()
    near = distance_m <= NEAR_M
    if not (near or st.flight.done(t_s, RETURN_GRACE_S)):
        return
    where = f"at p_des ({distance_m:.3f} m)" if near else f"plan over {distance_m:.2f} m from p_des"
    held = st.holding()
    if held is not None:
        fire(st, t_s, ev.ArrivedHolding(f"return: {where}, delivering {held}"))
    else:
        fire(st, t_s, ev.ArrivedEmpty(f"return: {where}, nothing held"))


def _step_deliver(st: CoreState, t_s: float) -> None:
    if st.holding() is None:
        fire(st, t_s, ev.ObjectTaken("deliver: object taken off the gripper"))


def _step_landing(st: CoreState, t_s: float) -> None:
    drone = st.drone_pose()
    limit_s = st.config.drone.land_duration_s + TIMEOUT_GRACE_S
    if drone is not None and drone.position_m[2] < NEAR_M:
        fire(st, t_s, ev.Landed(f"landed: z={drone.position_m[2]:.3f} m"))
    elif t_s - st.mode_t0_s >= limit_s:
        fire(st, t_s, ev.Landed(f"landed: {limit_s:.1f} s passed"))


STEP: dict[Mode, StepRule] = {
    Mode.IDLE: _step_nothing,
    Mode.TAKEOFF: _step_takeoff,
    Mode.HOVER: _step_hover,
    Mode.SLINGSHOT: _step_slingshot,
    Mode.RELEASED: _step_released,
    Mode.PROJECTILE: _step_projectile,
    Mode.SEARCH: _step_search,
    Mode.RETURN: _step_return,
    Mode.DELIVER: _step_deliver,
    Mode.LANDING: _step_landing,
    Mode.ESTOP: _step_nothing,
}


# ----- one tick -----

def step(st: CoreState, t_s: float) -> None:
    """The safety rules, then the mode's tick rule unless the inputs are too old to act on."""
    stale = _safety_step(st, t_s)
    if stale and st.mode not in RUN_WHEN_STALE:
        return
    STEP[st.mode](st, t_s)


def _safety_step(st: CoreState, t_s: float) -> bool:
    """Battery, staleness and tracking rules; True when the inputs are too old to act on."""
    if st.mode not in FLYING_MODES and st.mode is not Mode.LANDING:
        return False
    stale = stale_inputs(st, t_s)
    if st.mode is Mode.LANDING:
        return bool(stale)
    low = battery_low_now(st)
    too_long = [s.check for s in stale if s.age_s > STALE_LAND_FACTOR * s.limit_s]
    guard = _landing_guard(st, t_s)
    if low:
        fire(st, t_s, ev.AutoLand(f"{low.reason}: landing"))
    elif too_long:
        fire(st, t_s, ev.AutoLand(f"{too_long[0].reason} (> {STALE_LAND_FACTOR:g}× limit): landing"))
    elif guard is not None:
        fire(st, t_s, ev.AutoLand(guard))
    elif stale and st.mode in HOLD_WHERE_IT_IS | HOLD_AT_P_DES:
        fire(st, t_s, ev.InputStale(f"{stale[0].check.reason}: holding"))
    return bool(stale)


def _since(since_s: float | None, t_s: float, holds: object) -> float | None:
    """When a condition that holds at ``t_s`` began (None: it does not hold)."""
    if not holds:
        return None
    return t_s if since_s is None else since_s


def _landing_guard(st: CoreState, t_s: float) -> str | None:
    """Why to land now: mocap of the drone and the vehicle's own position disagreeing (names
    swapped, F1), or the drone beyond the fence despite its set-point (F4), each for its dwell."""
    safety = st.config.safety
    measured = mismatch_m(st, t_s)
    mismatch = measured is not None and measured[0] > measured[1]
    st.mismatch_since_s = _since(st.mismatch_since_s, t_s, mismatch)
    here_m = st.fresh_position(st.config.mocap.drone_body, t_s)
    out = None
    if here_m is not None and st.mode is not Mode.TAKEOFF:  # a take-off climbs from the floor
        out = outside_fence(here_m, st.fence, safety.fence_hold_m)
    st.fence_out_since_s = _since(st.fence_out_since_s, t_s, out)
    since_s = st.mismatch_since_s
    if mismatch and since_s is not None and t_s - since_s >= safety.pose_mismatch_s and (
            why := mismatch_check(st, t_s)) is not None:  # what mismatch_m measured, said
        st.tracking_doubt = f"tracking: {why.reason} for {t_s - since_s:.2f} s: landing"
        return st.tracking_doubt
    if out and st.fence_out_since_s is not None and t_s - st.fence_out_since_s >= safety.fence_land_s:
        return f"fence: {out.reason} for {t_s - st.fence_out_since_s:.2f} s: landing"
    return None


# ----- per input sample -----

def tilt_stop(st: CoreState, t_s: float, orientation: Quat, source: str) -> bool:
    """E-stop on one sample tilted beyond the limit (not while the motors are off)."""
    if st.mode in NO_TILT_CHECK:
        return False
    check = tilt_exceeded(orientation, st.config.safety.tilt_limit_rad)
    if check:
        emergency_stop(st, t_s, f"e-stop: {source} {check.reason}")
    return bool(check)


def on_drone_sample(st: CoreState, t_s: float, pose: Pose) -> None:
    """Tilt, tracking and fence, then release detection, release and launch: on every mocap
    sample of the drone, so a 30 Hz tick neither misses the moment nor delays it."""
    if tilt_stop(st, t_s, pose.orientation, "mocap") or _tracking_stop(st, t_s, pose.position_m):
        return
    if st.mode not in HOLD_AT_P_DES:
        return
    st.detector.feed(pull.aim_sample(st, t_s, pose.position_m))
    if st.detector.fired is None or not _tick_would_act(st, t_s):
        return
    if st.mode is Mode.SLINGSHOT:
        _release(st, t_s)
    if st.mode is Mode.RELEASED:
        _launch_when_back(st, t_s)


def _tracking_stop(st: CoreState, t_s: float, position_m: Vec3) -> bool:
    """A jump that persisted (F2) lands; the fence (F4): beyond ``fence_estop_m`` e-stops,
    beyond ``fence_hold_m`` while flying a plan lands. True when one of them fired."""
    if st.mode in NO_TILT_CHECK:
        return False
    safety = st.config.safety
    tracker = st.drone_tracker()
    if tracker is not None and tracker.relocated_m > 0.0 and st.mode in FLYING_MODES:
        st.tracking_doubt = (f"tracking: mocap of the drone jumped {tracker.relocated_m:.2f} m and "
                             f"stayed there {safety.jump_confirm_frames} frames: landing")
        fire(st, t_s, ev.AutoLand(st.tracking_doubt))
        return True
    excess_m = wall_excess_m(position_m, st.fence)  # measured once: outside_fence's, both margins
    if excess_m > safety.fence_estop_m:
        far = outside_fence(position_m, st.fence, safety.fence_estop_m)
        emergency_stop(st, t_s, f"e-stop: {far.reason}")
        return True
    if excess_m > safety.fence_hold_m and st.mode in HOLD_WHERE_IT_IS:
        out = outside_fence(position_m, st.fence, safety.fence_hold_m)
        fire(st, t_s, ev.AutoLand(f"fence: {out.reason} flying a plan: landing"))
        return True
    return False


def _tick_would_act(st: CoreState, t_s: float) -> bool:
    """A tick at ``t_s`` would run the mode's rule: no input stale, the battery not low."""
    return not stale_inputs(st, t_s) and battery_low_now(st) is None


def on_frame_objects(st: CoreState, objects: dict[str, Vec3]) -> None:
    if not (st.grip_closed and objects):
        return
    drone = st.drone_pose()
    if drone is not None:
        st.attach.feed(drone.position_m, objects)


def emergency_stop(st: CoreState, t_s: float, reason: str) -> None:
    """Never refused; the EmergencyStop command goes out once per entry into ESTOP."""
    if st.mode is not Mode.ESTOP:
        fire(st, t_s, ev.EmergencyStopped(reason))
