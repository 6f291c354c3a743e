"""One feed client's rosbridge v2 session, sans I/O (like ``websockets.protocol.Protocol``).

Frames go in with :meth:`FeedSession.receive`, topic frames with :meth:`FeedSession.offer`;
the adapter drains :meth:`next_frame` (what to send), :meth:`events_received` (operator
requests to hand to the core) and reads :attr:`closing`. Times are passed in: ``now_s``
(a real clock) paces the flood limit, the snapshot's ``t_s`` paces ``throttle_rate``.

Slow clients: each subscribed topic has an outbox holding only the newest
``max(1, queue_length)`` frames; an older unsent frame is dropped and counted, so a client
that cannot keep up gets the latest state, never a growing backlog.
"""

from __future__ import annotations

import hmac
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ...core.requests import HandPoseInput, OperatorRequest
from ...errors import MalformedFeedMessage
from .schema import (
    ALIGNMENT,
    HAND_POSE,
    INBOUND,
    LATCHED_TYPES,
    RELAYED_TYPES,
    TOPIC_TYPES,
    Alignment,
    Frame,
    PoseStamped,
    ServiceResponseFrame,
    StatusFrame,
    XrPageConfig,
    alignment_from_wire,
    encode_frame,
    pose_from_wire,
)
from .client_frames import check_type, count_field, echoable, parse_frame, subscription_key, topic_of
from .services import EMERGENCY_STOP, SERVICES, XR_CONFIG, service_request

CLIENT_TOPICS: dict[str, str] = {HAND_POSE: PoseStamped.ros_type, **RELAYED_TYPES,
                                 **{t: i.ros_type for t, i in INBOUND.items()}}  # clients may publish
SUBSCRIBABLE: dict[str, str] = {**TOPIC_TYPES, **RELAYED_TYPES, **LATCHED_TYPES}
CLOSE_POLICY_VIOLATION = 1008  # RFC 6455: the flood limit closes with this code
_LEVELS = ("info", "warning", "error", "none")  # rosbridge set_level order


@dataclass(slots=True)
class FeedStats:
    """Counters for the whole feed, shared by every session (mutable on purpose)."""

    clients: int = 0
    messages_in: int = 0
    errors: int = 0
    refused: int = 0
    dropped_slow: int = 0
    throttled: int = 0
    disconnects_flood: int = 0


@dataclass(frozen=True, slots=True)
class ServiceCall:
    service: str
    id: Any  # echoed verbatim in the response


@dataclass(frozen=True, slots=True)
class RequestEvent:
    """An operator request for the core; ``reply_to`` is None for a topic publish."""

    request: OperatorRequest
    reply_to: ServiceCall | None
    id: Any = None


@dataclass(slots=True)
class _Subscription:
    """One topic's subscriptions, by the client's ids; the fastest rate and the longest
    queue win. Both are kept up to date on change: ``admit`` reads them per client per tick."""

    by_id: dict[str, tuple[int, int]] = field(default_factory=dict)  # id → (throttle_ms, queue)
    last_offer_t_s: float | None = None
    throttle_ms: int = 0
    queue_length: int = 1

    def set(self, key: str, throttle_ms: int, queue_length: int) -> None:
        self.by_id[key] = (throttle_ms, queue_length)
        self._changed()

    def drop(self, key: str) -> None:
        self.by_id.pop(key, None)
        if self.by_id:
            self._changed()

    def _changed(self) -> None:
        self.throttle_ms = min(t for t, _ in self.by_id.values())
        self.queue_length = max(1, max(q for _, q in self.by_id.values()))


class FeedSession:
    def __init__(self, *, token: str | None, max_messages_per_s: float, stats: FeedStats,
                 now_s: float, xr_config: XrPageConfig | None = None) -> None:
        self._token = token
        self._xr_config = xr_config
        self._rate = max_messages_per_s
        self._allowance = max_messages_per_s  # token bucket: one second of burst
        self._last_s = now_s
        self._stats = stats
        self._level = _LEVELS.index("error")
        self._subs: dict[str, _Subscription] = {}
        self._topics: frozenset[str] = frozenset()  # the keys of _subs, read every tick
        self._replies: deque[str] = deque()
        self._outbox: dict[str, deque[str]] = {}
        self._ready: deque[str] = deque()
        self._events: list[RequestEvent] = []
        self._relayed: list[Alignment] = []
        self._inbound: list[tuple[str, Any]] = []
        self.closing: tuple[int, str] | None = None
        self._ops: dict[str, Callable[[dict[str, Any]], None]] = {
            "subscribe": self._subscribe, "unsubscribe": self._unsubscribe,
            "advertise": self._advertise, "unadvertise": self._unadvertise,
            "publish": self._publish, "call_service": self._call_service,
            "set_level": self._set_level,
        }

    # --- input ---------------------------------------------------------------------------

    def receive(self, now_s: float, data: str | bytes) -> None:
        """One WebSocket message from the client; bad input becomes a status error."""
        if self.closing is not None:
            return
        self._stats.messages_in += 1
        if not self._within_rate(now_s):
            self._stats.disconnects_flood += 1
            self._status("error", f"more than {self._rate:g} messages/s: disconnecting")
            self.closing = (CLOSE_POLICY_VIOLATION, "message rate limit exceeded")
            return
        msg_id = None
        try:
            msg = parse_frame(data)
            msg_id = msg.get("id")
            op = msg.get("op")
            handler = self._ops.get(op) if isinstance(op, str) else None
            if handler is None:
                raise MalformedFeedMessage(f"unknown or unsupported op {op!r:.40}")
            handler(msg)
        except MalformedFeedMessage as exc:
            self._status("error", str(exc), msg_id)

    def offer(self, t_s: float, topic: str, frame: str) -> None:
        """The newest encoded publish frame of ``topic``; kept only if subscribed."""
        if self.admit(t_s, topic):
            self.queue(topic, frame)

    def admit(self, t_s: float, topic: str) -> bool:
        """Is ``topic``'s frame of the tick at ``t_s`` due for this client (subscribed, not
        throttled)? True counts as sent for ``throttle_rate``: queue or write it."""
        sub = self._subs.get(topic)
        if sub is None:
            return False
        if sub.throttle_ms > 0 and sub.last_offer_t_s is not None:
            if (t_s - sub.last_offer_t_s) * 1000.0 < sub.throttle_ms:
                self._stats.throttled += 1
                return False
        sub.last_offer_t_s = t_s
        return True

    def queue(self, topic: str, frame: str) -> None:
        """An admitted frame into ``topic``'s newest-only outbox (drains via next_frame)."""
        sub = self._subs[topic]
        box = self._outbox.get(topic)
        if box is None or box.maxlen != sub.queue_length:
            box = self._outbox[topic] = deque(box or (), maxlen=sub.queue_length)
        if not box:
            self._ready.append(topic)
        elif len(box) == box.maxlen:
            self._stats.dropped_slow += 1
        box.append(frame)

    @property
    def idle(self) -> bool:
        """Nothing waits in an outbox: an admitted frame may go straight to the socket,
        ahead of nothing (the adapter's fast path), unless the session is closing."""
        return not self._replies and not self._ready and self.closing is None

    def complete(self, event: RequestEvent, refusal: str | None) -> None:
        """The core's answer to an event from :meth:`events_received` (None = accepted)."""
        if refusal is not None:
            self._stats.refused += 1
        if event.reply_to is not None:
            self._respond(event.reply_to, refusal)
        elif refusal is not None:
            self._status("error", f"{HAND_POSE}: {refusal}", event.id)

    # --- output --------------------------------------------------------------------------

    @property
    def subscribed_topics(self) -> frozenset[str]:
        """Kept by subscribe/unsubscribe, not built per call: publish reads every client's."""
        return self._topics

    def next_frame(self) -> str | None:
        """Replies first (in order), then topics round-robin, newest frames only."""
        if self._replies:
            return self._replies.popleft()
        while self._ready and self.closing is None:  # a closing client gets its status only
            topic = self._ready.popleft()
            box = self._outbox.get(topic)
            if box:
                frame = box.popleft()
                if box:
                    self._ready.append(topic)
                return frame
        return None

    def events_received(self) -> list[RequestEvent]:
        out, self._events = self._events, []
        return out

    def inbound_received(self) -> list[tuple[str, Any]]:
        """(topic, decoded message) of schema.INBOUND topics since the last call (drains)."""
        out, self._inbound = self._inbound, []
        return out

    def relayed_received(self) -> list[Alignment]:
        """Messages of RELAYED_TYPES topics since the last call, for every subscriber (drains)."""
        out, self._relayed = self._relayed, []
        return out

    # --- ops -----------------------------------------------------------------------------

    def _subscribe(self, msg: dict[str, Any]) -> None:
        topic = topic_of(msg, SUBSCRIBABLE)
        check_type(msg, SUBSCRIBABLE[topic])
        throttle_ms = count_field(msg, "throttle_rate")
        queue_length = count_field(msg, "queue_length")
        compression = msg.get("compression", "none")
        if compression not in ("none", None):
            self._status("warning", f"compression {compression!r:.20} unsupported: sending JSON")
        key = subscription_key(msg)  # validate everything before any state changes
        self._subs.setdefault(topic, _Subscription()).set(key, throttle_ms, queue_length)
        self._topics = frozenset(self._subs)

    def _unsubscribe(self, msg: dict[str, Any]) -> None:
        topic = topic_of(msg, SUBSCRIBABLE)
        sub = self._subs.get(topic)
        if sub is None:
            return
        if "id" in msg:
            sub.drop(subscription_key(msg))
        if "id" not in msg or not sub.by_id:
            del self._subs[topic]
            self._outbox.pop(topic, None)
            self._topics = frozenset(self._subs)

    def _advertise(self, msg: dict[str, Any]) -> None:
        """Only checked: like rosbridge, a publish does not need a prior advertise."""
        topic = topic_of(msg, CLIENT_TOPICS)
        check_type(msg, CLIENT_TOPICS[topic], required=True)

    def _unadvertise(self, msg: dict[str, Any]) -> None:
        topic_of(msg, CLIENT_TOPICS)

    def _publish(self, msg: dict[str, Any]) -> None:
        topic = topic_of(msg, CLIENT_TOPICS)
        if topic == ALIGNMENT:
            self._relayed.append(alignment_from_wire(msg.get("msg")))
            return
        if topic in INBOUND:  # a bad one raises MalformedFeedMessage: status error, counted
            self._inbound.append((topic, INBOUND[topic].decode(msg.get("msg"))))
            return
        pose = pose_from_wire(msg.get("msg"))
        self._events.append(RequestEvent(HandPoseInput(pose), None, msg.get("id")))

    def _set_level(self, msg: dict[str, Any]) -> None:
        level = msg.get("level")
        if level not in _LEVELS:
            raise MalformedFeedMessage(f"level must be one of {', '.join(_LEVELS)}")
        self._level = _LEVELS.index(level)

    def _call_service(self, msg: dict[str, Any]) -> None:
        service = msg.get("service")
        if not isinstance(service, str):
            raise MalformedFeedMessage("call_service needs a string 'service'")
        args = msg.get("args", {})
        if args is None or args == []:  # roslibjs sends [] for an empty request
            args = {}
        if not isinstance(args, dict):
            raise MalformedFeedMessage("call_service 'args' must be an object")
        call = ServiceCall(service, msg.get("id"))
        if service not in SERVICES:
            self._respond(call, f"unknown service {service!r:.60}; have {', '.join(SERVICES)}")
            return
        if service == XR_CONFIG:
            self._answer_xr_config(call)
            return
        if service != EMERGENCY_STOP:
            refusal = self._check_token(args.get("token"))
            if refusal is not None:
                self._stats.refused += 1
                self._respond(call, refusal)
                return
        try:
            request = service_request(service, args)
        except MalformedFeedMessage as exc:
            self._respond(call, str(exc))
            return
        self._events.append(RequestEvent(request, call))

    def _check_token(self, offered: Any) -> str | None:
        """Flight services need the configured token; with none configured they are off."""
        if self._token is None:
            return "flight services are disabled: no feed token is configured"
        if not isinstance(offered, str) or not hmac.compare_digest(
            offered.encode("utf-8", "replace"), self._token.encode("utf-8")
        ):
            return "missing or wrong token"
        return None

    # --- helpers -------------------------------------------------------------------------

    def _within_rate(self, now_s: float) -> bool:
        elapsed_s = max(0.0, now_s - self._last_s)
        self._last_s = now_s
        self._allowance = min(self._rate, self._allowance + elapsed_s * self._rate)
        if self._allowance < 1.0:
            return False
        self._allowance -= 1.0
        return True

    def _answer_xr_config(self, call: ServiceCall) -> None:
        if self._xr_config is None:
            self._respond(call, "this feed has no XR page configuration")
        else:
            self._send(ServiceResponseFrame(call.service, self._xr_config, True, call.id))

    def _respond(self, call: ServiceCall, refusal: str | None) -> None:
        values = {"success": True, "message": "accepted"} if refusal is None else {"message": refusal}
        frame = ServiceResponseFrame(call.service, values, refusal is None, call.id)
        self._send(frame)

    def _status(self, level: str, text: str, msg_id: Any = None) -> None:
        if level == "error":
            self._stats.errors += 1
        if _LEVELS.index(level) >= self._level:
            self._send(StatusFrame(level, text, echoable(msg_id)))

    def _send(self, frame: Frame) -> None:
        self._replies.append(encode_frame(frame))
