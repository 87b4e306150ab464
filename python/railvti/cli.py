"""The `railvti` command."""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

from .model import PAPER_STEP, default_fmu, display_units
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


def _wild(args) -> int:
    from .wild import WildSpec, run_wild, table_text

    if args.scheduler and args.workers:
        raise SpecError("--workers sizes the embedded local cluster; with --scheduler the "
                        "cluster's own workers run the passes")
    spec = WildSpec.from_file(args.spec, fmu_override=args.fmu)
    result = run_wild(spec, args.out, scheduler=args.scheduler, workers=args.workers,
                      progress=not args.no_progress)
    print(table_text(result.rows))
    flagged = sorted({(r["pass"], r["wheel"]) for r in result.rows if r["alarms"]})
    print(f"{result.passes} passes: {len(flagged)} wheel readings above an alarm level")
    print(f"results: {result.parquet} and {result.csv}; plot: "
          f"{', '.join(str(f) for f in result.figures)}")
    return 0


def _units(fmu):
    """The FMU's display units, or None when the FMU is not there (units then go by name)."""
    import fmpy

    path = Path(fmu) if fmu else default_fmu()
    if not path.is_file():
        return None
    return display_units(fmpy.read_model_description(str(path)))


def _parse_where(items) -> dict:
    where = {}
    for item in items or []:
        name, sep, text = item.partition("=")
        if not sep:
            raise SpecError(f"--where {item!r}: expected NAME=VALUE")
        try:
            value = float(text)
        except ValueError:
            value = text
        where[name.strip()] = value
    return where


def _plot(args) -> int:
    from . import plot
    from .model import scenario

    if args.kind == "history":
        names = args.y or ["wheel[1].contactForce", "wheel[2].contactForce"]
        if (args.source is None) == (args.scenario is None):
            raise SpecError("give a time-history CSV or --scenario S1..S4 (one of them)")
        if args.source is not None:
            data = plot.read_csv(args.source)
            title = args.title or Path(args.source).stem
            units = _units(args.fmu)
        else:
            from .fmu import LoadedFmu

            case = scenario(args.scenario)
            fmu = Path(args.fmu) if args.fmu else default_fmu()
            if not fmu.is_file():
                raise SpecError(f"{fmu}: no such FMU")
            with tempfile.TemporaryDirectory(prefix="railvti-plot-") as scratch:
                loaded = LoadedFmu.from_path(fmu, scratch)
                loaded.check_names([], names)
                run = loaded.run(case.start, args.stop_time or case.stop_time, args.step, names)
                units = display_units(loaded.model_description)
            data = {"time": run.times, **{n: run.column(n) for n in names}}
            title = args.title or f"{case.name}: {case.description}"
        time_range = None
        if args.t_from is not None or args.t_to is not None:
            time_range = (args.t_from if args.t_from is not None else -math.inf,
                          args.t_to if args.t_to is not None else math.inf)
        try:
            figure = plot.history(data, names, units, title, time_range)
        except ValueError as error:
            raise SpecError(str(error)) from None
    else:
        from .sweep import read_results

        rows = read_results(args.source).to_pylist()
        try:
            figure = plot.sweep(rows, args.x, args.y, args.by, _parse_where(args.where),
                                _units(args.fmu), args.title)
        except ValueError as error:
            raise SpecError(str(error)) from None
    for path in plot.save(figure, args.out):
        print(path)
    return 0


def _report(args) -> int:
    from .report import generate

    try:
        generate(args.out, args.fmu, processes=args.processes)
    except FileNotFoundError as error:
        raise SpecError(str(error)) from None
    return 0


def _bench(args) -> int:
    from .bench import main as bench_main

    return bench_main(args)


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

    wild = commands.add_parser(
        "wild", help="what a wheel impact load detector reads for every wheel of a train",
        description="Runs a train (any FMU with a track) over a wheel impact load detector at "
                    "every speed and flat size of a TOML spec (docs/guide/wild.md) on Dask and "
                    "reports per wheel the peak reading, the mean, the dynamic ratio and the "
                    "alarm levels crossed: a table on stdout, OUT/wild.csv, OUT/wild.parquet "
                    "and OUT/wild.png / .svg (the readings along the train).")
    wild.add_argument("spec", help="the detector site and the train's passes (TOML)")
    wild.add_argument("--out", required=True, help="output folder")
    wild.add_argument("--scheduler", help="address of a running Dask scheduler (default: an "
                      "embedded local cluster)")
    wild.add_argument("--workers", type=int, help="worker processes of the embedded cluster "
                      "(default: one per core)")
    wild.add_argument("--fmu", help="the FMU (overrides the spec's `fmu`)")
    wild.add_argument("--no-progress", action="store_true", help="no progress bar")
    wild.set_defaults(handler=_wild)

    plot = commands.add_parser(
        "plot", help="plot time histories or a sweep (PNG and SVG)",
        description="Time histories of a run (a CSV with a time column, e.g. out/S1.csv, or a "
                    "scenario run now) or a sweep result against a grid variable, one line per "
                    "value of another. Writes OUT.png and OUT.svg, in display units.")
    kinds = plot.add_subparsers(dest="kind", required=True)
    history = kinds.add_parser("history", help="time histories")
    history.add_argument("source", nargs="?", help="a time-history CSV (columns time, NAME...)")
    history.add_argument("--scenario", help="run this MODEL.md scenario (S1-S4) instead")
    history.add_argument("--y", nargs="+", help="outputs to draw (default: both contact forces)")
    history.add_argument("--step", type=float, default=PAPER_STEP,
                         help="communication step of a scenario run (s)")
    history.add_argument("--stop-time", type=float, help="end of a scenario run (s)")
    history.add_argument("--from", dest="t_from", type=float, help="first time drawn (s)")
    history.add_argument("--to", dest="t_to", type=float, help="last time drawn (s)")
    by_sweep = kinds.add_parser("sweep", help="a sweep's result column against a grid variable")
    by_sweep.add_argument("source", help="results.parquet, results.csv or the sweep's folder")
    by_sweep.add_argument("--x", required=True, help="grid variable on the x axis")
    by_sweep.add_argument("--y", required=True,
                          help="result column, e.g. peak:wheel[2].contactForce")
    by_sweep.add_argument("--by", help="one line per value of this grid variable")
    by_sweep.add_argument("--where", action="append", metavar="NAME=VALUE",
                          help="keep only the cases with this input value (SI), repeatable")
    for sub in (history, by_sweep):
        sub.add_argument("--out", required=True, help="output file (OUT.png and OUT.svg)")
        sub.add_argument("--title", help="figure title")
        sub.add_argument("--fmu", help="FMU whose units label the axes / that runs a scenario "
                         "(default: target/fmu/VehicleTrack.fmu)")
        sub.set_defaults(handler=_plot)

    report = commands.add_parser(
        "report", help="regenerate docs/validation.md and its figures from scratch",
        description="Re-runs every figure of the source paper with the FMU, compares every "
                    "number the paper publishes with ours and explains each difference; adds "
                    "the convergence in the step size and the mode count. Writes "
                    "OUT/validation.md, OUT/validation/*.png and OUT/validation/numbers.json.")
    report.add_argument("--out", default="docs", help="output folder (default: docs)")
    report.add_argument("--fmu", help="the FMU (default: target/fmu/VehicleTrack.fmu)")
    report.add_argument("--processes", type=int, default=2, help="parallel runs (default 2)")
    report.set_defaults(handler=_report)

    bench = commands.add_parser(
        "bench", help="the sweep benchmark: 1 vs 2 workers, overhead against bare fmpy, "
        "1000 cases", description="Times 64 S1-like cases with 1 and 2 Dask workers and "
        "bare fmpy, and a 1000-case sweep; prints the best of --repeat runs.")
    bench.add_argument("--fmu", default="target/fmu/VehicleTrack.fmu")
    bench.add_argument("--repeat", type=int, default=3, help="best of this many runs")
    bench.add_argument("--skip-1000", action="store_true", help="leave out the 1000 cases")
    bench.set_defaults(handler=_bench)
    return parser


def main(argv=None) -> int:
    from .fmu import capture_fmu_log

    parser = build_parser()
    args = parser.parse_args(argv)
    capture_fmu_log(True)
    try:
        return args.handler(args)
    except SpecError as error:
        print(f"railvti {args.command}: {error}", file=sys.stderr)
        return 2
