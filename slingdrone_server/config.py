"""Typed, frozen configuration loaded from TOML and validated at load.

Every section is a frozen dataclass; a field's ``metadata`` may carry ``min``/``max``
(inclusive) or ``choices``. Unknown keys, wrong types and out-of-range values raise
:class:`ConfigError` naming the file and the dotted key, so a typo never silently falls back
to a default. A config file only needs the keys it changes: everything else keeps the
defaults documented in ``configs/default.toml``.
"""

from __future__ import annotations

import dataclasses
import math
import tomllib
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .errors import ConfigError

Vec3 = tuple[float, float, float]


def _num(default: float, lo: float | None = None, hi: float | None = None) -> Any:
    return field(default=default, metadata={"min": lo, "max": hi})


def _choice(default: str, *choices: str) -> Any:
    return field(default=default, metadata={"choices": choices})


@dataclass(frozen=True, slots=True)
class ArenaConfig:
    min_m: Vec3 = (-2.5, -2.5, 0.0)
    max_m: Vec3 = (2.5, 2.5, 5.0)
    geofence_margin_m: float = _num(0.2, 0.0, 2.0)
    geofence_floor_m: float = _num(0.08, 0.0, 2.0)


@dataclass(frozen=True, slots=True)
class LoopConfig:
    tick_rate_hz: float = _num(30.0, 1.0, 500.0)


@dataclass(frozen=True, slots=True)
class SlingshotConfig:
    hover_m: Vec3 = (0.0, 0.0, 1.0)
    deadband_m: float = _num(0.020, 0.001, 0.5)
    gain_k: float = _num(95.0, 0.0, 1000.0)
    release_speed_mps: float = _num(0.04, 0.005, 10.0)
    hysteresis_m: float = _num(0.005, 0.0, 0.1)
    min_aim_s: float = _num(0.3, 0.0, 10.0)
    release_timeout_s: float = _num(1.0, 0.05, 30.0)
    release_samples: int = _num(2, 1, 20)
    jitter_factor: float = _num(4.0, 0.0, 100.0)
    jitter_window_s: float = _num(4.0, 0.5, 120.0)
    pull_dwell_s: float = _num(0.2, 0.0, 5.0)
    hand_reach_m: float = _num(0.15, 0.0, 5.0)
    leash_rest_length_m: float = _num(0.10, 0.0, 2.0)
    leash_taut_m: float = _num(0.001, 0.0, 0.5)
    pointing: str = _choice("slingshot", "slingshot", "linear")
    placement_mode: bool = False
    ball_mode: bool = False
    ground_goal: bool = False


@dataclass(frozen=True, slots=True)
class BallisticsConfig:
    model: str = _choice("quadratic", "quadratic", "paper", "linear")
    air_density_kgpm3: float = _num(1.23, 0.0, 10.0)
    drag_coefficient: float = _num(0.4, 0.0, 10.0)
    area_m2: float = _num(0.01, 0.0, 10.0)
    mass_kg: float = _num(10.0, 1e-6, 1e6)
    gravity_mps2: float = _num(9.81, 0.0, 100.0)
    sample_points: int = _num(60, 2, 10000)
    max_flight_time_s: float = _num(10.0, 0.1, 600.0)
    dash_length_m: float = _num(0.05, 0.001, 10.0)


@dataclass(frozen=True, slots=True)
class AxisPid:
    kp: float = _num(0.0, 0.0, 1000.0)
    ki: float = _num(0.0, 0.0, 1000.0)
    kd: float = _num(0.0, 0.0, 1000.0)


@dataclass(frozen=True, slots=True)
class PidConfig:
    xy: AxisPid = AxisPid(kp=0.4, ki=0.05, kd=0.2)
    z: AxisPid = AxisPid(kp=1.25, ki=0.05, kd=0.4)


@dataclass(frozen=True, slots=True)
class MocapConfig:
    kind: str = _choice("vicon", "vicon", "natnet", "motioncapture")
    host: str = "127.0.0.1"
    port: int = _num(51001, 0, 65535)  # 0 = any free port (simulator, tests)
    rate_hz: float = _num(100.0, 1.0, 2000.0)
    drone_body: str = "drone"
    hand_body: str = "hand"
    holder_body: str = "holder"
    object_bodies: tuple[str, ...] = ()
    allowlist: tuple[str, ...] = ()
    max_datagram_bytes: int = _num(65507, 16, 65507)
    multicast_group: str = ""
    command_port: int = _num(1510, 1, 65535)
    motioncapture_type: str = ""
    motioncapture_hostname: str = ""
    vicon_euler: str = _choice("intrinsic_xyz", "intrinsic_xyz", "extrinsic_xyz")


@dataclass(frozen=True, slots=True)
class DroneConfig:
    link: str = _choice("sim", "sim", "crazyflie", "mavlink")
    uri: str = ""
    max_speed_mps: float = _num(1.0, 0.05, 20.0)
    max_accel_mps2: float = _num(2.0, 0.05, 50.0)
    takeoff_duration_s: float = _num(2.0, 0.1, 30.0)
    land_duration_s: float = _num(2.0, 0.1, 30.0)
    telemetry_rate_hz: float = _num(100.0, 0.5, 1000.0)
    link_timeout_s: float = _num(1.0, 0.05, 60.0)
    connect_timeout_s: float = _num(20.0, 0.5, 300.0)
    grip_param: str = "gripper.closed"
    mavlink_pose_message: str = _choice("vision_position_estimate", "vision_position_estimate", "att_pos_mocap")
    mavlink_setpoint_rate_hz: float = _num(50.0, 5.0, 500.0)


@dataclass(frozen=True, slots=True)
class SafetyConfig:
    tilt_limit_rad: float = _num(1.0, 0.05, math.pi)
    mocap_stale_s: float = _num(0.25, 0.01, 10.0)
    telemetry_stale_s: float = _num(0.5, 0.01, 10.0)
    battery_land_v: float = _num(3.1, 0.0, 60.0)
    jump_limit_m: float = _num(0.5, 0.01, 100.0)
    jump_confirm_frames: int = _num(10, 1, 1000)
    jump_speed_mps: float = _num(3.0, 0.1, 100.0)
    jump_noise_m: float = _num(0.02, 0.0, 1.0)
    pose_mismatch_m: float = _num(0.10, 0.005, 100.0)
    pose_mismatch_s: float = _num(0.3, 0.0, 10.0)
    fence_plan_margin_m: float = _num(0.05, 0.0, 1.0)
    fence_hold_m: float = _num(0.05, 0.0, 2.0)
    fence_land_s: float = _num(1.0, 0.0, 30.0)
    fence_estop_m: float = _num(0.15, 0.0, 5.0)


@dataclass(frozen=True, slots=True)
class GrabConfig:
    search_side_m: float = _num(0.15, 0.0, 2.0)
    pick_radius_m: float = _num(0.03, 0.0, 1.0)
    pick_height_m: float = _num(0.05, 0.0, 1.0)
    object_radius_m: float = _num(0.05, 0.001, 2.0)


@dataclass(frozen=True, slots=True)
class ViewerConfig:
    enabled: bool = True
    host: str = "127.0.0.1"
    port: int = _num(8080, 0, 65535)


@dataclass(frozen=True, slots=True)
class FeedConfig:
    enabled: bool = True
    host: str = "127.0.0.1"
    port: int = _num(9090, 0, 65535)
    token: str = ""
    max_frame_bytes: int = _num(65536, 256, 16 * 1024 * 1024)
    max_messages_per_s: float = _num(200.0, 1.0, 1e6)
    tls_cert: str = ""  # PEM certificate chain; with tls_key: https + wss on the same port
    tls_key: str = ""


@dataclass(frozen=True, slots=True)
class XrConfig:
    hand_source: str = _choice("auto", "auto", "controller", "mocap")
    headset_body: str = ""


@dataclass(frozen=True, slots=True)
class SimObject:
    name: str = "object"
    position_m: Vec3 = (1.0, 0.0, 0.05)


@dataclass(frozen=True, slots=True)
class SimConfig:
    """The simulated world; every default's source is in configs/default.toml [sim]."""

    drone_mass_kg: float = _num(0.034, 0.001, 100.0)
    max_thrust_to_weight: float = _num(1.7, 1.01, 10.0)
    max_tilt_rad: float = _num(0.6, 0.05, 1.5)
    attitude_tau_s: float = _num(0.05, 0.001, 1.0)
    motor_tau_up_s: float = _num(0.0125, 0.0, 1.0)
    motor_tau_down_s: float = _num(0.025, 0.0, 1.0)
    estimate_delay_s: float = _num(0.014, 0.0, 0.5)
    drag_nspm: float = _num(0.01, 0.0, 10.0)
    battery_drain_vps: float = _num(0.0006, 0.0, 1.0)
    battery_resistance_ohm: float = _num(0.06, 0.0, 10.0)
    hover_current_a: float = _num(2.0, 0.0, 100.0)
    leash_rest_length_m: float = _num(0.10, 0.0, 2.0)
    leash_stiffness_npm: float = _num(8.0, 0.0, 1e4)
    leash_damping_nspm: float = _num(0.05, 0.0, 100.0)
    object_mass_kg: float = _num(0.005, 0.0, 10.0)
    magnet_capture_radius_m: float = _num(0.03, 0.0, 1.0)
    mocap_latency_s: float = _num(0.004, 0.0, 0.1)
    mocap_jitter_s: float = _num(0.001, 0.0, 0.05)
    mocap_noise_m: float = _num(0.0001, 0.0, 0.1)
    mocap_drop_rate: float = _num(0.005, 0.0, 1.0)
    mocap_late_rate: float = _num(0.002, 0.0, 1.0)
    gust_sigma_n: float = _num(0.00025, 0.0, 10.0)
    physics_rate_hz: float = _num(500.0, 50.0, 10000.0)
    fuse_extpos: bool = False
    seed: int = 1
    scenario: str = _choice("interactive", "interactive", "grab", "aim")
    objects: tuple[SimObject, ...] = (
        SimObject("cube", (1.6, 0.4, 0.05)),
        SimObject("ball", (1.2, -0.9, 0.05)),
        SimObject("can", (-1.0, 1.3, 0.05)),
    )


@dataclass(frozen=True, slots=True)
class StudyConfig:
    targets_m: tuple[Vec3, ...] = ()  # floor spots (z ignored); empty: a seeded layout within reach
    random_targets: int = _num(3, 1, 50)
    trials: int = _num(10, 1, 10000)


@dataclass(frozen=True, slots=True)
class RecorderConfig:
    path: str = ""
    flush_interval_s: float = _num(0.5, 0.01, 10.0)


@dataclass(frozen=True, slots=True)
class SlingDroneConfig:
    arena: ArenaConfig = ArenaConfig()
    loop: LoopConfig = LoopConfig()
    slingshot: SlingshotConfig = SlingshotConfig()
    ballistics: BallisticsConfig = BallisticsConfig()
    pid: PidConfig = PidConfig()
    mocap: MocapConfig = MocapConfig()
    drone: DroneConfig = DroneConfig()
    safety: SafetyConfig = SafetyConfig()
    grab: GrabConfig = GrabConfig()
    viewer: ViewerConfig = ViewerConfig()
    feed: FeedConfig = FeedConfig()
    xr: XrConfig = XrConfig()
    sim: SimConfig = SimConfig()
    recorder: RecorderConfig = RecorderConfig()
    study: StudyConfig = StudyConfig()


def load_config(path: str | Path | None = None) -> SlingDroneConfig:
    """Load ``path`` (or the built-in defaults when None)."""
    if path is None:
        return SlingDroneConfig()
    path = Path(path)
    try:
        raw = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ConfigError(f"{path}: config file not found") from None
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{path}: not valid TOML: {exc}") from None
    return from_dict(raw, source=str(path))


def from_dict(raw: dict[str, Any], source: str = "<dict>") -> SlingDroneConfig:
    return _build(SlingDroneConfig, raw, source, "")


def replace(config: Any, dotted: str, value: Any, source: str = "<override>", _prefix: str = "") -> Any:
    """Return ``config`` with one dotted key changed, validated like a file value."""
    head, _, rest = dotted.partition(".")
    names = {f.name: f for f in dataclasses.fields(config)}
    if head not in names:
        raise ConfigError(f"{source}: unknown key {_prefix + dotted!r}")
    if rest:
        value = replace(getattr(config, head), rest, value, source, f"{_prefix}{head}.")
    else:
        hint = typing.get_type_hints(type(config))[head]
        value = _coerce(names[head], hint, value, source, _prefix + head)
    return dataclasses.replace(config, **{head: value})


def _build(cls: type, raw: Any, source: str, prefix: str) -> Any:
    if not isinstance(raw, dict):
        raise ConfigError(f"{source}: [{prefix.rstrip('.')}] must be a table")
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(raw) - set(fields))
    if unknown:
        keys = ", ".join(prefix + k for k in unknown)
        raise ConfigError(f"{source}: unknown key(s) {keys}; allowed: {', '.join(sorted(fields))}")
    values = {}
    for name, value in raw.items():
        values[name] = _coerce(fields[name], hints[name], value, source, prefix + name)
    return cls(**values)


def _coerce(f: dataclasses.Field, hint: Any, value: Any, source: str, key: str) -> Any:
    out = _typed(hint, value, source, key)
    lo, hi = f.metadata.get("min"), f.metadata.get("max")
    if isinstance(out, (int, float)) and not isinstance(out, bool):
        if not math.isfinite(out):
            raise ConfigError(f"{source}: {key} = {value!r} must be a finite number")
        if (lo is not None and out < lo) or (hi is not None and out > hi):
            raise ConfigError(f"{source}: {key} = {value!r} is out of range [{lo}, {hi}]")
    choices = f.metadata.get("choices")
    if choices and out not in choices:
        raise ConfigError(f"{source}: {key} = {value!r}; choose one of {', '.join(choices)}")
    return out


def _typed(hint: Any, value: Any, source: str, key: str) -> Any:
    if dataclasses.is_dataclass(hint):
        return _build(hint, value, source, key + ".")
    origin = typing.get_origin(hint)
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, list):
            raise ConfigError(f"{source}: {key} must be an array, got {value!r}")
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_typed(args[0], v, source, f"{key}[{i}]") for i, v in enumerate(value))
        if len(value) != len(args):
            raise ConfigError(f"{source}: {key} must have {len(args)} elements, got {len(value)}")
        return tuple(_typed(a, v, source, f"{key}[{i}]") for i, (a, v) in enumerate(zip(args, value)))
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{source}: {key} must be true or false, got {value!r}")
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{source}: {key} must be an integer, got {value!r}")
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{source}: {key} must be a number, got {value!r}")
        return float(value)
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"{source}: {key} must be a string, got {value!r}")
        return value
    raise ConfigError(f"{source}: {key}: unsupported type {hint}")
