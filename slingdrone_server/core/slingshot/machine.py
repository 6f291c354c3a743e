"""SlingshotCore: mocap, telemetry and operator requests in; commands, transitions, snapshots out.

Sans-I/O like websockets' ``Protocol``: the caller passes every timestamp, drains
``commands_to_send()`` and ``transitions()`` after each input, and renders ``tick()``'s
snapshot. The core composes one :class:`CoreState` with the rules beside the table
(``enter.ENTER`` / ``rules.STEP``, modes change only through ``table.next_mode``), the release
detector, aim, mission and safety helpers. Nothing a caller feeds can raise out of a public
method: bad input is counted and ignored, an impossible request is refused with a reason.
"""

from __future__ import annotations

import math

from ...config import SlingDroneConfig
from ...errors import IllegalTransition
from ..fusion import Fusion
from ..geometry import Box, Pose, Vec3, is_finite
from ..requests import (
    EmergencyStopRequest,
    HandPoseInput,
    LandRequest,
    ResetRequest,
    SetOptionsRequest,
    TakeOffRequest,
)
from ..snapshot import Mode, Snapshot, Transition
from ..vehicle import DroneCommand, Telemetry
from . import operator_rules, rules, view
from .inputs import finite_time, telemetry_ok, well_formed
from .state import CoreCounters, CoreState, Options

OPTION_MODES = frozenset({Mode.IDLE, Mode.HOVER, Mode.SLINGSHOT})
POINTINGS = ("slingshot", "linear")


class SlingshotCore:
    """The slingshot state machine and its safety rules (one instance per drone)."""

    def __init__(self, config: SlingDroneConfig) -> None:
        self._state = CoreState.initial(config)
        self._last_tick_s = -math.inf
        self._tick_period_s = 1.0 / config.loop.tick_rate_hz  # what a bad tick stands for
        self._drone_fused = False
        self._last_snapshot = view.snapshot(self._state, 0.0)

    # ----- inputs -----

    def feed_mocap(
        self, t_s: float, bodies: dict[str, Pose], frame_number: int | None = None
    ) -> None:
        """One mocap frame; untracked bodies are simply absent from ``bodies``.

        After calling this method, call :meth:`commands_to_send` and send the commands to the
        drone (a tilted drone is e-stopped, a release frozen and a throw launched here, not at
        the next tick), and call :meth:`transitions` and publish them.
        """
        st = self._state
        if not (finite_time(t_s) and isinstance(bodies, dict)):
            st.counters.bad_inputs += 1
            return
        drone_seen = False
        # Objects matter only to a closed gripper (rules.on_frame_objects), and no rule the
        # drone's sample runs closes it: an open one needs no object list.
        gripping = st.grip_closed
        objects: dict[str, Vec3] = {}
        drone_body, tracker = st.config.mocap.drone_body, st.fusion.tracker
        for name, pose in bodies.items():
            if not (isinstance(name, str) and well_formed(pose)):
                st.counters.bad_inputs += 1
                continue
            if not tracker(name).update(t_s, pose, frame_number):
                continue  # counted by the tracker
            if name == drone_body:
                drone_seen = True
            elif gripping and st.is_object(name):
                objects[name] = pose.position_m
        self._drone_fused = drone_seen
        drone = st.drone_pose()
        if drone_seen and drone is not None:
            rules.on_drone_sample(st, t_s, drone)
        rules.on_frame_objects(st, objects)

    def feed_telemetry(self, tel: Telemetry) -> None:
        """One telemetry sample from the drone link.

        After calling this method, call :meth:`commands_to_send` and send the commands to the
        drone, and call :meth:`transitions` and publish them (a tilt e-stops here).
        """
        st = self._state
        if not telemetry_ok(tel, st.telemetry_in_t_s):
            st.counters.bad_inputs += 1
            return
        st.telemetry_in_t_s = tel.t_s
        if not math.isfinite(st.telemetry_first_t_s):
            st.telemetry_first_t_s = tel.t_s
        orientation_ok = is_finite(tel.orientation)
        if not (orientation_ok and is_finite(tel.position_m)):
            # Not fresh: an estimator that lost itself ages like a silent link. A finite
            # attitude is still checked; a NaN one leaves the tilt check to mocap.
            st.counters.bad_inputs += 1
            st.counters.telemetry_nonfinite += 1
            if orientation_ok:
                rules.tilt_stop(st, tel.t_s, tel.orientation, "telemetry")
            return
        st.telemetry = tel
        st.telemetry_t_s = tel.t_s
        rules.tilt_stop(st, tel.t_s, tel.orientation, "telemetry")

    def request(self, t_s: float, req: object) -> str | None:
        """Act on an operator request: None when accepted, else why it was refused.

        After calling this method, call :meth:`commands_to_send` and send the commands to the
        drone, and call :meth:`transitions` and publish them: an accepted take-off, landing or
        e-stop commands the drone at once.
        """
        t_s = t_s if finite_time(t_s) else self._now()
        try:
            reason = self._handle(t_s, req)
        except IllegalTransition as exc:
            reason = str(exc)
        if reason is not None:
            self._state.counters.refused += 1
        return reason

    # ----- outputs -----

    def tick(self, t_s: float) -> Snapshot:
        """Run the rules at ``t_s``. A non-finite or backwards time is counted and the rules
        run at the last good tick's time instead (before any good tick: the last snapshot);
        such ticks for longer than the mocap limit hold, then land (``inputs.stale_inputs``).

        After calling this method, call :meth:`commands_to_send` and send the commands to the
        drone, and call :meth:`transitions` and publish them with the snapshot.
        """
        st = self._state
        if not finite_time(t_s) or t_s < self._last_tick_s:
            st.counters.bad_ticks += 1
            if not math.isfinite(self._last_tick_s):
                return self._last_snapshot
            st.clock_stuck_s += self._tick_period_s
            t_s = self._last_tick_s
        else:
            st.clock_stuck_s = 0.0
            self._last_tick_s = t_s
        try:
            rules.step(st, t_s)
        except IllegalTransition:
            st.counters.internal_errors += 1
        self._last_snapshot = view.snapshot(st, t_s)
        return self._last_snapshot

    def commands_to_send(self) -> list[DroneCommand]:
        """Commands since the last call, in order (drains)."""
        st = self._state
        out, st.commands = st.commands, []
        return out

    def transitions(self) -> list[Transition]:
        """Mode changes since the last call, in order (drains)."""
        st = self._state
        out, st.transitions = st.transitions, []
        return out

    # ----- read-only views -----

    @property
    def snapshot(self) -> Snapshot:
        return self._last_snapshot

    @property
    def mode(self) -> Mode:
        return self._state.mode

    @property
    def p_des(self) -> Vec3:
        return self._state.p_des

    @property
    def options(self) -> Options:
        return self._state.options

    @property
    def drone_fused(self) -> bool:
        """Whether the last frame's drone pose was fused; False when it was absent, not finite,
        out of order or held back as a tracking jump."""
        return self._drone_fused

    @property
    def pose_for_vehicle(self) -> bool:
        """Whether to forward the last frame's drone pose to the vehicle's estimator
        (``ExternalPose``): only a fused one, and none while a flight lands because its
        tracking is doubted (F13: a vehicle fusing the wrong body's pose would land on it)."""
        return self._drone_fused and self._state.tracking_doubt is None

    @property
    def counters(self) -> CoreCounters:
        return self._state.counters

    @property
    def fence(self) -> Box:
        return self._state.fence

    @property
    def fusion(self) -> Fusion:
        return self._state.fusion

    # ----- requests -----

    def _handle(self, t_s: float, req: object) -> str | None:
        """Dispatch one request; the rules may raise IllegalTransition (a refusal)."""
        st = self._state
        match req:
            case TakeOffRequest():
                return operator_rules.take_off(st, t_s)
            case LandRequest():
                operator_rules.land(st, t_s)
            case EmergencyStopRequest(source=source):
                rules.emergency_stop(st, t_s, f"e-stop: by {source}")
            case ResetRequest():
                operator_rules.reset(st, t_s)
            case SetOptionsRequest():
                return self._set_options(req)
            case HandPoseInput(pose=pose):
                return self._hand_pose(t_s, pose)
            case _:
                return f"unknown request type {type(req).__name__}"
        return None

    def _set_options(self, req: SetOptionsRequest) -> str | None:
        st = self._state
        if st.mode not in OPTION_MODES:
            return f"options can't change in mode {st.mode.value} (only IDLE, HOVER, SLINGSHOT)"
        if req.pointing is not None and req.pointing not in POINTINGS:
            return f"pointing {req.pointing!r}: choose one of {', '.join(POINTINGS)}"
        if not all(v is None or isinstance(v, bool) for v in (req.placement_mode, req.ball_mode)):
            return "placement_mode and ball_mode must be true, false or None"
        opts = st.options
        st.options = Options(
            opts.placement_mode if req.placement_mode is None else req.placement_mode,
            opts.ball_mode if req.ball_mode is None else req.ball_mode,
            opts.pointing if req.pointing is None else req.pointing,
        )
        return None

    def _hand_pose(self, t_s: float, pose: Pose) -> str | None:
        st = self._state
        if not well_formed(pose):
            return "hand pose is not a well-formed Pose"
        if not st.fusion.update(t_s, st.config.mocap.hand_body, pose):
            return "hand pose rejected (not finite, duplicate or older than the last)"
        return None

    def _now(self) -> float:
        return self._last_tick_s if math.isfinite(self._last_tick_s) else 0.0
