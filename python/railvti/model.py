"""What the studies need to know about the model: MODEL.md's scenarios as FMU start values
(scenarios.json, generated from the library), the car body mass for a wheel load, and the
display units of the FMU's variables."""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

GRAVITY = 9.81  # m/s², MODEL.md "Conventions"

# Table 1 values the scenarios are built from (the FMU's own defaults are the same).
WHEEL_MASS = 500.0  # kg, M_w
BOGIE_MASS = 500.0  # kg, M_t
CAR_BODY_MASS = 19400.0  # kg, M_c
WHEEL_RADIUS = 0.42  # m, R
WHEELBASE = 1.25  # m, l_f + l_r
SLEEPER_SPACING = 0.6  # m, l_s
INITIAL_POSITION = 10.0  # m, x_0 of the front wheel
PAPER_STEP = 78e-6  # s, the paper's integration step and the FMU's default

# The pseudo-variable of a sweep grid that sets vehicle.carBodyMass from a static wheel load.
WHEEL_LOAD = "wheelLoad"


def static_wheel_load(car_body_mass=CAR_BODY_MASS, bogie_mass=BOGIE_MASS, wheel_mass=WHEEL_MASS):
    """MODEL.md: W = ((M_c + M_t)/2 + M_w) g with l_f = l_r (102.5145 kN for Table 1)."""
    return ((car_body_mass + bogie_mass) / 2.0 + wheel_mass) * GRAVITY


def car_body_mass_for_wheel_load(load, wheel_mass=WHEEL_MASS, bogie_mass=BOGIE_MASS):
    """MODEL.md, Table 1 note: M_c = 2(W/g − M_w) − M_t (82 kN → 15217.6 kg)."""
    return 2.0 * (load / GRAVITY - wheel_mass) - bogie_mass


@dataclass(frozen=True)
class Scenario:
    """A MODEL.md scenario: start values of VehicleTrack.fmu and the simulated time.

    The scenarios are the library's (`railvti::model::Scenario`), exported by
    `cargo run --release -p fmu-build -- scenarios` to this package's scenarios.json."""

    name: str
    start_values: tuple  # ((FMU variable name, value), ...)
    stop_time: float

    @property
    def start(self) -> dict:
        """The start values, a new dict on every call (a caller may change its copy)."""
        return dict(self.start_values)

    @property
    def car_body_mass(self) -> float:
        return self.start.get("vehicle.carBodyMass", CAR_BODY_MASS)

    @property
    def wheel_load(self) -> float:
        return static_wheel_load(self.car_body_mass)

    @property
    def description(self) -> str:
        """E.g. "W = 82 kN, 70 km/h, rear flat 0.4 mm x 52 mm at s_0 = 1.785 m"."""
        load = ("Table 1" if self.car_body_mass == CAR_BODY_MASS
                else f"W = {round(self.wheel_load / 1e3, 1):g} kN")
        parts = [load, f"{round(self.start['speed'] * 3.6, 3):g} km/h"]
        for wheel, which in ((1, "front"), (2, "rear")):
            for slot in (1, 2, 3):
                flat = f"wheel[{wheel}].flat[{slot}]."
                depth = self.start.get(flat + "depth", 0.0)
                if depth > 0.0:
                    parts.append(f"{which} flat {depth * 1e3:g} mm x "
                                 f"{self.start[flat + 'length'] * 1e3:g} mm at s_0 = "
                                 f"{self.start[flat + 'position']:.4g} m")
        return ", ".join(parts)


def _load_scenarios() -> dict:
    text = resources.files(__package__).joinpath("scenarios.json").read_text(encoding="utf-8")
    return {s["name"]: Scenario(s["name"], tuple(s["start"].items()), s["stop_time"])
            for s in json.loads(text)["scenarios"]}


SCENARIOS = _load_scenarios()


def scenario(name: str) -> Scenario:
    try:
        return SCENARIOS[name.upper()]
    except KeyError:
        raise ValueError(f"unknown scenario {name!r} (known: {', '.join(SCENARIOS)})") from None


def default_fmu() -> Path:
    """target/fmu/VehicleTrack.fmu of the current directory (where `fmu-build package` puts it)."""
    return Path("target") / "fmu" / "VehicleTrack.fmu"


@dataclass(frozen=True)
class Unit:
    """A unit and the display unit it is shown in: display = factor * value + offset."""

    unit: str
    display: str
    factor: float = 1.0
    offset: float = 0.0

    def to_display(self, values):
        return values * self.factor + self.offset


SECOND = Unit("s", "s")
NO_UNIT = Unit("", "")


def display_units(model_description) -> dict:
    """Variable name -> Unit (its display unit where the model description gives one)."""
    definitions = {}
    for unit in model_description.unitDefinitions:
        definitions[unit.name] = {d.name: d for d in unit.displayUnits}
    units = {}
    for variable in model_description.modelVariables:
        name = variable.unit or ""
        display = variable.displayUnit
        if display is None and definitions.get(name):
            display = next(iter(definitions[name]))
        if display and display in definitions.get(name, {}):
            d = definitions[name][display]
            units[variable.name] = Unit(name, display, d.factor, d.offset)
        else:
            units[variable.name] = Unit(name, name)
    units.setdefault("time", SECOND)
    units.setdefault(WHEEL_LOAD, Unit("N", "kN", 1e-3))
    return units


def column_unit(column: str, units: dict) -> Unit:
    """The unit of a result column: `peak:NAME`, `min:NAME` take NAME's, `time_of_*` seconds."""
    if column.startswith("time_of_"):
        return SECOND
    variable = column.split(":", 1)[1] if ":" in column else column
    return units.get(variable, NO_UNIT)
