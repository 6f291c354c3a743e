"""CRTP layouts the test peer speaks, read the way the Crazyflie firmware reads them.

Written from the firmware/cflib wire formats, not by calling cflib, so a test comparing what
cflib sent with what this decodes checks the real bytes. One ``struct.Struct`` per layout.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

from slingdrone_server.core.geometry import Pose, euler_xyz_from_quat
from slingdrone_server.core.vehicle import (
    DroneCommand,
    EmergencyStop,
    ExternalPose,
    GoTo,
    Land,
    Poly4DPiece,
    Stop,
    TakeOff,
    Telemetry,
)

# ----- ports (firmware crtp.h) -----
PORT_PARAM = 0x02
PORT_COMMANDER = 0x03
PORT_MEM = 0x04
PORT_LOG = 0x05
PORT_LOCALIZATION = 0x06
PORT_COMMANDER_GENERIC = 0x07
PORT_SETPOINT_HL = 0x08
PORT_SUPERVISOR = 0x09
PORT_PLATFORM = 0x0D
PORT_LINKCTRL = 0x0F


def header(port: int, channel: int) -> int:
    """CRTP header byte; bits 2–3 are always set (legacy bootloader compatibility)."""
    return (port & 0x0F) << 4 | 0x3 << 2 | (channel & 0x03)


def split_header(byte: int) -> tuple[int, int]:
    return byte >> 4, byte & 0x03


# ----- high-level commander (firmware crtp_commander_high_level.c) -----
HL_STOP = 3
HL_GO_TO = 4
HL_START_TRAJECTORY = 5
HL_DEFINE_TRAJECTORY = 6
HL_TAKEOFF_2 = 7
HL_LAND_2 = 8
HL_GO_TO_2 = 12
HL_START_TRAJECTORY_2 = 13
TAKEOFF_LAND = struct.Struct("<BBff?f")  # cmd, group, height_m, yaw_rad, use_current_yaw, duration_s
GO_TO = struct.Struct("<BBBfffff")  # cmd, group, relative, x, y, z, yaw, duration_s
GO_TO_2 = struct.Struct("<BBBBfffff")  # cmd, group, relative, linear, x, y, z, yaw, duration_s
START_TRAJECTORY = struct.Struct("<BBBBBf")  # cmd, group, relative, reversed, id, time_scale
START_TRAJECTORY_2 = struct.Struct("<BBBBBBf")  # … relative_yaw after relative
DEFINE_TRAJECTORY = struct.Struct("<BBBBIB")  # cmd, id, location, type, offset, n_pieces
POLY4D = struct.Struct("<8f8f8f8ff")  # x, y, z, yaw coefficients (ascending), duration_s
assert POLY4D.size == 132

# ----- localization / supervisor / generic commander -----
LOC_CH_POSITION = 0
LOC_CH_GENERIC = 1
LOC_EMERGENCY_STOP = 3
LOC_EXT_POSE = 8
EXT_POS = struct.Struct("<fff")
EXT_POSE = struct.Struct("<Bfffffff")  # type, x, y, z, qx, qy, qz, qw
SUPERVISOR_CH_COMMAND = 1
SUPERVISOR_EMERGENCY_STOP = 3
GENERIC_CH_META = 1
META_NOTIFY_SETPOINT_STOP = 0
NOTIFY_SETPOINT_STOP = struct.Struct("<BI")  # meta type, remain_valid_ms

# ----- memory (firmware mem.c) -----
MEM_TYPE_TRAJ = 0x12
MEM_DETAILS = struct.Struct("<BBBI8s")  # cmd, id, type, size_bytes, 1-wire address
MEM_ADDR = struct.Struct("<BI")  # mem id, address (read/write request and reply prefix)

# ----- log and param TOCs -----
U16 = struct.Struct("<H")
TOC_INFO_V2 = struct.Struct("<BHIBB")  # cmd, n_items, crc, max_blocks, max_ops
LOG_TYPES = {1: "<B", 2: "<H", 3: "<L", 4: "<b", 5: "<h", 6: "<i", 7: "<f", 8: "<e"}
LOG_FLOAT = 7
PARAM_UINT8 = 0x08
PARAM_FLOAT = 0x06
PARAM_TYPES = {0x08: "<B", 0x09: "<H", 0x0A: "<L", 0x00: "<b", 0x01: "<h", 0x02: "<i", 0x06: "<f"}


@dataclass(frozen=True, slots=True)
class NotifySetpointStop:
    remain_valid_ms: int


@dataclass(frozen=True, slots=True)
class DefineTrajectory:
    trajectory_id: int
    offset: int
    n_pieces: int
    kind: int  # 0 = Poly4D, 1 = compressed


@dataclass(frozen=True, slots=True)
class StartTrajectory:
    trajectory_id: int
    time_scale: float
    relative_position: bool
    reversed: bool


@dataclass(frozen=True, slots=True)
class ParamSet:
    name: str
    value: float


PeerCommand = DroneCommand | NotifySetpointStop | DefineTrajectory | StartTrajectory | ParamSet
"""What a decoded packet means; vehicle commands reuse the core's own types so a sim plugs in."""


def decode_hl(data: bytes) -> PeerCommand | None:
    """A high-level-commander packet; None for opcodes the peer does not model (group mask…)."""
    if not data:
        return None
    op = data[0]
    if op in (HL_TAKEOFF_2, HL_LAND_2) and len(data) == TAKEOFF_LAND.size:
        _, _, height_m, _yaw, _use_current, duration_s = TAKEOFF_LAND.unpack(data)
        return TakeOff(height_m, duration_s) if op == HL_TAKEOFF_2 else Land(duration_s)
    if op == HL_STOP and len(data) >= 2:
        return Stop()
    if op == HL_GO_TO_2 and len(data) == GO_TO_2.size:
        _, _, _rel, _lin, x, y, z, yaw, duration_s = GO_TO_2.unpack(data)
        return GoTo((x, y, z), duration_s, yaw)
    if op == HL_GO_TO and len(data) == GO_TO.size:
        _, _, _rel, x, y, z, yaw, duration_s = GO_TO.unpack(data)
        return GoTo((x, y, z), duration_s, yaw)
    if op == HL_DEFINE_TRAJECTORY and len(data) == DEFINE_TRAJECTORY.size:
        _, traj_id, _location, kind, offset, n = DEFINE_TRAJECTORY.unpack(data)
        return DefineTrajectory(traj_id, offset, n, kind)
    if op == HL_START_TRAJECTORY_2 and len(data) == START_TRAJECTORY_2.size:
        _, _, rel, _rel_yaw, rev, traj_id, scale = START_TRAJECTORY_2.unpack(data)
        return StartTrajectory(traj_id, scale, bool(rel), bool(rev))
    if op == HL_START_TRAJECTORY and len(data) == START_TRAJECTORY.size:
        _, _, rel, rev, traj_id, scale = START_TRAJECTORY.unpack(data)
        return StartTrajectory(traj_id, scale, bool(rel), bool(rev))
    return None


def decode_localization(t_s: float, channel: int, data: bytes) -> PeerCommand | None:
    if channel == LOC_CH_POSITION and len(data) == EXT_POS.size:
        return ExternalPose(t_s, Pose(EXT_POS.unpack(data)))
    if channel != LOC_CH_GENERIC or not data:
        return None
    if data[0] == LOC_EXT_POSE and len(data) == EXT_POSE.size:
        _, x, y, z, qx, qy, qz, qw = EXT_POSE.unpack(data)
        return ExternalPose(t_s, Pose((x, y, z), (qx, qy, qz, qw)))
    if data[0] == LOC_EMERGENCY_STOP:
        return EmergencyStop("localization e-stop packet")
    return None


def decode_poly4d(blob: bytes) -> Poly4DPiece:
    values = POLY4D.unpack(blob)
    return Poly4DPiece(
        duration_s=values[32],
        x=values[0:8],
        y=values[8:16],
        z=values[16:24],
        yaw=values[24:32],
    )


def log_values(tel: Telemetry, roll_override_deg: float | None = None) -> dict[str, float]:
    """Telemetry → the firmware's log variables (degrees; pitch negated, legacy CF2 frame)."""
    roll, pitch, yaw = (math.degrees(a) for a in euler_xyz_from_quat(tel.orientation))
    if roll_override_deg is not None:
        roll = roll_override_deg
    (x, y, z), (vx, vy, vz) = tel.position_m, tel.velocity_mps
    return {
        "stateEstimate.x": x,
        "stateEstimate.y": y,
        "stateEstimate.z": z,
        "stateEstimate.vx": vx,
        "stateEstimate.vy": vy,
        "stateEstimate.vz": vz,
        "stabilizer.roll": roll,
        "stabilizer.pitch": -pitch,
        "stabilizer.yaw": yaw,
        "pm.vbat": tel.battery_v,
    }
