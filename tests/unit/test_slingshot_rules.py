"""The rules beside the table, driven on a bare CoreState: no SlingshotCore, no mocap, no ticks."""

from __future__ import annotations

import pytest

from slingdrone_server.config import SlingDroneConfig
from slingdrone_server.core.geometry import Pose
from slingdrone_server.core.slingshot import operator_rules, rules
from slingdrone_server.core.slingshot.state import CoreState
from slingdrone_server.core.slingshot.table import (
    TRANSITIONS,
    EmergencyStopped,
    Landed,
    LandRequested,
    TakeOffRequested,
)
from slingdrone_server.core.snapshot import Mode, Transition
from slingdrone_server.core.vehicle import EmergencyStop, Land, Stop, TakeOff
from slingdrone_server.errors import IllegalTransition


def state() -> CoreState:
    return CoreState.initial(SlingDroneConfig())


def test_every_mode_has_one_entry_action_and_one_tick_rule() -> None:
    assert set(rules.ENTER) == set(rules.STEP) == set(TRANSITIONS) == set(Mode)


def test_fire_records_the_transition_then_runs_the_entry_action() -> None:
    st = state()
    rules.fire(st, 1.5, TakeOffRequested("why"))
    assert st.mode is Mode.TAKEOFF and st.mode_t0_s == 1.5
    assert st.transitions == [Transition(1.5, Mode.IDLE, Mode.TAKEOFF, "why")]
    assert st.last_transition == st.transitions[-1]
    assert st.commands == [TakeOff(st.p_des[2], st.config.drone.takeoff_duration_s)]


def test_an_illegal_event_changes_nothing() -> None:
    st = state()
    with pytest.raises(IllegalTransition, match="can't handle Landed in mode IDLE"):
        rules.fire(st, 1.0, Landed("no"))
    assert st.mode is Mode.IDLE and st.transitions == [] and st.commands == []


def test_landing_then_landed_stops_the_motors_on_entering_idle() -> None:
    st = state()
    for t_s, event in enumerate([TakeOffRequested("a"), LandRequested("b"), Landed("c")]):
        rules.fire(st, float(t_s), event)
    drone = st.config.drone
    assert st.commands == [TakeOff(st.p_des[2], drone.takeoff_duration_s),
                           Land(drone.land_duration_s), Stop()]
    assert st.mode is Mode.IDLE


def test_emergency_stop_enters_estop_once_with_its_reason() -> None:
    st = state()
    rules.emergency_stop(st, 2.0, "e-stop: by test")
    rules.emergency_stop(st, 2.1, "e-stop: again")
    assert st.mode is Mode.ESTOP and st.commands == [EmergencyStop("e-stop: by test")]
    with pytest.raises(IllegalTransition):
        rules.fire(st, 2.2, TakeOffRequested("no"))


def test_the_take_off_guard_wants_fresh_mocap_of_the_drone() -> None:
    st = state()
    assert operator_rules.take_off(st, 0.0) == "takeoff refused: mocap of the drone: never received"
    assert st.mode is Mode.IDLE and st.commands == []
    st.fusion.update(0.0, st.config.mocap.drone_body, Pose((0.0, 0.0, 0.02)))
    assert operator_rules.take_off(st, 0.01) is None and st.mode is Mode.TAKEOFF
    with pytest.raises(IllegalTransition, match="TakeOffRequested in mode TAKEOFF"):
        operator_rules.take_off(st, 0.02)


def test_step_in_idle_and_estop_does_nothing() -> None:
    st = state()
    rules.step(st, 1.0)
    rules.fire(st, 1.0, EmergencyStopped("tilt"))
    st.commands.clear()
    rules.step(st, 2.0)
    assert st.mode is Mode.ESTOP and st.commands == [] and len(st.transitions) == 1
