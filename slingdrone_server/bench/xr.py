"""Bench section ``xr``: the WebXR page's frame rate and feed-message → drawn-frame latency.

A headless demo (``--scenario aim``, real time: the scripted hand keeps aiming, so the
trajectory changes every tick) serves the page; Debian's Chromium (Playwright, software WebGL)
opens ``/xr/?emulate=quest3`` (IWER's emulated Quest 3) and enters an immersive-vr session.
The page measures itself (``window.slingdroneXR.stats()``, web_assets/xr/latency.js): frames
per second, and latency p50/p99 over its last 5 s from when the daemon sent a message to the
end of the first animation-loop callback that drew it. The stamp is the daemon's clock; in the
demo that is the simulator's virtual time, which falls behind the wall clock when the machine
cannot keep pace, so the page maps stamps to its clock by a local lower envelope, not one
offset. A watcher in this process (a plain rosbridge client on /slingdrone/state) measures the
simulator's pace over the same window, what one offset would have wrongly counted, and what
latency.js reports for the watcher itself (each message "drawn" on arrival): the estimator's
floor on this machine, the simulator's stalls included, which one-way stamps cannot tell from
transit stalls.

Goal: latency ≤ one frame at 90 Hz (11.1 ms). IWER runs XR frames off the window's
requestAnimationFrame, which headless Chromium runs at ≤ 60 Hz: the wait for the next frame
alone is up to 16.7 ms, so the goal cannot be met on IWER, whatever the page does. Baseline,
same run, same demo, same browser: the page's desktop view (no XR session), so
``vr_vs_desktop`` is what the XR path adds. Without a GPU (SwiftShader) the absolute figures
say more about the CPU than the page.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import re
import shutil
import subprocess
import sys
from collections.abc import AsyncIterator, Iterator
from typing import Any

from websockets.asyncio.client import connect

from ..outputs.feed.schema import STATE
from ..resources import web_assets_dir

GOAL_MS = 1000.0 / 90.0
PAGE_WINDOW_S = 5.0  # latency.js WINDOW_MS
RAF_HZ = 60.0  # headless Chromium's requestAnimationFrame, which paces IWER's XR frames
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ("--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader")
HEADSET_THREE = (0.0, 1.6, 2.4)  # behind the arena centre, facing the drone (three.js axes)
READY_TIMEOUT_S = 90.0
# latency.js run on the watcher's arrivals, each "drawn" on arrival: what the estimator alone
# reports for a client that adds nothing, i.e. the simulator's stalls (it cannot tell them from
# transit stalls) plus the watcher's own scheduling on this loaded machine.
_ESTIMATE_JS = """
import { LatencyStats } from "./latency.js";
let text = "";
for await (const chunk of process.stdin) text += chunk;
const rows = JSON.parse(text), stats = new LatencyStats();
for (const [atMs, stampS] of rows) { stats.arrived("state", stampS, atMs); stats.frameDrawn(atMs); }
console.log(JSON.stringify(stats.summary(rows[rows.length - 1][0])));
"""
_FEED = re.compile(r"\s+feed:\s+wss?://([^:]+):(\d+)")


@contextlib.contextmanager
def running_demo() -> Iterator[int]:
    """A headless aim demo on a free feed port; yields that port."""
    cmd = [sys.executable, "-m", "slingdrone_server", "demo", "--config", "demo", "--headless",
           "--scenario", "aim", "--speed", "realtime", "--duration", "900", "--feed-port", "0"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert proc.stdout is not None
        for line in proc.stdout:
            m = _FEED.match(line)
            if m:
                yield int(m.group(2))
                return
        raise RuntimeError(f"the demo exited ({proc.wait()}) before announcing its feed")
    finally:
        proc.terminate()
        proc.wait(20)


@contextlib.asynccontextmanager
async def chromium() -> AsyncIterator[Any]:
    """One headless Chromium for both views (a launch is seconds of a quick run)."""
    from playwright.async_api import async_playwright

    async with async_playwright() as p:
        browser = await p.chromium.launch(executable_path=CHROMIUM, args=list(CHROMIUM_ARGS))
        try:
            yield browser
        finally:
            await browser.close()


@contextlib.asynccontextmanager
async def xr_page(browser: Any, url: str) -> AsyncIterator[Any]:
    """A fresh page (its own context: no state from the other view) at ``url``, once ready."""
    context = await browser.new_context(viewport={"width": 1024, "height": 768})
    try:
        page = await context.new_page()
        await page.goto(url)
        await page.wait_for_function("document.documentElement.dataset.ready", timeout=READY_TIMEOUT_S * 1000)
        yield page
    finally:
        await context.close()


async def _stats(page: Any) -> dict[str, Any]:
    return await page.evaluate("window.slingdroneXR.stats()")


async def _measure(page: Any, port: int, window_s: float) -> dict[str, Any]:
    """The page's own figures after ``window_s`` of drawing (its window is the last 5 s), and
    the simulator's pace over the same time."""
    await page.wait_for_function("window.slingdroneXR.stats().latency_ms_p50 !== null",
                                 timeout=READY_TIMEOUT_S * 1000)
    start = await _stats(page)
    pace = await _pace(port, window_s)  # a benchmark measures wall time: the watcher lets it pass
    end = await _stats(page)
    return {"fps": end["fps"], "frames": end["frames"] - start["frames"], "session": end["session"],
            "latency_ms_p50": end["latency_ms_p50"], "latency_ms_p99": end["latency_ms_p99"], **pace}


async def _pace(port: int, window_s: float) -> dict[str, float]:
    """Stamp seconds per wall second of /slingdrone/state seen by a lean local client, and the
    p50 of (arrival − stamp) − its minimum over the page's last 5 s: the slip that a single clock
    offset (the page's estimate before 2026-12-17) counted as latency."""
    loop = asyncio.get_running_loop()
    rows: list[tuple[float, float]] = []
    async with connect(f"ws://127.0.0.1:{port}/", max_size=None) as ws:
        await ws.send(json.dumps({"op": "subscribe", "topic": STATE}))
        end = loop.time() + window_s
        while (left := end - loop.time()) > 0:
            try:
                frame = json.loads(await asyncio.wait_for(ws.recv(), left))
            except TimeoutError:
                break
            if frame.get("op") == "publish":
                stamp = frame["msg"]["header"]["stamp"]
                rows.append((loop.time(), stamp["sec"] + stamp["nanosec"] * 1e-9))
    if len(rows) < 2:
        raise RuntimeError(f"the watcher saw {len(rows)} state messages in {window_s} s")
    (w0, s0), (w1, s1) = rows[0], rows[-1]
    offsets = sorted(w - s for w, s in rows if w >= w1 - PAGE_WINDOW_S)
    watcher = _estimate([(1000 * w, s) for w, s in rows])
    return {"sim_pace": (s1 - s0) / (w1 - w0), "single_offset_p50_ms": 1000 * (offsets[len(offsets) // 2] - offsets[0]),
            "watcher_latency_ms_p50": watcher["p50Ms"], "watcher_latency_ms_p99": watcher["p99Ms"]}


def _estimate(rows: list[tuple[float, float]]) -> dict[str, Any]:
    """latency.js's summary of (arrival ms, stamp s) rows, each drawn as it arrived."""
    node = shutil.which("node")
    if node is None:
        raise RuntimeError("the xr section needs node (Makefile installs it for tests/js)")
    proc = subprocess.run([node, "--input-type=module", "-e", _ESTIMATE_JS], cwd=web_assets_dir() / "xr",
                          input=json.dumps(rows), capture_output=True, text=True, timeout=60, check=True)
    out: dict[str, Any] = json.loads(proc.stdout)
    return out


async def _vr(browser: Any, port: int, window_s: float) -> dict[str, Any]:
    async with xr_page(browser, f"http://127.0.0.1:{port}/xr/?emulate=quest3") as page:
        await page.evaluate("p => window.slingdroneXR.device.position.set(...p)", list(HEADSET_THREE))
        await page.click("#enter-vr")
        await page.wait_for_function("window.slingdroneXR.stats().session === 'immersive-vr'",
                                     timeout=READY_TIMEOUT_S * 1000)
        return await _measure(page, port, window_s)


async def _desktop(browser: Any, port: int, window_s: float) -> dict[str, Any]:
    async with xr_page(browser, f"http://127.0.0.1:{port}/xr/") as page:
        return await _measure(page, port, window_s)


async def _both(port: int, window_s: float) -> tuple[dict[str, Any], dict[str, Any]]:
    async with chromium() as browser:
        return await _desktop(browser, port, window_s), await _vr(browser, port, window_s)


def run(quick: bool) -> dict[str, Any]:
    window_s = 1.5 if quick else 20.0  # quick: ~40 frames a view, so `bench --quick` stays under a minute
    with running_demo() as port:
        desktop, vr = asyncio.run(_both(port, window_s))
    p99 = vr["latency_ms_p99"]
    return {"window_s": window_s, "vr": vr, "desktop": desktop, "goal_ms": GOAL_MS,
            "vr_vs_desktop_p50": vr["latency_ms_p50"] / max(desktop["latency_ms_p50"], 1e-9),
            "meets_goal": p99 is not None and p99 <= GOAL_MS}


def describe(result: dict[str, Any]) -> list[str]:
    def line(name: str, r: dict[str, Any]) -> str:
        return (f"{name}: {r['fps']:.1f} frames/s ({r['frames']} frames), sent → drawn frame "
                f"p50 {r['latency_ms_p50']:.1f} ms, p99 {r['latency_ms_p99']:.1f} ms; simulator at "
                f"{r['sim_pace']:.2f}× real time (one clock offset would add p50 {r['single_offset_p50_ms']:.0f} ms; "
                f"a client that draws on arrival: p50 {r['watcher_latency_ms_p50']:.1f}, p99 {r['watcher_latency_ms_p99']:.1f} ms)")

    return [line("immersive-vr (IWER Quest 3)", result["vr"]), line("desktop view (baseline)", result["desktop"]),
            (f"  vr/desktop p50 {result['vr_vs_desktop_p50']:.2f}×; goal p99 ≤ {result['goal_ms']:.1f} ms: "
             f"{'met' if result['meets_goal'] else 'NOT met'} (IWER's frames follow requestAnimationFrame, "
             f"≤ {RAF_HZ:.0f} Hz headless: up to {1000 / RAF_HZ:.1f} ms wait alone; software WebGL, no GPU)")]
