"""A MAVLink vehicle peer on 127.0.0.1 UDP: its own pymavlink connection, system 1, component 1.

It plays an autopilot (ArduPilot or PX4 flavour, as its HEARTBEAT says): HEARTBEAT with the
armed flag and mode, LOCAL_POSITION_NED + ATTITUDE at ``telemetry_rate_hz``, SYS_STATUS every
``status_every``-th of those (tenth), and a COMMAND_ACK for every COMMAND_LONG (result per command id, settable).
Every message it receives is recorded (type, fields, arrival ``loop.time()``) so tests assert
on real packets. Two seams take a simulator later: ``StateProvider.state()`` (world-frame
Telemetry) feeds the telemetry, and ``CommandSink.on_command()`` gets each packet translated
back into a world-frame DroneCommand. Fault knobs: ``silent`` (sends nothing: link loss),
``telemetry_silent`` (HEARTBEATs and ACKs go on, no telemetry: a dropped stream) and
``roll_override_deg`` (ATTITUDE reports that roll).

The NED ↔ world conversions here are written independently of the link's (matrices through
scipy's Rotation instead of hand-written quaternion products), so a frame bug in either shows.
"""

from __future__ import annotations

import asyncio
import math
from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager
from dataclasses import dataclass, field, replace
from typing import Any, Protocol, TypeVar

import numpy as np
from pymavlink import mavutil
from pymavlink.dialects.v20 import ardupilotmega as mav2
from scipy.spatial.transform import Rotation

from slingdrone_server.core.geometry import IDENTITY_QUAT, Pose, Quat, Vec3
from slingdrone_server.core.vehicle import (
    DroneCommand,
    EmergencyStop,
    ExternalPose,
    Grip,
    HoverAt,
    Land,
    Stop,
    TakeOff,
    Telemetry,
)
from slingdrone_server.drones.mavlink.link import MavlinkLink

T = TypeVar("T")
NED_FROM_ENU = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
FRD_FROM_FLU = np.diag([1.0, -1.0, -1.0])
PEER_TAKEOFF_DURATION_S = 2.0  # NAV_TAKEOFF carries no duration
PEER_LAND_DURATION_S = 2.0


def ned(v: Vec3) -> np.ndarray:
    return NED_FROM_ENU @ np.asarray(v, float)


def world(v: Any) -> Vec3:
    x, y, z = NED_FROM_ENU @ np.asarray(v, float)
    return (float(x), float(y), float(z))


def ned_rotation(q_world: Quat) -> Rotation:
    """R_ned_frd = M · R_world_flu · F."""
    return Rotation.from_matrix(NED_FROM_ENU @ Rotation.from_quat(q_world).as_matrix() @ FRD_FROM_FLU)


def world_quat(r_ned: Rotation) -> Quat:
    x, y, z, w = Rotation.from_matrix(NED_FROM_ENU @ r_ned.as_matrix() @ FRD_FROM_FLU).as_quat()
    return (float(x), float(y), float(z), float(w))


def world_yaw(ned_yaw_rad: float) -> float:
    return float(Rotation.from_quat(world_quat(Rotation.from_euler("z", ned_yaw_rad))).as_euler("ZYX")[0])


class StateProvider(Protocol):
    def state(self) -> Telemetry: ...


class CommandSink(Protocol):
    def on_command(self, cmd: DroneCommand) -> None: ...


@dataclass(slots=True)
class SimpleMavVehicle:
    """Jump-to-target state: enough to see commands reflected in the telemetry."""

    telemetry: Telemetry = field(
        default_factory=lambda: Telemetry(0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), IDENTITY_QUAT, 16.2)
    )
    gripper_closed: bool = False

    def state(self) -> Telemetry:
        return self.telemetry

    def on_command(self, cmd: DroneCommand) -> None:
        tel = self.telemetry
        x, y, _ = tel.position_m
        match cmd:
            case HoverAt(position_m=p):
                self.telemetry = replace(tel, position_m=p)
            case TakeOff(height_m=h):
                self.telemetry = replace(tel, position_m=(x, y, h))
            case Land():
                self.telemetry = replace(tel, position_m=(x, y, 0.0))
            case ExternalPose(pose=pose):  # the estimator follows mocap
                self.telemetry = replace(tel, position_m=pose.position_m, orientation=pose.orientation)
            case Stop() | EmergencyStop():
                self.telemetry = replace(tel, velocity_mps=(0.0, 0.0, 0.0))
            case Grip(closed=closed):
                self.gripper_closed = closed


@dataclass(frozen=True, slots=True)
class Received:
    t_s: float
    type: str
    fields: dict[str, Any]
    src_system: int
    src_component: int


class MavlinkPeer:
    def __init__(
        self,
        provider: StateProvider | None = None,
        sink: CommandSink | None = None,
        *,
        autopilot: str = "ardupilot",
        telemetry_rate_hz: float = 50.0,
        heartbeat_rate_hz: float = 10.0,
    ) -> None:
        vehicle = provider if isinstance(provider, SimpleMavVehicle) else SimpleMavVehicle()
        self.provider: StateProvider = provider or vehicle
        self.sink: CommandSink = sink or vehicle
        self.autopilot = mav2.MAV_AUTOPILOT_PX4 if autopilot == "px4" else mav2.MAV_AUTOPILOT_ARDUPILOTMEGA
        self.telemetry_rate_hz = telemetry_rate_hz
        self.heartbeat_rate_hz = heartbeat_rate_hz
        self.silent = False
        self.telemetry_silent = False
        self.roll_override_deg: float | None = None
        self.status_every = 10  # telemetry ticks per SYS_STATUS (its battery voltage): 5 Hz
        self.command_results: dict[int, int] = {}  # command id → MAV_RESULT (default ACCEPTED)
        self.unanswered: set[int] = set()  # command ids recorded but never ACKed
        self.armed = False
        self.custom_mode = 0
        self.received: list[Received] = []
        self._home_z_m = 0.0
        self._arrived = asyncio.Event()
        self._conn: Any = None
        self._tasks: list[asyncio.Task[None]] = []
        self._t0_s = 0.0

    # ----- lifecycle -----
    async def start(self) -> None:
        loop = asyncio.get_running_loop()
        self._t0_s = loop.time()
        conn = mavutil.mavlink_connection("udpin:127.0.0.1:0", source_system=1, source_component=1)
        conn.mav = mav2.MAVLink(conn, srcSystem=1, srcComponent=1)
        conn.mav.robust_parsing = True
        conn.first_byte = False
        self._conn = conn
        loop.add_reader(conn.fd, self._on_readable)
        self._tasks = [loop.create_task(self._heartbeats()), loop.create_task(self._telemetry())]

    async def close(self) -> None:
        for task in self._tasks:
            task.cancel()
        await asyncio.gather(*self._tasks, return_exceptions=True)
        asyncio.get_running_loop().remove_reader(self._conn.fd)
        self._conn.close()

    @property
    def port(self) -> int:
        return int(self._conn.port.getsockname()[1])

    @property
    def uri(self) -> str:
        return f"udpout:127.0.0.1:{self.port}"

    @property
    def link_addresses(self) -> set[tuple[str, int]]:
        """Where the link sends from (its UDP source addresses as the peer heard them)."""
        return set(self._conn.clients)

    # ----- what the peer received -----
    def messages(self, kind: str) -> list[Received]:
        return [m for m in self.received if m.type == kind]

    def commands(self, command: int) -> list[Received]:
        return [m for m in self.messages("COMMAND_LONG") if m.fields["command"] == command]

    async def wait_until(self, check: Callable[[], T | None]) -> T:
        """Re-check after every received message until ``check()`` gives something truthy."""
        while True:
            result = check()
            if result:
                return result
            self._arrived.clear()
            await self._arrived.wait()

    # ----- receive -----
    def _on_readable(self) -> None:
        while (msg := self._conn.recv_msg()) is not None:
            fields = msg.to_dict()
            kind = fields.pop("mavpackettype")
            t_s = asyncio.get_running_loop().time()
            self.received.append(Received(t_s, kind, fields, msg.get_srcSystem(), msg.get_srcComponent()))
            if not self.silent:
                self._react(kind, fields)
            self._arrived.set()

    def _react(self, kind: str, f: dict[str, Any]) -> None:
        if kind == "COMMAND_LONG":
            self._on_command_long(f)
        elif kind == "SET_POSITION_TARGET_LOCAL_NED":
            self.sink.on_command(HoverAt(world((f["x"], f["y"], f["z"])), world_yaw(f["yaw"])))
        elif kind == "ATT_POS_MOCAP":
            w, x, y, z = f["q"]
            pose = Pose(world(np.array([f["x"], f["y"], f["z"]])), world_quat(Rotation.from_quat([x, y, z, w])))
            self.sink.on_command(ExternalPose(f["time_usec"] / 1e6, pose))
        elif kind == "VISION_POSITION_ESTIMATE":
            r_ned = Rotation.from_euler("ZYX", [f["yaw"], f["pitch"], f["roll"]])
            pose = Pose(world(np.array([f["x"], f["y"], f["z"]])), world_quat(r_ned))
            self.sink.on_command(ExternalPose(f["usec"] / 1e6, pose))

    def _on_command_long(self, f: dict[str, Any]) -> None:
        command = f["command"]
        if command in self.unanswered:
            return
        result = self.command_results.get(command, mav2.MAV_RESULT_ACCEPTED)
        self._conn.mav.command_ack_send(command, result)
        if result == mav2.MAV_RESULT_ACCEPTED:
            self._apply(command, f)

    def _apply(self, command: int, f: dict[str, Any]) -> None:
        if command == mav2.MAV_CMD_COMPONENT_ARM_DISARM:
            self.armed = f["param1"] == 1
            if self.armed:
                self._home_z_m = self.provider.state().position_m[2]
            else:
                force = int(f["param2"]) == 21196
                self.sink.on_command(EmergencyStop("force disarm") if force else Stop())
        elif command == mav2.MAV_CMD_DO_SET_MODE:
            main, sub = int(f["param2"]), int(f["param3"])
            self.custom_mode = (main << 16) | (sub << 24) if self.autopilot == mav2.MAV_AUTOPILOT_PX4 else main
        elif command == mav2.MAV_CMD_NAV_TAKEOFF:
            self.sink.on_command(TakeOff(self._home_z_m + f["param7"], PEER_TAKEOFF_DURATION_S))
        elif command == mav2.MAV_CMD_NAV_LAND:
            self.sink.on_command(Land(PEER_LAND_DURATION_S))
        elif command == mav2.MAV_CMD_DO_GRIPPER:
            self.sink.on_command(Grip(closed=int(f["param2"]) == mav2.GRIPPER_ACTION_GRAB))

    # ----- send -----
    async def _heartbeats(self) -> None:
        while True:
            if not self.silent:
                base_mode = mav2.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
                if self.armed and self.provider.state().armed:
                    base_mode |= mav2.MAV_MODE_FLAG_SAFETY_ARMED
                self._conn.mav.heartbeat_send(
                    mav2.MAV_TYPE_QUADROTOR, self.autopilot, base_mode, self.custom_mode, mav2.MAV_STATE_ACTIVE
                )
            await asyncio.sleep(1.0 / self.heartbeat_rate_hz)

    async def _telemetry(self) -> None:
        tick = 0
        while True:
            if not (self.silent or self.telemetry_silent):
                self._send_state(self.provider.state(), tick % self.status_every == 0)
            tick += 1
            await asyncio.sleep(1.0 / self.telemetry_rate_hz)

    def _send_state(self, tel: Telemetry, with_status: bool) -> None:
        boot_ms = int((asyncio.get_running_loop().time() - self._t0_s) * 1000)
        (x, y, z), (vx, vy, vz) = ned(tel.position_m), ned(tel.velocity_mps)
        self._conn.mav.local_position_ned_send(boot_ms, x, y, z, vx, vy, vz)
        yaw, pitch, roll = ned_rotation(tel.orientation).as_euler("ZYX")
        if self.roll_override_deg is not None:
            roll = math.radians(self.roll_override_deg)
        self._conn.mav.attitude_send(boot_ms, roll, pitch, yaw, 0.0, 0.0, 0.0)
        if with_status:
            mv = int(round(tel.battery_v * 1000)) if math.isfinite(tel.battery_v) else 0xFFFF
            self._conn.mav.sys_status_send(0, 0, 0, 0, mv, -1, -1, 0, 0, 0, 0, 0, 0)


async def first_telemetry(link: MavlinkLink, check: Callable[[Telemetry], bool]) -> Telemetry:
    """The first telemetry sample from ``link`` for which ``check`` holds."""
    async for tel in link.telemetry():
        if check(tel):
            return tel
    raise AssertionError("telemetry ended")


@asynccontextmanager
async def peer_and_link(
    peer_kwargs: dict[str, Any] | None = None, **link_kwargs: Any
) -> AsyncIterator[tuple[MavlinkPeer, MavlinkLink]]:
    """A started peer and a MavlinkLink connected to it (udpout → the peer's udpin)."""
    peer = MavlinkPeer(**(peer_kwargs or {}))
    await peer.start()
    settings: dict[str, Any] = {"connect_timeout_s": 10.0, "pose_message": "att_pos_mocap"}
    settings.update(link_kwargs)
    link = MavlinkLink(peer.uri, **settings)
    try:
        await link.connect()
        yield peer, link
    finally:
        await link.close()
        await peer.close()
