"""The tracked bodies move on every mocap frame, not just each 30 Hz tick: the viewer is an
Observer of the daemon's frames. Seen by a real websocket client speaking viser's protocol;
no tick runs in these tests, so whatever moved, a frame moved it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from slingdrone_server.core.geometry import Pose
from slingdrone_server.mocap.base import MocapFrame
from slingdrone_server.outputs.viewer import server as viewer_server
from slingdrone_server.recording.replay import ReplayLink
from slingdrone_server.runtime.clock import ReplayClock
from slingdrone_server.runtime.stack import OutputChoice, Stack
from tests.integration.viewer_support import (
    ViserWireClient,
    is_type,
    node_points_update,
    of_node,
    position_of,
    running_viewer,
    viewer_config,
)

REPLAY_DONE = is_type("ReplayDoneMessage")


async def test_a_frame_through_the_daemon_moves_the_drone_before_any_tick() -> None:
    config = viewer_config()
    stack = Stack(config, ReplayClock(), ReplayLink(), OutputChoice(viewer=True))
    await stack.start(mocap=False)
    try:
        viewer = stack.out.viewer
        assert viewer is not None
        async with ViserWireClient(viewer.url) as client:
            await client.wait_for(REPLAY_DONE)
            mark = len(client.messages)
            drone_m = (0.31, -0.12, 1.04)
            stack.daemon.on_mocap_frame(MocapFrame(0.5, 7, {config.mocap.drone_body: Pose(drone_m)}))
            await client.wait_for(position_of("/drone", drone_m), since=mark)
            assert stack.daemon.stats.ticks == 0 and viewer.publish_count == 0
    finally:
        await stack.close()


@pytest.mark.parametrize("at_once", [True, False], ids=["sent-at-once", "flushed"])
async def test_a_frame_moves_drone_hand_holder_and_leash_in_one_window(
        at_once: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    """Both ways a frame leaves: viser's window set to zero (wire.send_at_once), and the
    flush a viser without that internal gets."""
    if not at_once:
        monkeypatch.setattr(viewer_server, "send_at_once", lambda server: False)
    config = viewer_config()
    names = config.mocap
    drone_m, hand_m, holder_m = (0.2, 0.1, 1.0), (0.1, 0.1, 0.8), (0.15, 0.1, 0.9)
    bodies = {names.drone_body: Pose(drone_m), names.hand_body: Pose(hand_m),
              names.holder_body: Pose(holder_m), "cube": Pose((1.0, 1.0, 0.05))}
    async with running_viewer(config) as viewer, ViserWireClient(viewer.url) as client:
        assert viewer.flushes is not at_once
        await client.wait_for(REPLAY_DONE)
        mark = len(client.messages)
        viewer.on_frame(MocapFrame(0.1, 1, bodies))
        leash = await client.wait_for(node_points_update("/leash"), since=mark)
        assert np.allclose(np.asarray(leash["updates"]["points"]).reshape(-1, 3), [drone_m, holder_m])
        moved = client.messages[mark:]
        for node, position_m in (("/drone", drone_m), ("/hand", hand_m), ("/holder", holder_m)):
            assert any(position_of(node, position_m)(m) for m in moved), node
        assert not of_node(moved, "SetPositionMessage", "/objects/o0")  # objects wait for the tick


async def test_a_glitchy_or_missing_body_keeps_its_last_pose() -> None:
    config = viewer_config()
    drone, hand = config.mocap.drone_body, config.mocap.hand_body
    async with running_viewer(config) as viewer, ViserWireClient(viewer.url) as client:
        await client.wait_for(REPLAY_DONE)
        viewer.on_frame(MocapFrame(0.1, 1, {drone: Pose((0.2, 0.0, 1.0))}))
        await client.wait_for(position_of("/drone", (0.2, 0.0, 1.0)))
        mark = len(client.messages)
        viewer.on_frame(MocapFrame(0.11, 2, {drone: Pose((math.nan, 0.0, 1.0))}))
        viewer.on_frame(MocapFrame(0.12, 3, {hand: Pose((0.5, 0.5, 0.5))}))  # no drone: a marker
        await client.wait_for(position_of("/hand", (0.5, 0.5, 0.5)), since=mark)
        after = client.messages[mark:]
        assert not of_node(after, "SetPositionMessage", "/drone")
        assert not of_node(after, "SetSceneNodeVisibilityMessage", "/drone")  # never hidden
