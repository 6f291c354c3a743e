"""ExactEncoder: equal bytes for equal values, different bytes for any difference, nesting included."""

from __future__ import annotations

import dataclasses
import math
import struct
from enum import Enum

import numpy as np
import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.geometry import Pose
from slingdrone_server.core.slingshot.machine import SlingshotCore
from slingdrone_server.core.snapshot import Mode, Snapshot
from slingdrone_server.core.trajectory_types import EndKind, Samples, Trajectory
from slingdrone_server.exact_encoding import ExactEncoder


def encode(value: object) -> bytes:
    return ExactEncoder().encode(value)


def snapshot() -> Snapshot:
    core = SlingshotCore(SlingDroneConfig())
    core.feed_mocap(0.0, {"drone": Pose((0.1, 0.2, 1.0)), "cube": Pose((1.0, 1.0, 0.05))})
    core.feed_mocap(0.01, {"drone": Pose((0.11, 0.2, 1.0)), "cube": Pose((1.0, 1.0, 0.05))})
    return core.tick(0.02)


def flip_lowest_bit(x: float) -> float:
    (bits,) = struct.unpack("<q", struct.pack("<d", x))
    return struct.unpack("<d", struct.pack("<q", bits ^ 1))[0]


def test_equal_values_give_equal_bytes_with_one_encoder_or_two() -> None:
    encoder = ExactEncoder()
    first = encoder.encode(snapshot())
    assert encoder.encode(snapshot()) == first == encode(snapshot())  # parts made once, reused


def test_one_bit_of_any_float_in_a_snapshot_changes_the_bytes() -> None:
    snap = snapshot()
    assert snap.drone is not None
    base = encode(snap)
    x, y, z = snap.drone.position_m
    changed = [
        dataclasses.replace(snap, t_s=flip_lowest_bit(snap.t_s)),
        dataclasses.replace(snap, drone=Pose((x, flip_lowest_bit(y), z), snap.drone.orientation)),
        dataclasses.replace(snap, health=dataclasses.replace(snap.health, mocap_age_s=1e-300)),
        dataclasses.replace(snap, objects={"cube": Pose((1.0, 1.0, flip_lowest_bit(0.05)))}),
        dataclasses.replace(snap, mode=Mode.HOVER),
        dataclasses.replace(snap, ball_m=(0.0, 0.0, 0.0)),
    ]
    encodings = [encode(s) for s in changed]
    assert base not in encodings and len(set(encodings)) == len(encodings)


@pytest.mark.parametrize(
    ("a", "b"),
    [
        ((1.0, 2.0), ((1.0,), 2.0)),
        ((1.0, (2.0,)), ((1.0,), 2.0)),
        (("ab", "c"), ("a", "bc")),
        ((0.0,), (-0.0,)),
        ((1.0,), (1,)),
        ((True,), (1,)),
        ([1.0], (1.0,)),
        ({"a": 1.0}, ("a", 1.0)),
        ((None,), ()),
        ((Mode.HOVER,), ("HOVER",)),  # a str-valued Enum is not its string
        ((Mode.HOVER,), (Mode.IDLE,)),
        ((EndKind.FLOOR,), (Mode.IDLE,)),
    ],
)
def test_different_values_never_share_bytes(a: object, b: object) -> None:
    assert encode(a) != encode(b)


def test_nan_and_infinities_are_encoded_as_their_bits() -> None:
    assert encode((math.nan,)) == encode((math.nan,))
    assert encode((math.inf,)) != encode((-math.inf,))
    assert encode(math.nan) == b"f" + struct.pack("<d", math.nan)


def test_samples_are_hashed_by_their_buffer() -> None:
    points = np.array([[0.0, 0.0, 1.0], [0.5, 0.1, 0.7], [1.0, 0.2, 0.0]])
    traj = Trajectory("quadratic", (0.0, 0.0, 1.0), (1.0, 0.2, 0.0), Samples(np.array([0.0, 0.5, 1.0])),
                      Samples(points), EndKind.FLOOR, (1.0, 0.2, 0.0), 1.0, (0.0, 0.0, 1.0))
    moved = points.copy()
    moved[1, 2] = flip_lowest_bit(moved[1, 2])
    assert encode(traj) == encode(dataclasses.replace(traj, points_m=Samples(points.copy())))
    assert encode(traj) != encode(dataclasses.replace(traj, points_m=Samples(moved)))
    assert encode(Samples(points)) != encode(Samples(points.reshape(-1)))  # the shape counts


class Opaque:
    def __init__(self, text: str) -> None:
        self.text = text

    def __repr__(self) -> str:
        return f"Opaque({self.text!r})"


def test_other_types_fall_back_to_their_repr() -> None:
    assert encode(Opaque("a")) == encode(Opaque("a")) != encode(Opaque("b"))


class Colour(Enum):
    RED = 1
    CRIMSON = 1  # an alias: the same member


def test_enum_aliases_are_the_same_member() -> None:
    assert encode(Colour.CRIMSON) == encode(Colour.RED)


def test_float_tuples_of_any_length_are_their_doubles_and_mixed_ones_are_not() -> None:
    """Float tuples are packed with their tag and length in one struct per length: the one
    documented layout at every length, inside a dataclass too."""
    for n in range(1, 13):
        values = tuple(0.1 * i - 3.0 for i in range(n))
        assert encode(values) == b"d" + struct.pack("<I", n) + struct.pack(f"<{n}d", *values)
    pose = Pose((0.1, 0.2, 1.0), (0.0, 0.6, 0.0, 0.8))
    assert encode(pose).endswith(encode(pose.position_m) + encode(pose.orientation))
    assert encode((1.0, 2, 3.0)) != encode((1.0, 2.0, 3.0))  # an int is not packed as a double
    assert encode((1.0, True)) != encode((1.0, 1.0))
