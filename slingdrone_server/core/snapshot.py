"""What the core publishes each tick: one immutable snapshot every output renders from.

Outputs (viewer, feed, recorder) never reach into the core; they get this value.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

from .geometry import Pose, Vec3
from .trajectory_types import Trajectory


class Mode(str, Enum):
    IDLE = "IDLE"
    TAKEOFF = "TAKEOFF"
    HOVER = "HOVER"
    SLINGSHOT = "SLINGSHOT"
    RELEASED = "RELEASED"
    PROJECTILE = "PROJECTILE"
    SEARCH = "SEARCH"
    RETURN = "RETURN"
    DELIVER = "DELIVER"
    LANDING = "LANDING"
    ESTOP = "ESTOP"


@dataclass(frozen=True, slots=True)
class Transition:
    """One mode change, always with the reason a person can read (e.g. 'release: v=…')."""

    t_s: float
    from_mode: Mode
    to_mode: Mode
    reason: str


@dataclass(frozen=True, slots=True)
class Health:
    """Freshness and rates of the inputs, for the GUI panel and the feed."""

    mocap_rate_hz: float = 0.0
    mocap_age_s: float = float("inf")
    telemetry_age_s: float = float("inf")
    mocap_ok: bool = False
    link_ok: bool = False


@dataclass(frozen=True, slots=True)
class Snapshot:
    t_s: float
    mode: Mode
    hover_m: Vec3  # p_des
    drone: Pose | None
    drone_velocity_mps: Vec3
    hand: Pose | None
    holder: Pose | None
    objects: dict[str, Pose] = field(default_factory=dict)
    displacement_m: Vec3 = (0.0, 0.0, 0.0)  # D = p - p_des
    displacement_norm_m: float = 0.0
    pull_force_n: float = 0.0
    trajectory: Trajectory | None = None
    trajectory_frozen: bool = False
    target_m: Vec3 | None = None  # where the trajectory ends
    target_object: str | None = None
    ground_goal_m: Vec3 | None = None
    ball_m: Vec3 | None = None  # ball mode: the virtual ball's position while it flies
    holding: str | None = None  # object in the gripper
    battery_v: float = float("nan")
    health: Health = Health()
    placement_mode: bool = False
    ball_mode: bool = False
    last_transition: Transition | None = None
