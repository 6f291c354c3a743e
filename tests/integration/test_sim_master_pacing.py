"""A demo at its pace (real time) runs each due tick a quarter mocap period after its frame (the gap before the
next one, so the tick does not hold back the viewer's send of the frame), and that changes only
when on the wall clock the tick runs: the recording of a paced run replays to the same digest
as the recording of a run at full speed."""

from __future__ import annotations

import asyncio
from pathlib import Path

from slingdrone_server.config import SlingDroneConfig, replace
from slingdrone_server.recording.replay import ReplayOptions, replay_file
from slingdrone_server.runtime.demo import DemoOptions, run_demo

SIM_S = 1.5


def _recorded_digest(folder: Path, speed: float | None) -> tuple[str, int]:
    config = replace(replace(SlingDroneConfig(), "sim.scenario", "grab"), "feed.enabled", False)
    config = replace(config, "mocap.port", 0)
    path = folder / f"demo-{speed}.mcap"
    demo = asyncio.run(run_demo(config, DemoOptions(headless=True, duration_s=SIM_S, speed=speed,
                                                     record_path=str(path)), announce=False))
    assert demo.wall_s >= (SIM_S / speed if speed else 0.0)  # it was paced
    summary = asyncio.run(replay_file(path, ReplayOptions())).summary()
    return summary["digest"], summary["ticks"]


def test_a_paced_run_ticks_between_frames_with_the_same_ticks_and_stamps(tmp_path: Path) -> None:
    fast, paced = _recorded_digest(tmp_path, None), _recorded_digest(tmp_path, 1.0)
    assert fast[1] == paced[1] > 40  # 30 Hz over 1.5 s
    assert paced == fast
