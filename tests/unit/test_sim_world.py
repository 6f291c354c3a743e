"""World physics: hover with the paper's gains, limits, motors off, flips, the gripper."""

from __future__ import annotations

import math

import pytest

from slingdrone_server.config import AxisPid, SlingDroneConfig, replace
from slingdrone_server.core.geometry import norm, sub, tilt_rad
from slingdrone_server.core.vehicle import EmergencyStop, Grip, HoverAt, TakeOff
from slingdrone_server.sim.loop import SimWorld
from slingdrone_server.sim.quad import GRAVITY_MPS2, INTEGRAL_RANGE_Z_MS, Demand
from slingdrone_server.sim.users import InteractiveUser
from slingdrone_server.sim.world import World

CONFIG = SlingDroneConfig()
P_DES = CONFIG.slingshot.hover_m


def hovering(config: SlingDroneConfig = CONFIG, settle_s: float = 4.0) -> SimWorld:
    sim = SimWorld(config, InteractiveUser())
    sim.firmware.apply(0.0, TakeOff(config.slingshot.hover_m[2], 2.0))
    sim.step_to(2.0)
    sim.firmware.apply(2.0, HoverAt(config.slingshot.hover_m))
    sim.step_to(2.0 + settle_s)
    return sim


def test_the_paper_gains_are_the_defaults() -> None:
    assert CONFIG.pid.xy == AxisPid(kp=0.4, ki=0.05, kd=0.2)
    assert CONFIG.pid.z == AxisPid(kp=1.25, ki=0.05, kd=0.4)


def test_hovers_within_1_cm_of_p_des_for_10_s() -> None:
    sim = hovering()
    errors_m = []
    for i in range(1, 1001):
        sim.step_to(6.0 + i * 0.01)
        errors_m.append(norm(sub(sim.world.drone_position_m, P_DES)))
    assert max(errors_m) < 0.01
    assert max(errors_m) > 0.0  # the air moves it a little: the controller is working


def test_hover_fails_with_broken_gains() -> None:
    """The same test would catch a controller without damping (a sanity check of the check)."""
    config = replace(CONFIG, "pid.xy.kd", 0.0)
    sim = hovering(config)
    sim.world.quad.velocity_mps = (0.05, 0.0, 0.0)  # a nudge
    worst_m = 0.0
    for i in range(1, 1001):
        sim.step_to(6.0 + i * 0.01)
        worst_m = max(worst_m, norm(sub(sim.world.drone_position_m, P_DES)))
    assert worst_m > 0.01


def test_thrust_limit_caps_the_climb() -> None:
    sim = hovering()
    sim.firmware.apply(6.0, HoverAt((0.0, 0.0, 4.0)))
    v0 = sim.world.drone_velocity_mps[2]
    sim.step_to(6.2)
    accel = (sim.world.drone_velocity_mps[2] - v0) / 0.2
    assert accel <= (CONFIG.sim.max_thrust_to_weight - 1.0) * GRAVITY_MPS2 + 1e-6
    assert accel > 0.5 * (CONFIG.sim.max_thrust_to_weight - 1.0) * GRAVITY_MPS2


def test_tilt_limit_holds_for_a_far_set_point() -> None:
    sim = hovering()
    sim.firmware.apply(6.0, HoverAt((2.0, 0.0, 1.0)))
    worst = 0.0
    for i in range(1, 101):
        sim.step_to(6.0 + i * 0.01)
        worst = max(worst, tilt_rad(sim.world.drone_orientation))
    assert CONFIG.sim.max_tilt_rad * 0.9 < worst <= CONFIG.sim.max_tilt_rad + 1e-9


def test_integral_is_clamped() -> None:
    world = World(CONFIG)
    below_floor = Demand(True, (0.0, 0.0, -1.0))  # unreachable: the error never goes away
    for _ in range(5000):
        world.step(0.002, below_floor)
    assert world.quad.integral_ms[2] == pytest.approx(-INTEGRAL_RANGE_Z_MS)


def test_hold_integral_keeps_it_at_zero() -> None:
    world = World(CONFIG)
    for _ in range(500):
        world.step(0.002, Demand(True, (0.0, 0.0, 0.5), hold_integral=True))
    assert world.quad.integral_ms == (0.0, 0.0, 0.0)
    world.step(0.002, Demand(True, (0.0, 0.0, 0.5)))
    assert world.quad.integral_ms != (0.0, 0.0, 0.0)
    world.reset_integral()
    assert world.quad.integral_ms == (0.0, 0.0, 0.0)


def test_motors_off_falls_and_stops_on_the_floor() -> None:
    sim = hovering()
    sim.firmware.apply(6.0, EmergencyStop("test"))
    sim.step_to(6.2)
    assert sim.world.drone_position_m[2] < P_DES[2] - 0.1  # falling
    sim.step_to(8.0)
    assert sim.world.drone_position_m[2] == 0.0
    assert sim.world.drone_velocity_mps == (0.0, 0.0, 0.0)
    assert not sim.world.motors_on


def test_flip_tilts_then_the_controller_levels_it() -> None:
    sim = hovering()
    sim.world.flip(1.5)
    assert tilt_rad(sim.world.drone_orientation) == pytest.approx(1.5, abs=0.01)  # hover tilt + flip
    sim.step_to(6.02)
    assert tilt_rad(sim.world.drone_orientation) > 1.0  # still visibly upset for a few frames
    sim.step_to(7.0)
    assert tilt_rad(sim.world.drone_orientation) < 0.2


def test_gripper_picks_the_nearest_object_in_reach_and_carries_it() -> None:
    world = World(CONFIG)
    world.place_object("cube", (0.02, 0.0, 0.0))
    world.place_object("ball", (-0.04, 0.0, 0.0))  # also in reach, but farther
    world.place_object("can", (-2.0, 0.0, 0.0))
    r = CONFIG.grab.object_radius_m
    assert world.objects["cube"] == (0.02, 0.0, r)  # on the floor: z = radius
    hover_z = r + CONFIG.grab.pick_height_m
    world.quad.position_m = (0.0, 0.0, hover_z)
    world.step(0.002, Demand(True, (0.0, 0.0, hover_z)))
    assert world.holding is None  # gripper open
    world.step(0.002, Demand(True, (0.0, 0.0, hover_z), grip_closed=True))
    assert world.holding == "cube"
    offset = sub(world.objects["cube"], world.drone_position_m)
    world.quad.position_m = (1.0, 1.0, 1.5)
    world.step(0.002, Demand(True, (1.0, 1.0, 1.5), grip_closed=True))
    assert sub(world.objects["cube"], world.drone_position_m) == pytest.approx(offset)
    assert world.objects["ball"] == (-0.04, 0.0, r)  # the other one stayed
    world.step(0.002, Demand(True, (1.0, 1.0, 1.5), grip_closed=False))  # open: it drops
    assert world.holding is None
    x, y, z = world.objects["cube"]
    assert z == r
    assert math.hypot(x - world.drone_position_m[0], y - world.drone_position_m[1]) < 0.03


def test_gripper_ignores_objects_out_of_reach() -> None:
    world = World(CONFIG)
    world.quad.position_m = (0.0, 0.0, 0.3)  # gripper at 0.25 m: 0.2 m above an object
    world.place_object("cube", (0.0, 0.0, 0.0))
    world.step(0.002, Demand(True, (0.0, 0.0, 0.3), grip_closed=True))
    assert world.holding is None


def test_take_and_place_object() -> None:
    sim = hovering()
    world = sim.world
    hover_z = CONFIG.grab.object_radius_m + CONFIG.grab.pick_height_m
    world.place_object("ball", (0.0, 0.0, 0.0))
    sim.firmware.apply(sim.t_s, HoverAt((0.0, 0.0, hover_z)))
    sim.firmware.apply(sim.t_s, Grip(True))
    sim.step_to(sim.t_s + 6.0)
    assert world.holding == "ball"
    world.take_object("ball")
    assert world.holding is None
    assert "ball" not in world.on_floor()
    assert world.objects["ball"] == world.hand_m  # in the person's hand
    world.place_object("ball", (1.0, -1.0, 3.0))
    assert world.objects["ball"] == (1.0, -1.0, CONFIG.grab.object_radius_m)
    with pytest.raises(KeyError):
        world.take_object("no-such-object")
