"""The viser 3D viewer output: scene + GUI panel, bridged between viser's thread and ours.

viser runs its own thread and event loop, and calls our GUI/gizmo callbacks there. This class
is the one place that crosses: every request and every pull is handed to the daemon's loop
with ``loop.call_soon_threadsafe`` (captured in :meth:`start`), so ``request_sink`` and
``hand_control`` only ever run on the daemon's loop. ``publish`` (each tick) and ``on_frame``
(each mocap frame: the viewer is also an ``Observer``, so the drone moves at the mocap rate)
run on the daemon's loop and only enqueue viser messages (viser's thread sends them).
Flight requests are checked against :class:`FlightAccess` (the feed's token, per browser)
on viser's thread, before they cross.
"""

from __future__ import annotations

import asyncio
import logging
import math
from collections.abc import Callable, Sequence

import viser

from ...config import SlingDroneConfig
from ...core.geometry import Vec3
from ...core.requests import OperatorRequest
from ...core.snapshot import Snapshot, Transition
from ...mocap.base import MocapFrame
from ..base import NullObserver, RequestSink
from .access import FlightAccess
from .gui import PULL_HELP, GuiPanel, QuestionnaireDone, QuestionnairePanel, TokenPrompt
from .pull import PULL_PER_GIZMO, PullHandle
from .scene import Node, SceneView
from .wire import send_at_once

log = logging.getLogger(__name__)

# The simulated hand: told the displacement D (m, from p_des) to hold, or None to let go.
HandControl = Callable[[Vec3 | None], None]

CAMERA_FOV_RAD = math.radians(75.0)  # vertical; viser's default, stated so tests can aim a mouse
_GIZMO_SIZE_PX = 90  # screen-sized, so it stays grabbable from across the arena
# Where the gizmo waits (below p_des, at leash length) before mocap has seen a hand or holder.
_GIZMO_DROP_M = 0.15


class ViewerOutput(NullObserver):
    """``Output`` (and ``Observer`` of mocap frames) serving the viser viewer on
    ``config.viewer.host:port``."""

    def __init__(
        self,
        config: SlingDroneConfig,
        request_sink: RequestSink,
        hand_control: HandControl | None = None,
    ) -> None:
        self._config = config
        self._sink = request_sink
        self._hand_control = hand_control
        self._loop: asyncio.AbstractEventLoop | None = None
        self._server: viser.ViserServer | None = None
        self._scene: SceneView | None = None
        self._gui: GuiPanel | None = None
        self._gizmo: Node | None = None
        self._questionnaire: QuestionnairePanel | None = None
        self._dragging = False  # touched only on viser's loop thread and read on ours
        self._pull = PullHandle()  # viser's loop thread only
        self._access = FlightAccess(config.feed.token or None)  # viser's loop thread only
        self.publish_count = 0  # ticks rendered (replay checks the viewer saw every one)
        self.flushes = True  # False once viser sends each window unasked (wire.send_at_once)

    @property
    def port(self) -> int:
        """The port viser really bound (differs from the config for port 0 or a taken port)."""
        if self._server is None:
            raise RuntimeError("viewer not started")
        return self._server.get_port()

    @property
    def url(self) -> str:
        host = self._config.viewer.host
        return f"http://{'[' + host + ']' if ':' in host else host}:{self.port}/"

    @property
    def scene(self) -> SceneView:
        if self._scene is None:
            raise RuntimeError("viewer not started")
        return self._scene

    async def start(self) -> None:
        self._loop = asyncio.get_running_loop()
        # The constructor binds the socket and waits for viser's thread: keep it off our loop.
        self._server = await self._loop.run_in_executor(None, self._make_server)
        self.flushes = not send_at_once(self._server)
        self._scene = SceneView(self._server.scene, self._config)
        let_go = self._let_go if self._hand_control is not None else None
        self._gui = GuiPanel(self._server.gui, self._submit, let_go, self._pull_help())
        if self._access.locked:
            self._guard_flight_controls(self._server, self._gui.access_order)
        if self._hand_control is not None:
            self._gizmo = self._add_gizmo(self._server)
        log.info("viewer at %s", self.url)

    def _pull_help(self) -> str:
        s = self._config.slingshot
        return PULL_HELP.format(gizmo_cm=1.0 / PULL_PER_GIZMO, aim_mm=(s.deadband_m + s.hysteresis_m) * 1000)

    def _guard_flight_controls(self, server: viser.ViserServer, order: float) -> None:
        """Every browser gets its own token prompt; leaving forgets its unlock."""
        access = self._access

        async def on_connect(client: viser.ClientHandle) -> None:
            TokenPrompt(client.gui, order, lambda text: access.offer(client.client_id, text))

        async def on_disconnect(client: viser.ClientHandle) -> None:
            access.forget(client.client_id)

        server.on_client_connect(on_connect)
        server.on_client_disconnect(on_disconnect)

    def _make_server(self) -> viser.ViserServer:
        cfg = self._config.viewer
        server = viser.ViserServer(host=cfg.host, port=cfg.port, label="SlingDrone", verbose=False)
        position_m, look_at_m = spectator_camera(self._config.slingshot.hover_m)
        server.initial_camera.position = position_m
        server.initial_camera.look_at = look_at_m
        server.initial_camera.fov = CAMERA_FOV_RAD
        return server

    def _add_gizmo(self, server: viser.ViserServer) -> Node:
        handle = server.scene.add_transform_controls(
            "/hand_gizmo", scale=_GIZMO_SIZE_PX, fixed=True, disable_rotations=True, depth_test=False
        )

        async def on_update(event: viser.TransformControlsEvent) -> None:
            # Runs on viser's loop, in drag order (async callbacks are not reordered).
            self._dragging = event.phase != "end"
            gizmo.forget()  # the browser moved it: the next publish must re-send its pose
            x, y, z = (float(v) for v in handle.position)
            self._to_loop(self._move_hand, self._pull.drag(event.phase, (x, y, z)))

        gizmo = Node(handle)
        handle.on_update(on_update)
        return gizmo

    def publish(self, snapshot: Snapshot, transitions: Sequence[Transition]) -> None:
        """Once per tick on the daemon's loop; enqueues only what changed, never blocks.

        ``transitions`` need no extra work: the panel shows ``snapshot.last_transition``.
        """
        if self._scene is None or self._gui is None or self._server is None:
            return
        # One tick = one message window, sent at once. Atomic: outside such a block every
        # message queued wakes viser's thread (a self-pipe write, ~5 a tick), which then
        # sends a partial window while this thread still holds the GIL for the rest.
        with self._server.atomic():
            self._scene.update(snapshot)
            self._gui.update(snapshot)
            if self._gizmo is not None and not self._dragging:
                self._gizmo.show(_gizmo_home(snapshot))
        self._send_now()
        self.publish_count += 1

    def on_frame(self, frame: MocapFrame) -> None:
        """Each mocap frame, before the core sees it: move the tracked bodies now, as one
        atomic window sent at once (viser's thread sends it; the tick redraws the rest)."""
        scene, server = self._scene, self._server
        if scene is None or server is None:
            return
        with server.atomic():
            moved = scene.move_bodies(frame.bodies)
        if moved:
            self._send_now()

    def _send_now(self) -> None:
        """What was queued goes out now, not after viser's 1/60 s window (mocap → browser p50
        ~11 ms → ~2 ms): by itself with the zero window, else by a flush."""
        if self.flushes and self._server is not None:
            self._server.flush()

    def show_study_target(self, label: str, target_m: Vec3 | None) -> None:
        """A study's open trial ("target k/N" at ``target_m``; None hides it). Daemon loop."""
        if self._scene is None or self._gui is None or self._server is None:
            return
        self._scene.show_study_target(label, target_m)
        self._gui.show_study(label if target_m is not None else "")
        self._send_now()

    def offer_questionnaire(self, sheet: str, statements: tuple[tuple[int, str], ...], scale: tuple[int, int],
                            submit: QuestionnaireDone | None) -> None:
        """Show the questionnaire (statements in the order to offer them), or remove it with
        ``submit`` None. The answers reach ``submit`` on the daemon's loop. Daemon loop."""
        if self._questionnaire is not None:
            self._questionnaire.remove()
            self._questionnaire = None
        if submit is None or self._server is None:
            return
        self._questionnaire = QuestionnairePanel(
            self._server.gui, sheet, statements, scale, lambda sh, answers: self._to_loop(submit, sh, answers))

    async def stop(self) -> None:
        server, self._server = self._server, None
        self._scene = self._gui = self._gizmo = self._questionnaire = None
        if server is not None and self._loop is not None:
            await self._loop.run_in_executor(None, server.stop)  # joins viser's thread

    # --- the bridge: viser's thread -> the daemon's loop -------------------------------

    def _to_loop(self, fn: Callable[..., None], *args: object) -> None:
        loop = self._loop
        if loop is None:
            return
        try:
            loop.call_soon_threadsafe(fn, *args)
        except RuntimeError:  # the daemon's loop closed while a click was in flight
            log.warning("viewer input dropped: the daemon loop is closed")

    def _submit(self, request: OperatorRequest, client_id: int | None) -> None:
        refusal = self._access.refusal(request, client_id)
        if refusal is None:
            self._to_loop(self._deliver, request)
        else:
            self._to_loop(self._show_result, request, refusal)

    def _deliver(self, request: OperatorRequest) -> None:
        self._show_result(request, self._sink(request))

    def _show_result(self, request: OperatorRequest, refusal: str | None) -> None:
        if refusal is not None:
            log.info("viewer request %s refused: %s", request, refusal)
        if self._gui is not None:
            self._gui.show_result(request, refusal)

    def _move_hand(self, pull_m: Vec3) -> None:
        if self._hand_control is not None:
            self._hand_control(pull_m)

    def _let_go(self) -> None:
        self._dragging = False
        self._pull.let_go()
        hand_control = self._hand_control
        if hand_control is not None:
            self._to_loop(hand_control, None)


def spectator_camera(hover_m: Vec3) -> tuple[Vec3, Vec3]:
    """(position, look-at) of the opening view: ~3.5 m from p_des, beside and a little above
    it, so the drone, the leash and throws of 1–2 m fill the view (zoom out for the arena)."""
    x, y, z = hover_m
    return (x + 1.6, y - 2.9, z + 0.7), (x + 0.2, y + 0.3, z - 0.45)


def _gizmo_home(s: Snapshot) -> Vec3:
    """The gizmo rests on the hand (what hand_control moves), else the holder, else below p_des."""
    for pose in (s.hand, s.holder):
        if pose is not None:
            return pose.position_m
    x, y, z = s.hover_m
    return (x, y, z - _GIZMO_DROP_M)
