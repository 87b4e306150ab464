"""The `railvti` command."""

from __future__ import annotations

import argparse
import sys

from .spec import Spec, SpecError


def _sweep(args) -> int:
    from .sweep import run_sweep

    spec = Spec.from_file(args.spec, fmu_override=args.fmu)
    if args.scheduler and args.workers:
        raise SpecError("--workers sizes the embedded local cluster; with --scheduler the "
                        "cluster's own workers run the cases")
    summary = run_sweep(spec, args.out, scheduler=args.scheduler, workers=args.workers,
                        progress=not args.no_progress)
    print(f"{summary.cases} cases: {summary.skipped} already finished, {summary.ran} run, "
          f"{summary.failed} failed ({summary.wall_s:.1f} s)")
    print(f"results: {summary.parquet} and {summary.csv}")
    if summary.failed:
        print(f"{summary.failed} cases failed: their messages are in the error column",
              file=sys.stderr)
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="railvti",
        description="Studies with the railvti FMUs: sweeps, plots, the validation report.")
    commands = parser.add_subparsers(dest="command", required=True)

    sweep = commands.add_parser(
        "sweep", help="run a parameter sweep (TOML spec) on Dask",
        description="Runs the cross product of a TOML spec's [grid] on Dask distributed and "
                    "writes one row per case to DIR/results.parquet and DIR/results.csv. A "
                    "re-run skips the cases already finished in DIR.")
    sweep.add_argument("spec", help="the sweep specification (TOML)")
    sweep.add_argument("--out", required=True, help="output folder")
    sweep.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. "
                       "tcp://127.0.0.1:8786 (default: an embedded local cluster)")
    sweep.add_argument("--workers", type=int, help="worker processes of the embedded cluster "
                       "(default: one per core)")
    sweep.add_argument("--fmu", help="the FMU (overrides the spec's `fmu`)")
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar")
    sweep.set_defaults(handler=_sweep)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args)
    except SpecError as error:
        print(f"railvti {args.command}: {error}", file=sys.stderr)
        return 2
