"""Strict reading of what a feed client sends: one rosbridge frame's JSON and its fields.

Every check raises :class:`MalformedFeedMessage` with a sentence for the client's status
message; the session (``protocol.py``) turns that into a status frame and counts it.
"""

from __future__ import annotations

import json
from typing import Any

from ...errors import MalformedFeedMessage


def normalize_type(ros_type: str) -> str:
    """'geometry_msgs/msg/PoseStamped' (ROS 2) and 'geometry_msgs/PoseStamped' are one type."""
    return ros_type.replace("/msg/", "/")


def parse_frame(data: str | bytes) -> dict[str, Any]:
    if not isinstance(data, str):
        raise MalformedFeedMessage("binary frames are not supported: send JSON text")
    try:
        msg = json.loads(data, parse_constant=_reject_constant)
    except (ValueError, RecursionError) as exc:  # JSONDecodeError is a ValueError
        raise MalformedFeedMessage(f"not valid JSON: {str(exc)[:80]}") from None
    if not isinstance(msg, dict):
        raise MalformedFeedMessage(f"a frame must be a JSON object, got {type(msg).__name__}")
    return msg


def _reject_constant(name: str) -> Any:
    raise ValueError(f"{name} is not JSON")


def echoable(msg_id: Any) -> Any:
    """Ids are echoed only when they are plain JSON scalars (never a 1 MB nested object)."""
    if isinstance(msg_id, (str, int, float)) and len(str(msg_id)) <= 256:
        return msg_id
    return None


def topic_of(msg: dict[str, Any], allowed: dict[str, str]) -> str:
    topic = msg.get("topic")
    if not isinstance(topic, str):
        raise MalformedFeedMessage(f"{msg.get('op')} needs a string 'topic'")
    if topic not in allowed:
        raise MalformedFeedMessage(f"topic {topic!r:.60} not available; have {', '.join(allowed)}")
    return topic


def check_type(msg: dict[str, Any], expected: str, required: bool = False) -> None:
    given = msg.get("type")
    if given in (None, "") and not required:
        return
    if not isinstance(given, str) or normalize_type(given) != expected:
        raise MalformedFeedMessage(f"{msg['topic']} has type {expected}, not {given!r:.60}")


def count_field(msg: dict[str, Any], name: str) -> int:
    value = msg.get(name, 0)
    if value is None:
        return 0
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= 10**9:
        raise MalformedFeedMessage(f"{name} must be a non-negative integer")
    return value


def subscription_key(msg: dict[str, Any]) -> str:
    """Subscriptions are keyed by the client's id (rosbridge semantics), '' when it has none."""
    msg_id = msg.get("id")
    if msg_id is not None and not isinstance(msg_id, (str, int)):
        raise MalformedFeedMessage("id must be a string")
    return "" if msg_id is None else str(msg_id)
