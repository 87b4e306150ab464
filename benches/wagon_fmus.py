"""WagonTrack.fmu against VehicleTrack.fmu: processor time per simulated second (of the one
thread that steps the FMU, so that other load on a shared machine counts less) and resident
memory, each FMU run in a process of its own, alternating rounds, best of each (a benchmark, not
a test).

    python benches/wagon_fmus.py [FMU_DIR] [--rounds 5] [--duration 0.5] [--fmu PATH ...]

Both run their defaults (RK4 at 78 us on a travelling window: VehicleTrack N = K = 100,
WagonTrack N = K = 150, the fewest a wagon needs being 121), and VehicleTrack also on
WagonTrack's N = K = 150, stepped by fmpy's FMU2Slave at 78 us, wheel[1].contactForce read
after every step. `--fmu PATH` adds an FMU with its defaults, e.g. a consist FMU written by
`fmu-build package --consist examples/consists/ten_wagons.toml`, in the same rounds.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CASES = {
    "VehicleTrack (N = K = 100)": ("VehicleTrack", {}),
    "VehicleTrack (N = K = 150)": ("VehicleTrack", {"track.sleeperCount": 150,
                                                    "track.modeCount": 150}),
    "WagonTrack (N = K = 150)": ("WagonTrack", {}),
}


def run_one(fmu_path: str, start: dict, duration: float) -> dict:
    """Runs in the child: instantiate, initialize, step; returns seconds and max RSS."""
    import fmpy
    from fmpy.fmi2 import FMU2Slave

    md = fmpy.read_model_description(fmu_path)
    unzip = fmpy.extract(fmu_path, tempfile.mkdtemp())
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [vrs["wheel[1].contactForce"]]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    for name, value in start.items():
        slave.setInteger([vrs[name]], [value])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    step = 78e-6
    steps = int(round(duration / step))
    begin = time.process_time()
    for n in range(steps):
        slave.doStep(n * step, step)
        slave.getReal(outputs)
    seconds = time.process_time() - begin
    slave.terminate()
    slave.freeInstance()
    rss_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return {"ms_per_simulated_s": 1e3 * seconds / (steps * step), "max_rss_mib": rss_kib / 1024}


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("fmu_dir", nargs="?", default=str(Path(__file__).resolve().parents[1]
                                                          / "target" / "fmu"))
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--duration", type=float, default=0.5)
    parser.add_argument("--fmu", action="append", default=[],
                        help="another FMU to run with its defaults (repeatable)")
    parser.add_argument("--child", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.child:
        fmu, start = json.loads(args.child)
        print(json.dumps(run_one(fmu, start, args.duration)))
        return
    cases = {label: (str(Path(args.fmu_dir) / f"{name}.fmu"), start)
             for label, (name, start) in CASES.items()}
    for path in args.fmu:
        cases[f"{Path(path).stem} (its defaults)"] = (str(Path(path).resolve()), {})
    best: dict[str, dict] = {}
    for _ in range(args.rounds):
        for label, (fmu, start) in cases.items():
            out = subprocess.run(
                [sys.executable, __file__, "--duration", str(args.duration),
                 "--child", json.dumps([fmu, start])],
                check=True, capture_output=True, text=True,
            ).stdout
            result = json.loads(out.strip().splitlines()[-1])
            ms = result["ms_per_simulated_s"]
            if label not in best or ms < best[label]["ms_per_simulated_s"]:
                best[label] = result
    reference = best["VehicleTrack (N = K = 100)"]["ms_per_simulated_s"]
    print("| FMU | CPU ms per simulated second (best) | against VehicleTrack's defaults | "
          "max resident memory (MiB) |")
    print("|---|---|---|---|")
    for label, result in best.items():
        ms = result["ms_per_simulated_s"]
        print(f"| {label} | {ms:.1f} | {ms / reference:.2f}x | {result['max_rss_mib']:.0f} |")


if __name__ == "__main__":
    main()
