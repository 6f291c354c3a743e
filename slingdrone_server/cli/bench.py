"""`slingdrone bench`: run every benchmark section and print (or --json) the figures."""

from __future__ import annotations

import argparse
import importlib
import json
import sys
import time

from ..bench import SECTIONS

HELP = "Run the benchmarks (ratios against baselines measured in the same run)."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (smoke run)")
    p.add_argument("--only", nargs="+", metavar="SECTION", help=f"subset of {', '.join(SECTIONS)}")


def run(args: argparse.Namespace) -> int:
    wanted = args.only or list(SECTIONS)
    unknown = sorted(set(wanted) - set(SECTIONS))
    if unknown:
        print(f"slingdrone bench: unknown section(s) {unknown}; have {list(SECTIONS)}", file=sys.stderr)
        return 2
    results: dict[str, object] = {}
    start_s = time.monotonic()
    for name in wanted:
        module = importlib.import_module(f"slingdrone_server.bench.{name}")  # listed: it must exist
        if not args.json:
            print(f"[{name}] running…", file=sys.stderr, flush=True)
        section_s = time.monotonic()
        result = module.run(quick=args.quick)
        results[name] = result
        # stderr, so that --json stays one object: where a run's minutes went
        print(f"[{name}] {time.monotonic() - section_s:.1f} s", file=sys.stderr, flush=True)
        if not args.json:
            for line in module.describe(result):
                print(f"  {line}")
    print(f"[bench] {len(wanted)} section(s) in {time.monotonic() - start_s:.1f} s", file=sys.stderr)
    if args.json:
        print(json.dumps(results, indent=2))
    return 0
