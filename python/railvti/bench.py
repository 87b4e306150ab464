"""`railvti bench`: the sweep benchmark (run on purpose, not part of the test suite):

    railvti bench [--fmu target/fmu/VehicleTrack.fmu] [--repeat 3] [--skip-1000]

1. 64 S1-like cases (speed x flat depth x wheel load) with 1 and with 2 Dask workers: wall time
   of the sweep (cluster start-up excluded, timed from the first submitted case to the tables
   written) and the speed-up;
2. the overhead per case against a bare fmpy run of the same cases in one process
   (`fmpy.simulate_fmu`, same stop time, step and outputs): (sweep time x workers / cases) /
   (bare time per case) - 1, at 1 worker;
3. a sweep of 1000 cases (speed x flat depth x flat length) on the embedded cluster with one
   worker per core.

Each figure is the best of --repeat runs (the machine may be shared: best-of is the figure
least disturbed by others). Prints a Markdown table.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from pathlib import Path

import fmpy

from .model import SCENARIOS
from .spec import Spec
from .sweep import run_sweep

S1 = SCENARIOS["S1"]
OUTPUTS = ["wheel[1].contactForce", "wheel[2].contactForce"]


def spec_64(fmu: Path) -> Spec:
    return Spec.from_toml(f"""
fmu = "{fmu}"
stop_time = {S1.stop_time!r}
step = 78e-6
[start]
"wheel[1].flat[1].depth" = 0.0
"wheel[2].flat[1].length" = 0.052
"wheel[2].flat[1].position" = {S1.start["wheel[2].flat[1].position"]!r}
[grid]
speed = [13.0, 16.0, 19.444444444444446, 22.0]
"wheel[2].flat[1].depth" = [2e-4, 4e-4, 6e-4, 8e-4]
wheelLoad = [63e3, 82e3, 92e3, 102514.5]
[outputs]
peak = {OUTPUTS!r}
min = ["wheel[2].contactForce"]
""".replace("'", '"'))


def spec_1000(fmu: Path) -> Spec:
    speeds = [10.0 + 2.0 * i for i in range(10)]  # 36-101 km/h
    depths = [1e-4 * (i + 1) for i in range(10)]  # 0.1-1.0 mm
    lengths = [0.03 + 0.005 * i for i in range(10)]  # 30-75 mm
    return Spec.from_toml(f"""
fmu = "{fmu}"
stop_time = {S1.stop_time!r}
step = 78e-6
[start]
"wheel[1].flat[1].depth" = 0.0
"wheel[2].flat[1].position" = {S1.start["wheel[2].flat[1].position"]!r}
[grid]
speed = {speeds!r}
"wheel[2].flat[1].depth" = {depths!r}
"wheel[2].flat[1].length" = {lengths!r}
[outputs]
peak = {OUTPUTS!r}
min = ["wheel[2].contactForce"]
""".replace("'", '"'))


def timed_sweep(spec: Spec, workers: int) -> tuple:
    """Wall time of the cases (cluster start-up excluded) and the summary."""
    from distributed import Client, LocalCluster

    out = Path(tempfile.mkdtemp(prefix="railvti-bench-"))
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        client.wait_for_workers(workers)
        began = time.perf_counter()
        summary = run_sweep(spec, out, scheduler=cluster.scheduler_address, progress=False,
                            log=lambda *_: None)
        wall = time.perf_counter() - began
    shutil.rmtree(out, ignore_errors=True)
    if summary.failed:
        raise RuntimeError(f"{summary.failed} cases failed")
    return wall, summary


def bare_fmpy(spec: Spec) -> float:
    """The same cases one after another with fmpy.simulate_fmu, in this process."""
    stop, step = spec.stop_time, spec.step
    cases = spec.cases("bench", stop, step)
    began = time.perf_counter()
    for case in cases:
        fmpy.simulate_fmu(str(spec.fmu), start_values=case.start, stop_time=stop,
                          output_interval=step, output=OUTPUTS)
    return time.perf_counter() - began


def main(args) -> int:
    fmu = Path(args.fmu).resolve()
    spec = spec_64(fmu)
    n = len(spec.cases("x", 1.0, 1.0))
    best = {}
    for _ in range(args.repeat):
        for workers in (1, 2):
            wall, _ = timed_sweep(spec, workers)
            best[workers] = min(best.get(workers, float("inf")), wall)
        bare = bare_fmpy(spec)
        best["bare"] = min(best.get("bare", float("inf")), bare)
    per_case_bare = best["bare"] / n
    overhead = best[1] / n / per_case_bare - 1.0
    rows = [
        ("64 S1-like cases, 1 worker", f"{best[1]:.2f} s", f"{1e3 * best[1] / n:.1f} ms/case"),
        ("64 S1-like cases, 2 workers", f"{best[2]:.2f} s", f"speed-up {best[1] / best[2]:.2f}x"),
        ("the same 64 cases, bare fmpy.simulate_fmu one by one", f"{best['bare']:.2f} s",
         f"{1e3 * per_case_bare:.1f} ms/case"),
        ("sweep overhead per case against bare fmpy (1 worker)", f"{100 * overhead:+.1f} %", ""),
    ]
    if not args.skip_1000:
        big = spec_1000(fmu)
        workers = os.cpu_count() or 1
        wall, summary = timed_sweep(big, workers)
        rows.append((f"1000 cases (speed x flat depth x flat length), {workers} workers",
                     f"{wall:.1f} s", f"{1e3 * wall / summary.cases:.1f} ms/case"))
    print(f"\nbest of {args.repeat} (the 1000-case sweep: once); S1-like: {S1.stop_time:.3f} s "
          "simulated at 78 µs, 3924 steps, 3 outputs read per step\n")
    print("| sweep | wall time | |\n|---|---:|---:|")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    return 0
