"""`railvti sweep`: Dask sweeps against fmpy, a real distributed scheduler, resuming after a kill,
failing cases.

Reference numbers come from fmpy's own `simulate_fmu`, run case by case in this process; the
sweep runs in other processes (Dask workers), so equality means the whole chain (spec, grid,
wheel load -> car body mass, start values, stepping, peak detection) is exact.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import fmpy
import numpy as np
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq
import pytest

from railvti.model import car_body_mass_for_wheel_load
from railvti.spec import Spec

BIN = Path(sys.executable).parent
STOP = 0.12  # s: S1's rear flat first strikes at t ~ 0.094 s
STEP = 78e-6
PEAK = ["wheel[2].contactForce", "monitor.padForce"]
MINIMUM = ["wheel[2].contactForce"]


def run_cli(*args, timeout=300, **kwargs):
    return subprocess.run([sys.executable, "-m", "railvti", *map(str, args)], text=True,
                          capture_output=True, timeout=timeout, **kwargs)


def write_spec(path: Path, fmu: Path, grid: str, stop=STOP, step=STEP, start="") -> Path:
    path.write_text(f"""
fmu = "{fmu}"
stop_time = {stop!r}
step = {step!r}

[start]
{start}

[grid]
{grid}

[outputs]
peak = {json.dumps(PEAK)}
min = {json.dumps(MINIMUM)}
""")
    return path


def fmpy_reference(fmu_path, start, stop=STOP, step=STEP):
    """The same case with fmpy's simulate_fmu, summarized like a sweep row."""
    result = fmpy.simulate_fmu(str(fmu_path), start_values=start, stop_time=stop,
                               output_interval=step, output=PEAK + MINIMUM)
    row = {}
    for name in PEAK:
        i = int(np.argmax(result[name]))
        row[f"peak:{name}"] = float(result[name][i])
        row[f"time_of_peak:{name}"] = float(result["time"][i])
    for name in MINIMUM:
        i = int(np.argmin(result[name]))
        row[f"min:{name}"] = float(result[name][i])
        row[f"time_of_min:{name}"] = float(result["time"][i])
    return row


def rows(table):
    return table.to_pylist()


GRID = """
speed = [19.444444444444446, 25.0]
wheelLoad = [82e3, 102514.5]
"wheel[2].flat[1].depth" = [4e-4, -1e-3]
"""


@pytest.fixture(scope="module")
def two_worker_sweep(fmu_path, tmp_path_factory):
    folder = tmp_path_factory.mktemp("sweep2")
    spec = write_spec(folder / "spec.toml", fmu_path, GRID)
    done = run_cli("sweep", spec, "--out", folder / "out", "--workers", 2, "--no-progress")
    assert done.returncode == 0, done.stderr
    return folder / "out", done


def test_two_workers_equal_fmpy_case_by_case(two_worker_sweep, fmu_path):
    out, done = two_worker_sweep
    assert "Dask: 2 workers" in done.stdout
    table = rows(pq.read_table(out / "results.parquet"))
    assert [r["case"] for r in table] == list(range(8))
    checked = 0
    for row in table:
        if row["wheel[2].flat[1].depth"] < 0:
            continue
        mass = car_body_mass_for_wheel_load(row["wheelLoad"])
        assert row["vehicle.carBodyMass"] == mass
        start = {"speed": row["speed"], "vehicle.carBodyMass": mass,
                 "wheel[2].flat[1].depth": row["wheel[2].flat[1].depth"]}
        reference = fmpy_reference(fmu_path, start)
        assert row["status"] == "ok" and row["error"] is None
        for column, value in reference.items():
            assert row[column] == value, (column, row[column], value)  # bit for bit
        checked += 1
    assert checked == 4
    # The grid matters: a heavier wheel, a faster train give other peaks.
    peaks = {(r["speed"], r["wheelLoad"]): r["peak:wheel[2].contactForce"]
             for r in table if r["status"] == "ok"}
    assert len(set(peaks.values())) == 4
    # Table 1 at 70 km/h: the rear flat's first strike (MODEL.md S1 with K = N: ~181.7 kN).
    assert 175e3 < peaks[(19.444444444444446, 102514.5)] < 190e3


def test_invalid_parameter_is_recorded_and_others_finish(two_worker_sweep):
    out, done = two_worker_sweep
    table = rows(pq.read_table(out / "results.parquet"))
    bad = [r for r in table if r["wheel[2].flat[1].depth"] < 0]
    good = [r for r in table if r["wheel[2].flat[1].depth"] > 0]
    assert len(bad) == 4 and len(good) == 4
    for row in bad:
        assert row["status"] == "error"
        assert "wheel[2].flat[1].depth" in row["error"] and "negative" in row["error"]
        assert row["peak:wheel[2].contactForce"] is None
    assert all(r["status"] == "ok" for r in good)
    assert "4 failed" in done.stdout


def test_csv_equals_parquet(two_worker_sweep):
    out, _ = two_worker_sweep
    parquet = rows(pq.read_table(out / "results.parquet"))
    csv = rows(pa_csv.read_csv(out / "results.csv"))
    assert len(csv) == len(parquet) == 8
    for a, b in zip(parquet, csv):
        for column, value in a.items():
            if isinstance(value, float):
                assert b[column] == value, column  # round-trip exact
            elif value is not None and column != "error":
                assert b[column] == value, column


def test_bad_spec_is_refused_by_name(fmu_path, tmp_path):
    spec = write_spec(tmp_path / "spec.toml", fmu_path, '"vehicle.noSuchMass" = [1.0]')
    done = run_cli("sweep", spec, "--out", tmp_path / "out")
    assert done.returncode == 2
    assert "vehicle.noSuchMass" in done.stderr
    spec.write_text('[grid]\nspeed = [1.0]\n[outputs]\npeak = ["wheel[1].contactForce"]\n'
                    'min = ["speed"]\n')
    assert "speed" in Spec.from_file(spec).outputs


def test_unquoted_dotted_keys_are_fmu_names():
    spec = Spec.from_toml("""
[start]
solver.maxStep = 1e-5
[grid]
track.modeCount = [100, 150]
[outputs]
peak = ["wheel[1].contactForce"]
""")
    assert spec.start == {"solver.maxStep": 1e-5}
    cases = spec.cases("sha", 0.1, 1e-5)
    assert [c.start for c in cases] == [{"solver.maxStep": 1e-5, "track.modeCount": 100},
                                        {"solver.maxStep": 1e-5, "track.modeCount": 150}]
    assert cases[0].case_id != cases[1].case_id


# ---------------------------------------------------------------------------------------------
# A real distributed cluster: `dask scheduler` and two `dask worker` processes.


def _stop(processes):
    for process in processes:
        if process.poll() is None:
            try:
                os.killpg(process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
    deadline = time.monotonic() + 15
    for process in processes:
        try:
            process.wait(timeout=max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait(timeout=10)


def test_sweep_on_a_distributed_scheduler(fmu_path, tmp_path):
    from distributed import Client

    import railvti.fmu

    # The client's copy of the FMU lives in a folder no worker ever sees.
    client_dir = tmp_path / "client"
    client_dir.mkdir()
    fmu_copy = client_dir / "VehicleTrack.fmu"
    fmu_copy.write_bytes(fmu_path.read_bytes())
    scheduler_file = tmp_path / "scheduler.json"
    processes = []
    logs = []

    def start(args, cwd):
        cwd.mkdir()
        log = (cwd / "log.txt").open("w")
        logs.append(log)
        processes.append(subprocess.Popen(args, cwd=cwd, stdout=log, stderr=subprocess.STDOUT,
                                          start_new_session=True))

    try:
        start([BIN / "dask", "scheduler", "--host", "127.0.0.1", "--port", "0",
               "--no-dashboard", "--scheduler-file", scheduler_file], tmp_path / "scheduler")
        deadline = time.monotonic() + 60
        while not scheduler_file.exists():
            assert time.monotonic() < deadline, "dask scheduler did not start"
            assert processes[0].poll() is None, "dask scheduler exited"
            time.sleep(0.1)
        time.sleep(0.2)  # the file is written in one go, but give it a moment
        address = json.loads(scheduler_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for name in ("w1", "w2"):
            worker_dir = tmp_path / name
            start([BIN / "dask", "worker", address, "--name", name, "--nthreads", "1",
                   "--nworkers", "1", "--no-dashboard", "--local-directory", worker_dir / "dask"],
                  worker_dir)
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=90)

        spec = write_spec(client_dir / "spec.toml", fmu_copy,
                          "speed = [17.0, 19.444444444444446, 22.0]")
        done = run_cli("sweep", spec, "--out", client_dir / "out", "--scheduler", address,
                       "--no-progress", timeout=240)
        assert done.returncode == 0, done.stdout + done.stderr
        assert "Dask: 2 workers (tcp://127.0.0.1:" in done.stdout
        table = rows(pq.read_table(client_dir / "out" / "results.parquet"))
        assert [r["status"] for r in table] == ["ok"] * 3
        for row in table:
            reference = fmpy_reference(fmu_path, {"speed": row["speed"]})
            for column, value in reference.items():
                assert row[column] == value, column

        # The FMU travelled as bytes: each worker extracted it at most once, into its own
        # local directory.
        with Client(address, timeout="30s") as client:
            counts = client.run(railvti.fmu.extraction_count)
            folders = client.run(lambda: sorted(str(p) for p in Path.cwd().rglob("model.fmu")))
        assert len(counts) == 2 and all(c <= 1 for c in counts.values())
        assert sum(counts.values()) >= 1
        for found in folders.values():
            assert all(str(tmp_path) in f and "client" not in f for f in found)
    finally:
        _stop(processes)
        for log in logs:
            log.close()
    assert all(p.poll() is not None for p in processes)


# ---------------------------------------------------------------------------------------------
# Resume after a kill.


def _records(path: Path):
    found = []
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                found.append(json.loads(line))
            except json.JSONDecodeError:
                pass
    return found


def test_resume_after_a_kill(fmu_path, tmp_path):
    # Ten cases of about 0.2 s each (10 000 steps) on one worker: slow enough to kill half-way.
    speeds = ", ".join(f"{19.0 + 0.1 * i!r}" for i in range(10))
    spec = write_spec(tmp_path / "spec.toml", fmu_path, f"speed = [{speeds}]", stop=0.1,
                      step=1e-5)
    out = tmp_path / "out"
    records = out / "cases.jsonl"
    process = subprocess.Popen(
        [sys.executable, "-m", "railvti", "sweep", spec, "--out", out, "--workers", "1",
         "--no-progress"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while len(_records(records)) < 3:
            assert process.poll() is None, "the sweep ended before it could be killed"
            assert time.monotonic() < deadline, "no case finished in time"
            time.sleep(0.01)
    finally:
        os.killpg(process.pid, signal.SIGKILL)  # the client, the nanny and the worker
        process.wait(timeout=30)
    before = _records(records)
    assert 3 <= len(before) < 10, f"{len(before)} cases finished before the kill"
    assert not (out / "results.parquet").exists()

    done = run_cli("sweep", spec, "--out", out, "--workers", "1", "--no-progress")
    assert done.returncode == 0, done.stderr
    assert f"({len(before)} already finished" in done.stdout
    after = _records(records)
    ids = [r["case_id"] for r in after]
    assert len(ids) == len(set(ids)) == 10, "a finished case was run again"
    assert after[: len(before)] == before
    table = rows(pq.read_table(out / "results.parquet"))
    assert [r["status"] for r in table] == ["ok"] * 10
    by_id = {r["case_id"]: r for r in after}
    for row in table:
        peak = "peak:wheel[2].contactForce"
        assert row[peak] == by_id[row["case_id"]][peak]
    # A case finished before the kill is the same as a fresh one-by-one fmpy run.
    first = next(r for r in table if r["case_id"] == before[0]["case_id"])
    reference = fmpy_reference(fmu_path, {"speed": first["speed"]}, stop=0.1, step=1e-5)
    assert first["peak:wheel[2].contactForce"] == reference["peak:wheel[2].contactForce"]
