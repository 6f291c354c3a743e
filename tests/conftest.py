"""A suite that leaves a busy non-daemon thread behind fails at once instead of hanging.

The interpreter joins non-daemon threads (and every ThreadPoolExecutor worker) at exit. A thread
stuck in a library's lock then keeps pytest from exiting after its summary: CI sees only a
timeout. After the session this names every such thread with its stack and exits non-zero.
Idle executor workers are not counted: the exit wakes and ends them.

The files that run longest (real-time flights through protocol peers, browsers, the study
session) are collected first, so that `pytest -n 3 --dist loadfile` starts them first and the
workers end together instead of one waiting out a long file at the end.

Hypothesis runs without its 200 ms per-example deadline: on a shared 2-core machine a slow
example is load, not a failure (the suite never fails on timing).
"""

from __future__ import annotations

import os
import sys
import threading
import time
import traceback

import pytest
from hypothesis import settings

settings.register_profile("slingdrone", deadline=None)
settings.load_profile("slingdrone")

GRACE_S = 5.0
_IDLE_WORKER = ("concurrent/futures/thread.py", "_worker")


def _idle_executor_worker(thread: threading.Thread) -> bool:
    frame = sys._current_frames().get(thread.ident or -1)
    while frame is not None:
        code = frame.f_code
        if code.co_filename.endswith(_IDLE_WORKER[0]) and code.co_name == _IDLE_WORKER[1]:
            return "work_queue.get" in "".join(traceback.format_stack(frame, limit=1))
        frame = frame.f_back
    return False


def _stuck_threads() -> list[threading.Thread]:
    return [
        t for t in threading.enumerate()
        if t is not threading.main_thread() and not t.daemon and t.is_alive() and not _idle_executor_worker(t)
    ]


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config: pytest.Config) -> None:
    deadline = time.monotonic() + GRACE_S
    while (stuck := _stuck_threads()) and time.monotonic() < deadline:
        time.sleep(0.1)
    if not stuck:
        return
    frames = sys._current_frames()
    out = [f"\n{len(stuck)} non-daemon thread(s) still busy after the suite; the exit would hang joining them:"]
    for t in stuck:
        out.append(f"--- {t.name}")
        out.extend(traceback.format_stack(frames.get(t.ident or -1)) if t.ident in frames else ["(no frame)"])
    sys.stderr.write("\n".join(out) + "\n")
    sys.stderr.flush()
    os._exit(3)


LONGEST_FIRST = (  # roughly the slowest first: tens of seconds to minutes each
    "test_faults_mavlink.py", "test_faults_crazyflie.py", "test_faults_signals.py",
    "test_study_sim.py", "test_demo_browser.py", "test_hw_mavlink_scenario.py",
    "test_faults_suspend.py", "test_hw_crazyflie_scenario.py", "test_demo_headless.py",
    "test_xr_browser.py", "test_sim_loop.py", "test_faults_sim.py",
)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: file order kept

