"""The daemon bench's superseded updates: a frame whose drone position never reached the client
counts until the next position that did arrived, so dropping it cannot flatter the tail."""

from __future__ import annotations

from slingdrone_server.bench.daemon import superseded


def _key(i: int) -> tuple[float, float, float]:
    return (float(i), 0.0, 1.0)


def test_a_frame_replaced_in_the_buffer_is_shown_when_the_next_update_arrives() -> None:
    sent = {_key(i): 0.01 * i for i in range(6)}  # frames 0..5, 10 ms apart
    arrived = {_key(0): 0.0015, _key(1): 0.0115, _key(3): 0.0318, _key(5): 0.0512}  # 2 and 4 replaced
    assert superseded(sent, arrived) == [(0.02, 0.0318), (0.04, 0.0512)]


def test_frames_before_the_first_or_after_the_last_arrival_are_not_counted() -> None:
    sent = {_key(i): 0.01 * i for i in range(5)}
    arrived = {_key(1): 0.0115, _key(2): 0.0214}  # 0 before the client listened, 3 and 4 after the end
    assert superseded(sent, arrived) == []
    assert superseded(sent, {}) == []


def test_arrivals_of_positions_no_frame_sent_are_ignored() -> None:
    sent = {_key(0): 0.0, _key(1): 0.01, _key(2): 0.02}
    arrived = {_key(0): 0.001, (9.0, 9.0, 9.0): 0.015, _key(2): 0.0213}
    assert superseded(sent, arrived) == [(0.01, 0.0213)]
