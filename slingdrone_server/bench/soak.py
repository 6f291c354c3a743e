"""Bench section ``soak``: one simulated hour of the demo, watching memory and tick rate.

The headless demo exactly as `slingdrone demo --headless` builds it (simulator, Vicon over
127.0.0.1 UDP, the real receiver, daemon, feed server), in its "grab" scenario so the
drone really aims, flies, searches and returns all hour, at full speed (lockstep, virtual
clock). Every ``WINDOW_SIM_S`` of simulated time a sampler collects garbage and reads
``tracemalloc``'s traced memory. ``memory_growth_bytes``: traced memory at the end minus at
the end of the warm-up window (caches, interned names and the feed's first clients settle
in it). ``tick_hz_min``: the slowest window's daemon ticks per *wall* second, i.e. the rate
the daemon could sustain at that point of the hour (≥ ``loop.tick_rate_hz`` = keeps real
time even under tracemalloc); a leak or a growing structure shows as a falling rate.
The battery drains at ``SOAK_DRAIN_VPS`` (a pack swapped on time): at the default drain the
low-battery rule lands the drone after ~24 min and the rest of the hour would be idle.
``--quick`` simulates 10 s (two windows, before the scripted person's first grab): a smoke
run of the sampler, not a soak.
"""

from __future__ import annotations

import asyncio
import gc
import time
import tracemalloc
from typing import Any

from ..config import load_config, replace
from ..resources import shipped_config
from ..runtime.demo import DemoOptions, DemoRun

FULL_SIM_S = 3600.0
QUICK_SIM_S = 10.0  # two 5 s windows: the whole `bench --quick` stays under a minute
WINDOW_SIM_S = {True: 5.0, False: 60.0}
SAMPLE_WALL_S = 0.05
SOAK_DRAIN_VPS = 0.0002  # 4.1 V → ~3.3 V loaded after an hour: above the 3.1 V landing voltage


async def _sampled(demo: DemoRun, window_s: float) -> list[tuple[float, float, int, int]]:
    """(wall s, sim s, ticks, traced bytes) at every window boundary, until the run ends."""
    task = asyncio.create_task(demo.run(announce=False))
    samples: list[tuple[float, float, int, int]] = []
    next_s = 0.0
    while not task.done():
        await asyncio.sleep(SAMPLE_WALL_S)
        master = demo.stack.master
        if master is not None and master.t_s >= next_s:
            gc.collect()
            samples.append((time.perf_counter(), master.t_s, demo.stack.daemon.stats.ticks,
                            tracemalloc.get_traced_memory()[0]))
            next_s = master.t_s + window_s
    await task
    gc.collect()
    samples.append((time.perf_counter(), demo.stack.master.t_s, demo.stack.daemon.stats.ticks,
                    tracemalloc.get_traced_memory()[0]))
    return samples


def run(quick: bool) -> dict[str, Any]:
    config = replace(load_config(shipped_config("demo")), "sim.scenario", "grab")
    config = replace(config, "sim.battery_drain_vps", SOAK_DRAIN_VPS)
    sim_s = QUICK_SIM_S if quick else FULL_SIM_S
    demo = DemoRun(config, DemoOptions(headless=True, duration_s=sim_s, speed=None))
    tracemalloc.start()
    try:
        samples = asyncio.run(_sampled(demo, WINDOW_SIM_S[quick]))
        peak_bytes = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    rates = [(k1 - k0) / max(w1 - w0, 1e-9) for (w0, _, k0, _), (w1, _, k1, _) in zip(samples, samples[1:])]
    warm = samples[1] if len(samples) > 2 else samples[0]
    summary = demo.summary()
    return {
        "sim_s": round(samples[-1][1], 1),
        "memory_growth_bytes": samples[-1][3] - warm[3],
        "tick_hz_min": round(min(rates[1:] or rates), 1),  # the first window includes start-up
        "tick_hz_first": round(rates[1] if len(rates) > 1 else rates[0], 1),
        "tick_hz_last": round(rates[-1], 1),
        "ticks_per_sim_s": round(samples[-1][2] / samples[-1][1], 3),
        "traced_bytes_end": samples[-1][3],
        "traced_peak_bytes": peak_bytes,
        "grabs": summary["grabs"],
        "wall_s": round(samples[-1][0] - samples[0][0], 1),
    }


def describe(result: dict[str, Any]) -> list[str]:
    return [
        f"{result['sim_s']} s simulated in {result['wall_s']} s: traced memory grew "
        f"{result['memory_growth_bytes'] / 1024:.1f} KiB after warm-up (end "
        f"{result['traced_bytes_end'] / 2**20:.1f} MiB, peak {result['traced_peak_bytes'] / 2**20:.1f} MiB)",
        f"daemon tick capacity {result['tick_hz_min']} Hz at the slowest window (first "
        f"{result['tick_hz_first']}, last {result['tick_hz_last']}); {result['ticks_per_sim_s']} ticks "
        f"per simulated s; grabs {result['grabs']['successes']}/{result['grabs']['attempts']}",
    ]
