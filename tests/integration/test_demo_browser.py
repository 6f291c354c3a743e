"""`slingdrone demo` end to end in a real browser (Debian Chromium via Playwright, no download):
the scripted user aims and the viewer shows the drone and the dashed trajectory; a newcomer
drags the gizmo with a real mouse, aims inside the arena, and hits an object.

What the drone really did is read from the demo's rosbridge feed, not from the page.
Screenshots go to tests/artifacts/demo_aiming.png and demo_pull*.png.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
from collections.abc import AsyncIterator, Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import websockets
from playwright.async_api import Page

from slingdrone_server.config import SlingDroneConfig, load_config
from slingdrone_server.core.ballistics.aim import aim_displacement
from slingdrone_server.core.geometry import Vec3, add, norm, scale, sub
from slingdrone_server.outputs.feed.schema import STATE, TRAJECTORY
from slingdrone_server.outputs.viewer.gui import ESTOP_LABEL, LET_GO_LABEL
from slingdrone_server.outputs.viewer.pull import PULL_PER_GIZMO
from slingdrone_server.outputs.viewer.scene import TRAJECTORY_RGB
from slingdrone_server.outputs.viewer.server import CAMERA_FOV_RAD, spectator_camera
from slingdrone_server.sim.users import GRASP_SLACK_M
from tests.integration import browser
from tests.integration.demo_process import ROOT, running_demo
from tests.integration.test_viewer_browser import (
    MIN_DRONE_PIXELS,
    _is_dashed,
    drone_blue,
)

pytestmark = pytest.mark.browser
AIM_TIMEOUT_S = 120.0
# Seen from the default corner camera a 1–2 m throw is only ~40–90 magenta pixels of dashes;
# nothing else in the scene or the GUI is magenta.
MIN_DEMO_LINE_PIXELS = 30
SCENE_COLUMNS = slice(0, 680)  # left of the GUI panel, whose blue buttons look like the drone


def scene(img: np.ndarray) -> np.ndarray:
    return img[:, SCENE_COLUMNS]


async def test_demo_viewer_shows_drone_and_dashed_trajectory_while_aiming() -> None:
    # "aim": the scripted user aims and holds at spots without releasing, so the live (magenta)
    # trajectory stays up for seconds at a time.
    with running_demo("--scenario", "aim", "--seed", "4", "--port", "0") as demo:
        async with browser.viser_page(demo.viewer_url, ESTOP_LABEL) as page:
            await browser.dismiss_software_webgl_notice(page)
            shown = await browser.wait_for_screenshot(
                page,
                lambda img: browser.count_near(img, TRAJECTORY_RGB) > MIN_DEMO_LINE_PIXELS
                and _is_dashed(scene(img)),
                timeout_s=AIM_TIMEOUT_S,
                page_shows=page.get_by_text("SLINGSHOT").first.is_visible,
            )
            await browser.screenshot_rgb(page, "demo_aiming.png")
    # A page that rendered nothing has no magenta, no dash blobs and no drone: all three fail.
    assert drone_blue(scene(shown)) > MIN_DRONE_PIXELS
    assert "Traceback" not in "".join(demo.output)


# ----- a newcomer's drags in the interactive demo ---------------------------------------

DEMO_CONFIG: SlingDroneConfig = load_config(Path(ROOT) / "configs" / "demo.toml")
FLIGHT_TIMEOUT_S = 60.0
SETTLED_S = 0.5  # the pull is held: |D| stays within SETTLED_M for this much demo time
SETTLED_M = 0.001
ARROW_GRAB_PX = 40.0  # on the gizmo's X arrow (≈85 px long), away from the planes at its root
XY_PLANE_RGB = (54, 142, 226)  # the gizmo's blue XY square (its Z arrow has the same blue)

State = dict[str, Any]


class FeedWatch:
    """The demo's rosbridge feed: every State, and the latest trajectory's end point."""

    def __init__(self) -> None:
        self.states: list[State] = []
        self.trajectory_end_m: Vec3 | None = None
        self._changed = asyncio.Event()

    async def run(self, port: int) -> None:
        async with websockets.connect(f"ws://127.0.0.1:{port}") as ws:
            for topic in (STATE, TRAJECTORY):
                await ws.send(json.dumps({"op": "subscribe", "topic": topic}))
            async for raw in ws:
                self._receive(json.loads(raw))

    def _receive(self, message: dict[str, Any]) -> None:
        if message.get("op") != "publish":
            return
        if message["topic"] == STATE:
            self.states.append(message["msg"])
        elif message["msg"]["poses"]:
            end = message["msg"]["poses"][-1]["pose"]["position"]
            self.trajectory_end_m = (end["x"], end["y"], end["z"])
        self._changed.set()

    async def wait_for(self, done: Callable[[list[State]], bool], timeout_s: float = FLIGHT_TIMEOUT_S) -> State:
        async def poll() -> State:
            while not (self.states and done(self.states)):
                self._changed.clear()
                await self._changed.wait()
            return self.states[-1]

        return await asyncio.wait_for(poll(), timeout_s)


@contextlib.asynccontextmanager
async def watching(port: int) -> AsyncIterator[FeedWatch]:
    watch = FeedWatch()
    task = asyncio.create_task(watch.run(port))
    try:
        yield watch
    finally:
        task.cancel()
        with contextlib.suppress(asyncio.CancelledError):
            await task


def mode_is(*modes: str) -> Callable[[list[State]], bool]:
    return lambda states: states[-1]["mode"] in modes


def stamp_s(state: State) -> float:
    return state["header"]["stamp"]["sec"] + state["header"]["stamp"]["nanosec"] * 1e-9


def displacement_m(state: State) -> Vec3:
    d = state["displacement"]
    return (d["x"], d["y"], d["z"])


def pull_settled(states: list[State]) -> bool:
    """Aiming, and D has stayed put for SETTLED_S (a pull still growing does not count)."""
    last = states[-1]
    if last["mode"] != "SLINGSHOT" or stamp_s(last) - stamp_s(states[0]) < SETTLED_S:
        return False
    recent = [s for s in states if stamp_s(s) >= stamp_s(last) - SETTLED_S]
    return all(s["mode"] == "SLINGSHOT" for s in recent) and all(
        norm(sub(displacement_m(s), displacement_m(last))) < SETTLED_M for s in recent
    )


def demo_camera() -> browser.ScreenCamera:
    return browser.ScreenCamera(*spectator_camera(DEMO_CONFIG.slingshot.hover_m), CAMERA_FOV_RAD)


def holder_spot_m() -> Vec3:
    """Where the gizmo waits: on the hand, holding the holder under p_des."""
    return sub(DEMO_CONFIG.slingshot.hover_m, (0.0, 0.0, DEMO_CONFIG.sim.leash_rest_length_m - GRASP_SLACK_M))


def along_px(start: tuple[float, float], toward: tuple[float, float], distance_px: float) -> tuple[float, float]:
    dx, dy = toward[0] - start[0], toward[1] - start[1]
    length = float(np.hypot(dx, dy))
    return (start[0] + dx * distance_px / length, start[1] + dy * distance_px / length)


async def xy_plane_px(page: Page, centre: tuple[float, float]) -> tuple[float, float]:
    """The middle of the gizmo's XY square: its blue, right of the (same blue) Z arrow."""
    img = await browser.screenshot_rgb(page)
    near = (np.abs(img.astype(np.int16) - np.asarray(XY_PLANE_RGB)) <= 25).all(axis=-1)
    ys, xs = np.nonzero(near)
    square = (xs > centre[0] + 8) & (np.abs(ys - centre[1]) < 30) & (xs < centre[0] + 80)
    assert np.count_nonzero(square) > 20, "the gizmo's XY square is not where the hand is"
    return float(xs[square].mean()), float(ys[square].mean())


def inside_the_arena(end_m: Vec3) -> bool:
    """Ends on the floor inside the geofence (not clipped at a wall or the ceiling)."""
    limit_m = DEMO_CONFIG.arena.max_m[0] - DEMO_CONFIG.arena.geofence_margin_m
    return abs(end_m[0]) < limit_m and abs(end_m[1]) < limit_m and end_m[2] < 0.1


async def test_a_first_40_px_mouse_drag_aims_inside_the_arena_and_let_go_throws() -> None:
    with running_demo("--scenario", "interactive", "--port", "0") as demo:
        async with watching(demo.feed_port) as feed, browser.viser_page(demo.viewer_url, ESTOP_LABEL) as page:
            await feed.wait_for(mode_is("HOVER"))
            camera = demo_camera()
            centre = camera.project(holder_spot_m())
            plus_x = camera.project(add(holder_spot_m(), (0.1, 0.0, 0.0)))
            grab = along_px(centre, plus_x, ARROW_GRAB_PX)
            await browser.mouse_drag(page, grab, along_px(centre, plus_x, ARROW_GRAB_PX + 40.0))
            aiming = await feed.wait_for(pull_settled)
            await browser.screenshot_rgb(page, "demo_pull.png")
            d = displacement_m(aiming)
            aim_threshold_m = DEMO_CONFIG.slingshot.deadband_m + DEMO_CONFIG.slingshot.hysteresis_m
            assert aim_threshold_m < norm(d) < 0.05, d  # a few cm: aiming, not out of the arena
            assert d[0] > 0.9 * norm(d)  # along the dragged arrow (+X)
            end_m = feed.trajectory_end_m
            assert end_m is not None and inside_the_arena(end_m), end_m
            assert end_m[0] < -1.0  # thrown away from the pull, a metre or more
            await page.get_by_role("button", name=LET_GO_LABEL).click()
            await feed.wait_for(mode_is("PROJECTILE"))  # the let-go was seen as a release


async def test_a_mouse_drag_aimed_at_the_can_grabs_it_and_it_is_put_back() -> None:
    s = DEMO_CONFIG.slingshot
    (can,) = (o for o in DEMO_CONFIG.sim.objects if o.name == "can")
    pull_m = aim_displacement(
        s.hover_m, can.position_m, DEMO_CONFIG.ballistics, s.gain_k, s.deadband_m + s.hysteresis_m + 0.004
    )
    assert pull_m is not None
    with running_demo("--scenario", "interactive", "--port", "0") as demo:
        async with watching(demo.feed_port) as feed, browser.viser_page(demo.viewer_url, ESTOP_LABEL) as page:
            await feed.wait_for(mode_is("HOVER"))
            camera = demo_camera()
            spot = holder_spot_m()
            grab = await xy_plane_px(page, camera.project(spot))
            grab_m = camera.on_height(grab, spot[2])  # the square drags in the hand's XY plane
            travel_m = scale((pull_m[0], pull_m[1], 0.0), 1.0 / PULL_PER_GIZMO)
            await browser.mouse_drag(page, grab, camera.project(add(grab_m, travel_m)))
            aiming = await feed.wait_for(pull_settled)
            await browser.screenshot_rgb(page, "demo_pull_can.png")
            assert aiming["target_object"] == "can", (displacement_m(aiming), pull_m)
            await page.get_by_role("button", name=LET_GO_LABEL).click()
            await feed.wait_for(lambda states: states[-1]["holding"] == "can")
            back = await feed.wait_for(lambda states: states[-1]["mode"] == "HOVER" and not states[-1]["holding"])
            assert "taken" in back["last_transition"]["reason"]  # delivered, and the hand took it
