"""Running any distance through fmpy (MODEL.md "Running any distance", FMI.md "Inputs across a
step" and "When a run cannot go on"): the fixed rail's end, the mode-count refusal, the
calculated static loads, standstill, and Track.fmu's outputs read before new inputs are set.
"""

from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated

from fmi_log import LOG

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
STATIC_LOAD = 102514.5  # N, MODEL.md Table 1
GRAVITY = 9.81
V70 = 70 / 3.6


class Slave:
    """An FMU2Slave with its variables by name, values set by their type."""

    def __init__(self, name, instance, start=None, stop_time=None, logging=False):
        path = FMU_DIR / f"{name}.fmu"
        self.md = fmpy.read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzip = fmpy.extract(str(path))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance,
        )
        self.fmu.instantiate(callbacks=LOG.callbacks, loggingOn=logging)
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop_time)
        self.set(start or {})
        self.name = instance

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, values):
        for name, value in values.items():
            kind = self.vars[name].type
            if kind in ("Integer", "Enumeration"):
                self.fmu.setInteger([self.vr(name)], [int(value)])
            elif kind == "Boolean":
                self.fmu.setBoolean([self.vr(name)], [bool(value)])
            else:
                self.fmu.setReal([self.vr(name)], [float(value)])

    def initialize(self):
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        return self

    def get(self, *names):
        values = self.fmu.getReal([self.vr(n) for n in names])
        return values if len(names) > 1 else values[0]

    def derivatives(self, values):
        """{name: (first, second)} as input derivatives."""
        for name, (first, second) in values.items():
            self.fmu.setRealInputDerivatives([self.vr(name)], [1], [first])
            self.fmu.setRealInputDerivatives([self.vr(name)], [2], [second])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


# --------------------------------------------------------------------------------------------
# Fixed rail: the run ends at the rail's end with fmi2Discard; fmpy keeps what it computed.


def rail_end_time():
    # Default track: 101 bays of 0.6 m = 60.6 m; the front wheel starts at 10 m.
    return (101 * 0.6 - 10.0) / V70


def test_fixed_rail_end_is_a_discard_with_terminated_and_last_successful_time():
    s = Slave("VehicleTrack", "fixedEnd", {"track.travelling": False}, logging=True).initialize()
    time, h, status = 0.0, 1e-3, None
    while time < 5.0:
        try:
            s.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=h)
        except FMICallException as e:
            status = e.status
            break
        time += h
    assert status == fmi2Discard
    assert s.fmu.getBooleanStatus(fmi2Terminated)
    last = s.fmu.getRealStatus(fmi2LastSuccessfulTime)
    # Integrated as far as the rail allows: the front wheel is at the right support.
    assert time < last <= time + h
    assert last == pytest.approx(rail_end_time(), abs=1e-9)
    position = s.get("wheel[1].position")
    assert position == pytest.approx(60.6, abs=1e-9) and position < 60.6
    assert 0.5 * STATIC_LOAD < s.get("wheel[1].contactForce") < 2 * STATIC_LOAD
    messages = [r[3] for r in LOG.of(s.name)]
    assert any("end of the fixed rail" in (m or "") for m in messages), messages
    # No further step: the master has to stop.
    with pytest.raises(FMICallException):
        s.fmu.doStep(currentCommunicationPoint=last, communicationStepSize=h)
    s.free()


def test_fmpy_simulate_fmu_returns_the_results_up_to_the_rail_end():
    result = fmpy.simulate_fmu(
        str(FMU_DIR / "VehicleTrack.fmu"),
        start_values={"track.travelling": False},
        stop_time=5.0,
        output_interval=1e-3,
        output=["wheel[1].position", "wheel[2].contactForce"],
    )
    end = rail_end_time()
    assert result["time"][-1] == pytest.approx(end, abs=1e-9)
    assert len(result) == pytest.approx(end / 1e-3 + 2, abs=1)
    assert result["wheel[1].position"][-1] == pytest.approx(60.6, abs=1e-9)
    assert np.all(np.isfinite(result["wheel[2].contactForce"]))
    # S1's flat impacts are in the results (the rear flat returns every 2.64 m).
    assert result["wheel[2].contactForce"].max() > 1.5 * STATIC_LOAD


def test_travelling_window_runs_past_the_fixed_rails_end():
    # Perfect wheels: a quasi-static ride all the way, through some 70 window moves.
    result = fmpy.simulate_fmu(
        str(FMU_DIR / "VehicleTrack.fmu"),
        start_values={"wheel[2].flat[1].depth": 0.0},
        stop_time=4.0,
        output_interval=1e-3,
        output=["wheel[1].position", "wheel[1].contactForce"],
    )
    assert result["time"][-1] == pytest.approx(4.0)
    assert result["wheel[1].position"][-1] == pytest.approx(10.0 + 4.0 * V70, abs=1e-6)
    front = result["wheel[1].contactForce"][result["time"] > 0.5]
    assert np.max(np.abs(front - STATIC_LOAD)) < 0.005 * STATIC_LOAD


# --------------------------------------------------------------------------------------------
# Parameters.


@pytest.mark.parametrize("name", ["VehicleTrack", "Track"])
def test_fewer_modes_than_sleepers_are_refused_by_name(name):
    s = Slave(name, f"modes{name}", {"track.sleeperCount": 350, "track.modeCount": 100})
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    errors = " ".join(r[3] or "" for r in LOG.errors_of(s.name))
    for needle in ("track.modeCount", "track.sleeperCount", "100 rail modes", "350 sleepers",
                   "cannot be resolved"):
        assert needle in errors, errors
    s.fmu.freeInstance()


def test_vehicle_track_gives_its_static_wheel_loads_and_a_load_is_set_by_the_car_body_mass():
    s = Slave("VehicleTrack", "loads").initialize()
    assert s.get("wheel[1].staticLoad", "wheel[2].staticLoad") == pytest.approx(
        [STATIC_LOAD, STATIC_LOAD], rel=1e-9
    )
    s.free()
    # README: a static wheel load W through vehicle.carBodyMass = 2 (W/g - M_w) - M_t.
    for load in (82e3, 63e3, 120e3):
        mass = 2 * (load / GRAVITY - 500.0) - 500.0
        s = Slave("VehicleTrack", "loads", {"vehicle.carBodyMass": mass}).initialize()
        assert s.get("wheel[1].staticLoad") == pytest.approx(load, rel=1e-12)
        assert s.get("wheel[2].contactForce") == pytest.approx(load, rel=1e-9)
        s.free()


def test_monitor_names_a_sleeper_ahead_and_reports_zero_until_the_window_holds_it():
    # Sleeper 150 (x = 90 m): outside the first window (sleepers 1..100) until the window has
    # moved 50 bays, i.e. until the bogie centre is near 60 m (t ≈ 2.6 s).
    s = Slave("VehicleTrack", "ahead", {"monitor.sleeper": 150}).initialize()
    time, h, pads = 0.0, 1e-3, []
    while time < 5.5:
        s.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=h)
        time += h
        pads.append((time, s.get("monitor.padForce")))
    s.free()
    before = [p for t, p in pads if t < 2.0]
    assert before and all(p == 0.0 for p in before)
    # Passed by the wheels at t = (90 - 10)/v ≈ 4.1 s (front) and 4.2 s (rear): loaded then.
    near = [p for t, p in pads if 4.0 < t < 4.4]
    assert max(near) > 3e4


# --------------------------------------------------------------------------------------------
# Standstill through the FMU.


def test_braking_to_standstill_with_a_speed_ramp_through_the_fmu():
    s = Slave("VehicleTrack", "stop").initialize()
    time, h = 0.0, 1e-3
    x0 = s.get("wheel[1].position")
    distance = 0.0
    while time < V70 + 2.0 - 1e-9:
        v = max(V70 - time, 0.0) if time < V70 else 0.0
        a = -1.0 if time < V70 else 0.0
        s.fmu.setReal([s.vr("speed")], [v])
        s.fmu.setRealInputDerivatives([s.vr("speed")], [1], [a])
        s.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=h)
        distance += v * h + 0.5 * a * h * h
        time += h
    travelled = s.get("wheel[1].position") - x0
    assert travelled == pytest.approx(distance, abs=1e-3)
    assert travelled == pytest.approx(V70**2 / 2, abs=1e-3)
    assert s.get("wheel[1].contactForce") == pytest.approx(STATIC_LOAD, rel=1e-3)
    s.free()


# --------------------------------------------------------------------------------------------
# Track.fmu: outputs after a step are evaluated with the inputs at the step's end.

# Inputs of Track.fmu as exact polynomials of time (so that a master can give them exactly
# with their derivatives): treads around the datum, wheels moving at 70 km/h.
def tread(t, j):
    return 1e-5 * (0.5 + j) * t + 2e-4 * t * t


def tread_rates(t, j):
    return 1e-5 * (0.5 + j) + 4e-4 * t, 4e-4


def position(t, j):
    return (10.0 if j == 1 else 8.75) + V70 * t


def track_run(step, read_first, stop=0.312):
    """Track.fmu with the inputs above. `read_first`: the master reads the outputs right after
    each step, before it sets the next inputs (fmuCheck, fmusim, fmpy with an input table);
    otherwise it sets the new inputs first. Returns {time: (P1, P2)}."""
    s = Slave("Track", f"track{step}{read_first}").initialize()
    names = [f"wheel[{j}].{f}" for j in (1, 2) for f in ("treadDisplacement", "position")]

    def set_inputs(t):
        values = [tread(t, 1), position(t, 1), tread(t, 2), position(t, 2)]
        s.fmu.setReal([s.vr(n) for n in names], values)
        s.fmu.setReal([s.vr("speed")], [V70])
        for j in (1, 2):
            s.derivatives({f"wheel[{j}].treadDisplacement": tread_rates(t, j),
                           f"wheel[{j}].position": (V70, 0.0)})

    forces = {}
    n_steps = round(stop / step)
    set_inputs(0.0)
    for n in range(n_steps):
        t, t_next = n * step, (n + 1) * step
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        if read_first:
            forces[n + 1] = s.get("wheel[1].contactForce", "wheel[2].contactForce")
            set_inputs(t_next)
        else:
            set_inputs(t_next)
            forces[n + 1] = s.get("wheel[1].contactForce", "wheel[2].contactForce")
    s.free()
    return {round(k * step * 1e6): v for k, v in forces.items()}  # keyed by µs


def test_track_outputs_read_before_new_inputs_do_not_depend_on_the_step():
    runs = {h: track_run(h, read_first=True) for h in (78e-6, 312e-6, 1e-3)}
    common = set(runs[78e-6]) & set(runs[312e-6]) & set(runs[1e-3])
    assert len(common) >= 8, sorted(common)
    worst = 0.0
    for t in common:
        for j in (0, 1):
            reference = runs[78e-6][t][j]
            for h in (312e-6, 1e-3):
                worst = max(worst, abs(runs[h][t][j] - reference) / reference)
    print(f"Track.fmu read before setting: contact forces at {len(common)} common instants "
          f"agree within {worst:.2e} relative for 78 us, 312 us and 1 ms")
    assert worst < 1e-6
    # And reading before or after setting the new inputs is the same.
    after = track_run(312e-6, read_first=False)
    for t in runs[312e-6]:
        assert runs[312e-6][t] == pytest.approx(after[t], rel=1e-12)


# --------------------------------------------------------------------------------------------
# The window offset is part of the FMU state.

SMALL = {"track.sleeperCount": 10, "track.modeCount": 10, "vehicle.initialPosition": 3.0,
         "monitor.sleeper": 30}


def run_steps(s, time, count, h=1e-3):
    rows = []
    for _ in range(count):
        s.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=h)
        time += h
        rows.append(s.get("wheel[1].contactForce", "wheel[2].contactForce", "monitor.padForce",
                          "wheel[1].railDisplacement"))
    return time, rows


@pytest.mark.parametrize("method", ["rk4", "exponential"])
@pytest.mark.parametrize("name", ["VehicleTrack", "Track"])
def test_window_offset_is_saved_restored_serialized_and_reset(name, method):
    # A 6.6 m window: at 70 km/h it moves a bay every 31 ms; after 0.5 s it has moved some
    # 15 bays, and monitor.sleeper 30 (18 m) comes into it at about 0.6 s. The exponential
    # scheme runs with three rail modes per bay (beyond RK4's limit at the default step).
    small = dict(SMALL)
    if method == "exponential":
        small.update({"solver.method": 2, "track.modeCount": 30})
    if name == "Track":
        del small["vehicle.initialPosition"]
        small.update({"wheel[1].position": 3.0, "wheel[2].position": 1.75})
    s = Slave(name, f"state{name}", small).initialize()
    if name == "Track":
        # Track's wheels follow its position inputs: move them with the speed.
        def drive(time):
            for j, x0 in ((1, 3.0), (2, 1.75)):
                s.fmu.setReal([s.vr(f"wheel[{j}].position")], [x0 + V70 * time])
    else:
        def drive(time):
            pass
    time = 0.0
    for _ in range(500):
        drive(time)
        time, _ = run_steps(s, time, 1)
    saved = s.fmu.getFMUstate()
    data = s.fmu.serializeFMUstate(saved)
    expected = []
    t = time
    for _ in range(200):
        drive(t)
        t, rows = run_steps(s, t, 1)
        expected += rows
    assert any(r[2] != 0.0 for r in expected), "the monitored sleeper came into the window"
    assert all(np.isfinite(r).all() for r in expected)
    # Rollback: the same steps again give the same bits.
    s.fmu.setFMUstate(saved)
    again = []
    t = time
    for _ in range(200):
        drive(t)
        t, rows = run_steps(s, t, 1)
        again += rows
    assert again == expected
    # Serialized into another instance, which never ran.
    other = Slave(name, f"other{name}", small).initialize()
    state = other.fmu.deSerializeFMUstate(data)
    other.fmu.setFMUstate(state)
    s, keep = other, s
    copied = []
    t = time
    for _ in range(200):
        drive(t)
        t, rows = run_steps(s, t, 1)
        copied += rows
    assert copied == expected
    s = keep
    # Reset: back to the start values, the window at its start (offset 0).
    other.fmu.freeFMUstate(state)
    s.fmu.freeFMUstate(saved)
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.set(small)
    s.initialize()
    fresh = Slave(name, f"fresh{name}", small).initialize()
    for slave in (s, fresh):
        slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    assert s.get("wheel[1].contactForce", "monitor.padForce") == fresh.get(
        "wheel[1].contactForce", "monitor.padForce")
    assert fresh.get("monitor.padForce") == 0.0  # sleeper 30 is not in the first window
    fresh.free()
    s.free()
    other.free()
