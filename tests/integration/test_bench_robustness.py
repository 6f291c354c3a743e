"""Smoke tests of the ``fuzz``, ``fence`` and ``outcome`` bench sections (quick counts): the
contract's keys, every datagram/throw/aim accounted for, and the safety figures that must hold
at any count. ``soak`` is left to `slingdrone bench` (10 simulated seconds are its quick run).
"""

from __future__ import annotations

import json
import math

from slingdrone_server.bench import fence, fuzz, outcome


def test_fuzz_counts_every_datagram_and_nothing_crashes() -> None:
    result = fuzz.run(quick=True)
    assert json.loads(json.dumps(result)) == result
    assert result["datagrams"] == fuzz.QUICK_DATAGRAMS
    assert result["crashes"] == 0 and result["uncounted"] == 0
    assert all(n > 0 for n in result["frames"])  # mutated datagrams did reach every accept path
    assert fuzz.describe(result)


def test_fence_throws_never_reach_the_arena_walls() -> None:
    result = fence.run(quick=True)
    assert {"throws", "breaches"} <= result.keys()
    assert result["throws"] == fence.QUICK_THROWS
    assert 0 <= result["breaches"] <= result["throws"] - result["refused"]
    margin_m = fence.load_config(fence.shipped_config("demo")).arena.geofence_margin_m
    assert result["max_excess_m"] < margin_m  # past the geofence at worst, never the wall
    assert fence.describe(result)


def test_outcome_reports_every_aim_with_the_contract_keys() -> None:
    result = outcome.run(quick=True)
    keys = {"aims", "grab_success", "end_error_mean_m", "end_error_p95_m", "false_aims", "false_releases"}
    assert keys <= result.keys()
    assert result["aims"] == outcome.QUICK_AIMS == sum(result["outcomes"].values())
    assert 0.0 <= result["grab_success"] <= 1.0
    assert 0.0 < result["end_error_mean_m"] <= result["end_error_p95_m"] and math.isfinite(result["end_error_p95_m"])
    assert result["false_releases"] == 0 and result["false_aims"] == 0
    assert outcome.describe(result)
