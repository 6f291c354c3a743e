"""`kill -9` a recording demo: the file still replays, up to at most ~1 s before the kill.

The demo prints each transition with its simulated time (``-v``); it is killed as soon as
the take-off's end is read from its output, so the simulated time at the kill is at least
the one printed. What the cut file keeps is measured on the same (simulated) clock: the last
datagram it holds. A loaded machine slows the simulation and the recorder alike, so the
bound holds however slow the machine is.
"""

from __future__ import annotations

import queue
import re
import signal
import subprocess
import threading
import time
from pathlib import Path


from tests.integration.replay_cli import ROOT, demo_command, replay

MAX_LOST_S = 1.0  # two flushes of [recorder] flush_interval_s (0.5 s)
LINE_TIMEOUT_S = 60.0
_HOVER = re.compile(r" (\d+\.\d+) TAKEOFF -> HOVER: ")


def lines_of(proc: subprocess.Popen[str]) -> queue.Queue[str]:
    """stdout lines as they come, so waiting for one can have a timeout."""
    out: queue.Queue[str] = queue.Queue()

    def pump() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            out.put(line)

    threading.Thread(target=pump, daemon=True).start()
    return out


def wait_for_hover(lines: queue.Queue[str]) -> float:
    """The simulated time the demo printed for its TAKEOFF -> HOVER transition."""
    deadline = time.monotonic() + LINE_TIMEOUT_S
    while True:
        line = lines.get(timeout=max(0.1, deadline - time.monotonic()))
        if match := _HOVER.search(line):
            return float(match.group(1))


def test_a_killed_recorder_leaves_a_replayable_file(tmp_path: Path) -> None:
    mcap = tmp_path / "killed.mcap"
    cmd = demo_command("--scenario", "grab", "--speed", "realtime", "--duration", "60", "-v",
                       "--record", str(mcap))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=ROOT)
    try:
        hover_s = wait_for_hover(lines_of(proc))
        proc.send_signal(signal.SIGKILL)  # still recording: it was asked for 60 s
        assert proc.wait(timeout=30) == -signal.SIGKILL
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    summary = replay(tmp_path / "s.json", str(mcap))
    assert summary["source"]["truncated"]  # no footer: it was never closed
    assert summary["mocap_frames"] > 0 and summary["decode_errors"] == 0
    assert summary["recording"]["transitions_match"]
    assert summary["ticks"] == summary["recording"]["ticks"]
    last_datagram_s = summary["bodies"]["drone"]["last_t_s"]
    assert hover_s - last_datagram_s <= MAX_LOST_S, f"kept up to {last_datagram_s:.3f} s of ≥ {hover_s:.3f} s"
