"""The peer's stand-in vehicle, and the two seams a real simulator plugs into.

``StateProvider.state()`` feeds the log blocks; ``CommandSink.on_command()`` receives every
decoded packet. :class:`SimpleVehicle` implements both with no dynamics at all: each command
jumps the state to its end point. The lead's sim world+firmware replaces it behind the peer.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Protocol

from slingdrone_server.core.geometry import IDENTITY_QUAT
from slingdrone_server.core.vehicle import (
    EmergencyStop,
    ExternalPose,
    FlightPlan,
    FlyTrajectory,
    GoTo,
    Grip,
    Land,
    Stop,
    TakeOff,
    Telemetry,
)

from .crtp_codec import PeerCommand


class StateProvider(Protocol):
    def state(self) -> Telemetry: ...


class CommandSink(Protocol):
    def on_command(self, cmd: PeerCommand) -> None: ...


def plan_end_m(plan: FlightPlan) -> tuple[float, float, float]:
    """Where a Poly4D plan ends: each axis polynomial evaluated at its last piece's duration."""
    last = plan.pieces[-1]
    t = last.duration_s
    x, y, z = (sum(c * t**i for i, c in enumerate(axis)) for axis in (last.x, last.y, last.z))
    return (x, y, z)


@dataclass(slots=True)
class SimpleVehicle:
    """Jump-to-target state: enough to see commands reflected in the telemetry."""

    telemetry: Telemetry = field(
        default_factory=lambda: Telemetry(0.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), IDENTITY_QUAT, 4.0)
    )
    gripper_closed: bool = False

    def state(self) -> Telemetry:
        return self.telemetry

    def on_command(self, cmd: PeerCommand) -> None:
        tel = self.telemetry
        x, y, _ = tel.position_m
        match cmd:
            case TakeOff(height_m=h):
                self.telemetry = replace(tel, position_m=(x, y, h), armed=True)
            case Land():
                self.telemetry = replace(tel, position_m=(x, y, 0.0))
            case GoTo(position_m=p):
                self.telemetry = replace(tel, position_m=p)
            case FlyTrajectory(plan=plan):
                self.telemetry = replace(tel, position_m=plan_end_m(plan))
            case ExternalPose(pose=pose):  # the estimator follows mocap
                self.telemetry = replace(tel, position_m=pose.position_m)
            case Stop() | EmergencyStop():
                self.telemetry = replace(tel, armed=False, velocity_mps=(0.0, 0.0, 0.0))
            case Grip(closed=closed):
                self.gripper_closed = closed
            case _:
                pass  # protocol bookkeeping (notify, define, param writes) has no effect here
