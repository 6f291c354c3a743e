"""Foxglove's well-known channels, so a recording opens in Foxglove's 3-D panel with no plugin.

Per tick: ``/foxglove/scene`` (``foxglove.SceneUpdate``: arena, p_des, drone, hand, holder and
leash, objects, the dashed trajectory, its end, the ground goal and the ball), ``/foxglove/tf``
(``foxglove.FrameTransforms``: world → each body, and world → the headset's local floor once a
headset published its alignment), ``/foxglove/drone_pose`` (``foxglove.PoseInFrame``) and
``/foxglove/state`` (the feed's ``slingdrone_msgs/State`` as JSON, with its JSON Schema);
beside them the recorder's own ``/daemon/summary`` (:func:`tick_summary`, a
``schema.JSON_TOPICS`` channel the writer registers), which `slingdrone report` reads
instead of replaying the file.
Messages are the ``foxglove-schemas-protobuf`` classes; their schemas are the classes'
FileDescriptorSets (``mcap-protobuf-support``). Each SceneUpdate first deletes every entity,
so it is the whole scene of its tick: seeking shows the right scene without any history.
Replay does not read these channels (it re-runs the daemon from the raw inputs).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Any

from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.CubePrimitive_pb2 import CubePrimitive
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.FrameTransforms_pb2 import FrameTransforms
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Point3_pb2 import Point3
from foxglove_schemas_protobuf.Pose_pb2 import Pose as FgPose
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneEntityDeletion_pb2 import SceneEntityDeletion
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.SpherePrimitive_pb2 import SpherePrimitive
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp
from mcap_protobuf.schema import build_file_descriptor_set

from ...config import SlingDroneConfig
from ...core.ballistics.throw import dashed_segments
from ...core.geometry import Pose, Vec3, dot
from ...core.snapshot import Mode, Snapshot
from ..feed.schema import XR_CHILD_FRAME, Alignment, Header, State, Time
from ..feed.topics import state_message
from . import schema as rs
from .json_schemas import schema_document

TOPIC_SCENE = "/foxglove/scene"
TOPIC_TF = "/foxglove/tf"
TOPIC_DRONE_POSE = "/foxglove/drone_pose"
TOPIC_STATE = "/foxglove/state"
WORLD_FRAME = "world"
STATE_SCHEMA_NAME = "slingdrone_msgs.State"

# The viewer's colours (outputs/viewer/scene.py), as Foxglove's RGBA in 0..1.
Rgba = tuple[float, float, float, float]
ARENA_RGBA: Rgba = (0.43, 0.43, 0.43, 1.0)
HOVER_RGBA: Rgba = (0.0, 0.78, 0.31, 1.0)
DRONE_RGBA: Rgba = (0.12, 0.31, 1.0, 1.0)
HAND_RGBA: Rgba = (0.94, 0.75, 0.59, 1.0)
HOLDER_RGBA: Rgba = (0.59, 0.31, 0.08, 1.0)
LEASH_RGBA: Rgba = (0.27, 0.27, 0.27, 1.0)
OBJECT_RGBA: Rgba = (0.0, 0.67, 0.67, 1.0)
TARGET_OBJECT_RGBA: Rgba = (1.0, 0.9, 0.0, 1.0)
HELD_OBJECT_RGBA: Rgba = (0.0, 0.86, 0.0, 1.0)
TRAJECTORY_RGBA: Rgba = (1.0, 0.0, 1.0, 1.0)
FROZEN_TRAJECTORY_RGBA: Rgba = (1.0, 0.47, 0.0, 1.0)
END_RGBA: Rgba = (1.0, 0.24, 0.47, 1.0)
GROUND_GOAL_RGBA: Rgba = (0.0, 0.78, 1.0, 1.0)
BALL_RGBA: Rgba = (0.9, 0.12, 0.12, 1.0)
DRONE_SIZE_M: Vec3 = (0.1, 0.1, 0.03)
MARKER_M = 0.04  # p_des, hand, holder and end spheres
TRAJECTORY_THICKNESS_PX = 3.0
SUMMARY_PATH_POINTS = 40  # a thinned trajectory still draws smoothly at report scale


def thin(points: Sequence[Vec3], n: int = SUMMARY_PATH_POINTS) -> tuple[Vec3, ...]:
    """At most ``n`` evenly spaced points, first and last kept."""
    count = len(points)
    if count <= n:
        return tuple(points)
    return tuple(points[round(i * (count - 1) / (n - 1))] for i in range(n))


def tick_summary(s: Snapshot) -> rs.TickSummary:
    """The summary of one tick's snapshot."""
    d, d_norm = s.displacement_m, s.displacement_norm_m
    speed = -dot(s.drone_velocity_mps, d) / d_norm if d_norm > 0.0 else 0.0
    traj = s.trajectory
    path = thin(traj.points_m) if traj is not None and s.trajectory_frozen and s.mode is Mode.RELEASED else ()
    return rs.TickSummary(
        t_s=s.t_s, mode=s.mode, hover_m=s.hover_m,
        drone_m=s.drone.position_m if s.drone is not None else None,
        displacement_norm_m=d_norm, speed_to_p_des_mps=speed, pull_force_n=s.pull_force_n,
        end_m=s.target_m, frozen=s.trajectory_frozen, ball_m=s.ball_m,
        mocap_rate_hz=s.health.mocap_rate_hz, mocap_ok=s.health.mocap_ok, link_ok=s.health.link_ok,
        battery_v=s.battery_v, path_m=path,
    )


def proto_schema(message_class: Any) -> tuple[str, bytes]:
    """(schema name, FileDescriptorSet bytes) of a protobuf class, as MCAP stores it."""
    return message_class.DESCRIPTOR.full_name, build_file_descriptor_set(message_class).SerializeToString()


PROTO_CHANNELS: dict[str, Any] = {TOPIC_SCENE: SceneUpdate, TOPIC_TF: FrameTransforms,
                                  TOPIC_DRONE_POSE: PoseInFrame}


def state_schema() -> bytes:
    return schema_document(STATE_SCHEMA_NAME, State)


def timestamp(t_s: float) -> Timestamp:
    seconds, nanos = divmod(rs.log_time_ns(t_s), 1_000_000_000)
    return Timestamp(seconds=seconds, nanos=nanos)


def _color(rgba: Rgba) -> Color:
    return Color(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])


def _point(p: Vec3) -> Point3:
    return Point3(x=p[0], y=p[1], z=p[2])


def fg_pose(p: Pose) -> FgPose:
    """Our Pose (T_world_body; quaternion x, y, z, w) as Foxglove's."""
    q = p.orientation
    return FgPose(position=Vector3(x=p.position_m[0], y=p.position_m[1], z=p.position_m[2]),
                  orientation=Quaternion(x=q[0], y=q[1], z=q[2], w=q[3]))


def _at(p: Vec3) -> FgPose:
    return FgPose(position=Vector3(x=p[0], y=p[1], z=p[2]), orientation=Quaternion(w=1.0))


def sphere(p: Vec3, diameter_m: float, rgba: Rgba) -> SpherePrimitive:
    return SpherePrimitive(pose=_at(p), size=Vector3(x=diameter_m, y=diameter_m, z=diameter_m),
                           color=_color(rgba))


def line_list(segments: Any, rgba: Rgba) -> LinePrimitive:
    """Separate segments (a dashed line) as one LINE_LIST: points in pairs."""
    points = [_point(p) for segment in segments for p in segment]
    return LinePrimitive(type=LinePrimitive.LINE_LIST, pose=_at((0.0, 0.0, 0.0)), thickness=TRAJECTORY_THICKNESS_PX,
                         scale_invariant=True, points=points, color=_color(rgba))


def entity(t_s: float, name: str, **primitives: Any) -> SceneEntity:
    return SceneEntity(timestamp=timestamp(t_s), frame_id=WORLD_FRAME, id=name, **primitives)


def arena_edges(min_m: Vec3, max_m: Vec3) -> tuple[tuple[Vec3, Vec3], ...]:
    """The 12 edges of the arena box."""
    corners = [(x, y, z) for x in (min_m[0], max_m[0]) for y in (min_m[1], max_m[1]) for z in (min_m[2], max_m[2])]
    return tuple((a, b) for i, a in enumerate(corners) for b in corners[i + 1:]
                 if sum(u != v for u, v in zip(a, b)) == 1)


class FoxgloveChannels:
    """Turns snapshots (and headset alignments) into the Foxglove channels' messages and the
    tick summary."""

    def __init__(self, config: SlingDroneConfig) -> None:
        self._arena = arena_edges(config.arena.min_m, config.arena.max_m)
        self._dash_m = config.ballistics.dash_length_m
        self._object_diameter_m = 2.0 * config.grab.object_radius_m
        self._alignment: Alignment | None = None

    def keep_alignment(self, alignment: Alignment) -> None:
        """From now on /foxglove/tf also places the headset's local floor in the world."""
        self._alignment = alignment

    def messages(self, s: Snapshot) -> Iterator[tuple[str, bytes]]:
        """(topic, encoded message) of every Foxglove channel for one tick."""
        yield TOPIC_SCENE, self.scene(s).SerializeToString()
        yield TOPIC_TF, self.transforms(s).SerializeToString()
        if s.drone is not None:
            pose = PoseInFrame(timestamp=timestamp(s.t_s), frame_id=WORLD_FRAME, pose=fg_pose(s.drone))
            yield TOPIC_DRONE_POSE, pose.SerializeToString()
        yield TOPIC_STATE, rs.encode_json(state_message(s, Header(Time.from_seconds(s.t_s))))
        yield rs.TOPIC_SUMMARY, rs.encode_json(tick_summary(s))

    def scene(self, s: Snapshot) -> SceneUpdate:
        t = s.t_s
        entities = [entity(t, "arena", lines=[line_list(self._arena, ARENA_RGBA)]),
                    entity(t, "p_des", spheres=[sphere(s.hover_m, MARKER_M, HOVER_RGBA)])]
        if s.drone is not None:
            entities.append(entity(t, "drone", cubes=[CubePrimitive(
                pose=fg_pose(s.drone), size=Vector3(x=DRONE_SIZE_M[0], y=DRONE_SIZE_M[1], z=DRONE_SIZE_M[2]),
                color=_color(DRONE_RGBA))]))
        entities += self._bodies(s)
        if s.objects:
            entities.append(entity(t, "objects", spheres=[
                sphere(p.position_m, self._object_diameter_m, self._object_rgba(name, s))
                for name, p in sorted(s.objects.items())]))
        if s.trajectory is not None:
            rgba = FROZEN_TRAJECTORY_RGBA if s.trajectory_frozen else TRAJECTORY_RGBA
            entities.append(entity(t, "trajectory", lines=[
                line_list(dashed_segments(s.trajectory.points_m, self._dash_m), rgba)]))
        for name, point, rgba in (("end", s.target_m, END_RGBA), ("ground_goal", s.ground_goal_m, GROUND_GOAL_RGBA),
                                  ("ball", s.ball_m, BALL_RGBA)):
            if point is not None:
                entities.append(entity(t, name, spheres=[sphere(point, MARKER_M, rgba)]))
        deletion = SceneEntityDeletion(timestamp=timestamp(t), type=SceneEntityDeletion.ALL)
        return SceneUpdate(deletions=[deletion], entities=entities)

    def _bodies(self, s: Snapshot) -> list[SceneEntity]:
        out = []
        for name, pose, rgba in (("hand", s.hand, HAND_RGBA), ("holder", s.holder, HOLDER_RGBA)):
            if pose is not None:
                out.append(entity(s.t_s, name, spheres=[sphere(pose.position_m, MARKER_M, rgba)]))
        if s.holder is not None and s.drone is not None:
            leash = ((s.holder.position_m, s.drone.position_m),)
            out.append(entity(s.t_s, "leash", lines=[line_list(leash, LEASH_RGBA)]))
        return out

    @staticmethod
    def _object_rgba(name: str, s: Snapshot) -> Rgba:
        if name == s.holding:
            return HELD_OBJECT_RGBA
        return TARGET_OBJECT_RGBA if name == s.target_object else OBJECT_RGBA

    def transforms(self, s: Snapshot) -> FrameTransforms:
        stamp = timestamp(s.t_s)
        bodies = {"drone": s.drone, "hand": s.hand, "holder": s.holder, **s.objects}
        out = [FrameTransform(timestamp=stamp, parent_frame_id=WORLD_FRAME, child_frame_id=name,
                              translation=fg_pose(p).position, rotation=fg_pose(p).orientation)
               for name, p in bodies.items() if p is not None]
        a = self._alignment
        if a is not None:
            tr, q = a.transform.translation, a.transform.rotation
            out.append(FrameTransform(timestamp=stamp, parent_frame_id=WORLD_FRAME, child_frame_id=XR_CHILD_FRAME,
                                      translation=Vector3(x=tr.x, y=tr.y, z=tr.z),
                                      rotation=Quaternion(x=q.x, y=q.y, z=q.z, w=q.w)))
        return FrameTransforms(transforms=out)
