"""target/fmu/VehicleTrack-split.ssp (Vehicle.fmu + Track.fmu wired in SSP 1.0) through fmpy.

The archive is built by `cargo run --release -p fmu-build -- ssp`; this file builds nothing.

fmpy's `simulate_ssp` is a fixed-step Jacobi master whose connectors all start at 0 and are
never set before the first step. For this pair that means Track's wheel positions are 0 m and
Vehicle's contact forces 0 N in the first step: the stock runner runs the system, but with a
start-up jolt. The same archive runs cleanly with fmpy's SSP reader and FMU handling once the
connectors start from the FMUs' initial values, which is what a master owes coupled FMUs.
"""

from pathlib import Path

import numpy as np
import pytest
from fmpy.ssp import simulation as ssp_sim
from fmpy.ssp.ssd import System, read_ssd

REPO_ROOT = Path(__file__).resolve().parents[2]
SSP_PATH = REPO_ROOT / "target" / "fmu" / "VehicleTrack-split.ssp"

SPEED = 70 / 3.6  # the FMUs' default scenario (S1): rear flat, 70 km/h
STATIC_LOAD = 102514.5  # N, MODEL.md Table 1
STEP = 78e-6


@pytest.fixture(scope="module")
def ssp_path() -> Path:
    if not SSP_PATH.is_file():
        pytest.fail(
            f"{SSP_PATH} does not exist: build it with `cargo run --release -p fmu-build -- ssp`",
            pytrace=False,
        )
    return SSP_PATH


def test_system_structure_is_valid_ssp_1_0(ssp_path):
    # read_ssd validates SystemStructure.ssd against the SSP 1.0 schema shipped with fmpy.
    ssd = read_ssd(str(ssp_path))
    assert ssd.version == "1.0"
    components = {c.name: c for c in ssd.system.elements}
    assert {name: c.source for name, c in components.items()} == {
        "Vehicle": "resources/Vehicle.fmu",
        "Track": "resources/Track.fmu",
    }
    wiring = {
        (c.startElement, c.startConnector, c.endElement, c.endConnector)
        for c in ssd.system.connections
    }
    for j in (1, 2):
        wire = ("Track", f"wheel[{j}].contactForce", "Vehicle", f"wheel[{j}].contactForce")
        assert wire in wiring
        for name in ("treadDisplacement", "position"):
            assert ("Vehicle", f"wheel[{j}].{name}", "Track", f"wheel[{j}].{name}") in wiring
    assert (None, "speed", "Vehicle", "speed") in wiring
    assert (None, "speed", "Track", "speed") in wiring


def test_stock_simulate_ssp_runs_but_starts_with_a_jolt(ssp_path):
    # The stock runner starts every connector at 0: Track.fmu steps first with its wheels at
    # x = 0 m (its travelling window follows them there and back) and Vehicle.fmu with 0 N of
    # contact force. It runs, but the first exchanged contact force is a jolt of more than ten
    # static loads, and 0.05 s later the forces are still more than 1 % off the static load.
    result = ssp_sim.simulate_ssp(
        str(ssp_path), stop_time=0.05, step_size=STEP, input={"speed": lambda t: SPEED}
    )
    for j in (1, 2):
        force = result[f"Track.wheel[{j}].contactForce"]
        assert np.all(np.isfinite(force))
        assert force[0] > 10 * STATIC_LOAD, force[:3]
        assert abs(force[-1] - STATIC_LOAD) > 0.01 * STATIC_LOAD, force[-1]
    assert result["Track.wheel[1].position"][-1] == pytest.approx(10.0 + SPEED * 0.05, abs=1e-3)


def jacobi_from_initial_values(ssp_filename, stop_time, step_size, speed):
    """fmpy's simulate_ssp loop, with every connector starting from its FMU's value after
    initialization (outputs) or its start value (inputs) instead of 0."""
    ssd = read_ssd(ssp_filename)
    ssp_sim.add_path(ssd.system)
    components = ssp_sim.find_components(ssd.system)
    connectors = ssp_sim.find_connectors(ssd.system)
    connections = ssp_sim.get_connections(ssd.system)
    unzipdir = ssp_sim.extract(ssp_filename)
    for component in components:
        ssp_sim.instantiate_fmu(component, unzipdir, 0.0, stop_time)
    for connector in connectors:
        parent = connector.parent
        if isinstance(parent, System):
            # The system's speed; its braking inputs (acceleration, slip velocities) at 0.
            connector.value = speed(0.0) if connector.name == "speed" else 0.0
        else:
            connector.value = ssp_sim.get_value(parent, connector.name)
    # The system's speed reaches the components' inputs at once.
    for start, end in connections:
        end.value = start.value
    rows = []
    time = 0.0
    try:
        while time < stop_time - 0.5 * step_size:
            for connector in ssd.system.connectors:
                if connector.name == "speed":
                    connector.value = speed(time)
            for start, end in connections:
                if isinstance(start.parent, System):
                    end.value = start.value
            for component in components:
                ssp_sim.do_step(component, time, step_size)
            for start, end in connections:
                end.value = start.value
            time += step_size
            rows.append([time] + [c.value for c in connectors])
    finally:
        for component in components:
            ssp_sim.free_fmu(component)
    names = ["time"] + [c.path for c in connectors]
    return {name: np.array(column) for name, column in zip(names, zip(*rows))}


@pytest.fixture(scope="module")
def jacobi_run(ssp_path):
    return jacobi_from_initial_values(str(ssp_path), 0.12, STEP, lambda t: SPEED)


def test_ssp_runs_with_initialized_connectors(jacobi_run):
    for name, values in jacobi_run.items():
        assert np.all(np.isfinite(values)), f"{name} is not finite"
    positions = jacobi_run["Vehicle.wheel[1].position"]
    assert positions[-1] == pytest.approx(10.0 + SPEED * jacobi_run["time"][-1], abs=1e-6)


def test_contact_force_stays_near_the_static_load_before_the_flat(jacobi_run):
    time = jacobi_run["time"]
    # The rear flat (s_0 = 1.785 m) first meets the rail at about 0.092 s.
    before = time < 0.085
    for j in (1, 2):
        force = jacobi_run[f"Track.wheel[{j}].contactForce"][before]
        worst = np.max(np.abs(force - STATIC_LOAD)) / STATIC_LOAD
        assert worst < 0.01, f"wheel {j}: {worst:.2%} off the static load"


def test_rear_flat_impact_is_seen(jacobi_run):
    time = jacobi_run["time"]
    rear = jacobi_run["Track.wheel[2].contactForce"]
    after = time > 0.085
    peak_time = time[after][np.argmax(rear[after])]
    # At 70 km/h the flat's first contact (1.785 m + half its 52 mm) is at about 0.093 s.
    assert 0.09 < peak_time < 0.1
    assert rear[after].max() > 1.2 * STATIC_LOAD
    # The force never turns negative (loss of contact is allowed, tension is not).
    assert rear.min() >= 0.0


def test_jacobi_impact_against_vehicle_track_fmu(jacobi_run):
    """The plain Jacobi exchange lags the contact force by a step: Track's force is read right
    after its step, still with the tread of the step's start. At 78 us that costs about 15 % of
    the first rear impact peak against the monolithic FMU (the recommended scheme of
    `fmu-build split` is within 0.3 %); the timing of the impact is unaffected."""
    import fmpy

    fmu = REPO_ROOT / "target" / "fmu" / "VehicleTrack.fmu"
    mono = fmpy.simulate_fmu(
        str(fmu), stop_time=0.12, output_interval=STEP, output=["wheel[2].contactForce"]
    )
    window = (mono["time"] > 0.085) & (mono["time"] < 0.12)
    mono_peak = mono["wheel[2].contactForce"][window].max()
    mono_time = mono["time"][window][np.argmax(mono["wheel[2].contactForce"][window])]
    time = jacobi_run["time"]
    rear = jacobi_run["Track.wheel[2].contactForce"]
    after = time > 0.085
    peak = rear[after].max()
    assert abs(time[after][np.argmax(rear[after])] - mono_time) <= 2 * STEP
    assert 0.75 * mono_peak < peak < mono_peak
