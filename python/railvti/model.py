"""What the studies need to know about the model: MODEL.md's scenarios as FMU start values,
the car body mass for a wheel load, and the display units of the FMU's variables."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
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


def flat_position_over_sleeper(sleeper, length, initial_position=INITIAL_POSITION,
                               wheel_offset=WHEELBASE):
    """Rolled distance s_0 at which a flat of `length` on a wheel `wheel_offset` behind the
    front wheel has its centre above `sleeper` (MODEL.md S1: s_0 = (13.2 − (x_0 − 1.25) − L/2)
    mod 2πR)."""
    start = initial_position - wheel_offset
    return (sleeper * SLEEPER_SPACING - start - length / 2.0) % (2.0 * math.pi * WHEEL_RADIUS)


@dataclass(frozen=True)
class Scenario:
    """A MODEL.md scenario: start values of VehicleTrack.fmu and the simulated time."""

    name: str
    description: str
    start: dict = field(default_factory=dict)
    stop_time: float = 0.25

    @property
    def wheel_load(self):
        return static_wheel_load(self.start.get("vehicle.carBodyMass", CAR_BODY_MASS))


def _rear_flat_scenario(name, load):
    speed = 70.0 / 3.6
    length = 0.052
    start = {
        "speed": speed,
        "wheel[1].flat[1].depth": 0.0,
        "wheel[2].flat[1].depth": 0.4e-3,
        "wheel[2].flat[1].length": length,
        "wheel[2].flat[1].position": flat_position_over_sleeper(22, length),
    }
    if load is not None:
        start["vehicle.carBodyMass"] = car_body_mass_for_wheel_load(load)
    # Until the rear wheel is 1.5 m past sleeper 22.
    stop = (22 * SLEEPER_SPACING + 1.5 - (INITIAL_POSITION - WHEELBASE)) / speed
    what = "Table 1" if load is None else f"W = {load / 1e3:g} kN"
    return Scenario(name, f"{what}, 70 km/h, rear flat 0.4 mm x 52 mm over sleeper 22", start, stop)


SCENARIOS = {
    "S1": _rear_flat_scenario("S1", None),
    "S2": _rear_flat_scenario("S2", 82e3),
    "S3": _rear_flat_scenario("S3", 63e3),
    "S4": Scenario(
        "S4",
        "Table 1, 27 km/h, front flat 1 mm x 52.8 mm at s_0 = 0.5 m",
        {
            "speed": 27.0 / 3.6,
            "wheel[1].flat[1].depth": 1e-3,
            "wheel[1].flat[1].length": 0.0528,
            "wheel[1].flat[1].position": 0.5,
            "wheel[2].flat[1].depth": 0.0,
        },
        0.25,
    ),
}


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
