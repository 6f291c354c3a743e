"""Operator requests: what a person (viewer button, feed service, key) asks the core to do.

They enter the core through ``SlingshotCore.request(t_s, req)``; the core decides what, if
anything, to command. Authentication happens at the edge (feed token), never here.
"""

from __future__ import annotations

from dataclasses import dataclass

from .geometry import Pose


@dataclass(frozen=True, slots=True)
class TakeOffRequest:
    pass


@dataclass(frozen=True, slots=True)
class LandRequest:
    pass


@dataclass(frozen=True, slots=True)
class EmergencyStopRequest:
    source: str = "operator"  # who pressed it: "viewer", "feed", "keyboard", …


@dataclass(frozen=True, slots=True)
class ResetRequest:
    """Leave ESTOP (operator only, after checking the vehicle) back to IDLE."""


@dataclass(frozen=True, slots=True)
class SetOptionsRequest:
    """Change pointing options; None leaves an option as it is."""

    placement_mode: bool | None = None
    ball_mode: bool | None = None
    pointing: str | None = None  # "slingshot" | "linear"


@dataclass(frozen=True, slots=True)
class HandPoseInput:
    """A hand pose from a headset controller, standing in for mocap of the hand."""

    pose: Pose


OperatorRequest = (
    TakeOffRequest
    | LandRequest
    | EmergencyStopRequest
    | ResetRequest
    | SetOptionsRequest
    | HandPoseInput
)
