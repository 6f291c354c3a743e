"""The recording's codec: every command/request/telemetry round-trips and fits its schema."""

from __future__ import annotations

import json
import math
import typing

import jsonschema
import pytest

from slingdrone_server.core.geometry import Pose
from slingdrone_server.core.requests import (
    EmergencyStopRequest,
    HandPoseInput,
    LandRequest,
    OperatorRequest,
    ResetRequest,
    SetOptionsRequest,
    TakeOffRequest,
)
from slingdrone_server.core.snapshot import Mode, Transition
from slingdrone_server.core.vehicle import (
    DroneCommand,
    EmergencyStop,
    ExternalPose,
    FlightPlan,
    FlyTrajectory,
    GoTo,
    Grip,
    HoverAt,
    Land,
    Poly4DPiece,
    Stop,
    TakeOff,
    Telemetry,
)
from slingdrone_server.outputs.recorder import schema as rs
from slingdrone_server.outputs.recorder.json_schemas import topic_schema

PLAN = FlightPlan(
    pieces=tuple(
        Poly4DPiece(0.25 + i, tuple(0.1 * j + i for j in range(8)), (1.5,) * 8, (-0.3,) * 8,
                    (0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0, 1e-9))
        for i in range(3)
    ),
    start_m=(0.1, -0.2, 1.0),
)
POSE = Pose((0.1234567890123, -2.5, 1.0), (0.0, 0.0, 0.38268343236508984, 0.9238795325112867))
COMMANDS: list[DroneCommand] = [
    TakeOff(1.0, 2.0), Land(2.0), HoverAt((0.0, 0.1, 1.0), 0.5, True), GoTo((1.0, 2.0, 0.3), 1.5, -0.2),
    FlyTrajectory(PLAN, 1.7), Grip(True), Grip(False), Stop(), EmergencyStop("tilt 1.2 rad"),
    ExternalPose(12.345, POSE),
]
REQUESTS: list[OperatorRequest] = [
    TakeOffRequest(), LandRequest(), EmergencyStopRequest("viewer"), ResetRequest(),
    SetOptionsRequest(placement_mode=True, pointing="linear"), SetOptionsRequest(), HandPoseInput(POSE),
]
RECORDS = [
    *(rs.CommandRecord(1.0 + i, c) for i, c in enumerate(COMMANDS)),
    *(rs.RequestRecord(0.5, r, None if i % 2 else "takeoff refused: mocap stale") for i, r in enumerate(REQUESTS)),
    Telemetry(3.25, (0.1, 0.2, 0.3), (0.0, -0.1, 0.2), POSE.orientation, 3.7, True),
    Telemetry(3.26, (0.1, 0.2, 0.3)),  # battery NaN: "not reported" must survive
    Telemetry(3.27, (0.1, 0.2, 0.3), battery_v=math.inf, armed=False),
    rs.TickRecord(1 / 30, Mode.SLINGSHOT),
    Transition(2.0766666666666667, Mode.TAKEOFF, Mode.HOVER, "takeoff: at p_des (0.044 m) — δd"),
]
TOPIC_OF = {cls: topic for topic, cls in rs.JSON_TOPICS.items()}


def test_the_records_cover_every_command_and_request_type() -> None:
    assert {type(c) for c in COMMANDS} == set(typing.get_args(DroneCommand))
    assert {type(r) for r in REQUESTS} == set(typing.get_args(OperatorRequest))


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: type(getattr(r, "command", getattr(r, "request", r))).__name__)
def test_round_trip_is_exact(record: object) -> None:
    data = rs.encode_json(record)
    back = rs.decode_json(TOPIC_OF[type(record)], data)
    assert repr(back) == repr(record)  # repr: every float exactly, and NaN == NaN


@pytest.mark.parametrize("record", RECORDS, ids=lambda r: type(r).__name__)
def test_encoded_records_validate_against_the_stored_schema(record: object) -> None:
    topic = TOPIC_OF[type(record)]
    schema = json.loads(topic_schema(topic))
    jsonschema.Draft202012Validator.check_schema(schema)
    jsonschema.validate(json.loads(rs.encode_json(record)), schema)


def test_schema_rejects_what_the_decoder_rejects() -> None:
    schema = json.loads(topic_schema(rs.TOPIC_COMMAND))
    bad = {"t_s": 1.0, "command": {"type": "HoverAt", "position_m": [0.0, 1.0]}}  # a 2-vector
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, schema)
    with pytest.raises(rs.MalformedRecord):
        rs.from_json(rs.CommandRecord, bad)


@pytest.mark.parametrize("topic, data", [
    (rs.TOPIC_TICK, b"{}"),
    (rs.TOPIC_TICK, b'{"t_s": "soon", "mode": "HOVER"}'),
    (rs.TOPIC_TICK, b'{"t_s": 1.0, "mode": "FLYING"}'),
    (rs.TOPIC_TICK, b"[1, 2]"),
    (rs.TOPIC_TICK, b'{"t_s": 1.0, "mode": "HOV'),
    (rs.TOPIC_TELEMETRY, b'{"t_s": 1.0, "position_m": [1, 2, true]}'),
    (rs.TOPIC_COMMAND, b'{"t_s": 1.0, "command": {"type": "Teleport"}}'),
    (rs.TOPIC_COMMAND, b'{"t_s": 1.0, "command": {"duration_s": 2.0}}'),
    (rs.TOPIC_REQUEST, b'{"t_s": 1.0, "request": {"type": "LandRequest"}, "refusal": 7}'),
    (rs.TOPIC_TRANSITION, b"\xff\xfe"),
])
def test_malformed_records_raise_one_error_type(topic: str, data: bytes) -> None:
    with pytest.raises(rs.MalformedRecord):
        rs.decode_json(topic, data)


def test_unencodable_values_raise_malformed_record() -> None:
    with pytest.raises(rs.MalformedRecord):
        rs.encode_json(rs.CommandRecord(1.0, "fly!"))  # type: ignore[arg-type]
    with pytest.raises(rs.MalformedRecord):
        rs.encode_json(rs.TickRecord(1.0, "HOVER"))  # type: ignore[arg-type]


@pytest.mark.parametrize("sender, port, payload", [
    ("127.0.0.1", 51001, bytes(range(256)) * 2),
    ("::1", 0, b""),
    ("", 1511, b"\x07\x00\x4c\x01"),
])
def test_datagram_round_trip(sender: str, port: int, payload: bytes) -> None:
    t_s = 1509244025.141882
    assert rs.decode_datagram(rs.encode_datagram(t_s, sender, port, payload)) == (
        rs.RawDatagram(t_s, sender, port, payload))


@pytest.mark.parametrize("data", [b"", b"\x00" * 10, rs.encode_datagram(1.0, "abc", 1, b"")[:12],
                                  rs.encode_datagram(math.nan, "", 1, b"x")])
def test_damaged_datagram_records_raise(data: bytes) -> None:
    with pytest.raises(rs.MalformedRecord):
        rs.decode_datagram(data)


def test_log_time_is_never_negative() -> None:
    assert rs.log_time_ns(1.5) == 1_500_000_000
    assert rs.log_time_ns(-3.0) == 0
    assert rs.log_time_ns(math.nan) == 0
