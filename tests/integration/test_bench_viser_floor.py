"""The ``daemon`` bench's floor (``bench/viser_floor.py``): each stamped datagram moves the
node on a real viser server to the stamp, and anything else is counted, not decoded."""

from __future__ import annotations

import asyncio
import contextlib
import sys

import viser

from slingdrone_server.bench import mocap_send, viser_floor


def test_a_stamped_datagram_moves_the_node_to_its_stamp_and_a_malformed_one_is_counted() -> None:
    with contextlib.redirect_stdout(sys.stderr):
        server = viser.ViserServer(host="127.0.0.1", port=0, verbose=False)
    try:
        handle = server.scene.add_icosphere(viser_floor.NODE, radius=0.05)
        mover = viser_floor._Mover(server, handle)
        mover.datagram_received(b"\x00" * 3, ("127.0.0.1", 1))
        mover.datagram_received(mocap_send.STAMP.pack(12.5, 7.0), ("127.0.0.1", 1))
        assert (mover.received, mover.malformed) == (1, 1)
        assert tuple(handle.position) == (12.5, 7.0, 1.0)
    finally:
        server.stop()


def test_the_floor_is_measured_on_every_update_after_the_warm_up() -> None:
    with contextlib.redirect_stdout(sys.stderr):
        result = asyncio.run(viser_floor.measure(1.0))
    assert result["viser_floor_sent"] == round(1.0 * viser_floor.RATE_HZ)
    assert result["viser_floor_received"] == result["viser_floor_sent"] + round(viser_floor.WARM_UP_S * viser_floor.RATE_HZ)
    # viser may drop a position superseded before its window went out, never add one
    assert 0 < result["viser_floor_samples"] <= result["viser_floor_sent"]
    assert 0 < result["viser_floor_ms_p50"] <= result["viser_floor_ms_p99"]
    assert result["viser_floor_malformed"] == 0
