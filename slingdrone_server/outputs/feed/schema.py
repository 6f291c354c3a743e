"""The feed's one wire schema: ROS-shaped frozen dataclasses (their one codec is in ``codec.py``).

Every JSON object the feed sends is a dataclass from this file turned into JSON by
:func:`encode_frame`, so a headset (Unity ROS#, roslibjs, roslibpy) sees exactly the ROS 2
shapes named in ``ros_type`` (``builtin_interfaces/Time`` is {sec, nanosec}). JSON has no
NaN/inf, so non-finite floats go out as ``null`` instead of producing invalid JSON.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from ...core.geometry import Pose, Quat, Vec3
from ...errors import MalformedFeedMessage
from .codec import MAX_INT_LIST, from_wire, omit_none, wire_name
from .codec import encode_frame as encode_frame  # re-exported: the schema and its one codec
from .codec import to_wire as to_wire

FRAME_ID = "world"  # every pose is T_world_body, world Z up, metres

STATE = "/slingdrone/state"
DRONE_POSE = "/slingdrone/drone/pose"
HAND_POSE = "/slingdrone/hand/pose"
HOLDER_POSE = "/slingdrone/holder/pose"
OBJECTS = "/slingdrone/objects"
TRAJECTORY = "/slingdrone/trajectory"
TARGET = "/slingdrone/target"
GROUND_GOAL = "/slingdrone/ground_goal"
BALL = "/slingdrone/ball"
ALIGNMENT = "/slingdrone/xr/alignment"  # published by a headset, relayed to every subscriber
STUDY_TARGET = "/slingdrone/study/target"  # the study's open trial (not TARGET: the trajectory's end)
STUDY_QUESTIONNAIRE = "/slingdrone/study/questionnaire"
STUDY_ANSWERS = "/slingdrone/study/answers"  # published by a headset page, handed to the study
XR_CHILD_FRAME = "xr_local_floor"  # the headset's local-floor space, axes mapped to Z up


@dataclass(frozen=True, slots=True)
class Time:
    ros_type: ClassVar[str] = "builtin_interfaces/Time"
    sec: int
    nanosec: int

    @staticmethod
    def from_seconds(t_s: float) -> Time:
        if not math.isfinite(t_s) or t_s < 0:
            return Time(0, 0)
        sec = math.floor(t_s)
        return Time(sec, min(round((t_s - sec) * 1e9), 999_999_999))


@dataclass(frozen=True, slots=True)
class Header:
    ros_type: ClassVar[str] = "std_msgs/Header"
    stamp: Time
    frame_id: str = FRAME_ID


@dataclass(frozen=True, slots=True)
class Point:
    ros_type: ClassVar[str] = "geometry_msgs/Point"
    x: float
    y: float
    z: float

    @staticmethod
    def of(v: Vec3) -> Point:
        return Point(*v)


@dataclass(frozen=True, slots=True)
class Quaternion:
    ros_type: ClassVar[str] = "geometry_msgs/Quaternion"
    x: float
    y: float
    z: float
    w: float


@dataclass(frozen=True, slots=True)
class PoseMsg:
    ros_type: ClassVar[str] = "geometry_msgs/Pose"
    position: Point
    orientation: Quaternion

    @staticmethod
    def of(pose: Pose) -> PoseMsg:
        return PoseMsg(Point.of(pose.position_m), Quaternion(*pose.orientation))


@dataclass(frozen=True, slots=True)
class PoseStamped:
    ros_type: ClassVar[str] = "geometry_msgs/PoseStamped"
    header: Header
    pose: PoseMsg


@dataclass(frozen=True, slots=True)
class PointStamped:
    ros_type: ClassVar[str] = "geometry_msgs/PointStamped"
    header: Header
    point: Point


@dataclass(frozen=True, slots=True)
class Path:
    """nav_msgs/Path; each pose's stamp is when the ball would be there (t + flight time)."""

    ros_type: ClassVar[str] = "nav_msgs/Path"
    header: Header
    poses: tuple[PoseStamped, ...]


@dataclass(frozen=True, slots=True)
class TransitionMsg:
    ros_type: ClassVar[str] = "slingdrone_msgs/Transition"
    stamp: Time
    from_mode: str = wire_name("from")
    to_mode: str = wire_name("to")
    reason: str = ""


@dataclass(frozen=True, slots=True)
class AimGateMsg:
    """slingdrone_msgs/AimGate: the effective aiming thresholds (``core.snapshot.AimGate``).

    null = that body is not tracked (hand_near, leash_length_m, leash_slack)."""

    ros_type: ClassVar[str] = "slingdrone_msgs/AimGate"
    deadband_m: float  # effective δd: max(paper δd, jitter factor × measured jitter)
    hysteresis_m: float
    offset: Point  # where the drone rests on its own, relative to p_des
    jitter_m: float
    pull_m: float  # |D − offset|, what the thresholds are compared with
    dwell_s: float
    release_speed_mps: float  # δv
    hand_near: bool | None
    leash_length_m: float | None
    leash_slack: bool | None


@dataclass(frozen=True, slots=True)
class SafetyHealth:
    """slingdrone_msgs/SafetyHealth: the safety rules' own counters (docs/safety.md, F1-F4, F7)."""

    ros_type: ClassVar[str] = "slingdrone_msgs/SafetyHealth"
    mocap_jumps: int  # drone samples held back as tracking jumps
    jump_pending_m: float  # the jump held back now (0: none)
    telemetry_nonfinite: int  # telemetry samples with a NaN/inf pose
    bad_ticks: int  # NaN or backwards ticks
    pose_mismatch_m: float | None  # |mocap − telemetry position|; null: unknown
    fence_excess_m: float  # how far the drone is beyond the geofence


@dataclass(frozen=True, slots=True)
class State:
    """slingdrone_msgs/State: what the headset's HUD shows. Empty string = none (ROS has no null)."""

    ros_type: ClassVar[str] = "slingdrone_msgs/State"
    header: Header
    mode: str
    hover: Point  # p_des
    displacement: Point  # D = p - p_des, geometry_msgs/Vector3 shape
    displacement_norm_m: float
    pull_force_n: float
    battery_v: float
    mocap_ok: bool
    link_ok: bool
    mocap_rate_hz: float
    placement_mode: bool
    ball_mode: bool
    holding: str
    target_object: str
    trajectory_frozen: bool
    last_transition: TransitionMsg
    aim_gate: AimGateMsg
    safety: SafetyHealth


@dataclass(frozen=True, slots=True)
class NamedPose:
    ros_type: ClassVar[str] = "slingdrone_msgs/NamedPose"
    name: str
    pose: PoseMsg


@dataclass(frozen=True, slots=True)
class Objects:
    ros_type: ClassVar[str] = "slingdrone_msgs/Objects"
    header: Header
    objects: tuple[NamedPose, ...]


@dataclass(frozen=True, slots=True)
class Transform:
    ros_type: ClassVar[str] = "geometry_msgs/Transform"
    translation: Point  # geometry_msgs/Vector3 shape
    rotation: Quaternion


@dataclass(frozen=True, slots=True)
class Alignment:
    """slingdrone_msgs/Alignment: T_world_xr solved by a headset (TransformStamped + residual).

    ``transform`` maps a point of ``child_frame_id`` (the headset's local-floor space with its
    axes mapped to Z up: x, -z, y) into the mocap world; ``rms_m``/``max_m`` are the fit's
    residuals over ``points`` touch points (0 points: from a mocap-tracked headset body).
    """

    ros_type: ClassVar[str] = "slingdrone_msgs/Alignment"
    header: Header
    child_frame_id: str
    transform: Transform
    rms_m: float
    max_m: float
    points: int


@dataclass(frozen=True, slots=True)
class StudyTarget:
    """slingdrone_msgs/StudyTarget: the spot the open trial asks for, labelled "target k/N".

    Sent every tick while a study runs; ``active`` false = no target shown (between trials).
    """

    ros_type: ClassVar[str] = "slingdrone_msgs/StudyTarget"
    header: Header
    active: bool
    trial: int  # k, 1-based (0 when inactive)
    trials: int  # N
    point: Point
    label: str


@dataclass(frozen=True, slots=True)
class Questionnaire:
    """slingdrone_msgs/Questionnaire: the end-of-session questionnaire on offer (``open`` false: none).

    ``statements`` are by index; ``order`` is the random order to offer them in; answers go
    back as :class:`QuestionnaireAnswers` naming this ``sheet``.
    """

    ros_type: ClassVar[str] = "slingdrone_msgs/Questionnaire"
    header: Header
    open: bool
    sheet: str
    statements: tuple[str, ...]
    order: tuple[int, ...]
    scale_min: int
    scale_max: int


@dataclass(frozen=True, slots=True)
class QuestionnaireAnswers:
    """slingdrone_msgs/QuestionnaireAnswers (client → feed): ``answers[i]`` rates statement i,
    0 = skipped (ROS has no null); all zeros skips the questionnaire."""

    ros_type: ClassVar[str] = "slingdrone_msgs/QuestionnaireAnswers"
    header: Header
    sheet: str
    answers: tuple[int, ...]


FeedMessage = State | PoseStamped | Objects | Path | PointStamped | Alignment | StudyTarget | Questionnaire

# Every topic the feed publishes, with its one message type (subscribers may name it).
TOPIC_TYPES: dict[str, str] = {
    STATE: State.ros_type,
    DRONE_POSE: PoseStamped.ros_type,
    HAND_POSE: PoseStamped.ros_type,
    HOLDER_POSE: PoseStamped.ros_type,
    OBJECTS: Objects.ros_type,
    TRAJECTORY: Path.ros_type,
    TARGET: PointStamped.ros_type,
    GROUND_GOAL: PointStamped.ros_type,
    BALL: PointStamped.ros_type,
}
# Topics a client publishes that the feed relays to every subscriber (latest value only).
RELAYED_TYPES: dict[str, str] = {ALIGNMENT: Alignment.ros_type}
# Topics the feed publishes from outside the snapshot (the study sets their latest message,
# ``FeedOutput.set_latched``), offered every tick like the relayed ones.
LATCHED_TYPES: dict[str, str] = {STUDY_TARGET: StudyTarget.ros_type, STUDY_QUESTIONNAIRE: Questionnaire.ros_type}
MAX_ANSWERS = MAX_INT_LIST  # a sheet is 8 ratings: anything much longer is not one
MAX_SHEET_CHARS = 200


@dataclass(frozen=True, slots=True)
class XrPageConfig:
    """The values of the /slingdrone/xr/config service: what the XR page needs that no topic carries."""

    arena_min: Point
    arena_max: Point
    dash_length_m: float
    object_radius_m: float
    hand_source: str  # "auto" | "controller" | "mocap"
    headset_body: str  # mocap body tracking the headset ("" = align by touching the drone)


# --- protocol frames (server → client) -------------------------------------------------


@dataclass(frozen=True, slots=True)
class PublishFrame:
    op: ClassVar[str] = "publish"
    topic: str
    msg: FeedMessage


@dataclass(frozen=True, slots=True)
class ServiceResponseFrame:
    op: ClassVar[str] = "service_response"
    service: str
    values: Mapping[str, Any] | XrPageConfig
    result: bool
    id: Any = omit_none()  # the caller's id, echoed verbatim


@dataclass(frozen=True, slots=True)
class StatusFrame:
    op: ClassVar[str] = "status"
    level: str
    msg: str
    id: Any = omit_none()


Frame = PublishFrame | ServiceResponseFrame | StatusFrame


def pose_from_wire(msg: Any) -> Pose:
    """A client's geometry_msgs/PoseStamped → Pose (unit quaternion), checked field by field.

    The header is optional (ROS 1 clients send {secs, nsecs}); if present its frame must be
    ours, because the core only knows the world frame.
    """
    if not isinstance(msg, dict):
        raise MalformedFeedMessage(f"msg must be an object, got {type(msg).__name__}")
    header = msg.get("header", {})
    frame_id = header.get("frame_id", "") if isinstance(header, dict) else None
    if frame_id not in ("", FRAME_ID):
        raise MalformedFeedMessage(f"msg.header.frame_id must be {FRAME_ID!r}, got {frame_id!r:.40}")
    pose: PoseMsg = from_wire(PoseMsg, msg.get("pose"), "msg.pose")
    p = pose.position
    return Pose((p.x, p.y, p.z), _unit(pose.orientation, "msg.pose.orientation"))


def alignment_from_wire(msg: Any) -> Alignment:
    """A headset's slingdrone_msgs/Alignment, checked: our frames, unit rotation, residuals ≥ 0."""
    a: Alignment = from_wire(Alignment, msg)
    if a.header.frame_id != FRAME_ID or a.child_frame_id != XR_CHILD_FRAME:
        raise MalformedFeedMessage(f"alignment must map {XR_CHILD_FRAME!r} into {FRAME_ID!r}")
    if min(a.rms_m, a.max_m, a.points) < 0:
        raise MalformedFeedMessage("alignment residuals and point count must be ≥ 0")
    unit = Quaternion(*_unit(a.transform.rotation, "msg.transform.rotation"))
    return dataclasses.replace(a, transform=Transform(a.transform.translation, unit))


def answers_from_wire(msg: Any) -> QuestionnaireAnswers:
    """A headset's slingdrone_msgs/QuestionnaireAnswers, checked for shape: a short sheet id and
    ratings ≥ 0 (the study checks them against its open sheet and its scale)."""
    a: QuestionnaireAnswers = from_wire(QuestionnaireAnswers, msg)
    if len(a.sheet) > MAX_SHEET_CHARS:
        raise MalformedFeedMessage(f"msg.sheet is longer than {MAX_SHEET_CHARS} characters")
    if any(v < 0 for v in a.answers):
        raise MalformedFeedMessage("msg.answers must be ratings ≥ 0 (0 = skipped)")
    return a


@dataclass(frozen=True, slots=True)
class Inbound:
    """A topic clients publish for the Python side (not relayed): its type and strict decoder."""

    ros_type: str
    decode: Callable[[Any], Any]


# Client topics the feed decodes and hands to ``FeedOutput.inbound_sinks`` (a bad message is a
# status error, counted in ``FeedStats.errors``, and goes no further).
INBOUND: dict[str, Inbound] = {STUDY_ANSWERS: Inbound(QuestionnaireAnswers.ros_type, answers_from_wire)}


def _unit(q: Quaternion, where: str) -> Quat:
    n = math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w)
    if not 1e-6 < n < 1e6:
        raise MalformedFeedMessage(f"{where} must be a non-zero quaternion")
    return (q.x / n, q.y / n, q.z / n, q.w / n)
