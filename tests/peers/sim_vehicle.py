"""The simulator behind a vehicle-protocol test peer (CRTP today, MAVLink later).

A peer decodes packets into the core's own ``DroneCommand`` types and reads ``state()`` for
its telemetry; this adapter plugs ``SimWorld`` into both seams, so the same world the master
loop steps (and whose mocap it sends) is the vehicle the daemon flies over the real protocol.
Nothing here knows a wire format: protocol bookkeeping the peer reports (notify-setpoint-stop,
trajectory definitions, parameter writes) is not a ``DroneCommand`` and is only counted.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace

from slingdrone_server.core.vehicle import DroneCommand, Telemetry
from slingdrone_server.errors import CommandRejected
from slingdrone_server.sim.loop import SimWorld


@dataclass(slots=True)
class SimVehicleLog:
    """What the vehicle did with what the peer handed it, at sim time."""

    applied: list[tuple[float, DroneCommand]] = field(default_factory=list)
    rejected: list[tuple[float, DroneCommand, str]] = field(default_factory=list)
    bookkeeping: int = 0  # protocol-only messages: no effect on the vehicle


class SimVehicle:
    """``state()`` = the sim's onboard estimate now; ``on_command()`` = its firmware, now.

    Commands take effect at the sim's own time (the master steps it between packets), which
    is what a real vehicle does with a packet: act on it at its current instant.
    """

    def __init__(self, sim: SimWorld) -> None:
        self.sim = sim
        self.log = SimVehicleLog()
        self.battery_override_v: float | None = None  # fault knob: the battery the vehicle reports
        self.state_fault: Callable[[Telemetry], Telemetry] | None = None  # fault knob: rewrites each report

    def state(self) -> Telemetry:
        tel = self.sim.telemetry_now()
        if self.battery_override_v is not None:
            tel = replace(tel, battery_v=self.battery_override_v)
        return tel if self.state_fault is None else self.state_fault(tel)

    def on_command(self, cmd: object) -> None:
        if not isinstance(cmd, DroneCommand):
            self.log.bookkeeping += 1
            return
        t_s = self.sim.t_s
        try:
            self.sim.firmware.apply(t_s, cmd)
        except CommandRejected as exc:  # e.g. motion after an e-stop: the firmware refuses it
            self.log.rejected.append((t_s, cmd, str(exc)))
            return
        self.log.applied.append((t_s, cmd))
