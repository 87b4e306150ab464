"""One run of a co-simulation FMU through fmpy, exactly as `fmpy.simulate_fmu` steps it.

The communication points are those of fmpy's `simulate_fmu` (t_n = n·step, the last step cut
at the stop time, outputs sampled at t = 0 and after every step), so a case run here and the
same case run with `simulate_fmu(..., output_interval=step)` give the same numbers bit for
bit. Only the requested outputs are read, through buffers allocated once per run.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import os
import tempfile
import threading
from ctypes import byref
from dataclasses import dataclass
from pathlib import Path

import fmpy
import numpy as np
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Discard,
    fmi2LastSuccessfulTime,
    fmi2Real,
    fmi2Terminated,
    fmi2ValueReference,
)
from fmpy.logging import addLoggerProxy


class CaseError(Exception):
    """A run that could not be completed; the message says why (with the FMU's log)."""


class _LogCapture:
    """The FMU's log messages, by instance name.

    fmpy's native logger proxy formats the variadic logger call and forwards the text to the
    last registered Python callable, so there is one capture per process.
    """

    def __init__(self):
        self._lock = threading.Lock()
        self._messages: dict[str, list[str]] = {}
        # Attributes, so that the ctypes callbacks outlive every call the FMU makes.
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, instance_name, status, category, message):
        name = instance_name.decode("utf-8", "replace") if instance_name else ""
        text = message.decode("utf-8", "replace") if message else ""
        if status >= 2:  # fmi2Discard, fmi2Error, fmi2Fatal: the reasons a run stops
            with self._lock:
                self._messages.setdefault(name, []).append(text)

    def take(self, instance_name: str) -> list[str]:
        with self._lock:
            return self._messages.pop(instance_name, [])


_LOG: _LogCapture | None = None
_instance_numbers = itertools.count(1)
_CAPTURE = {"on": False}


def capture_fmu_log(on: bool = True):
    """Put the FMU's error messages into CaseError messages (default: off).

    fmpy's native logger proxy forwards to one Python callable per process (the last one
    registered), so this is for processes that railvti owns: its command line, its Dask tasks
    and its report workers switch it on. A host that captures FMU logs itself leaves it off;
    errors then carry fmpy's status text and the FMU logs through fmpy's default logger."""
    _CAPTURE["on"] = on


def _log_capture() -> _LogCapture | None:
    global _LOG
    if not _CAPTURE["on"]:
        return None
    if _LOG is None:
        _LOG = _LogCapture()
    return _LOG


@dataclass
class Run:
    """Time histories of one run: `values[i, j]` is output `names[j]` at `times[i]`."""

    names: list
    times: np.ndarray
    values: np.ndarray

    def column(self, name: str) -> np.ndarray:
        return self.values[:, self.names.index(name)]


class LoadedFmu:
    """An extracted FMU and its model description, reused for every run in this process."""

    def __init__(self, unzip_dir: str | Path):
        self.unzip_dir = str(unzip_dir)
        self.model_description = fmpy.read_model_description(self.unzip_dir)
        md = self.model_description
        if md.coSimulation is None:
            raise CaseError(f"{self.unzip_dir}: not a co-simulation FMU")
        self.variables = {v.name: v for v in md.modelVariables}
        self.outputs = [v.name for v in md.modelVariables if v.causality == "output"]
        self.settable = [
            v.name for v in md.modelVariables if v.causality in ("parameter", "input")
        ]
        experiment = md.defaultExperiment
        self.default_stop_time = None
        self.default_step = None
        if experiment is not None:
            if experiment.stopTime is not None:
                self.default_stop_time = float(experiment.stopTime)
            if experiment.stepSize is not None:
                self.default_step = float(experiment.stepSize)

    @classmethod
    def from_path(cls, fmu_path: str | Path, unzip_dir: str | Path | None = None):
        unzip_dir = unzip_dir or tempfile.mkdtemp(prefix="railvti-fmu-")
        return cls(fmpy.extract(str(fmu_path), str(unzip_dir)))

    def check_names(self, start_names, output_names):
        """Raises ValueError naming every unknown or unsettable start value and every unknown
        output."""
        problems = []
        for name in start_names:
            variable = self.variables.get(name)
            if variable is None:
                problems.append(f"no variable {name!r}")
            elif name not in self.settable:
                problems.append(f"{name!r} is a {variable.causality}, not a parameter or input")
        for name in output_names:
            variable = self.variables.get(name)
            if variable is None:
                problems.append(f"no output {name!r}")
            elif variable.type not in ("Real", "Integer", "Boolean"):
                problems.append(f"{name!r} is not numeric")
        if problems:
            raise ValueError("; ".join(problems))

    def _set(self, slave, name, value):
        variable = self.variables[name]
        vr = [variable.valueReference]
        if variable.type == "Real":
            slave.setReal(vr, [float(value)])
        elif variable.type in ("Integer", "Enumeration"):
            if isinstance(value, float) and not value.is_integer():
                raise CaseError(f"{name} is an Integer, got {value!r}")
            slave.setInteger(vr, [int(value)])
        elif variable.type == "Boolean":
            slave.setBoolean(vr, [bool(value)])
        else:
            slave.setString(vr, [str(value)])

    def run(self, start: dict, stop_time: float, step: float, outputs: list) -> Run:
        """Runs from t = 0 to `stop_time` with communication step `step`, sampling `outputs`
        (Real) at t = 0 and after every step. Raises CaseError with the FMU's messages."""
        if not (step > 0 and math.isfinite(step)):
            raise CaseError(f"communication step must be > 0, got {step!r}")
        if not (stop_time > 0 and math.isfinite(stop_time)):
            raise CaseError(f"stop time must be > 0, got {stop_time!r}")
        md = self.model_description
        log = _log_capture()
        name = f"railvti-{os.getpid()}-{next(_instance_numbers)}"
        slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzip_dir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        vrs = [self.variables[o].valueReference for o in outputs]
        vr_array = (fmi2ValueReference * len(vrs))(*vrs)
        buffer = (fmi2Real * len(vrs))()
        rows = []
        times = []
        stage = "fmi2Instantiate"
        instantiated = False
        try:
            slave.instantiate(callbacks=log.callbacks if log else None)
            instantiated = True
            stage = "fmi2SetupExperiment"
            slave.setupExperiment(startTime=0.0, stopTime=stop_time)
            for key, value in start.items():
                stage = f"setting {key} = {value!r}"
                self._set(slave, key, value)
            stage = "fmi2EnterInitializationMode"
            slave.enterInitializationMode()
            stage = "fmi2ExitInitializationMode"
            slave.exitInitializationMode()
            get_real = slave.fmi2GetReal
            component = slave.component
            count = len(vrs)

            def sample(t):
                get_real(component, vr_array, count, buffer)
                times.append(t)
                rows.append(tuple(buffer))

            # fmpy's simulate_fmu loop for co-simulation (simulation.py, simulateCS).
            time = 0.0
            n_steps = 0
            sample(time)
            while not (time > stop_time or math.isclose(time, stop_time)):
                next_point = (n_steps + 1) * step
                if next_point > stop_time and not math.isclose(next_point, stop_time):
                    next_point = stop_time
                stage = f"fmi2DoStep at t = {time:.9g} s"
                try:
                    slave.doStep(currentCommunicationPoint=time,
                                 communicationStepSize=next_point - time)
                except FMICallException as error:
                    # FMI 2.0 §4.2.3: fmi2Discard + fmi2Terminated ends the run where the FMU
                    # could go (the end of its domain); fmpy's simulate_fmu does the same.
                    if error.status != fmi2Discard or not slave.getBooleanStatus(fmi2Terminated):
                        raise
                    sample(slave.getRealStatus(fmi2LastSuccessfulTime))
                    break
                time = next_point
                n_steps += 1
                sample(time)
            stage = "fmi2Terminate"
            slave.terminate()
        except Exception as error:  # noqa: BLE001 - every failure of a case is its result
            messages = log.take(name) if log else []
            if messages:  # the FMU's own words say more than fmpy's status text
                raise CaseError(f"{stage} failed: {' | '.join(messages)}") from None
            raise CaseError(f"{stage}: {error}") from None
        finally:
            if instantiated:
                slave.freeInstance()
            else:
                slave.freeLibrary()
            if log:
                log.take(name)
        return Run(list(outputs), np.asarray(times), np.asarray(rows, dtype=float).reshape(
            len(times), len(vrs)))


# ---------------------------------------------------------------------------------------------
# FMUs that travel as bytes (to Dask workers without a shared file system).

_BY_DIGEST: dict[str, LoadedFmu] = {}
_BY_DIGEST_LOCK = threading.Lock()
EXTRACTIONS = {"count": 0}


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def loaded_from_bytes(data: bytes, sha256: str, folder: str | None = None) -> LoadedFmu:
    """The FMU with content hash `sha256`, extracted once per process under `folder`."""
    with _BY_DIGEST_LOCK:
        loaded = _BY_DIGEST.get(sha256)
        if loaded is None:
            name = f"railvti-fmu-{sha256[:16]}-{os.getpid()}"
            root = Path(folder or tempfile.gettempdir()) / name
            root.mkdir(parents=True, exist_ok=True)
            archive = root / "model.fmu"
            archive.write_bytes(data)
            loaded = LoadedFmu(fmpy.extract(str(archive), str(root / "unzipped")))
            _BY_DIGEST[sha256] = loaded
            EXTRACTIONS["count"] += 1
        return loaded


def extraction_count() -> int:
    """How many FMUs this process has received and extracted (for checks on Dask workers)."""
    return EXTRACTIONS["count"]
