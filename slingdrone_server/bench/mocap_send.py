"""The mocap sender of the ``ingest`` bench section, a process of its own that imports only the
codecs: ``python -m slingdrone_server.bench.mocap_send KIND RATE_HZ SECONDS PORT`` sends
13-body frames to 127.0.0.1:PORT at RATE_HZ for SECONDS, then prints ``{"sent": n}``.

KIND ``stamped`` (the ``daemon`` section's floor, :mod:`.viser_floor`) sends ``STAMP`` instead:
this process's ``time.monotonic()`` as it sends, and the datagram's number from 1.
"""

from __future__ import annotations

import json
import socket
import struct
import sys
import time

from ..core.geometry import Pose
from ..mocap import vicon
from ..mocap.natnet.frame import FrameOfData, RigidBody, encode_frame

BODIES = 13
NAMES = ("drone", "hand", *(f"object{i}" for i in range(BODIES - 2)))
DISTINCT_FRAMES = 100  # encoded once, cycled with rising frame numbers
_FRAME_NUMBER_AT = {"vicon": 0, "natnet": 4}  # NatNet: after the u16 message id and u16 size
STAMP = struct.Struct("<dd")  # sent_s (CLOCK_MONOTONIC), datagram number


def _pose(i: int, k: int) -> Pose:
    return Pose((0.3 * i - 1.5, 0.001 * (k % 97), 1.0 + 0.01 * i))


def datagrams(kind: str, n: int) -> list[bytes]:
    """``n`` frames of the 13 bodies (drone, hand, objects), as the mocap system sends them."""
    if kind == "vicon":
        return [vicon.encode(k + 1, {name: _pose(i, k) for i, name in enumerate(NAMES)}) for k in range(n)]
    return [encode_frame(FrameOfData(k + 1, rigid_bodies=tuple(
        RigidBody(i + 1, _pose(i, k).position_m, (0.0, 0.0, 0.0, 1.0), 0.0, 1) for i in range(BODIES))),
        (3, 0)) for k in range(n)]


def send(kind: str, rate_hz: float, seconds: float, port: int) -> int:
    """Paced sends for ``seconds`` (catching up at once when late); how many datagrams left."""
    if kind == "stamped":
        def datagram(k: int) -> bytes:
            return STAMP.pack(time.monotonic(), float(k + 1))
    else:
        frames, at = datagrams(kind, DISTINCT_FRAMES), _FRAME_NUMBER_AT[kind]

        def datagram(k: int) -> bytes:
            data = frames[k % len(frames)]  # frame numbers keep rising as the frames cycle
            return data[:at] + (k + 1).to_bytes(4, "little") + data[at + 4 :]
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    period_s, n = 1.0 / rate_hz, round(seconds * rate_hz)
    print("sending", flush=True)
    start_s = time.perf_counter()
    for k in range(n):
        sock.sendto(datagram(k), ("127.0.0.1", port))
        delay_s = start_s + (k + 1) * period_s - time.perf_counter()
        if delay_s > 0:
            time.sleep(delay_s)
    return n


if __name__ == "__main__":
    kind_arg, rate_arg, seconds_arg, port_arg = sys.argv[1:5]
    print(json.dumps({"sent": send(kind_arg, float(rate_arg), float(seconds_arg), int(port_arg))}))
