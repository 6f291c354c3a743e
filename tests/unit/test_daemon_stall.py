"""A live daemon after a stall (the process suspended 5 s): one tick, the missed ones counted.

A real Daemon over the in-process sim link, its clock a counter this test moves: mocap at
100 Hz fed as the stack feeds it (datagram, then frame), telemetry, the live loop's ticks.
A 5 s jump stands for SIGSTOP/SIGCONT: the missed ticks must not run one after another on
inputs that never came (they walked HOVER → LANDING → IDLE in a few ms while the drone flew).
"""

from __future__ import annotations

from slingdrone_server.config import load_config
from slingdrone_server.core.requests import TakeOffRequest
from slingdrone_server.core.snapshot import Mode
from slingdrone_server.core.vehicle import DroneCommand, Land
from slingdrone_server.drones.base import make_link
from slingdrone_server.mocap.decoder import MocapDecoder
from slingdrone_server.outputs.base import NullObserver
from slingdrone_server.resources import shipped_config
from slingdrone_server.runtime.daemon import STALL_PERIODS, Daemon
from slingdrone_server.sim.loop import SimWorld

CONFIG = load_config(shipped_config("demo"))  # the interactive scenario: nobody pulls
FRAME_S = 0.01
JUMP_S = 5.0
TICK_S = 1.0 / CONFIG.loop.tick_rate_hz
LIMIT_S = 30.0


class Sent(NullObserver):
    def __init__(self) -> None:
        self.commands: list[tuple[float, DroneCommand]] = []

    def on_command(self, t_s: float, cmd: DroneCommand) -> None:
        self.commands.append((t_s, cmd))


class Rig:
    """The daemon, the sim and the clock they share (seconds = frames × 10 ms + any jump)."""

    def __init__(self) -> None:
        self.frames = 0
        self.jumped_s = 0.0
        self.sim = SimWorld(CONFIG)
        self.sent = Sent()
        self.daemon = Daemon(CONFIG, make_link("sim", CONFIG, world=self.sim, now=self.now),
                             now=self.now, observers=[self.sent])
        self.decoder = MocapDecoder("vicon", vicon_euler=CONFIG.mocap.vicon_euler)

    def now(self) -> float:
        return self.frames * FRAME_S + self.jumped_s

    async def step(self) -> None:
        """One mocap period: its datagrams and telemetry in, then the live loop's ticks."""
        self.frames += 1
        t_s = self.now()
        for data in self.sim.mocap_datagrams(t_s):
            self.daemon.on_datagram(t_s, "127.0.0.1", 0, data)
            frame = self.decoder.feed(t_s, "127.0.0.1", data)
            if frame is not None:
                self.daemon.on_mocap_frame(frame)
        for tel in self.sim.telemetry(t_s):
            self.daemon.on_telemetry(tel)
        self.daemon.run_live_ticks_to(t_s)
        await self.daemon.sender.flush()

    async def until(self, mode: Mode) -> None:
        while self.daemon.core.mode is not mode:
            assert self.now() < LIMIT_S + self.jumped_s, [(t.to_mode, t.reason) for t in self.daemon.stats.transitions]
            await self.step()

    def jump(self, dt_s: float) -> float:
        """The clock jumps (the process did not run): nothing is fed meanwhile."""
        self.jumped_s += dt_s
        return self.now()


async def hovering() -> Rig:
    rig = Rig()
    await rig.daemon.link.connect()
    await rig.daemon.start()
    for _ in range(20):
        await rig.step()
    assert rig.daemon.request(TakeOffRequest()) is None
    await rig.until(Mode.HOVER)
    for _ in range(50):
        await rig.step()
    return rig


async def land_on_inputs(rig: Rig, landing_s: float) -> None:
    """After the stall: fed again, the core lands once and says IDLE with the drone down."""
    await rig.until(Mode.IDLE)
    idle = rig.daemon.stats.transitions[-1]
    assert idle.reason.startswith("landed: z="), idle  # seen on the floor, not the 3 s timer
    assert rig.sim.world.drone_position_m[2] < 0.05
    lands = [(t_s, cmd) for t_s, cmd in rig.sent.commands if isinstance(cmd, Land)]
    assert len(lands) == 1 and lands[0][0] == landing_s
    await rig.daemon.stop()


async def test_a_five_second_jump_runs_one_tick_and_the_core_lands_on_fed_ticks_only() -> None:
    rig = await hovering()
    stats = rig.daemon.stats
    ticks, seen = stats.ticks, len(stats.transitions)
    t_s = rig.jump(JUMP_S)
    rig.daemon.run_live_ticks_to(t_s)
    assert stats.ticks == ticks + 1 and stats.stalls == 1
    assert abs(stats.ticks_skipped - JUMP_S / TICK_S) <= 1  # ~150 ticks due, one run
    after = stats.transitions[seen:]
    assert [(tr.t_s, tr.from_mode, tr.to_mode) for tr in after] == [(t_s, Mode.HOVER, Mode.LANDING)]
    assert after[0].reason.startswith("mocap stale: 5.0")  # what the core knew: nothing for 5 s
    assert rig.daemon.last_snapshot is not None and rig.daemon.last_snapshot.mode is Mode.LANDING
    await rig.daemon.sender.flush()
    await land_on_inputs(rig, t_s)
    assert stats.stalls == 1  # the catch-up was one tick; the ones after it ran on time


async def test_after_a_jump_the_first_input_runs_the_stall_tick_before_it_is_fed() -> None:
    rig = await hovering()
    stats = rig.daemon.stats
    ticks, frames, seen = stats.ticks, stats.mocap_frames, len(stats.transitions)
    rig.jump(JUMP_S)
    await rig.step()  # the buffered datagrams arrive before the live loop's timer runs
    t_s = rig.now()
    assert stats.ticks == ticks + 1 and stats.stalls == 1 and stats.mocap_frames > frames
    after = stats.transitions[seen:]
    assert [(tr.t_s, tr.from_mode, tr.to_mode) for tr in after] == [(t_s, Mode.HOVER, Mode.LANDING)]
    assert after[0].reason.startswith("mocap stale: 5.0")  # ticked before the frames were fed
    await land_on_inputs(rig, t_s)


async def test_a_delay_of_a_few_periods_is_caught_up_tick_by_tick() -> None:
    rig = await hovering()
    stats = rig.daemon.stats
    ticks = stats.ticks
    rig.daemon.run_live_ticks_to(rig.jump(STALL_PERIODS * TICK_S))
    assert stats.ticks == ticks + STALL_PERIODS and stats.ticks_skipped == 0 and stats.stalls == 0
    assert rig.daemon.core.mode is Mode.HOVER
    await rig.daemon.stop()


async def test_replay_and_the_sim_still_run_every_tick_due() -> None:
    rig = await hovering()
    stats = rig.daemon.stats
    ticks = stats.ticks
    await rig.daemon.advance_to(rig.jump(JUMP_S))  # replay's and SimMaster's path: bit for bit
    assert abs(stats.ticks - ticks - JUMP_S / TICK_S) <= 1 and stats.ticks_skipped == 0
    await rig.daemon.stop()
