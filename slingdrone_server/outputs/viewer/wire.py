"""Scene writes queued straight as viser messages, for the values that change every mocap frame.

viser's public setters (``handle.position = p``) re-check every write: ``cast_vector``,
``np.asarray`` and ``np.allclose`` (~30 µs of the ~50–90 µs a set costs), or for arrays a cast,
``np.array_equal`` and two copies. The viewer's ``Node`` already compared the value with the
one it sent last (a tuple compare), so here a changed value does only what the setter does
after its check: store it in the handle's state (what ``handle.position`` reads back) and
queue the same message (``SetPositionMessage``, ``SetOrientationMessage``,
``SceneNodeUpdateMessage``) through the scene's owner-stamping queue. That is ~5 µs, and a
mocap frame (drone pose, hand, holder, leash) costs ~30 µs instead of ~250 µs.

These are viser internals (1.x): :func:`fast_writes` checks once per handle that they are
there and the viewer falls back to the public setters when they are not (or the node was
removed, which the public setter refuses loudly). tests/unit/test_viewer_fast_scene.py holds
both paths to the same client-visible state.

:func:`send_at_once` is the other internal: the broadcast buffer's message window.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import viser
from viser import _messages

Vec3 = tuple[float, float, float]
Wxyz = tuple[float, float, float, float]


def fast_writes(handle: viser.SceneNodeHandle) -> bool:
    """True when ``handle`` has the state and queue this module writes to (viser 1.x)."""
    impl = getattr(handle, "_impl", None)
    return (
        impl is not None
        and isinstance(getattr(impl, "position", None), np.ndarray)
        and isinstance(getattr(impl, "wxyz", None), np.ndarray)
        and hasattr(getattr(impl, "api", None), "_queue_scene_message")
        and hasattr(impl, "props")
        and isinstance(getattr(impl, "removed", None), bool)
        and hasattr(_messages, "SetPositionMessage")
        and hasattr(_messages, "SetOrientationMessage")
        and hasattr(_messages, "SceneNodeUpdateMessage")
    )


def set_position(handle: viser.SceneNodeHandle, position_m: Vec3, fast: bool) -> None:
    """``handle.position = position_m``; ``fast``: without viser's re-check."""
    if not fast or handle._impl.removed:
        handle.position = position_m
        return
    impl = handle._impl
    value = (float(position_m[0]), float(position_m[1]), float(position_m[2]))
    impl.position[:] = value
    impl.api._queue_scene_message(_messages.SetPositionMessage(impl.name, value))


def set_wxyz(handle: viser.SceneNodeHandle, wxyz: Wxyz, fast: bool) -> None:
    """``handle.wxyz = wxyz``; ``fast``: without viser's re-check."""
    if not fast or handle._impl.removed:
        handle.wxyz = wxyz
        return
    impl = handle._impl
    value = (float(wxyz[0]), float(wxyz[1]), float(wxyz[2]), float(wxyz[3]))
    impl.wxyz[:] = value
    impl.api._queue_scene_message(_messages.SetOrientationMessage(impl.name, value))


def set_array_prop(handle: viser.SceneNodeHandle, name: str, value: np.ndarray, fast: bool) -> None:
    """``setattr(handle, name, value)`` for an array property (line segments' ``points``) whose
    new value the caller knows differs; ``fast``: without viser's cast and equality check."""
    current: Any = getattr(handle._impl.props, name, None) if fast else None
    if not isinstance(current, np.ndarray) or handle._impl.removed or value.dtype != current.dtype:
        setattr(handle, name, value)
        return
    impl = handle._impl
    stored = value.copy()  # neither the caller's array nor the one queued: both may be reused
    setattr(impl.props, name, stored)
    impl.api._queue_scene_message(_messages.SceneNodeUpdateMessage(impl.name, {name: stored.copy()}))


def send_at_once(server: viser.ViserServer) -> bool:
    """Let viser send each window of messages as soon as it is queued, without a flush.

    After each window, viser's sender waits out ``window_duration_sec`` (1/60 s) unless it is
    flushed. A flush wakes viser's thread a second time: ``call_soon_threadsafe`` is a
    self-pipe write, and the write hands it the GIL. With a zero window, the wake from the end
    of the atomic block is enough. That is one GIL hand-over fewer per mocap frame and per tick
    (bench ``daemon``: datagram → viewer p99 3.8–4.7 → 2.8–3.1 ms). Returns False when this
    viser has no such buffer: the caller then keeps flushing."""
    buffer = getattr(getattr(server, "_websock_server", None), "_broadcast_buffer", None)
    if not isinstance(getattr(buffer, "window_duration_sec", None), float):
        return False
    buffer.window_duration_sec = 0.0  # type: ignore[union-attr]
    return True
