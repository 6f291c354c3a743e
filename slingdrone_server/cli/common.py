"""Argument helpers shared by several subcommands (config loading, speed parsing)."""

from __future__ import annotations

import argparse
import logging
import math

from ..config import SlingDroneConfig, load_config
from ..errors import ConfigError


def add_config_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", metavar="FILE", help="TOML config (default: built-in defaults)")
    p.add_argument("-v", "--verbose", action="store_true", help="log mode transitions and warnings")


def config_from(args: argparse.Namespace) -> SlingDroneConfig:
    logging.basicConfig(
        level=logging.INFO if getattr(args, "verbose", False) else logging.WARNING,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
    )
    return load_config(args.config)


def parse_speed(text: str) -> float | None:
    """``max`` → None (as fast as possible), ``realtime`` → 1.0, else a positive multiple."""
    if text == "max":
        return None
    if text == "realtime":
        return 1.0
    try:
        value = float(text)
    except ValueError:
        raise ConfigError(f"--speed must be max, realtime or a number, got {text!r}") from None
    if not math.isfinite(value) or value <= 0:
        raise ConfigError(f"--speed must be > 0, got {text!r}")
    return value
