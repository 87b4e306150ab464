"""The wheel impact load detector through fmpy (docs/design/detector.md): `detector.position`,
`detector.cribCount`, `detector.gaugeOffset` and the outputs `detector[c].load` of the FMUs that
hold a track. A perfect wheel reads its static load between a crib's gauges, an impact reads
the contact force plus the rail's inertia, every wheel of a wagon is read in turn, a crib the
window does not hold reads 0, and bad values are refused with the variable named."""

import math
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from railvti.model import scenario

from fmi_log import LOG

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
MAX_CRIBS = 16
STATIC_WHEEL_LOAD = 102514.5  # N, MODEL.md: M_c = 38 800 kg (S4's body is the half car's)
SLEEPER_SPACING = 0.6  # m, Table 1
GAUGE_OFFSET = 0.25  # bays, the default: each gauge 0.15 m from its sleeper
KMH = 1 / 3.6
NO_FLATS = {f"wheel[{j}].flat[1].depth": 0.0 for j in (1, 2)}


def fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`")
    return str(path)


def loads(cribs):
    return [f"detector[{c}].load" for c in range(1, cribs + 1)]


def gauges(position, crib):
    """The gauges (a, b) of crib `crib` (1-based) of a detector at `position` on the line."""
    start = (round(position / SLEEPER_SPACING) + crib - 1) * SLEEPER_SPACING
    offset = GAUGE_OFFSET * SLEEPER_SPACING
    return start + offset, start + SLEEPER_SPACING - offset


def simulate(name, start, stop, step, outputs):
    return fmpy.simulate_fmu(fmu(name), start_values=start, stop_time=stop, step_size=step,
                             output_interval=step, output=outputs)


def test_the_detector_is_off_by_default_and_its_outputs_read_zero():
    md = fmpy.read_model_description(fmu("VehicleTrack"))
    variables = {v.name: v for v in md.modelVariables}
    assert variables["detector.cribCount"].start in (0, "0")
    assert [n for n in variables if n.startswith("detector[")] == loads(MAX_CRIBS)
    run = simulate("VehicleTrack", {}, 0.01, 1e-3, loads(MAX_CRIBS))
    for name in loads(MAX_CRIBS):
        assert np.all(run[name] == 0.0), name


def test_a_perfect_wheel_at_5_kmh_reads_its_static_load_between_the_gauges():
    # S4's quarter car without its flat, front wheel at 10 m, 5 km/h; three cribs from 10.8 m:
    # the front wheel crosses all three in 2.8 s, the rear wheel (1.25 m behind) the first.
    position = 10.8
    start = {**scenario("S4").start, **NO_FLATS, "speed": 5 * KMH,
             "detector.position": position, "detector.cribCount": 3}
    names = loads(MAX_CRIBS) + ["wheel[1].position", "wheel[2].position",
                                "wheel[1].staticLoad"]
    run = simulate("VehicleTrack", start, 2.8, 1e-3, names)
    load = run["wheel[1].staticLoad"][0]
    assert abs(load - STATIC_WHEEL_LOAD) < 0.05, load
    x = np.stack([run["wheel[1].position"], run["wheel[2].position"]])
    worst_between, worst_empty, samples = 0.0, 0.0, 0
    for crib in (1, 2, 3):
        a, b = gauges(position, crib)
        reading = run[f"detector[{crib}].load"]
        between = ((x > a) & (x < b)).sum(axis=0) == 1
        bay = (x > a - GAUGE_OFFSET * SLEEPER_SPACING) & (x < b + GAUGE_OFFSET * SLEEPER_SPACING)
        empty = ~bay.any(axis=0)
        samples += between.sum()
        worst_between = max(worst_between, np.abs(reading[between] - load).max() / load)
        worst_empty = max(worst_empty, np.abs(reading[empty]).max() / load)
    assert samples > 3 * 200, samples  # 0.3 m at 1.39 m/s: 216 samples a crib
    assert worst_between < 0.01, worst_between
    # No wheel in the bay: only the inertia of the rail between the gauges (0 at rest).
    assert worst_empty < 0.002, worst_empty
    for name in loads(MAX_CRIBS)[3:]:
        assert np.all(run[name] == 0.0), f"{name} is beyond detector.cribCount"


def test_on_an_impact_the_crib_reads_the_contact_force_and_the_rails_inertia():
    # S4 (27 km/h, 1 mm flat on the front wheel, its impact at 10.5 m): the crib 10.2-10.8 m,
    # whose gauges are 10.35 and 10.65 m. The crib reads R = P_1 - m_r int_a^b w_r'' dx; at the
    # peak of P_1 the rail between the gauges decelerates, so the reading peaks above P_1:
    # 227.93 against 221.61 kN (docs/design/detector.md, tests/model_detector.rs).
    start = {**scenario("S4").start, "detector.position": 9.6, "detector.cribCount": 2}
    step = 78e-6
    run = simulate("VehicleTrack", start, 0.09, step,
                   loads(2) + ["wheel[1].contactForce", "wheel[1].position"])
    a, b = gauges(9.6, 2)
    x, force, reading = (run["wheel[1].position"], run["wheel[1].contactForce"],
                         run["detector[2].load"])
    inside = (x > a + 1e-3) & (x < b - 1e-3)
    peak_force, peak_reading = force[inside].max(), reading[inside].max()
    assert abs(peak_force - 221.61e3) < 0.01e3 + 5e-4 * 221.61e3, peak_force
    assert abs(peak_reading - 227.93e3) < 0.01e3 + 5e-4 * 227.93e3, peak_reading
    assert peak_force < peak_reading < 1.05 * peak_force
    # Away from the impact (the flat strikes at 10.5 m) the rail hardly accelerates: the crib
    # reads the contact force within 1 % of the static load.
    calm = inside & (x < 10.45)
    assert calm.sum() > 10
    assert np.abs(reading[calm] - force[calm]).max() < 0.01 * STATIC_WHEEL_LOAD
    # Crib 1 (gauges 9.75-10.05 m) holds the front wheel at the start: it reads its load;
    # once the wheel has left it (the rear wheel is still 1 m behind) only the inertia of the
    # rail between its gauges is left, a few kN while the impact shakes the rail.
    a1, b1 = gauges(9.6, 1)
    crib1 = run["detector[1].load"]
    assert a1 < x[0] < b1 and abs(crib1[0] - STATIC_WHEEL_LOAD) < 1e-3 * STATIC_WHEEL_LOAD
    left = x > b1 + 0.01
    assert left.sum() > 1000 and np.abs(crib1[left]).max() < 0.05 * STATIC_WHEEL_LOAD


def test_every_wheel_of_a_wagon_passes_and_reads_its_static_load():
    # WagonTrack.fmu's wagon without its flat at 36 km/h: its wheels at 30, 28.75, 17.8 and
    # 16.55 m all cross the crib 31.2-31.8 m within 1.6 s, one at a time.
    position = 31.2
    start = {"wheel[1].flat[1].depth": 0.0, "speed": 36 * KMH,
             "detector.position": position, "detector.cribCount": 1}
    names = ["detector[1].load"] + [f"wheel[{j}].{f}" for j in range(1, 5)
                                    for f in ("position", "staticLoad")]
    run = simulate("WagonTrack", start, 1.6, 5e-4, names)
    a, b = gauges(position, 1)
    reading = run["detector[1].load"]
    x = np.stack([run[f"wheel[{j}].position"] for j in range(1, 5)])
    between = (x > a) & (x < b)
    assert between.sum(axis=0).max() == 1, "two wheels between the gauges at once"
    last_time = -math.inf
    for j in range(4):
        load = run[f"wheel[{j + 1}].staticLoad"][0]
        assert abs(load - STATIC_WHEEL_LOAD) < 0.05, (j + 1, load)
        read = between[j]
        assert read.sum() > 40, f"wheel {j + 1} read {read.sum()} times"
        times = run["time"][read]
        assert times[0] > last_time, f"wheel {j + 1} out of turn"
        last_time = times[-1]
        worst = np.abs(reading[read] - load).max() / load
        assert worst < 0.01, (j + 1, worst)


def test_a_crib_outside_the_window_reads_zero():
    # The window of 100 sleepers travels with the vehicle: a detector 300 m ahead of it, and
    # one 300 m behind, are not in the window and read exactly 0.
    for position in (310.0, -290.0):
        start = {"detector.position": position, "detector.cribCount": MAX_CRIBS}
        run = simulate("VehicleTrack", start, 0.02, 1e-3, loads(MAX_CRIBS))
        for name in loads(MAX_CRIBS):
            assert np.all(run[name] == 0.0), (position, name)
    # Through the split pair's track alone too.
    run = simulate("Track", {"detector.position": 310.0, "detector.cribCount": 4}, 0.01, 1e-3,
                   loads(4))
    assert all(np.all(run[n] == 0.0) for n in loads(4))


def test_track_fmu_reads_a_standing_wheel():
    # Track.fmu under its static loads with the wheels standing (speed 0): the crib under the
    # front wheel (at 10 m by default) reads that wheel's load; the gauges 9.75-10.05 m.
    start = {"speed": 0.0, "detector.position": 9.6, "detector.cribCount": 2}
    run = simulate("Track", start, 0.01, 1e-3, loads(2) + ["wheel[1].position",
                                                           "wheel[1].staticLoad"])
    x = run["wheel[1].position"][0]
    a, b = gauges(9.6, 1)
    assert a < x < b, (a, x, b)
    load = run["wheel[1].staticLoad"][0]
    assert np.abs(run["detector[1].load"] - load).max() < 1e-3 * load
    assert np.abs(run["detector[2].load"]).max() < 1e-3 * load


def instance(name, label):
    md = fmpy.read_model_description(fmu(name))
    unzip_dir = fmpy.extract(fmu(name))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName=label)
    slave.instantiate(callbacks=LOG.callbacks)
    slave.setupExperiment(startTime=0.0)
    return slave, {v.name: v.valueReference for v in md.modelVariables}


@pytest.mark.parametrize("name", ["VehicleTrack", "Track", "WagonTrack", "Track4"])
@pytest.mark.parametrize("variable,value,phase", [
    ("detector.cribCount", MAX_CRIBS + 1, "set"),
    ("detector.cribCount", -1, "set"),
    ("detector.position", math.nan, "set"),
    ("detector.gaugeOffset", 0.6, "set"),
    # Within the declared bounds [0, 0.5] but on a sleeper: refused when the model is built.
    ("detector.gaugeOffset", 0.0, "exit"),
    ("detector.gaugeOffset", 0.5, "exit"),
    ("detector.position", 1e300, "exit"),
])
def test_bad_detector_values_are_refused_with_the_variable_named(name, variable, value, phase):
    label = f"detector-{name}-{variable}-{value}"
    slave, vr = instance(name, label)
    try:
        got = "ran"
        try:
            got = "set"
            if variable == "detector.cribCount":
                slave.setInteger([vr[variable]], [value])
            else:
                slave.setReal([vr[variable]], [value])
                if phase == "exit":  # a detector to validate
                    slave.setInteger([vr["detector.cribCount"]], [3])
            got = "exit"
            slave.enterInitializationMode()
            slave.exitInitializationMode()
            got = "ran"
        except FMICallException as error:
            assert error.status == 3, error  # fmi2Error
        assert got == phase
        errors = [r[3] for r in LOG.errors_of(label)]
        assert len(errors) == 1 and variable in errors[0], errors
    finally:
        slave.freeInstance()
