"""VehicleTrack.fmu driven through fmpy, the way a third-party co-simulation master uses it.

Reference values come from /work/shared/MODEL.md (check values, scenarios S1 and S4); the
interface rules from FMI 2.0 (see FMI.md). Every test asserts numbers or statuses that a wrong
FMU would get wrong.
"""

import math
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime
from fmpy.validation import validate_fmu

from railvti.model import scenario

# MODEL.md: static wheel load W = ((M_c + M_t)/2 + M_w) g and the static check values.
STATIC_WHEEL_LOAD = 102514.5  # N
STATIC_BEARING_FORCE = 97609.5  # N
PAPER_STEP = 78e-6  # s, the integration step of the paper and the FMU's default step

# Scenario S4 of MODEL.md: a 1 mm x 52.8 mm flat on the front wheel, 27 km/h, 0.25 s (the
# default (S1) rear flat removed).
S4_START = scenario("S4").start
S4_STOP = scenario("S4").stop_time

# Statics with perfect wheels: the only default flat is S1's rear one. The vehicle stands
# still: at speed the t = 0 state carries the moving-start rates v * dy/dx_0 (MODEL.md), whose
# damper forces (e.g. C_p times the pad's compression rate) are not part of the static check
# values; displacements are the same either way.
NO_FLAT = {"wheel[2].flat[1].depth": 0.0, "speed": 0.0}


def rel_err(value, reference):
    return abs(value - reference) / abs(reference)


def assert_rel(value, reference, tol, what):
    assert math.isfinite(value), f"{what} = {value}"
    assert rel_err(value, reference) <= tol, (
        f"{what} = {value!r}, expected {reference!r} within {tol:g} relative "
        f"(off by {rel_err(value, reference):.3g})"
    )


# Log capture: one process-wide callback struct (see fmi_log.py).
from fmi_log import LOG  # noqa: E402

# --------------------------------------------------------------------------------------------
# A minimal master on FMU2Slave.


def new_slave(unzip_dir, model_description, name, guid=None):
    return FMU2Slave(
        guid=model_description.guid if guid is None else guid,
        unzipDirectory=unzip_dir,
        modelIdentifier=model_description.coSimulation.modelIdentifier,
        instanceName=name,
    )


def set_values(slave, model_description, values):
    """Set each value with the FMI call that matches the variable's type."""
    by_name = {v.name: v for v in model_description.modelVariables}
    for name, value in values.items():
        var = by_name[name]
        if var.type in ("Integer", "Enumeration"):
            slave.setInteger([var.valueReference], [int(value)])
        elif var.type == "Boolean":
            slave.setBoolean([var.valueReference], [bool(value)])
        else:
            slave.setReal([var.valueReference], [float(value)])


def start_slave(unzip_dir, model_description, name, start_values=None, stop_time=None):
    """Instantiate, set start values, initialize; returns the slave in stepComplete."""
    slave = new_slave(unzip_dir, model_description, name)
    slave.instantiate(callbacks=LOG.callbacks)
    slave.setupExperiment(startTime=0.0, stopTime=stop_time)
    set_values(slave, model_description, start_values or {})
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave


def output_refs(model_description):
    return [v.valueReference for v in model_description.modelVariables if v.causality == "output"]


def simulate(fmu, **kwargs):
    """fmpy.simulate_fmu with fmpy's default callbacks. Their logger is the same native proxy,
    so messages reach LOG. (Passing logger= would register a temporary ctypes thunk in the
    proxy's global, which dangles once simulate_fmu returns.)"""
    return fmpy.simulate_fmu(str(fmu), **kwargs)


# --------------------------------------------------------------------------------------------
# Static checks through the importer.


def test_validate_fmu_reports_no_problems(fmu_path):
    # Schema, variable rules (causality/variability/initial), ModelStructure, units.
    problems = validate_fmu(str(fmu_path))
    assert problems == [], "\n".join(problems)


def test_model_description_declares_the_interface(model_description):
    # The rest of this file relies on these declarations; a rename must fail loudly here.
    md = model_description
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None
    assert md.coSimulation.modelIdentifier == "VehicleTrack"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert float(md.defaultExperiment.stepSize) == pytest.approx(PAPER_STEP, rel=1e-12)
    names = {v.name for v in md.modelVariables}
    for name in list(S4_START) + [
        "vehicle.wheelMass",
        "vehicle.initialPosition",
        "track.sleeperCount",
        "monitor.sleeper",
        "wheel[1].contactForce",
        "wheel[2].contactForce",
        "monitor.ballastDisplacement",
    ]:
        assert name in names, name


# --------------------------------------------------------------------------------------------
# Scenario S1 with the FMU's defaults.


def test_s1_defaults_run_to_stop_time(fmu_path, model_description, capsys):
    res = simulate(fmu_path, output_interval=PAPER_STEP)
    stop = float(model_description.defaultExperiment.stopTime)
    assert stop == pytest.approx(0.306, abs=1e-9)
    assert res["time"][0] == 0.0
    assert float(res["time"][-1]) == pytest.approx(stop, abs=1e-9)
    # 0.306 s is not a multiple of 78 us: fmpy shortens the last step, which the FMU accepts.
    steps = np.diff(res["time"])
    assert np.all(steps > 0) and np.all(steps <= PAPER_STEP * (1 + 1e-9))
    assert len(res) == math.floor(stop / PAPER_STEP) + 2

    # Every output is finite at every communication point.
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), f"{name} has non-finite values"

    # t = 0 is static equilibrium; the rear flat (s_0 = 1.785 m) is not yet in contact.
    first = res[0]
    for j in (1, 2):
        assert_rel(first[f"wheel[{j}].contactForce"], STATIC_WHEEL_LOAD, 1e-4, f"P{j}(0)")
        assert_rel(first[f"wheel[{j}].bearingForce"], STATIC_BEARING_FORCE, 1e-4, f"F{j}(0)")
    assert_rel(first["wheel[1].displacement"], 1.21798e-3, 1e-4, "w_w1(0)")
    assert_rel(first["carBody.displacement"], 32.4897e-3, 1e-4, "w_c(0)")
    assert first["wheel[1].position"] == pytest.approx(10.0, abs=1e-12)
    assert first["wheel[2].position"] == pytest.approx(10.0 - 1.25, abs=1e-12)

    # S1 ends when the rear wheel is 1.5 m past sleeper 22 (x = 13.2 m).
    assert res["wheel[2].position"][-1] == pytest.approx(13.2 + 1.5, abs=1e-6)

    # The flat is on the rear wheel only, reaches its full depth, and its centre meets the
    # rail above sleeper 22.
    assert np.all(res["wheel[1].flatDepth"] == 0.0)
    rear_depth = res["wheel[2].flatDepth"]
    assert rear_depth.max() == pytest.approx(0.4e-3, rel=1e-3)
    x_deepest = res["wheel[2].position"][np.argmax(rear_depth)]
    assert x_deepest == pytest.approx(13.2, abs=0.01)

    # Contact forces are never negative (loss of contact allowed, no tension).
    assert res["wheel[1].contactForce"].min() >= 0.0
    assert res["wheel[2].contactForce"].min() >= 0.0

    p2 = res["wheel[2].contactForce"]
    i_peak = int(np.argmax(p2))
    peak_p2 = float(p2[i_peak])
    # The flat impact: well above the static load, and after the deepest point of the flat
    # meets the rail (the wheel drops into the flat, then strikes the rail at its trailing edge).
    assert peak_p2 > 1.5 * STATIC_WHEEL_LOAD
    x_peak = float(res["wheel[2].position"][i_peak])
    assert 13.2 <= x_peak <= 13.2 + 0.1
    # The front wheel has no flat: it only feels the track and the bogie pitch.
    peak_p1 = float(res["wheel[1].contactForce"].max())
    assert peak_p1 < peak_p2

    with capsys.disabled():
        print(
            "\nS1 peaks: P2 = {:.1f} kN at t = {:.4f} s (x2 = {:.3f} m), min P2 = {:.1f} kN, "
            "P1 = {:.1f} kN, rear bearing = {:.1f} kN, pad(22) = {:.1f} kN, "
            "ballast(22) = {:.1f} kN, "
            "rail(22) = {:.4f} mm".format(
                peak_p2 / 1e3,
                res["time"][i_peak],
                x_peak,
                p2.min() / 1e3,
                peak_p1 / 1e3,
                res["wheel[2].bearingForce"].max() / 1e3,
                res["monitor.padForce"].max() / 1e3,
                res["monitor.ballastForce"].max() / 1e3,
                res["monitor.railDisplacement"].max() * 1e3,
            )
        )


# --------------------------------------------------------------------------------------------
# Scenario S4 (MODEL.md check values, converged in step size).


@pytest.fixture(scope="module")
def s4_fine(fmu_path):
    return simulate(fmu_path, start_values=S4_START, stop_time=S4_STOP, output_interval=PAPER_STEP)


def test_s4_check_values(s4_fine, capsys):
    res = s4_fine
    assert float(res["time"][-1]) == pytest.approx(S4_STOP, abs=1e-9)
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), f"{name} has non-finite values"
    # The flat is on the front wheel only.
    assert np.all(res["wheel[2].flatDepth"] == 0.0)
    assert res["wheel[1].flatDepth"].max() == pytest.approx(1e-3, rel=1e-2)

    p1 = res["wheel[1].contactForce"]
    assert_rel(float(p1.max()), 221.6e3, 5e-3, "peak P1")
    assert res["time"][np.argmax(p1)] == pytest.approx(0.0727, abs=1e-3)
    assert_rel(float(p1.min()), 18.3e3, 5e-3, "min P1")
    assert_rel(float(res["wheel[2].contactForce"].max()), 127.1e3, 5e-3, "peak P2")
    assert_rel(float(res["wheel[1].bearingForce"].max()), 145.3e3, 5e-3, "peak front bearing force")
    assert_rel(float(res["wheel[1].displacement"].max()), 2.056e-3, 5e-3, "peak w_w1")

    with capsys.disabled():
        print(
            "\nS4 peaks: P1 = {:.2f} kN at t = {:.5f} s, min P1 = {:.2f} kN, P2 = {:.2f} kN, "
            "F1 = {:.2f} kN, w_w1 = {:.4f} mm".format(
                p1.max() / 1e3,
                res["time"][np.argmax(p1)],
                p1.min() / 1e3,
                res["wheel[2].contactForce"].max() / 1e3,
                res["wheel[1].bearingForce"].max() / 1e3,
                res["wheel[1].displacement"].max() * 1e3,
            )
        )


def test_s4_result_does_not_depend_on_communication_step(
    fmu_path, s4_fine, unzip_dir, model_description
):
    """The FMU sub-steps internally at <= solver.maxStep, so a 1 ms communication step must
    give the same trajectory as a 78 us one.

    The peak of P1 cannot be compared directly: a 1 ms grid samples the ~7 ms impact pulse
    next to, not at, its maximum (0.073 s vs 0.0726 s), which alone lowers the sampled peak by
    about 2 %. So the sampled 1 ms peak is only required not to exceed the true one, and the
    trajectories are compared where both runs have values: at every 1 ms point. A master of
    our own steps by 78 us and shortens the last step before each 1 ms mark to land on it
    (the FMU declares canHandleVariableCommunicationStepSize). Its peak over all its 78 us
    points must also agree with fmpy's 78 us run.
    """
    fine_peak = float(s4_fine["wheel[1].contactForce"].max())

    coarse = simulate(fmu_path, start_values=S4_START, stop_time=S4_STOP, output_interval=1e-3)
    coarse_p1 = coarse["wheel[1].contactForce"]
    assert len(coarse) == 251
    assert float(coarse_p1.max()) <= fine_peak * (1 + 1e-3)

    vr_p1 = {v.name: v.valueReference for v in model_description.modelVariables}[
        "wheel[1].contactForce"
    ]
    slave = start_slave(unzip_dir, model_description, "s4-78us", S4_START, stop_time=S4_STOP)
    try:
        t = 0.0
        at_ms = [slave.getReal([vr_p1])[0]]
        every = [at_ms[0]]
        for ms in range(1, 251):
            mark = ms * 1e-3
            while mark - t > 1e-12:
                h = min(PAPER_STEP, mark - t)
                slave.doStep(t, h)
                t += h
                every.append(slave.getReal([vr_p1])[0])
            at_ms.append(every[-1])
        slave.terminate()
    finally:
        slave.freeInstance()

    at_ms = np.array(at_ms)
    # Same trajectory at every 1 ms point, to 0.1 % of the peak force.
    worst = float(np.max(np.abs(at_ms - coarse_p1)))
    assert worst <= 1e-3 * fine_peak, f"largest difference {worst:.1f} N at 1 ms points"
    # Around the impact, 0.1 % of the local value.
    window = (coarse["time"] > 0.065) & (coarse["time"] < 0.085)
    assert np.all(np.abs(at_ms[window] - coarse_p1[window]) <= 1e-3 * np.abs(coarse_p1[window]))
    # The peak seen at 78 us steps agrees with fmpy's 78 us run.
    assert_rel(max(every), fine_peak, 1e-3, "peak P1 from the variable-step master")


# --------------------------------------------------------------------------------------------
# MODEL.md static check values through FMI (t = 0, perfect wheels).


def static_row(fmu, start_values):
    # One short step is enough: the first result row is the initialized state at t = 0.
    res = simulate(fmu, start_values=start_values, stop_time=PAPER_STEP, output_interval=PAPER_STEP)
    assert res["time"][0] == 0.0
    return res[0]


def test_static_check_values_under_the_wheels(fmu_path):
    row = static_row(fmu_path, NO_FLAT)
    for j in (1, 2):
        assert_rel(row[f"wheel[{j}].contactForce"], STATIC_WHEEL_LOAD, 1e-4, f"P{j}")
        assert_rel(row[f"wheel[{j}].bearingForce"], STATIC_BEARING_FORCE, 1e-4, f"F{j}")
        assert row[f"wheel[{j}].flatDepth"] == 0.0
    assert_rel(row["wheel[1].displacement"], 1.21798e-3, 1e-4, "w_w1")
    assert_rel(row["wheel[1].railDisplacement"], 1.10642e-3, 1e-4, "w_r(x_1)")
    assert_rel(row["bogie.displacement"], 1.34177e-3, 1e-4, "w_t")
    assert_rel(row["carBody.displacement"], 32.4897e-3, 1e-4, "w_c")
    # psi ~ 1.2e-7 rad: the two wheels stand on differently supported rail sections.
    assert 1.1e-7 < row["bogie.pitch"] < 1.3e-7


def test_static_check_values_at_sleeper_15(fmu_path):
    row = static_row(fmu_path, {**NO_FLAT, "monitor.sleeper": 15})
    assert_rel(row["monitor.padForce"], 50.347e3, 1e-4, "pad force at sleeper 15")
    assert_rel(row["monitor.ballastForce"], 63.629e3, 1e-4, "ballast force at sleeper 15")
    assert_rel(row["monitor.railDisplacement"], 1.16898e-3, 1e-4, "rail at sleeper 15")
    assert_rel(row["monitor.sleeperDisplacement"], 0.74942e-3, 1e-4, "sleeper 15")
    assert_rel(row["monitor.ballastDisplacement"], 0.47278e-3, 1e-4, "ballast at sleeper 15")


@pytest.mark.parametrize(
    "sleeper, pad, ballast",
    [(13, 11.727e3, 6.138e3), (16, 50.297e3, 62.782e3), (18, 16.870e3, 13.559e3)],
)
def test_static_pad_and_ballast_forces_along_the_track(fmu_path, sleeper, pad, ballast):
    # The monitored sleeper really selects a sleeper: neighbours carry different loads.
    row = static_row(fmu_path, {**NO_FLAT, "monitor.sleeper": sleeper})
    assert_rel(row["monitor.padForce"], pad, 1e-4, f"pad force at sleeper {sleeper}")
    assert_rel(row["monitor.ballastForce"], ballast, 1e-4, f"ballast force at sleeper {sleeper}")


def test_moving_start_rates_at_t0(fmu_path):
    """At 70 km/h the initial state is the static shape with rates v * dy/dx_0: same
    displacements as standing still, but the rail ahead of the front wheel is being pressed
    down (pad compressing, pad force above static) and behind the rear wheel it springs back
    (pad force below static)."""
    moving = {"wheel[2].flat[1].depth": 0.0, "speed": 70 / 3.6}
    for sleeper, sign in ((18, +1), (13, -1)):  # x = 10.8 m ahead of x_1 = 10 m; 7.8 m behind x_2
        still = static_row(fmu_path, {**NO_FLAT, "monitor.sleeper": sleeper})
        rolling = static_row(fmu_path, {**moving, "monitor.sleeper": sleeper})
        for name in ("monitor.railDisplacement", "monitor.sleeperDisplacement",
                     "monitor.ballastDisplacement", "wheel[1].displacement"):
            assert_rel(rolling[name], still[name], 1e-9, f"{name} at sleeper {sleeper}")
        pad = still["monitor.padForce"]
        change = (rolling["monitor.padForce"] - pad) / pad
        assert sign * change > 0.01, f"pad force at sleeper {sleeper} changed by {change:.3%}"
        assert abs(change) < 0.1


# --------------------------------------------------------------------------------------------
# FMI behaviour through FMU2Slave: errors are statuses and log lines, never crashes.


def test_wrong_guid_is_refused_and_logged(unzip_dir, model_description):
    # The GUID contains printf directives: the FMU must log it as text, never use it as a
    # format (with fmpy's formatting proxy, %n would write through a garbage pointer).
    bad_guid = "{%s%n%s-not-the-guid}"
    slave = new_slave(unzip_dir, model_description, "wrong-guid", guid=bad_guid)
    with pytest.raises(Exception, match="Failed to instantiate"):
        slave.instantiate(callbacks=LOG.callbacks)
    slave.freeLibrary()
    errors = LOG.errors_of("wrong-guid")
    assert errors, "no error was logged for a wrong GUID"
    assert any(bad_guid in r[3] for r in errors), errors


def test_state_machine_errors_leave_the_process_usable(unzip_dir, model_description, value_refs):
    name = "bad calls %s%n"  # printf directives in the instance name must be passed through as text
    slave = new_slave(unzip_dir, model_description, name)
    slave.instantiate(callbacks=LOG.callbacks)
    try:
        # DoStep before initialization.
        with pytest.raises(FMICallException) as exc:
            slave.doStep(0.0, 1e-3)
        assert exc.value.status == 3  # fmi2Error
        errors = LOG.errors_of(name)
        assert len(errors) == 1, LOG.records
        assert errors[0][0] == name  # the instance name arrives literally
        assert errors[0][2] == "logStatusError"

        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()

        # A fixed parameter cannot change after initialization.
        with pytest.raises(FMICallException):
            slave.setReal([value_refs["vehicle.wheelMass"]], [600.0])
        assert len(LOG.errors_of(name)) == 2
        assert "vehicle.wheelMass" in LOG.errors_of(name)[-1][3]

        # currentCommunicationPoint differs from the FMU's time.
        with pytest.raises(FMICallException):
            slave.doStep(0.5, 1e-3)
        assert len(LOG.errors_of(name)) == 3
        # A step size that is zero or negative.
        for h in (0.0, -1e-3):
            with pytest.raises(FMICallException):
                slave.doStep(0.0, h)
        assert len(LOG.errors_of(name)) == 5
    finally:
        slave.freeInstance()

    # The process is alive and a fresh instance computes the correct statics and steps on.
    fresh = start_slave(unzip_dir, model_description, "after errors", NO_FLAT)
    try:
        p1 = value_refs["wheel[1].contactForce"]
        assert_rel(fresh.getReal([p1])[0], STATIC_WHEEL_LOAD, 1e-4, "P1 of a fresh instance")
        t = 0.0
        for _ in range(10):
            fresh.doStep(t, 1e-3)
            t += 1e-3
        # A perfect wheel at 70 km/h stays within 0.5 % of the static load (MODEL.md).
        assert_rel(fresh.getReal([p1])[0], STATIC_WHEEL_LOAD, 5e-3, "P1 after 10 ms")
        fresh.terminate()
    finally:
        fresh.freeInstance()
    assert LOG.errors_of("after errors") == []


def test_interleaved_instances_give_identical_results(unzip_dir, model_description, fmu_path):
    """No state is shared between instances: two S4 instances and one S1 instance stepped in
    turn in one process match each other and a run of their own."""
    outs = output_refs(model_description)
    a = start_slave(unzip_dir, model_description, "S4 a", S4_START)
    b = start_slave(unzip_dir, model_description, "S4 b", S4_START)
    c = start_slave(unzip_dir, model_description, "S1 c")
    rows = {"a": [], "b": [], "c": []}
    try:
        t, h = 0.0, 1e-3
        for _ in range(100):
            for key, slave in (("a", a), ("b", b), ("c", c)):
                slave.doStep(t, h)
                rows[key].append(slave.getReal(outs))
            t += h
    finally:
        for slave in (a, b, c):
            slave.freeInstance()
    ra, rb, rc = (np.array(rows[k]) for k in "abc")
    assert np.all(np.isfinite(ra)) and np.all(np.isfinite(rc))
    np.testing.assert_array_equal(ra, rb)
    # The S1 instance really ran a different case (otherwise the comparisons are empty).
    assert not np.allclose(ra, rc)

    # Each matches a run alone in fmpy's own master at the same communication step.
    names = [v.name for v in model_description.modelVariables if v.causality == "output"]
    for key, start_values in (("a", S4_START), ("c", {})):
        alone = simulate(fmu_path, start_values=start_values, stop_time=0.1, output_interval=1e-3)
        expected = np.array([[alone[n][i] for n in names] for i in range(1, 101)])
        # fmpy steps to the points (n + 1) h, this master accumulates t += h, so the step sizes
        # differ in their last bit. Round-off level only: per output, 1e-10 of its largest
        # magnitude (a pad force passing through zero differs in its last digits).
        scale = np.max(np.abs(expected), axis=0)
        assert np.all(np.abs(np.array(rows[key]) - expected) <= 1e-10 * scale), key


def test_fmu_extracted_to_a_path_with_spaces(fmu_path, tmp_path):
    # fmpy passes the resources as a file: URI, so the spaces arrive as %20.
    target = tmp_path / "dir with spaces" / "Vehicle Track"
    target.mkdir(parents=True)
    unzipped = fmpy.extract(str(fmu_path), str(target))
    assert "%20" in Path(unzipped, "resources").as_uri()
    here = simulate(unzipped, start_values=S4_START, stop_time=0.02, output_interval=1e-3)
    reference = simulate(fmu_path, start_values=S4_START, stop_time=0.02, output_interval=1e-3)
    assert len(here) == 21
    for name in reference.dtype.names:
        np.testing.assert_array_equal(here[name], reference[name], err_msg=name)
    assert_rel(here["wheel[1].contactForce"][0], STATIC_WHEEL_LOAD, 1e-4, "P1(0)")


# --------------------------------------------------------------------------------------------
# Bad parameters and leaving the modelled track.


def initialize_with(unzip_dir, model_description, name, values):
    """Try to set values and initialize; returns the FMICallException raised, or None."""
    slave = new_slave(unzip_dir, model_description, name)
    slave.instantiate(callbacks=LOG.callbacks)
    try:
        slave.setupExperiment(startTime=0.0)
        set_values(slave, model_description, values)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
    except FMICallException as e:
        return e
    finally:
        slave.freeInstance()
    return None


def test_negative_wheel_mass_is_an_error_naming_the_variable(unzip_dir, model_description):
    # Accepted or refused at the set call, a negative mass must not get past initialization.
    err = initialize_with(unzip_dir, model_description, "neg mass", {"vehicle.wheelMass": -1.0})
    assert err is not None and err.status == 3
    errors = LOG.errors_of("neg mass")
    assert errors and any("vehicle.wheelMass" in r[3] for r in errors), LOG.of("neg mass")


def test_out_of_range_sleeper_count_is_refused_by_the_set_call(
    unzip_dir, model_description, value_refs
):
    # 10**9 sleepers would allocate gigabytes; the declared max bounds it at the set call.
    slave = new_slave(unzip_dir, model_description, "huge N")
    slave.instantiate(callbacks=LOG.callbacks)
    try:
        slave.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException) as exc:
            slave.setInteger([value_refs["track.sleeperCount"]], [10**9])
        assert exc.value.status == 3
        errors = LOG.errors_of("huge N")
        assert len(errors) == 1 and "track.sleeperCount" in errors[0][3], LOG.of("huge N")
    finally:
        slave.freeInstance()


def test_solver_method_is_an_fmi_enumeration(model_description):
    # FMI 2.0 2.2.3: a SimpleType with the items, referred to by declaredType; fmpy reads both.
    var = next(v for v in model_description.modelVariables if v.name == "solver.method")
    assert var.type == "Enumeration" and var.causality == "parameter"
    assert var.declaredType.name == "SolverMethod"
    assert {item.name: int(item.value) for item in var.declaredType.items} == {
        "rk4": 1,
        "exponential": 2,
    }
    assert int(var.start) == 1


def test_solver_method_values_other_than_its_items_are_refused_by_the_set_call(
    unzip_dir, model_description, value_refs
):
    slave = new_slave(unzip_dir, model_description, "bad method")
    slave.instantiate(callbacks=LOG.callbacks)
    try:
        slave.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException) as exc:
            slave.setInteger([value_refs["solver.method"]], [3])
        assert exc.value.status == 3
        errors = LOG.errors_of("bad method")
        assert len(errors) == 1 and "solver.method" in errors[0][3], LOG.of("bad method")
        assert "rk4 = 1, exponential = 2" in errors[0][3]
        slave.setInteger([value_refs["solver.method"]], [1])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        assert slave.getInteger([value_refs["solver.method"]]) == [1]
    finally:
        slave.freeInstance()


def test_exponential_method_gives_the_converged_s4_peaks_at_the_paper_step(fmu_path):
    # solver.method = exponential (2) with K = 4N = 400 modes at 78 us (RK4 would need 17 us):
    # MODEL.md's values converged in the mode count, within 0.1 % (the 78 us output grid).
    start = {**S4_START, "solver.method": 2, "track.modeCount": 400}
    result = fmpy.simulate_fmu(
        str(fmu_path),
        start_values=start,
        stop_time=S4_STOP,
        output_interval=PAPER_STEP,
        output=["wheel[1].contactForce", "wheel[2].contactForce"],
    )
    assert_rel(result["wheel[1].contactForce"].max(), 219.97e3, 1e-3, "peak P1")
    assert_rel(result["wheel[2].contactForce"].max(), 127.28e3, 1e-3, "peak P2")


def test_negative_max_step_is_an_error_naming_the_variable(unzip_dir, model_description):
    err = initialize_with(unzip_dir, model_description, "bad step", {"solver.maxStep": -1e-5})
    assert err is not None
    assert any("solver.maxStep" in r[3] for r in LOG.errors_of("bad step")), LOG.of("bad step")


def test_running_off_the_fixed_rail_is_a_discard_not_nan(unzip_dir, model_description):
    # track.travelling = false, the paper's fixed rail: (N + 1) l_s = 60.6 m; from x_0 = 59 m at
    # 70 km/h the front wheel reaches the end after (60.6 - 59) / 19.444 = 0.0823 s. The step
    # that gets there integrates up to the end and returns fmi2Discard (FMI.md "When a run
    # cannot go on"); no output is ever NaN and no wheel is ever past the rail.
    outs = output_refs(model_description)
    x1 = {v.name: v.valueReference for v in model_description.modelVariables}["wheel[1].position"]
    slave = start_slave(
        unzip_dir, model_description, "off track",
        {"vehicle.initialPosition": 59.0, "track.travelling": False},
    )
    try:
        t, h = 0.0, 1e-3
        failed_at = None
        while t < 0.2:
            try:
                slave.doStep(t, h)
            except FMICallException as e:
                assert e.status == 2  # fmi2Discard, not fmi2Error
                failed_at = t
                break
            t += h
            values = slave.getReal(outs)
            assert np.all(np.isfinite(values)), f"non-finite outputs at t = {t}"
            assert slave.getReal([x1])[0] <= 60.6
        assert failed_at is not None, "the wheel left the rail without a Discard"
        assert 0.081 <= failed_at <= 0.083
        assert LOG.errors_of("off track") == [], LOG.of("off track")
        assert slave.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(
            (60.6 - 59.0) / (70 / 3.6), abs=1e-9)
        after = slave.getReal(outs)
        assert np.all(np.isfinite(after))
        assert slave.getReal([x1])[0] == pytest.approx(60.6, abs=1e-9)
    finally:
        slave.freeInstance()


def test_the_travelling_window_runs_on_where_the_fixed_rail_ends(unzip_dir, model_description):
    # The same start with the default track.travelling = true: the window follows the vehicle
    # and the wheel passes 60.6 m without any refusal.
    x1 = {v.name: v.valueReference for v in model_description.modelVariables}["wheel[1].position"]
    slave = start_slave(unzip_dir, model_description, "past end", {"vehicle.initialPosition": 59.0})
    try:
        t, h = 0.0, 1e-3
        for _ in range(200):
            slave.doStep(t, h)
            t += h
        assert slave.getReal([x1])[0] == pytest.approx(59.0 + 0.2 * 70 / 3.6, abs=1e-9)
        assert LOG.errors_of("past end") == []
    finally:
        slave.freeInstance()
