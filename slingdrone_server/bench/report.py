"""Bench section ``report``: how long `slingdrone report` takes on a long recording.

Goal: the report of a 30-minute recording in ≤ 20 s. The input is a `demo` recording (grab
scenario, Foxglove channels included): its ticks come from the recorder's per-tick summary
(``/daemon/summary``), so the report does not replay the mocap. ``--quick`` records 15 s and
scales the goal by duration. Baselines, timed in the same run on the same file: one read-only
pass over its messages (the lean MCAP reader replay uses), so ``report_vs_read`` is a ratio of
like with like; and the report as an older recording without the summary gets it, its ticks
from a replay through the daemon (``replay_fallback_s``, read + replay only). The report is
split into its parts: reading, trials + statistics, and the HTML with its figures. Best of N
(the machine is shared: noise only adds time).
"""

from __future__ import annotations

import asyncio
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ..config import SlingDroneConfig, replace
from ..recording.mcap_read import McapMessages
from ..study.html import report_html
from ..study.reader import Recording, read_recording
from ..study.summary import report_json, session_trials

GOAL_S = 20.0
GOAL_DURATION_S = 1800.0  # the goal is for a 30-minute recording
QUICK_DURATION_S = 15.0  # --quick: with the other sections, `bench --quick` stays under a minute


def _timed(fn: Callable[[], Any]) -> tuple[float, Any]:
    t0 = time.perf_counter()
    value = fn()
    return time.perf_counter() - t0, value


def demo_recording(path: Path, duration_s: float) -> Path:
    """A headless demo (grab scenario, as fast as the machine goes) recorded to ``path``."""
    from ..runtime.demo import DemoOptions, run_demo

    config = replace(replace(SlingDroneConfig(), "sim.scenario", "grab"), "mocap.port", 0)
    config = replace(config, "feed.port", 0)
    options = DemoOptions(headless=True, duration_s=duration_s, speed=None, record_path=str(path))
    asyncio.run(run_demo(config, options, announce=False))
    return path


def _read_only(path: Path) -> int:
    with open(path, "rb") as f:
        return sum(1 for _ in McapMessages(f))


def _report_once(path: Path) -> tuple[dict[str, Any], Recording]:
    read_s, rec = _timed(lambda: read_recording(path))
    stats_s, (sessions, data) = _timed(lambda: ([st := session_trials(rec)], report_json([st])))
    html_s, _ = _timed(lambda: report_html(sessions, data))
    return {"total_s": read_s + stats_s + html_s, "read_s": read_s, "stats_s": stats_s, "html_s": html_s,
            "ticks": len(rec.samples), "trials": len(data["trials"]), "replayed": rec.replayed}, rec


def run(quick: bool) -> dict[str, Any]:
    duration_s, repeats = (QUICK_DURATION_S, 1) if quick else (GOAL_DURATION_S, 2)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "demo.mcap"
        record_s, _ = _timed(lambda: demo_recording(path, duration_s))
        read_only_s = min(_timed(lambda: _read_only(path))[0] for _ in range(repeats))
        best, rec = min((_report_once(path) for _ in range(repeats)), key=lambda r: r[0]["total_s"])
        fallback_s, replayed = _timed(lambda: read_recording(path, replay=True))
        size_mb = path.stat().st_size / 1e6
    goal_s = GOAL_S * duration_s / GOAL_DURATION_S
    return {"duration_s": duration_s, "file_mb": round(size_mb, 2), "record_s": round(record_s, 1),
            "read_only_s": read_only_s, **best, "report_vs_read": best["total_s"] / read_only_s,
            "replay_fallback_s": fallback_s, "fallback_ticks_equal": repr(replayed.samples) == repr(rec.samples),
            "goal_s": goal_s, "meets_goal": best["total_s"] <= goal_s}


def describe(result: dict[str, Any]) -> list[str]:
    r = result
    return [
        (f"report of a {r['duration_s']:.0f} s demo recording ({r['file_mb']:.1f} MB, {r['ticks']} ticks, "
         f"{r['trials']} throws, replayed: {r['replayed']}): {r['total_s']:.2f} s "
         f"(goal ≤ {r['goal_s']:.1f} s: {'met' if r['meets_goal'] else 'NOT met'})"),
        (f"  read {r['read_s']:.2f} s, trials + stats {r['stats_s']:.3f} s, html {r['html_s']:.2f} s; "
         f"{r['report_vs_read']:.1f}× a read-only pass ({r['read_only_s']:.3f} s)"),
        (f"  an older recording (no summary: ticks by replay) reads in {r['replay_fallback_s']:.2f} s "
         f"({r['replay_fallback_s'] / r['read_s']:.1f}× the summary's read; same ticks: {r['fallback_ticks_equal']})"),
    ]
