"""Bench section `feed`: publish → receive latency and server CPU per subscribed client.

A 100 Hz producer publishes real Snapshots to a real FeedOutput; N plain rosbridge clients
subscribed to /slingdrone/state run in a child process (so this process's CPU time is the
server's and the producer's alone) and time each message against its header stamp (both
sides read CLOCK_MONOTONIC). CPU per client is the slope between a 1-client and an
N-client run measured in the same invocation, so the shared machine's speed cancels out.
"""

from __future__ import annotations

import asyncio
import json
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any

from .feed_load import Producer, loopback_config, running_feed

CLIENTS = 20
RATE_HZ = 100.0


async def _run_clients(n: int, measure_s: float) -> dict[str, Any]:
    """One run: n clients for measure_s seconds; server CPU (ms/s) and client latencies."""
    async with running_feed(loopback_config(), lambda r: None) as output:
        producer = Producer(lambda s: output.publish(s, ()), RATE_HZ)
        task = asyncio.create_task(producer.run())
        child = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "slingdrone_server.bench.feed_load", "127.0.0.1",
            str(output.port), str(n), str(measure_s + 1.0), stdout=asyncio.subprocess.PIPE)
        assert child.stdout is not None
        await child.stdout.readline()  # "ready"
        await asyncio.wait_for(_until(lambda: output.stats.clients >= n), 30.0)
        await asyncio.sleep(0.2)  # let every subscription settle before timing
        cpu0_s, wall0_s, ticks0 = time.process_time(), time.monotonic(), len(producer.stamps_s)
        await asyncio.sleep(measure_s)
        cpu_s, wall_s = time.process_time() - cpu0_s, time.monotonic() - wall0_s
        ticks = len(producer.stamps_s) - ticks0
        out, _ = await child.communicate()
        task.cancel()
        latencies_ms = json.loads(out.decode().strip().splitlines()[-1])["latencies_ms"]
    return {"cpu_ms_s": 1e3 * cpu_s / wall_s, "latencies_ms": latencies_ms,
            "ticks_hz": ticks / wall_s, "dropped_slow": output.stats.dropped_slow}


async def _until(done: Callable[[], bool]) -> None:
    while not done():
        await asyncio.sleep(0.01)


def _percentile(values: list[float], q: float) -> float:
    return statistics.quantiles(values, n=100, method="inclusive")[int(q) - 1] if values else float("nan")


def run(quick: bool) -> dict[str, Any]:
    measure_s = 1.5 if quick else 5.0
    one = asyncio.run(_run_clients(1, measure_s))
    many = asyncio.run(_run_clients(CLIENTS, measure_s))
    lat = many["latencies_ms"]
    per_client = (many["cpu_ms_s"] - one["cpu_ms_s"]) / (CLIENTS - 1)
    return {
        "clients": CLIENTS,
        "rate_hz": RATE_HZ,
        "measured_tick_hz": round(many["ticks_hz"], 1),
        "latency_p50_ms": round(_percentile(lat, 50), 3),
        "latency_p99_ms": round(_percentile(lat, 99), 3),
        "baseline_latency_p50_ms": round(_percentile(one["latencies_ms"], 50), 3),
        "baseline_cpu_ms_s": round(one["cpu_ms_s"], 2),
        "cpu_ms_s": round(many["cpu_ms_s"], 2),
        "cpu_ms_per_client_s": round(per_client, 3),
        "cpu_ratio_vs_1_client": round(many["cpu_ms_s"] / one["cpu_ms_s"], 2),
        "dropped_slow": many["dropped_slow"],
        "messages_received": len(lat),
    }


def describe(result: dict[str, Any]) -> list[str]:
    return [
        f"{result['clients']} clients on /slingdrone/state, producer at {result['rate_hz']:g} Hz "
        f"(ran at {result['measured_tick_hz']} Hz)",
        f"publish → receive latency p50 {result['latency_p50_ms']} ms, p99 "
        f"{result['latency_p99_ms']} ms (1 client: p50 {result['baseline_latency_p50_ms']} ms)",
        f"server CPU {result['cpu_ms_s']} ms/s vs {result['baseline_cpu_ms_s']} ms/s with 1 client "
        f"(x{result['cpu_ratio_vs_1_client']}): {result['cpu_ms_per_client_s']} ms/s per extra client",
        f"slow-client drops {result['dropped_slow']}, {result['messages_received']} messages received",
    ]
