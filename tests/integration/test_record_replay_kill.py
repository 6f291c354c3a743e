"""`kill -9` a recording demo: the file still replays, up to at most ~1 s before the kill.

The demo runs at realtime pace, so its simulated time never runs ahead of the wall clock
since it announced itself (the banner is printed right before the simulator starts): the
wall time from the banner to the kill bounds the sim time at the kill from above, and the
last datagram the cut file still holds bounds what was kept from below.
"""

from __future__ import annotations

import queue
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

from tests.integration.replay_cli import ROOT, demo_command, replay

KILL_AFTER_S = 3.0
MAX_LOST_S = 1.0
BANNER_TIMEOUT_S = 60.0


def lines_of(proc: subprocess.Popen[str]) -> queue.Queue[str]:
    """stdout lines as they come, so waiting for one can have a timeout."""
    out: queue.Queue[str] = queue.Queue()

    def pump() -> None:
        assert proc.stdout is not None
        for line in proc.stdout:
            out.put(line)

    threading.Thread(target=pump, daemon=True).start()
    return out


def wait_for_banner(lines: queue.Queue[str]) -> None:
    deadline = time.monotonic() + BANNER_TIMEOUT_S
    while "Ctrl-C" not in lines.get(timeout=max(0.1, deadline - time.monotonic())):
        pass


def test_a_killed_recorder_leaves_a_replayable_file(tmp_path: Path) -> None:
    mcap = tmp_path / "killed.mcap"
    cmd = demo_command("--scenario", "grab", "--speed", "realtime", "--duration", "60",
                       "--record", str(mcap))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=ROOT)
    try:
        wait_for_banner(lines_of(proc))
        started_s = time.monotonic()
        with pytest.raises(subprocess.TimeoutExpired):
            proc.wait(timeout=KILL_AFTER_S)  # still recording: it was asked for 60 s
        proc.send_signal(signal.SIGKILL)
        killed_s = time.monotonic()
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
    lost_s = (killed_s - started_s) - last_datagram_s
    assert lost_s <= MAX_LOST_S, f"kept up to {last_datagram_s:.3f} s of {killed_s - started_s:.3f} s"
