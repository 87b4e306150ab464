"""Parameter sweeps on Dask distributed.

The client reads the FMU once and scatters its bytes to every worker (`broadcast=True`), so
workers need no file system in common with the client: each worker extracts the FMU once into
its own local directory and keeps it loaded for all its cases. Each case is one Dask task that
never raises: a case that fails returns its error message, which goes into the table.

Every finished case is appended at once to `DIR/cases.jsonl` (one JSON object a line), so a
sweep that is killed loses only the cases that were running; a re-run reads that file, skips
the cases already finished (same FMU bytes, stop time, step and start values) and runs the rest,
the failed ones included. At the end `DIR/results.parquet` and `DIR/results.csv` hold one row
per case of the spec, in grid order.
"""

from __future__ import annotations

import json
import logging
import math
import os
import sys
import tempfile
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq

from .fmu import CaseError, LoadedFmu, Run, capture_fmu_log, digest, loaded_from_bytes
from .spec import Spec, SpecError

RECORDS = "cases.jsonl"
RESULTS_PARQUET = "results.parquet"
RESULTS_CSV = "results.csv"


def summarize(run: Run, peak: list, minimum: list, rms: list = ()) -> dict:
    """peak:NAME / time_of_peak:NAME and min:NAME / time_of_min:NAME of a run (the first
    sample where the extreme is reached), and rms:NAME, the root mean square of NAME's
    departure from its value at t = 0 over every sample."""
    results = {}
    for name in peak:
        column = run.column(name)
        i = int(np.argmax(column))
        results[f"peak:{name}"] = float(column[i])
        results[f"time_of_peak:{name}"] = float(run.times[i])
    for name in minimum:
        column = run.column(name)
        i = int(np.argmin(column))
        results[f"min:{name}"] = float(column[i])
        results[f"time_of_min:{name}"] = float(run.times[i])
    for name in rms:
        column = run.column(name)
        results[f"rms:{name}"] = float(np.sqrt(np.mean((column - column[0]) ** 2)))
    return results


def _worker_folder() -> str | None:
    try:
        from distributed import get_worker

        return get_worker().local_directory
    except (ImportError, ValueError):
        return None


def run_history(fmu_bytes: bytes, sha256: str, start: dict, stop_time: float, step: float,
                outputs: list) -> Run:
    """One case's time histories: the FMU travels as bytes and is extracted once per process
    (in a Dask worker's local directory). Raises CaseError. The sweep's tasks and the
    report's runs both go through here."""
    fmu = loaded_from_bytes(fmu_bytes, sha256, _worker_folder())
    return fmu.run(start, stop_time, step, outputs)


def run_case(fmu_bytes: bytes, sha256: str, start: dict, stop_time: float, step: float,
             peak: list, minimum: list, rms: list = ()) -> dict:
    """The Dask task of one case. Never raises: a failure is returned as the case's error."""
    began = time.perf_counter()
    capture_fmu_log(True)  # a Dask worker process runs railvti's tasks only
    try:
        run = run_history(fmu_bytes, sha256, start, stop_time, step,
                          list(dict.fromkeys([*peak, *minimum, *rms])))
        record = {"status": "ok", "error": None, **summarize(run, peak, minimum, rms)}
    except CaseError as error:
        record = {"status": "error", "error": str(error)}
    except Exception as error:  # noqa: BLE001 - a case's failure is its result
        record = {"status": "error", "error": f"{type(error).__name__}: {error}"}
    record["elapsed_s"] = time.perf_counter() - began
    return record


class RecordFile:
    """DIR/cases.jsonl: one line per finished case, flushed as soon as it is known."""

    def __init__(self, path: Path):
        self.path = path

    def read(self) -> dict:
        """case_id -> its latest record; a successful record is never replaced by a failed one.
        A line cut short by a kill is ignored."""
        records = {}
        if not self.path.exists():
            return records
        with self.path.open() as lines:
            for line in lines:
                try:
                    record = json.loads(line)
                    case_id = record["case_id"]
                except (json.JSONDecodeError, KeyError, TypeError):
                    continue
                if records.get(case_id, {}).get("status") == "ok" and record.get("status") != "ok":
                    continue
                records[case_id] = record
        return records

    def __enter__(self):
        # A kill may have cut the last line short: start on a fresh line.
        needs_newline = False
        if self.path.exists() and self.path.stat().st_size > 0:
            with self.path.open("rb") as existing:
                existing.seek(-1, os.SEEK_END)
                needs_newline = existing.read(1) != b"\n"
        self._file = self.path.open("a")
        if needs_newline:
            self._file.write("\n")
        return self

    def append(self, record: dict):
        self._file.write(json.dumps(record) + "\n")
        self._file.flush()

    def __exit__(self, *exc):
        self._file.close()


@dataclass
class SweepSummary:
    cases: int
    skipped: int
    ran: int
    failed: int
    wall_s: float
    parquet: Path
    csv: Path


def _table(spec: Spec, cases: list, records: dict) -> pa.Table:
    inputs = spec.input_columns()
    results = spec.result_columns
    columns = {"case": [c.index for c in cases]}
    for name in inputs:
        columns[name] = [c.grid.get(name, c.start.get(name)) for c in cases]
    columns["status"] = [records.get(c.case_id, {}).get("status", "missing") for c in cases]
    columns["error"] = [records.get(c.case_id, {}).get("error") for c in cases]
    for name in results:
        columns[name] = [records.get(c.case_id, {}).get(name) for c in cases]
    columns["elapsed_s"] = [records.get(c.case_id, {}).get("elapsed_s") for c in cases]
    columns["case_id"] = [c.case_id for c in cases]
    arrays = {}
    for name, values in columns.items():
        if name in results or name == "elapsed_s":
            arrays[name] = pa.array(values, type=pa.float64())
        elif name in ("status", "error", "case_id"):
            arrays[name] = pa.array(values, type=pa.string())
        else:
            kinds = {type(v) for v in values}
            if kinds <= {int, float}:
                arrays[name] = pa.array(
                    values, type=pa.int64() if kinds == {int} else pa.float64())
            else:
                arrays[name] = pa.array([str(v) for v in values], type=pa.string())
    return pa.table(arrays)


def _write_atomically(write, path: Path):
    partial = path.with_name(f".{path.name}.partial")
    write(partial)
    os.replace(partial, path)


def _start_client(scheduler: str | None, workers: int | None):
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    cluster = LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
        local_directory=tempfile.mkdtemp(prefix="railvti-dask-"),
    )
    return Client(cluster), cluster


def run_on_dask(task, fmu_bytes: bytes, sha256: str, calls: list, scheduler: str | None = None,
                workers: int | None = None, progress: bool = True, log=print,
                labels: list | None = None, unit: str = "case"):
    """Runs `task(fmu, sha256, *arguments)` for every tuple of `calls` on Dask (a running
    scheduler, or an embedded local cluster of `workers` processes) and yields
    `(index in calls, result)` as each finishes. The FMU's bytes are scattered once to every
    worker. A task that raised (or whose worker died) gives `{"status": "error", "error": ...}`;
    a result with a status other than "ok" counts as failed on the progress bar."""
    from distributed import as_completed
    from tqdm import tqdm

    labels = list(range(len(calls))) if labels is None else labels
    client, cluster = _start_client(scheduler, workers)
    try:
        log(f"Dask: {len(client.scheduler_info()['workers'])} workers "
            f"({scheduler or 'embedded local cluster'})")
        fmu_future = client.scatter(fmu_bytes, broadcast=True, hash=False)
        run_tag = uuid.uuid4().hex[:8]
        futures = {
            client.submit(task, fmu_future, sha256, *arguments, pure=False,
                          key=f"railvti-{unit}-{label}-{run_tag}"): index
            for index, (arguments, label) in enumerate(zip(calls, labels))
        }
        failed = 0
        with tqdm(total=len(calls), unit=unit, file=sys.stderr, disable=not progress,
                  smoothing=0.1) as bar:
            for future in as_completed(futures):
                index = futures.pop(future)
                try:
                    result = future.result()
                except Exception as error:  # noqa: BLE001 - e.g. the worker died
                    result = {"status": "error", "error": f"{type(error).__name__}: {error}"}
                future.release()
                if isinstance(result, dict) and result.get("status", "ok") != "ok":
                    failed += 1
                    bar.set_postfix(failed=failed)
                yield index, result
                bar.update(1)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def run_sweep(spec: Spec, out: str | Path, scheduler: str | None = None,
              workers: int | None = None, progress: bool = True,
              log=print) -> SweepSummary:
    """Runs every case of `spec` not yet finished in `out`, then writes the tables."""
    began = time.perf_counter()
    out = Path(out)
    if workers is not None and workers < 1:
        raise SpecError(f"--workers must be >= 1, got {workers}")
    if not spec.fmu.is_file():
        raise SpecError(f"{spec.fmu}: no such FMU (build it with "
                        "`cargo run --release -p fmu-build -- package`)")
    fmu_bytes = spec.fmu.read_bytes()
    sha256 = digest(fmu_bytes)
    with tempfile.TemporaryDirectory(prefix="railvti-spec-") as scratch:
        loaded = LoadedFmu.from_path(spec.fmu, scratch)
        stop_time = spec.stop_time or loaded.default_stop_time
        step = spec.step or loaded.default_step
        if stop_time is None or step is None:
            raise SpecError("give stop_time and step: the FMU has no default experiment")
        try:
            loaded.check_names(spec.start_names(), spec.outputs)
        except ValueError as error:
            raise SpecError(f"{spec.fmu}: {error}") from None
    cases = spec.cases(sha256, stop_time, step)
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.toml").write_text(spec.source)
    record_file = RecordFile(out / RECORDS)
    finished = {k for k, r in record_file.read().items() if r.get("status") == "ok"}
    todo = [c for c in cases if c.case_id not in finished]
    log(f"{len(cases)} cases ({len(cases) - len(todo)} already finished in {out}, "
        f"{len(todo)} to run), {stop_time:g} s at a step of {step:g} s")
    if todo:
        calls = [(case.start, stop_time, step, spec.peak, spec.minimum, spec.rms)
                 for case in todo]
        with record_file:
            for i, record in run_on_dask(run_case, fmu_bytes, sha256, calls, scheduler, workers,
                                         progress, log, labels=[c.index for c in todo]):
                case = todo[i]
                record.setdefault("elapsed_s", None)
                record.update(case_id=case.case_id, case=case.index, finished_at=time.time())
                record_file.append(record)
    records = record_file.read()
    table = _table(spec, cases, records)
    _write_atomically(lambda p: pq.write_table(table, p), out / RESULTS_PARQUET)
    _write_atomically(lambda p: pa_csv.write_csv(table, p), out / RESULTS_CSV)
    total_failed = sum(1 for c in cases if records.get(c.case_id, {}).get("status") != "ok")
    return SweepSummary(len(cases), len(cases) - len(todo), len(todo), total_failed,
                        time.perf_counter() - began, out / RESULTS_PARQUET, out / RESULTS_CSV)


def read_results(path: str | Path) -> pa.Table:
    """A sweep's table from its Parquet or CSV file (or the folder holding them)."""
    path = Path(path)
    if path.is_dir():
        path = path / RESULTS_PARQUET
    if path.suffix == ".parquet":
        return pq.read_table(path)
    return pa_csv.read_csv(path)


def is_number(value) -> bool:
    return isinstance(value, (int, float)) and not (isinstance(value, float) and math.isnan(value))
