"""Everything the slingshot rules read and write, as one plain mutable object.

``CoreState`` holds the mode, the aim, the mission and the output buffers; its methods only
read it (queries) or keep two fields in step (the gripper and its attachment tracker). The
rules that change the mode are in ``rules.py``; the public API is ``SlingshotCore``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ...config import SlingDroneConfig
from ..aim import BallFlight, OnsetHistory, ShownAim
from ..fusion import BodyTracker, Fusion, JumpGate
from ..geometry import Box, Pose, Vec3, norm, sub
from ..hover_noise import HoverNoise
from ..mission import AttachmentTracker, FlightTimer
from ..pull_gate import Deadband
from ..release import ReleaseDetector
from ..safety import arena_box, clip_to_geofence, geofence, plan_fence
from ..snapshot import Mode, Transition
from ..trajectory_types import Trajectory
from ..vehicle import DroneCommand, FlightPlan, Grip, Telemetry

VELOCITY_WINDOW_S = 0.05  # fusion's least-squares window (see fusion.py)


@dataclass(slots=True)
class CoreCounters:
    """Inputs the core refused to act on, by kind (mutable, for health and tests)."""

    bad_inputs: int = 0  # malformed mocap/telemetry values, stale or duplicate telemetry
    telemetry_nonfinite: int = 0  # of those, telemetry with a NaN/inf position or orientation
    bad_ticks: int = 0  # non-finite or backwards tick times (run at the last good time)
    refused: int = 0  # operator requests answered with a reason
    internal_errors: int = 0  # IllegalTransition raised inside tick (a bug, never a crash)
    plan_errors: int = 0  # flight plans flightplan refused (PlanError)
    predict_errors: int = 0  # pulls ballistics refused (ValueError): no trajectory shown


@dataclass(frozen=True, slots=True)
class Options:
    """Operator-switchable pointing options (SetOptionsRequest replaces them)."""

    placement_mode: bool
    ball_mode: bool
    pointing: str


@dataclass(slots=True)
class CoreState:
    """The core's one mutable state; build it with :meth:`initial`."""

    config: SlingDroneConfig
    fence: Box  # the geofence every trajectory and setpoint is clipped to
    plan_fence: Box  # throw plans: the fence less the vehicle's tracking allowance
    arena: Box
    fusion: Fusion
    p_des: Vec3
    options: Options
    detector: ReleaseDetector
    attach: AttachmentTracker
    hover_noise: HoverNoise  # the drone's own hover, measured while in HOVER
    deadband: Deadband  # this hover's thresholds; frozen from aim entry until the next hover
    mode: Mode = Mode.IDLE
    mode_t0_s: float = 0.0
    commands: list[DroneCommand] = field(default_factory=list)  # drained by the API
    transitions: list[Transition] = field(default_factory=list)  # drained by the API
    last_transition: Transition | None = None
    telemetry: Telemetry | None = None  # the newest finite sample
    telemetry_t_s: float = -math.inf  # ... and its time: telemetry is fresh from this
    telemetry_first_t_s: float = -math.inf  # the first sample of any kind (an all-NaN link ages)
    telemetry_in_t_s: float = -math.inf  # the newest sample of any kind (order check)
    clock_stuck_s: float = 0.0  # consecutive NaN/backwards ticks × the tick period
    mismatch_since_s: float | None = None  # mocap and telemetry position disagree since
    fence_out_since_s: float | None = None  # measured beyond fence_hold_m since
    tracking_doubt: str | None = None  # why this flight lands on tracking (F1/F2): no pose to the vehicle
    takeoff_from_z_m: float = 0.0  # where mocap saw the drone when the take-off was commanded
    history: OnsetHistory = field(default_factory=OnsetHistory)
    live: ShownAim | None = None  # this aim's latest shown trajectory/target
    frozen: Trajectory | None = None  # the released trajectory
    launch_plan: FlightPlan | None = None  # the frozen trajectory's plan, made at RELEASED entry
    launch_refusal: str = ""  # why flightplan refused to plan it (PlanError), if it did
    launch_clip: str = ""  # where the throw left the plan fence, if it did (said at launch)
    ball: BallFlight | None = None
    flight: FlightTimer = FlightTimer(0.0, None)  # the plan being flown and since when
    end_object: str | None = None  # object the flown trajectory ends on
    end_object_z_m: float = 0.0
    grip_closed: bool = False
    pull_armed: bool = False  # aiming needs |D| inside the deadband once after each HOVER entry
    pull_since_s: float | None = None  # a pull beyond the thresholds since (HOVER's dwell)
    pull_since_m: float = 0.0  # |D − offset| when that dwell started
    settled_t_s: float = -math.inf  # HOVER: no aim before this (the drone came back fast)
    stroke_from_m: float | None = None  # |D − offset| where the current fast return began
    off_spot: bool = False  # holding away from p_des after stale inputs
    counters: CoreCounters = field(default_factory=CoreCounters)
    # Read many times a tick and a frame, so kept once found: the drone's tracker (fusion
    # never drops one) and which bodies are objects (the config decides, per name).
    drone_tracker_found: BodyTracker | None = None
    object_names: dict[str, bool] = field(default_factory=dict)

    @classmethod
    def initial(cls, config: SlingDroneConfig) -> CoreState:
        """IDLE at the configured hover point (clipped to the geofence), options as configured."""
        s, safety = config.slingshot, config.safety
        fence = geofence(config.arena)
        gate = JumpGate(safety.jump_limit_m, safety.jump_confirm_frames, safety.jump_speed_mps,
                        safety.jump_noise_m, 1.0 / config.mocap.rate_hz)
        return cls(
            config=config,
            fence=fence,
            plan_fence=plan_fence(fence, safety.fence_plan_margin_m),
            arena=arena_box(config.arena),
            fusion=Fusion(VELOCITY_WINDOW_S, safety.mocap_stale_s, {config.mocap.drone_body: gate}),
            p_des=clip_to_geofence(s.hover_m, fence).position_m,
            options=Options(s.placement_mode, s.ball_mode, s.pointing),
            detector=ReleaseDetector(s.release_speed_mps, s.release_samples, s.min_aim_s,
                                     s.deadband_m - s.hysteresis_m),
            attach=AttachmentTracker(config.grab.pick_radius_m, config.grab.pick_height_m),
            hover_noise=HoverNoise(s.jitter_window_s),
            deadband=Deadband(s.deadband_m),
        )

    # ----- the two writes that keep fields in step -----

    def send(self, cmd: DroneCommand) -> None:
        self.commands.append(cmd)

    def open_gripper(self) -> None:
        if self.grip_closed:
            self.send(Grip(closed=False))
            self.grip_closed = False
            self.attach.reset()

    def close_gripper(self) -> None:
        self.send(Grip(closed=True))
        self.grip_closed = True
        self.attach.reset()

    # ----- queries -----

    def holding(self) -> str | None:
        return self.attach.holding if self.grip_closed else None

    def drone_tracker(self) -> BodyTracker | None:
        tracker = self.drone_tracker_found
        if tracker is None:
            tracker = self.drone_tracker_found = self.fusion.get(self.config.mocap.drone_body)
        return tracker

    def drone_pose(self) -> Pose | None:
        tracker = self.drone_tracker()
        return tracker.pose if tracker is not None else None

    def drone_velocity_mps(self) -> Vec3:
        """The drone's filtered mocap velocity, zero before it was seen (fitted on demand)."""
        tracker = self.drone_tracker()
        return tracker.velocity_mps if tracker is not None else (0.0, 0.0, 0.0)

    def current_position(self) -> Vec3:
        """Best known position: mocap, else telemetry, else p_des."""
        drone = self.drone_pose()
        if drone is not None:
            return drone.position_m
        return self.telemetry.position_m if self.telemetry else self.p_des

    def fresh_position(self, name: str, t_s: float) -> Vec3 | None:
        """Where body ``name`` is, if mocap saw it within the stale limit (else None)."""
        tracker = self.fusion.get(name)
        if tracker is None:
            return None
        pose = tracker.pose
        # tracker.age_s(t_s) > limit, written out (the limit is > 0): runs several times a tick
        if pose is None or t_s - tracker.last_t_s > self.config.safety.mocap_stale_s:
            return None
        return pose.position_m

    def distance_to_p_des(self) -> float:
        drone = self.drone_pose()
        return norm(sub(drone.position_m, self.p_des)) if drone else math.inf

    def telemetry_since_s(self) -> float:
        """Where telemetry's age counts from: its newest finite sample, else its first sample
        (a link that only ever sent NaN goes stale), else -inf (it never reported)."""
        return self.telemetry_t_s if math.isfinite(self.telemetry_t_s) else self.telemetry_first_t_s

    def battery_v(self) -> float:
        return self.telemetry.battery_v if self.telemetry else math.nan

    def is_object(self, name: str) -> bool:
        known = self.object_names.get(name)
        if known is None:
            mocap = self.config.mocap
            if mocap.object_bodies:
                known = name in mocap.object_bodies
            else:
                known = name not in (mocap.drone_body, mocap.hand_body, mocap.holder_body)
            self.object_names[name] = known
        return known

    def object_poses(self) -> dict[str, Pose]:
        out = {}
        is_object = self.is_object
        for name, tracker in self.fusion.trackers():
            pose = tracker.pose
            if pose is not None and is_object(name):
                out[name] = pose
        return out
