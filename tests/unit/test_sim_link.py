"""SimLink: the DroneLink of the simulator (in-process, no sockets)."""

from __future__ import annotations

import asyncio

import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.vehicle import EmergencyStop, HoverAt, TakeOff, Telemetry
from slingdrone_server.drones.base import make_link
from slingdrone_server.drones.sim import TELEMETRY_QUEUE_SAMPLES, SimLink
from slingdrone_server.errors import CommandRejected, LinkError
from slingdrone_server.sim.loop import SimWorld
from slingdrone_server.sim.users import InteractiveUser

CONFIG = SlingDroneConfig()
TIMEOUT_S = 10.0


class Clock:
    def __init__(self) -> None:
        self.t_s = 0.0

    def now(self) -> float:
        return self.t_s


def new_link() -> tuple[SimWorld, Clock, SimLink]:
    sim = SimWorld(CONFIG, InteractiveUser())
    clock = Clock()
    link = make_link("sim", CONFIG, world=sim, now=clock.now)
    assert isinstance(link, SimLink)
    return sim, clock, link


async def test_commands_reach_the_firmware_at_the_clock_time() -> None:
    sim, clock, link = new_link()
    await link.connect()
    clock.t_s = 1.0
    sim.step_to(1.0)
    await link.send(TakeOff(1.0, 2.0))
    sim.step_to(1.5)
    assert sim.world.motors_on
    assert 0.0 < sim.world.drone_position_m[2] < 0.5  # the climb started at t = 1 s, not 0
    sim.step_to(4.0)
    assert sim.world.drone_position_m[2] == pytest.approx(1.0, abs=0.02)
    assert link.stats.commands == 1


async def test_telemetry_pushed_by_the_master_loop_comes_out_in_order() -> None:
    sim, clock, link = new_link()
    await link.connect()
    await link.send(TakeOff(1.0, 2.0))
    samples = sim.telemetry(0.5)
    assert len(samples) == 50  # drone.telemetry_rate_hz = 100
    for tel in samples:
        link.push_telemetry(tel)
    stream = link.telemetry()
    got = [await asyncio.wait_for(anext(stream), TIMEOUT_S) for _ in samples]
    assert got == samples
    last = got[-1]
    assert isinstance(last, Telemetry) and last.armed
    assert 3.5 < last.battery_v < 4.1  # a 1S LiPo under load
    assert last.position_m[2] > 0.0 and last.velocity_mps[2] > 0.0
    await link.close()
    with pytest.raises(StopAsyncIteration):
        await asyncio.wait_for(anext(stream), TIMEOUT_S)


async def test_battery_drains_while_flying() -> None:
    sim, clock, link = new_link()
    await link.connect()
    await link.send(TakeOff(1.0, 2.0))
    first = sim.telemetry(3.0)[-1].battery_v
    await link.send(HoverAt((0.0, 0.0, 1.0)))
    later = sim.telemetry(120.0)[-1].battery_v
    assert 0.03 < first - later < 0.2


async def test_a_slow_reader_gets_the_newest_samples() -> None:
    sim, clock, link = new_link()
    await link.connect()
    samples = sim.telemetry(TELEMETRY_QUEUE_SAMPLES * 0.01 + 1.0)
    for tel in samples:
        link.push_telemetry(tel)
    assert link.stats.telemetry_dropped == len(samples) - TELEMETRY_QUEUE_SAMPLES
    first = await asyncio.wait_for(anext(link.telemetry()), TIMEOUT_S)
    assert first == samples[-TELEMETRY_QUEUE_SAMPLES]


async def test_rejections_and_emergency_stop() -> None:
    sim, clock, link = new_link()
    with pytest.raises(LinkError):
        await link.send(TakeOff(1.0, 2.0))  # not connected
    await link.connect()
    with pytest.raises(CommandRejected):
        await link.send(TakeOff(float("nan"), 2.0))
    assert link.stats.rejected == 1
    await link.send(TakeOff(1.0, 2.0))
    sim.step_to(3.0)
    clock.t_s = 3.0
    await link.close()
    await link.send(EmergencyStop("after close"))  # never refused, even now
    assert sim.firmware.estop_latched
    sim.step_to(5.0)
    assert not sim.world.motors_on
    with pytest.raises(LinkError):
        await link.send(HoverAt((0.0, 0.0, 1.0)))
