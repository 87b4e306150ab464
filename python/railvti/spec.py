"""The sweep specification (TOML) and the cases it stands for.

    fmu = "target/fmu/VehicleTrack.fmu"    # optional; relative paths from the current directory
    stop_time = 0.306                      # s, optional (the FMU's default experiment)
    step = 78e-6                           # s, communication step, optional (idem)

    [start]                                # fixed start values, by FMU variable name
    "wheel[2].flat[1].length" = 0.052

    [grid]                                 # variable -> values; the cases are the cross product
    speed = [15.0, 20.0, 25.0]             # m/s
    wheelLoad = [63e3, 82e3]               # N: sets vehicle.carBodyMass (MODEL.md)
    "wheel[2].flat[1].depth" = [2e-4, 4e-4]

    [outputs]
    peak = ["wheel[2].contactForce"]       # columns peak:NAME and time_of_peak:NAME
    min = ["wheel[2].contactForce"]        # columns min:NAME and time_of_min:NAME
    rms = ["wheel[2].contactForce"]        # column rms:NAME, the RMS of NAME - NAME(t = 0)

Unquoted dotted keys (`solver.maxStep = 1e-5`) are TOML tables; they are joined back into the
FMU's dotted names. All values are SI, like the FMU's variables.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .model import BOGIE_MASS, WHEEL_LOAD, WHEEL_MASS, car_body_mass_for_wheel_load, default_fmu

CAR_BODY_MASS = "vehicle.carBodyMass"


class SpecError(ValueError):
    """A sweep specification that cannot be run; the message says what to fix."""


def _flatten(table: dict, prefix: str = "") -> dict:
    flat = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(_flatten(value, name + "."))
        else:
            flat[name] = value
    return flat


def _number(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise SpecError(f"{name}: expected a number, got {value!r}")
    return value


@dataclass
class Case:
    """One case: its index in the grid, its grid values and every start value it sets."""

    index: int
    grid: dict
    start: dict
    case_id: str = ""


@dataclass
class Spec:
    fmu: Path
    stop_time: float | None
    step: float | None
    start: dict = field(default_factory=dict)
    grid: dict = field(default_factory=dict)
    peak: list = field(default_factory=list)
    minimum: list = field(default_factory=list)
    source: str = ""
    # RMS of the departure from the value at t = 0 (the static equilibrium the runs start in):
    # the dynamic part of a contact force over irregular track.
    rms: list = field(default_factory=list)

    @classmethod
    def from_toml(cls, text: str, fmu_override: str | Path | None = None) -> Spec:
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as error:
            raise SpecError(f"not valid TOML: {error}") from None
        known = {"fmu", "stop_time", "step", "start", "grid", "outputs"}
        unknown = sorted(set(data) - known)
        if unknown:
            raise SpecError(f"unknown keys {unknown} (known: {sorted(known)})")
        fmu = fmu_override or data.get("fmu") or default_fmu()
        stop_time = data.get("stop_time")
        step = data.get("step")
        for name, value in (("stop_time", stop_time), ("step", step)):
            if value is not None:
                _number(name, value)
                if not (math.isfinite(value) and value > 0):
                    raise SpecError(f"{name} must be a positive number of seconds, got {value!r}")
        start = _flatten(data.get("start", {}))
        for name, value in start.items():
            if not isinstance(value, (int, float, bool, str)):
                raise SpecError(f"[start] {name}: expected a single value, got {value!r}")
        grid = _flatten(data.get("grid", {}))
        for name, values in grid.items():
            if not isinstance(values, list) or not values:
                raise SpecError(f"[grid] {name}: expected a non-empty list of values")
            if name == WHEEL_LOAD:
                for value in values:
                    _number(name, value)
                    if not value > 0:
                        raise SpecError(f"[grid] wheelLoad: loads must be > 0 N, got {value!r}")
        overlap = sorted(set(start) & set(grid))
        if overlap:
            raise SpecError(f"{overlap} both in [start] and in [grid]")
        if WHEEL_LOAD in grid and (CAR_BODY_MASS in grid or CAR_BODY_MASS in start):
            raise SpecError("wheelLoad sets vehicle.carBodyMass: give one of them, not both")
        if WHEEL_LOAD in start:
            raise SpecError("wheelLoad belongs in [grid] (or set vehicle.carBodyMass in [start])")
        outputs = data.get("outputs", {})
        bad = sorted(set(outputs) - {"peak", "min", "rms"})
        if bad:
            raise SpecError(f"[outputs]: unknown keys {bad} (known: peak, min, rms)")
        peak = list(outputs.get("peak", []))
        minimum = list(outputs.get("min", []))
        rms = list(outputs.get("rms", []))
        if not peak and not minimum and not rms:
            raise SpecError("[outputs]: give at least one output in peak, min or rms")
        for name in peak + minimum + rms:
            if not isinstance(name, str):
                raise SpecError(f"[outputs]: output names are strings, got {name!r}")
        return cls(Path(fmu), stop_time, step, start, grid, peak, minimum, text, rms)

    @classmethod
    def from_file(cls, path: str | Path, fmu_override=None) -> Spec:
        path = Path(path)
        try:
            text = path.read_text()
        except OSError as error:
            raise SpecError(f"{path}: {error.strerror}") from None
        try:
            return cls.from_toml(text, fmu_override)
        except SpecError as error:
            raise SpecError(f"{path}: {error}") from None

    @property
    def outputs(self) -> list:
        """Every output read during a run, each once."""
        return list(dict.fromkeys(self.peak + self.minimum + self.rms))

    @property
    def result_columns(self) -> list:
        columns = []
        for name in self.peak:
            columns += [f"peak:{name}", f"time_of_peak:{name}"]
        for name in self.minimum:
            columns += [f"min:{name}", f"time_of_min:{name}"]
        columns += [f"rms:{name}" for name in self.rms]
        return columns

    def start_names(self) -> list:
        names = list(self.start) + [n for n in self.grid if n != WHEEL_LOAD]
        if WHEEL_LOAD in self.grid:
            names.append(CAR_BODY_MASS)
        return names

    def input_columns(self) -> list:
        """The columns that say what a case is: grid values first, then the derived mass,
        then the fixed start values."""
        columns = list(self.grid)
        if WHEEL_LOAD in self.grid:
            columns.append(CAR_BODY_MASS)
        columns += [n for n in self.start if n not in columns]
        return columns

    def cases(self, fmu_sha256: str, stop_time: float, step: float) -> list:
        """The cross product of the grid, in grid order (the last variable varies fastest).

        Each case's id hashes the FMU's bytes, the stop time, the step and every start value, so
        a re-run skips a case only when it would compute exactly the same thing."""
        names = list(self.grid)
        combinations = itertools.product(*(self.grid[n] for n in names)) if names else [()]
        cases = []
        for index, values in enumerate(combinations):
            grid = dict(zip(names, values))
            start = dict(self.start)
            for name, value in grid.items():
                if name == WHEEL_LOAD:
                    wheel_mass = float(self.start.get("vehicle.wheelMass", WHEEL_MASS))
                    bogie_mass = float(self.start.get("vehicle.bogieMass", BOGIE_MASS))
                    start[CAR_BODY_MASS] = car_body_mass_for_wheel_load(
                        float(value), wheel_mass, bogie_mass)
                else:
                    start[name] = value
            identity = json.dumps(
                {"fmu": fmu_sha256, "stop_time": stop_time, "step": step,
                 "start": sorted(start.items())},
                sort_keys=True, default=repr)
            case_id = hashlib.sha256(identity.encode()).hexdigest()[:20]
            cases.append(Case(index, grid, start, case_id))
        return cases
