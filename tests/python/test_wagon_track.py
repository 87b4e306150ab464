"""WagonTrack.fmu (one wagon, four wheels) through fmpy: it validates, it gives MODEL.md's check
value W1 (the wagon against the quarter car of VehicleTrack.fmu on the same rail), and its
state is saved and restored bit for bit."""

from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from railvti.model import scenario

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
STEP = 78e-6  # s, RK4's step of the check values and the FMU's default step

# MODEL.md W1: one wagon, N = K = 150 on a fixed rail, front wheel at 30 m, 27 km/h, S4's flat
# on wheel 1 (WagonTrack.fmu's defaults, but on a fixed rail), 0.25 s.
W1_START = {"track.travelling": False}
W1_STOP = 0.25
STATIC_WHEEL_LOAD = 102514.5  # N, every wheel of the wagon (M_c = 38 800 kg)
# The FMU gives the model's numbers: held to the rounding of the check values' last digit
# (0.005 kN of 18.27 kN).
CHECK_TOLERANCE = 5e-4


def fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`")
    return path


def assert_rel(value, reference, what, tolerance=CHECK_TOLERANCE):
    error = abs(value - reference) / abs(reference)
    assert error <= tolerance, f"{what} = {value!r}, expected {reference!r} (off by {error:.3g})"


@pytest.fixture(scope="module")
def w1():
    """W1 through WagonTrack.fmu, every communication point."""
    return fmpy.simulate_fmu(
        str(fmu("WagonTrack")),
        start_values=W1_START,
        stop_time=W1_STOP,
        step_size=STEP,
        output_interval=STEP,
        output=[f"wheel[{j}].{name}" for j in range(1, 5) for name in ("contactForce",
                                                                       "staticLoad",
                                                                       "position")]
        + ["carBody.pitch", "bogie[1].displacement", "bogie[2].displacement"],
    )


def test_fmpy_validates_the_fmu():
    assert validate_fmu(str(fmu("WagonTrack"))) == []


def test_w1_through_the_fmu(w1):
    for j in range(1, 5):
        assert_rel(w1[f"wheel[{j}].staticLoad"][0], STATIC_WHEEL_LOAD, f"P{j} static", 1e-6)
        assert abs(w1[f"wheel[{j}].contactForce"][0] - STATIC_WHEEL_LOAD) < 0.05
    # The wheels stand where the wagon puts them: 1.25 m wheelbase, bogies 12.2 m apart.
    positions = [w1[f"wheel[{j}].position"][0] for j in range(1, 5)]
    np.testing.assert_allclose(positions, [30.0, 28.75, 17.8, 16.55], atol=1e-12)
    p1 = w1["wheel[1].contactForce"]
    peak = int(np.argmax(p1))
    assert_rel(p1[peak], 221.61e3, "W1 peak P1")
    assert abs(w1["time"][peak] - 0.0726) < 1e-3, w1["time"][peak]
    assert_rel(p1.min(), 18.27e3, "W1 minimum P1")
    assert_rel(w1["wheel[2].contactForce"].max(), 127.16e3, "W1 peak P2")
    for j in (3, 4):
        worst = np.abs(w1[f"wheel[{j}].contactForce"] - STATIC_WHEEL_LOAD).max()
        assert worst < 0.025 * STATIC_WHEEL_LOAD, f"wheel {j}: {worst} N"
    # The impact pitches the body and moves the leading bogie more than the trailing one.
    assert np.abs(w1["carBody.pitch"]).max() > 0.0
    lead = np.ptp(w1["bogie[1].displacement"])
    trail = np.ptp(w1["bogie[2].displacement"])
    assert lead > trail > 0.0


def test_w1_against_the_quarter_car_of_vehicle_track(w1):
    # MODEL.md W1: the quarter car (S4) on the same rail, at the same place, 221.57 / 18.27 /
    # 127.14 kN; the body pitch makes the wagon's impact some 0.02 % the stronger.
    start = dict(scenario("S4").start)
    start.update({"track.travelling": False, "track.sleeperCount": 150,
                  "track.modeCount": 150, "vehicle.initialPosition": 30.0})
    quarter = fmpy.simulate_fmu(
        str(fmu("VehicleTrack")),
        start_values=start,
        stop_time=W1_STOP,
        step_size=STEP,
        output_interval=STEP,
        output=["wheel[1].contactForce", "wheel[2].contactForce"],
    )
    q_peak = quarter["wheel[1].contactForce"].max()
    assert_rel(q_peak, 221.57e3, "quarter car peak P1")
    assert_rel(quarter["wheel[1].contactForce"].min(), 18.27e3, "quarter car minimum P1")
    assert_rel(quarter["wheel[2].contactForce"].max(), 127.14e3, "quarter car peak P2")
    change = (w1["wheel[1].contactForce"].max() - q_peak) / q_peak
    assert 0.0 < change < 1e-3, change


def slave(unzip_dir, md, name):
    instance = FMU2Slave(guid=md.guid, unzipDirectory=unzip_dir,
                         modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    instance.instantiate()
    return instance


def test_state_is_saved_and_restored_bit_for_bit(tmp_path):
    path = fmu("WagonTrack")
    md = fmpy.read_model_description(str(path))
    unzip_dir = fmpy.extract(str(path), str(tmp_path / "WagonTrack"))
    reals = [v.valueReference for v in md.modelVariables if v.type == "Real"]
    vr = {v.name: v.valueReference for v in md.modelVariables}
    brake = [vr["acceleration"]] + [vr[f"wheel[{j}].slipVelocity"] for j in range(1, 5)]

    def run(instance, first, count):
        trace = []
        for k in range(first, first + count):
            # Braking that varies from step to step and differs per wheel.
            instance.setReal(brake, [-0.5 - 0.01 * k] + [1e-3 * j * k for j in range(1, 5)])
            instance.doStep(k * STEP, STEP)
            trace.append(instance.getReal(reals))
        return trace

    a = slave(unzip_dir, md, "a")
    a.setupExperiment(startTime=0.0)
    a.enterInitializationMode()
    a.exitInitializationMode()
    run(a, 0, 40)
    state = a.getFMUState()
    data = a.serializeFMUstate(state)
    first = run(a, 40, 40)
    a.setFMUState(state)
    assert run(a, 40, 40) == first

    b = slave(unzip_dir, md, "b")
    restored = b.deSerializeFMUstate(data)
    b.setFMUState(restored)
    assert run(b, 40, 40) == first
    b.freeFMUState(restored)
    a.freeFMUState(state)
    for instance in (a, b):
        instance.terminate()
        instance.freeInstance()
