"""The viewer's lean paths against the simple ones, as a browser that connects afterwards sees
them (viser replays its buffer to a new client; the last message of each kind wins).

- Fast writes (outputs/viewer/wire.py) vs viser's public setters: the same writes on two
  nodes leave the same replayed state and the same handle values.
- A scene that lived through many ticks and mocap frames (every value compared before it was
  sent, most skipped) vs a freshly built scene given only the last snapshot.
- Sending at once (wire.send_at_once: no 1/60 s window, so no flush) is in force on this viser,
  and a viser without it leaves the viewer flushing. tests/integration/test_viewer_frames.py
  shows that frames and ticks reach a client with it.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import pytest
import viser

from slingdrone_server.core.geometry import Pose, quat_from_euler_xyz
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.mocap.base import MocapFrame
from slingdrone_server.outputs.viewer.wire import (
    fast_writes,
    send_at_once,
    set_array_prop,
    set_position,
    set_wxyz,
)
from tests.integration.viewer_support import (
    ViserWireClient,
    is_type,
    make_snapshot,
    running_viewer,
    trajectory_for_pull,
    viewer_config,
)

_STATE_MESSAGES = {
    "SetPositionMessage": lambda m: {"position": tuple(m["position"])},
    "SetOrientationMessage": lambda m: {"wxyz": tuple(m["wxyz"])},
    "SetSceneNodeVisibilityMessage": lambda m: {"visible": m["visible"]},
    "SceneNodeUpdateMessage": lambda m: {k: _plain(v) for k, v in m["updates"].items()},
}


def _plain(value: Any) -> Any:
    return tuple(value.tolist()) if isinstance(value, np.ndarray) else value


def replayed_scene(messages: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Each scene node's state after a client applied ``messages`` in order."""
    nodes: dict[str, dict[str, Any]] = {}
    for m in messages:
        name = m.get("name")
        if not isinstance(name, str) or not name.startswith("/"):
            continue
        state = nodes.setdefault(name, {"visible": True})
        if m["type"] in _STATE_MESSAGES:
            state.update(_STATE_MESSAGES[m["type"]](m))
        elif isinstance(m.get("props"), dict):  # the node's creation: its initial props
            state.update({"kind": m["type"], **{k: _plain(v) for k, v in m["props"].items()}})
    return nodes


async def replay_of(url: str) -> list[dict[str, Any]]:
    async with ViserWireClient(url) as client:
        await client.wait_for(is_type("ReplayDoneMessage"))
        return list(client.messages)


def shown(scene: dict[str, dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """The nodes a browser draws: visible, and every ancestor visible (a hidden node's pose
    and a node that was never made look the same)."""

    def drawn(name: str) -> bool:
        parts = name.split("/")
        return all(scene.get("/".join(parts[:i]), {"visible": True})["visible"] for i in range(2, len(parts) + 1))

    return {name: state for name, state in scene.items() if drawn(name)}


async def test_fast_writes_leave_what_the_public_setters_leave() -> None:
    server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        nodes = {fast: server.scene.add_line_segments(f"/{fast}", np.zeros((1, 2, 3), np.float32), (1, 2, 3))
                 for fast in (True, False)}
        assert fast_writes(nodes[True])
        rng = np.random.default_rng(7)
        for _ in range(20):
            position = tuple(float(v) for v in rng.normal(size=3))
            wxyz = tuple(float(v) for v in quat_from_euler_xyz(*rng.normal(size=3)))
            points = rng.normal(size=(int(rng.integers(1, 4)), 2, 3)).astype(np.float32)
            for fast, handle in nodes.items():
                set_position(handle, position, fast)
                set_wxyz(handle, wxyz, fast)
                set_array_prop(handle, "points", points, fast)
            points[:] = 0.0  # a caller reusing its buffer must not change what was sent
        scene = replayed_scene(await replay_of(f"http://127.0.0.1:{server.get_port()}/"))
        assert scene["/True"] == scene["/False"]
        assert scene["/True"]["position"] == position and scene["/True"]["wxyz"] == wxyz
        fast, plain = nodes[True], nodes[False]
        assert np.array_equal(fast.position, plain.position) and np.array_equal(fast.wxyz, plain.wxyz)
        assert np.array_equal(fast.points, plain.points) and fast.points.dtype == plain.points.dtype
        fast.remove()
        with pytest.raises(RuntimeError):  # as loud as the public setter on a removed node
            set_position(fast, (0.0, 0.0, 0.0), True)
    finally:
        server.stop()


async def test_the_viewer_sends_each_window_at_once_or_keeps_flushing() -> None:
    async with running_viewer(viewer_config()) as viewer:
        assert not viewer.flushes  # this viser has the window: a frame costs one wake, not two
        window_s = viewer._server._websock_server._broadcast_buffer.window_duration_sec  # type: ignore[union-attr]
        assert window_s == 0.0
    assert not send_at_once(object())  # type: ignore[arg-type]  # no such internals: the caller flushes


def _ticks(config: Any) -> list[Any]:
    """Snapshots of a throw: hover, aiming with a live trajectory, release, a frozen flight
    with the ball out and an object in the gripper; one object leaves the mocap stream."""
    base = make_snapshot(config, 0.0)
    names = list(base.objects)
    rng = np.random.default_rng(3)
    out = []
    for i in range(40):
        jitter = tuple(float(v) for v in rng.normal(scale=0.002, size=3))
        drone = Pose(tuple(a + b for a, b in zip(base.drone.position_m, jitter)), quat_from_euler_xyz(0.01 * i, 0, 0))
        aiming = 10 <= i < 25
        pull = (-0.03 - 0.001 * min(i, 24), 0.01, -0.01)  # frozen at release: equal, not the same object
        traj = trajectory_for_pull(config, pull) if i >= 10 else None
        objects = {n: Pose(tuple(v + 0.001 * i for v in p.position_m)) for n, p in base.objects.items()}
        if i >= 30:
            objects.pop(names[-1])
        out.append(dataclasses.replace(
            base, t_s=i / 30, mode=Mode.SLINGSHOT if aiming else Mode.PROJECTILE if i >= 25 else Mode.HOVER,
            drone=drone, objects=objects, trajectory=traj, trajectory_frozen=i >= 25,
            target_m=traj.points_m[-1] if traj else None, ball_mode=i >= 25, ball_m=(1.0, 0.1 * i, 1.0),
            ground_goal_m=(0.5, 0.5, 0.0) if i % 7 else None, target_object=names[0] if aiming else None,
            holding=names[1] if i >= 35 else None, displacement_norm_m=0.001 * i))
    return out


async def test_a_scene_after_many_ticks_equals_a_fresh_one_of_the_last_snapshot() -> None:
    config = viewer_config()
    ticks = _ticks(config)
    body = config.mocap.drone_body
    async with running_viewer(config) as lived, running_viewer(config) as fresh:
        for i, snapshot in enumerate(ticks):
            lived.publish(snapshot, ())
            for k in range(3):  # mocap frames between ticks move the drone, hand and holder
                moved = Pose((1.0, 0.01 * k, 1.0 + 0.001 * i), quat_from_euler_xyz(0.0, 0.02 * k, 0.0))
                lived.on_frame(MocapFrame(snapshot.t_s + k / 100, 3 * i + k, {body: moved}))
        lived.publish(ticks[-1], ())  # the tick after the frames: back to the snapshot's poses
        fresh.publish(ticks[-1], ())
        lived_scene = replayed_scene(await replay_of(lived.url))
        fresh_scene = replayed_scene(await replay_of(fresh.url))
        # 15 live trajectories, then one colour change at release; the frozen one never again
        assert lived.scene.trajectory_updates == 16
        for name in ("drone", "hand", "holder", "hover", "target", "ball", "leash", "trajectory"):
            lived_node, fresh_node = getattr(lived.scene, name).handle, getattr(fresh.scene, name).handle
            assert np.array_equal(lived_node.position, fresh_node.position), name
            assert np.array_equal(lived_node.wxyz, fresh_node.wxyz), name
            assert lived_node.visible == fresh_node.visible, name
    assert shown(lived_scene) == shown(fresh_scene)
    assert {"/trajectory", "/ball", "/drone", "/leash"} <= shown(fresh_scene).keys()
