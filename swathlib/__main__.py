"""Command line: ``python -m swathlib {run,bench,hydro} ...`` (also installed as ``swathlib``).

A user error (bad value, bad file, unknown scenario) prints one line to standard error and exits 2,
with no traceback and no partial file.
"""
from __future__ import annotations

import argparse
import json
import sys


class UserError(Exception):
    """A mistake in what the user asked for: reported in one line, exit status 2."""


def _cmd_hydro(args):
    from . import hydro
    path = hydro.build_database(out=args.out, coarse=args.coarse, progress=not args.quiet)
    print(f"wrote {path}")


def _cmd_run(args):
    from . import scenarios
    scenarios.main_run(args)


def _cmd_bench(args):
    from . import bench
    if args.repeat < 1:
        raise UserError(f"--repeat must be at least 1, got {args.repeat}")
    if args.methods:
        result = bench.nfd_benchmark(repeats=args.repeat)
        print(json.dumps(result, default=str) if args.json else bench.format_nfd_benchmark(result))
        return
    from . import scenarios
    if args.scenario not in scenarios.SCENARIOS:
        raise UserError(f"unknown scenario {args.scenario!r}: choose scenario1, scenario2 or scenario3")
    result = bench.scenario_benchmark(args.scenario, repeats=args.repeat)
    print(json.dumps(result, default=str) if args.json else bench.format_scenario_benchmark(result))


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="swathlib", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="solve a scenario with every method and write data/results/scenarioN.nc")
    r.add_argument("scenario", help="scenario1, scenario2, scenario3 or all")
    r.add_argument("--out", default=None, help="output folder (default data/results)")
    r.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a scenario parameter (repeatable): speed (kn), h13 (m), seed, gain (rad per m/s) "
                        "or gain_deg (deg per m/s), tau (s), sample_time (s), n (FFT samples), nfd_method, drag_scale")
    r.set_defaults(func=_cmd_run)
    b = sub.add_parser("bench", help="time the NFD solve against the time-domain simulation")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.add_argument("--repeat", type=int, default=5, help="runs per timing (median)")
    b.add_argument("--scenario", default="scenario3", help="scenario to time (default scenario3)")
    b.add_argument("--methods", action="store_true",
                   help="instead, every NFD method on the 1-DOF test oscillators")
    b.set_defaults(func=_cmd_bench)
    h = sub.add_parser("hydro", help="rebuild the hydrodynamic database with Capytaine")
    h.add_argument("--out", default=None, help="output path (default data/swath6a_hydro.nc)")
    h.add_argument("--coarse", action="store_true", help="coarse mesh and fewer frequencies (fast, for tests)")
    h.add_argument("--quiet", action="store_true", help="no progress bar")
    h.set_defaults(func=_cmd_hydro)
    return p


def main(argv=None) -> int:
    parser = _parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:          # argparse has printed its one-line usage error
        return int(exc.code or 0)
    try:
        args.func(args)
    except (UserError, ValueError, FileNotFoundError) as exc:
        print(f"swathlib {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("swathlib: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
