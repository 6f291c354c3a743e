"""NatNet FRAMEOFDATA (message 7) for NatNet 3.x, 4.0 and >= 4.1: a pure codec.

Payload layout (little-endian; ``[size]`` = i32 byte size of the items, NatNet >= 4.1 only)::

    i32 frame number
    i32 n marker sets [size], each: name\\0, i32 n, n x 3 f32
    i32 n legacy unlabeled markers [size], n x 3 f32
    i32 n rigid bodies [size], each: i32 id, 3 f32 pos, 4 f32 qx qy qz qw, f32 mean error, i16 params
    i32 n skeletons [size], each: i32 id, i32 n, n rigid bodies as above
    i32 n assets, i32 size, assets                       (NatNet >= 4.1; skipped by size)
    i32 n labeled markers [size], each: i32 id (model << 16 | marker), 3 f32, f32 size, i16 params,
                                        f32 residual
    i32 n force plates [size], i32 n devices [size], each: i32 id, i32 n channels,
                                        each channel: i32 n frames, n f32
    u32 timecode, u32 subframe, f64 timestamp (s), u64 mid-exposure, u64 data received,
    u64 transmit (clock ticks), [u32 precision s, u32 fraction (NatNet >= 4.1)], i16 params,
    i32 end-of-data tag

Decoding must consume the payload exactly and every ``[size]`` must match what it covers;
anything else is a MalformedDatagram (a layout we misread must never become a pose).
Positions and quaternions stay in Motive's frame here; :func:`world_bodies` converts.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TypeVar

from ..core.geometry import Pose, Quat, Vec3
from ..errors import MalformedDatagram
from .natnet import I32, VEC3, Cursor, MessageId, Version, cstr_bytes, has_section_sizes
from .natnet import motive_to_world, pack_message

_RIGID_BODY = struct.Struct("<i3f4ffh")  # 38 B
_LABELED_MARKER = struct.Struct("<I3ffhf")  # 26 B; the id's bits read unsigned
_ASSETS = struct.Struct("<ii")  # count, byte size (NatNet >= 4.1)
_F32 = struct.Struct("<f")
_SUFFIX = struct.Struct("<IIdQQQ")  # timecode, subframe, timestamp, three clock stamps
_PRECISION = struct.Struct("<II")  # NatNet >= 4.1
_TAIL = struct.Struct("<hi")  # frame params, end-of-data tag
TRACKING_VALID = 0x01  # rigid body params bit 0
QUAT_NORM_TOLERANCE = 1e-3

_T = TypeVar("_T")


@dataclass(frozen=True, slots=True)
class RigidBody:
    id: int
    position_m: Vec3
    orientation: Quat  # (qx, qy, qz, qw)
    mean_error_m: float
    params: int

    @property
    def tracking_valid(self) -> bool:
        return bool(self.params & TRACKING_VALID)


@dataclass(frozen=True, slots=True)
class MarkerSet:
    name: str
    markers_m: tuple[Vec3, ...]


@dataclass(frozen=True, slots=True)
class Skeleton:
    id: int
    bones: tuple[RigidBody, ...]


@dataclass(frozen=True, slots=True)
class LabeledMarker:
    model_id: int
    marker_id: int
    position_m: Vec3
    size_m: float
    params: int  # 0x01 occluded, 0x02 point-cloud solved, 0x04 model solved, 0x08 has model, ...
    residual: float

    @property
    def occluded(self) -> bool:
        return bool(self.params & 0x01)


@dataclass(frozen=True, slots=True)
class AnalogData:
    """A force plate or device: per channel, the samples taken during this mocap frame."""

    id: int
    channels: tuple[tuple[float, ...], ...]


@dataclass(frozen=True, slots=True)
class FrameOfData:
    frame_number: int
    marker_sets: tuple[MarkerSet, ...] = ()
    unlabeled_markers_m: tuple[Vec3, ...] = ()
    rigid_bodies: tuple[RigidBody, ...] = ()
    skeletons: tuple[Skeleton, ...] = ()
    labeled_markers: tuple[LabeledMarker, ...] = ()
    force_plates: tuple[AnalogData, ...] = ()
    devices: tuple[AnalogData, ...] = ()
    timecode: int = 0
    timecode_subframe: int = 0
    timestamp_s: float = 0.0  # Motive's software clock
    mid_exposure_ticks: int = 0
    data_received_ticks: int = 0
    transmit_ticks: int = 0
    precision_timestamp: tuple[int, int] = (0, 0)  # (s, fraction); NatNet >= 4.1
    params: int = 0  # 0x01 recording, 0x02 tracked models changed
    end_tag: int = 0


def decode_frame(payload: bytes, version: Version) -> FrameOfData:
    """Decode a FRAMEOFDATA payload (the message without its 4-byte header)."""
    if version < (3, 0):
        raise MalformedDatagram(f"natnet: NatNet {version} frames are not supported (need >= 3.0)")
    cur = Cursor(payload)
    (frame_number,) = cur.take(I32)
    marker_sets = _section(cur, version, "marker set", 5, _read_marker_set)
    unlabeled = _section(cur, version, "unlabeled marker", VEC3.size, lambda c: c.take(VEC3))
    bodies = _section(cur, version, "rigid body", _RIGID_BODY.size, _read_rigid_body)
    skeletons = _section(cur, version, "skeleton", 8, _read_skeleton)
    if has_section_sizes(version):  # assets are not used: skipped by their size
        _, assets_size = cur.take(_ASSETS)
        cur.skip(assets_size)
    labeled = _section(cur, version, "labeled marker", _LABELED_MARKER.size, _read_labeled_marker)
    plates = _section(cur, version, "force plate", 8, _read_analog)
    devices = _section(cur, version, "device", 8, _read_analog)
    timecode, subframe, timestamp_s, mid, received, transmit = cur.take(_SUFFIX)
    precision = cur.take(_PRECISION) if has_section_sizes(version) else (0, 0)
    params, end_tag = cur.take(_TAIL)
    if cur.remaining:
        raise MalformedDatagram(f"natnet: {cur.remaining} B left after the end of a frame")
    return FrameOfData(
        frame_number, marker_sets, unlabeled, bodies, skeletons, labeled, plates, devices,
        timecode, subframe, timestamp_s, mid, received, transmit, precision, params, end_tag,
    )  # fmt: skip


def _section(
    cur: Cursor, version: Version, what: str, min_bytes: int, read: Callable[[Cursor], _T]
) -> tuple[_T, ...]:
    n = cur.count(what, min_bytes)
    end = cur.section(version)
    items = tuple(read(cur) for _ in range(n))
    cur.expect_at(end, f"{what} section")
    return items


def _read_marker_set(cur: Cursor) -> MarkerSet:
    name = cur.cstr()
    n = cur.count("marker", VEC3.size)
    return MarkerSet(name, tuple(cur.take(VEC3) for _ in range(n)))


def _read_rigid_body(cur: Cursor) -> RigidBody:
    rb_id, x, y, z, qx, qy, qz, qw, error, params = cur.take(_RIGID_BODY)
    return RigidBody(rb_id, (x, y, z), (qx, qy, qz, qw), error, params)


def _read_skeleton(cur: Cursor) -> Skeleton:
    (skeleton_id,) = cur.take(I32)
    n = cur.count("skeleton bone", _RIGID_BODY.size)
    return Skeleton(skeleton_id, tuple(_read_rigid_body(cur) for _ in range(n)))


def _read_labeled_marker(cur: Cursor) -> LabeledMarker:
    marker, x, y, z, size, params, residual = cur.take(_LABELED_MARKER)
    return LabeledMarker(marker >> 16, marker & 0xFFFF, (x, y, z), size, params, residual)


def _read_analog(cur: Cursor) -> AnalogData:
    (device_id,) = cur.take(I32)
    channels = []
    for _ in range(cur.count("analog channel", 4)):
        n = cur.count("analog sample", _F32.size)
        channels.append(tuple(cur.take(_F32)[0] for _ in range(n)))
    return AnalogData(device_id, tuple(channels))


def encode_frame(frame: FrameOfData, version: Version) -> bytes:
    """A whole FRAMEOFDATA message in the layout of ``version`` (>= 3.0); assets are empty."""
    if version < (3, 0):
        raise ValueError(f"natnet: cannot encode NatNet {version} frames (need >= 3.0)")
    sized = has_section_sizes(version)

    def section(items: tuple, write) -> bytes:
        body = b"".join(write(item) for item in items)
        return I32.pack(len(items)) + (I32.pack(len(body)) if sized else b"") + body

    parts = [
        I32.pack(frame.frame_number),
        section(frame.marker_sets, _write_marker_set),
        section(frame.unlabeled_markers_m, lambda p: VEC3.pack(*p)),
        section(frame.rigid_bodies, _write_rigid_body),
        section(frame.skeletons, _write_skeleton),
        section((), bytes) if sized else b"",  # assets
        section(frame.labeled_markers, _write_labeled_marker),
        section(frame.force_plates, _write_analog),
        section(frame.devices, _write_analog),
        _SUFFIX.pack(
            frame.timecode, frame.timecode_subframe, frame.timestamp_s,
            frame.mid_exposure_ticks, frame.data_received_ticks, frame.transmit_ticks,
        ),  # fmt: skip
        _PRECISION.pack(*frame.precision_timestamp) if sized else b"",
        _TAIL.pack(frame.params, frame.end_tag),
    ]
    return pack_message(MessageId.FRAMEOFDATA, b"".join(parts))


def _write_marker_set(ms: MarkerSet) -> bytes:
    return cstr_bytes(ms.name) + I32.pack(len(ms.markers_m)) + b"".join(VEC3.pack(*p) for p in ms.markers_m)


def _write_rigid_body(rb: RigidBody) -> bytes:
    return _RIGID_BODY.pack(rb.id, *rb.position_m, *rb.orientation, rb.mean_error_m, rb.params)


def _write_skeleton(sk: Skeleton) -> bytes:
    return I32.pack(sk.id) + I32.pack(len(sk.bones)) + b"".join(map(_write_rigid_body, sk.bones))


def _write_labeled_marker(m: LabeledMarker) -> bytes:
    marker = (m.model_id << 16) | m.marker_id
    return _LABELED_MARKER.pack(marker, *m.position_m, m.size_m, m.params, m.residual)


def _write_analog(a: AnalogData) -> bytes:
    channels = b"".join(I32.pack(len(ch)) + b"".join(_F32.pack(v) for v in ch) for ch in a.channels)
    return I32.pack(a.id) + I32.pack(len(a.channels)) + channels


def world_bodies(frame: FrameOfData, names: Mapping[int, str], up_axis: str = "y") -> dict[str, Pose]:
    """Tracking-valid rigid bodies as {name: world pose}; an id without a name is keyed by its
    decimal id. A valid body with a non-finite pose or a quaternion that is not unit length
    (beyond float32 rounding) makes the frame malformed: it must never reach the core."""
    bodies: dict[str, Pose] = {}
    seen: set[int] = set()
    for rb in frame.rigid_bodies:
        if rb.id in seen:
            raise MalformedDatagram(f"natnet: rigid body id {rb.id} appears twice in one frame")
        seen.add(rb.id)
        if not rb.tracking_valid:
            continue
        norm = math.sqrt(sum(q * q for q in rb.orientation))
        if not (math.isfinite(norm) and all(map(math.isfinite, rb.position_m))):
            raise MalformedDatagram(f"natnet: rigid body {rb.id} has a non-finite pose")
        if abs(norm - 1.0) > QUAT_NORM_TOLERANCE:
            raise MalformedDatagram(f"natnet: rigid body {rb.id} quaternion norm {norm:.6f} is not 1")
        qx, qy, qz, qw = (q / norm for q in rb.orientation)
        bodies[names.get(rb.id, str(rb.id))] = motive_to_world(rb.position_m, (qx, qy, qz, qw), up_axis)
    return bodies
