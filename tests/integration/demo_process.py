"""A real `slingdrone demo` process for end-to-end tests: started, its ports read, stopped."""

from __future__ import annotations

import contextlib
import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STARTUP_TIMEOUT_S = 60.0
_URL = re.compile(r"^\s+(viewer|feed|headset|mocap):\s+(\S+)")


@dataclass
class DemoProcess:
    proc: subprocess.Popen[str]
    urls: dict[str, str] = field(default_factory=dict)
    output: list[str] = field(default_factory=list)

    @property
    def feed_port(self) -> int:
        return int(self.urls["feed"].rsplit(":", 1)[1].strip("/"))

    @property
    def viewer_url(self) -> str:
        return self.urls["viewer"]


@contextlib.contextmanager
def running_demo(*args: str) -> Iterator[DemoProcess]:
    """``slingdrone demo --config configs/demo.toml --feed-port 0 ARGS``, until the block ends."""
    cmd = [sys.executable, "-m", "slingdrone_server", "demo", "--config", str(ROOT / "configs" / "demo.toml"),
           "--feed-port", "0", *args]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    demo = DemoProcess(proc)
    ready = threading.Event()
    threading.Thread(target=_read, args=(demo, ready), daemon=True).start()
    try:
        if not ready.wait(STARTUP_TIMEOUT_S):
            raise RuntimeError("demo did not announce itself:\n" + "".join(demo.output))
        yield demo
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            try:
                proc.wait(20)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        time.sleep(0)  # let the reader thread see EOF


def _read(demo: DemoProcess, ready: threading.Event) -> None:
    assert demo.proc.stdout is not None
    for line in demo.proc.stdout:
        demo.output.append(line)
        m = _URL.match(line)
        if m:
            demo.urls[m.group(1)] = m.group(2)
        if "Ctrl-C to stop" in line:
            ready.set()
    ready.set()
