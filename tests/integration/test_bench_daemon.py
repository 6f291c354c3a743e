"""Smoke test of the ``daemon`` bench section: one quick real-time run (sim → UDP → daemon →
viser → a websocket client in a child process) yields sane, self-consistent figures.
No timing thresholds: only that every figure was really measured and fits the others."""

from __future__ import annotations

import json
import math

from slingdrone_server.bench import daemon

TICK_KEYS = ("tick_us_p50", "tick_us_p99", "tick_core_only_us_p50", "tick_core_only_us_p99")
LATENCY_KEYS = ("mocap_to_viewer_ms_p50", "mocap_to_viewer_ms_p99", "mocap_to_daemon_ms_p50",
                "mocap_to_daemon_ms_p99", "publish_to_viewer_ms_p50", "publish_to_viewer_ms_p99")


def test_quick_run_measures_ticks_and_latencies_against_their_baselines() -> None:
    result = daemon.run(quick=True)
    assert json.loads(json.dumps(result)) == result
    for key in (*TICK_KEYS, *LATENCY_KEYS, "mocap_to_publish_ms_p50", "tick_ratio", "latency_ratio"):
        assert math.isfinite(result[key]) and result[key] > 0, key
    for stem in ("tick_us", "tick_core_only_us", "mocap_to_viewer_ms", "mocap_to_daemon_ms"):
        assert result[f"{stem}_p99"] >= result[f"{stem}_p50"], stem
    assert math.isclose(result["tick_ratio"], result["tick_us_p50"] / result["tick_core_only_us_p50"], abs_tol=0.01)
    assert math.isclose(
        result["latency_ratio"], result["mocap_to_viewer_ms_p50"] / result["mocap_to_daemon_ms_p50"], abs_tol=0.1
    )
    # The scenario really aimed, the baseline really ticked the same states, and the client
    # received updates that all came from frames this run sent.
    assert result["aims"] == 1 and 0 < result["aim_ticks"] < result["ticks"]
    assert result["baseline_same_ticks"] is True
    # the viewer moves the drone on every mocap frame (more updates than ticks, ≤ 1 per frame;
    # a superseded one counts until the next arrived)
    assert result["ticks"] < result["samples"] <= result["mocap_frames"]
    assert result["unmatched_updates"] == 0
    assert 0 <= result["superseded_updates"] < result["samples"]
    assert result["mocap_frames"] > result["ticks"]  # 100 Hz mocap, 30 Hz ticks
    assert result["viewer_frames"] > 0 and result["viewer_bytes"] > 0
    # the floor (a bare viser server, no daemon) was measured in the same run, on its own stamps
    for key in ("viser_floor_ms_p50", "viser_floor_ms_p99", "mocap_to_viewer_vs_floor_p50",
                "mocap_to_viewer_vs_floor_p99"):
        assert math.isfinite(result[key]) and result[key] > 0, key
    assert result["viser_floor_ms_p99"] >= result["viser_floor_ms_p50"]
    assert 0 < result["viser_floor_samples"] <= result["viser_floor_sent"] <= result["viser_floor_received"]
    assert result["viser_floor_malformed"] == 0
    assert math.isclose(result["mocap_to_viewer_vs_floor_p99"],
                        result["mocap_to_viewer_ms_p99"] / result["viser_floor_ms_p99"], abs_tol=0.01)
    lines = daemon.describe(result)
    assert lines and all(isinstance(line, str) and line for line in lines)
