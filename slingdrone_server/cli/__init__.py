"""`slingdrone` command line: argument parsing only; each subcommand lives in its own module.

A subcommand module exposes ``HELP: str``, ``add_arguments(parser)`` and ``run(args) -> int``.
Errors the user can fix (bad config, bad flags, missing file) print one line and exit 2,
without a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from .. import __version__
from ..errors import SlingDroneError

SUBCOMMANDS: tuple[str, ...] = ("trajectory", "bench", "demo", "serve", "replay", "configs", "study", "report", "vicon")
# The shipped config a subcommand loads when --config is not given (others: built-in defaults).
DEFAULT_CONFIGS: dict[str, str] = {"demo": "demo"}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """Every subcommand; with ``command`` (one of them) only its module is imported, the others
    get a bare entry: their imports (viser, scipy, the recorder) cost seconds at each start.
    Without one (``--help``, a typo) all are, for their help lines."""
    parser = argparse.ArgumentParser(
        prog="slingdrone", description="SlingDrone: a leashed quadrotor as a slingshot pointer."
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in SUBCOMMANDS:
        if command in SUBCOMMANDS and name != command:
            sub.add_parser(name)
            continue
        module = importlib.import_module(f"{__name__}.{name}")  # listed: it must exist
        p = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
        if name in DEFAULT_CONFIGS:
            p.set_defaults(config=DEFAULT_CONFIGS[name])  # a string default goes through its type
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    named = next((arg for arg in argv if not arg.startswith("-")), None)  # no top-level option takes a value
    args = build_parser(named).parse_args(argv)
    try:
        return int(args._run(args))
    except SlingDroneError as exc:
        print(f"slingdrone {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `slingdrone configs | head`: the reader left early, nothing is wrong
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no second error at exit
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
