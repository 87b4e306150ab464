"""Robustness at the C interface: absurd parameters are refused with the variable's name (never a
huge allocation or a hang), and non-finite inputs between steps are refused and leave the
instance as if it had never seen them (see robustness.py)."""

import math
from ctypes import byref

import pytest
from robustness import (
    FAILING_STEP,
    FAILING_STEP_MESSAGE,
    RUNAWAY_SPEED,
    SMALL,
    SMALL_FOR,
    H,
    error_lines,
    fresh_name,
    outputs,
    run_steps,
)

import fmi_ctypes as F
from fmi_ctypes import ERROR, OK, Instance, Model, int_array, real_array, vr_array

# ============================================================================================
# 3. Absurd parameters: refused with the variable's name, never a huge allocation or a hang.


NON_FINITE = [math.nan, math.inf, -math.inf]
BAD_INTEGERS = [0, -1, 10**9, -(2**31), 2**31 - 1]
# Physical quantities that must be > 0 (a zero or negative value has no meaning); dampings and
# flat geometry may be 0, flat positions are arbitrary rolled distances.
MUST_BE_POSITIVE = (
    "Mass",
    "Inertia",
    "Stiffness",
    "wheelRadius",
    "hertzCoefficient",
    "sleeperSpacing",
    "maxStep",
    "WheelDistance",
)


def attempt(model, log, values, h=H):
    """Set `values` on a small set-up and initialize and step once. Returns (phase, status,
    error messages): phase is where it stopped ("set", "exit", "step") or "ran"."""
    inst = Instance(model, log, fresh_name("param"))
    try:
        assert inst.setup() == OK
        assert inst.set(SMALL_FOR[model.identifier]) == OK
        status = inst.set(values)
        if status != OK:
            return "set", status, [r[4] for r in log.errors_of(inst.name)]
        assert inst.lib.fmi2EnterInitializationMode(inst.c) == OK
        status = inst.lib.fmi2ExitInitializationMode(inst.c)
        if status != OK:
            return "exit", status, [r[4] for r in log.errors_of(inst.name)]
        status = inst.step(h)
        if status != OK:
            return "step", status, [r[4] for r in log.errors_of(inst.name)]
        outputs = inst.get_reals(model.names("output"))
        assert all(math.isfinite(v) for v in outputs), outputs
        return "ran", OK, []
    finally:
        inst.free()


@pytest.mark.parametrize(
    "name,value,phase,function",
    [
        ("track.sleeperCount", 10**9, "set", "fmi2SetInteger"),
        ("track.modeCount", 10**9, "set", "fmi2SetInteger"),
        ("solver.maxStep", 1e-300, "exit", "fmi2ExitInitializationMode"),
        # The RK4 stability limit of the fastest rail mode: refused, not a divergence later.
        ("solver.maxStep", 1.0, "exit", "fmi2ExitInitializationMode"),
        ("solver.maxStep", math.nan, "set", "fmi2SetReal"),
        ("vehicle.carBodyMass", math.inf, "set", "fmi2SetReal"),
        ("vehicle.carBodyMass", -1.0, "exit", "fmi2ExitInitializationMode"),
        ("vehicle.carBodyMass", 0.0, "exit", "fmi2ExitInitializationMode"),
        ("vehicle.carBodyMass", 1e300, "exit", "fmi2ExitInitializationMode"),
    ],
)
def test_absurd_parameter_is_refused_with_its_name(vt, log, name, value, phase, function):
    peak_before = F.proc_status_kib("VmHWM")
    got_phase, status, errors = attempt(vt, log, {name: value})
    assert (got_phase, status) == (phase, ERROR), errors
    assert len(errors) == 1 and errors[0].startswith(function) and name in errors[0], errors
    # Nothing was allocated for 10**9 sleepers or modes, nor 1e300 / 1e-300 s worth of steps.
    assert F.proc_status_kib("VmHWM") - peak_before < 50_000


def test_divergence_fails_the_step_and_reset_recovers(vt, log):
    # A plausible but far too light wheel (0.5 kg: contact and primary suspension vibrate beyond
    # RK4's stability limit at solver.maxStep) passes initialization and diverges: a clear
    # error within the first steps, the instance in the error state, and fmi2Reset + sane
    # values give a working instance again.
    inst = Instance(vt, log, fresh_name("light"))
    assert inst.set({**SMALL, "vehicle.wheelMass": 0.5}) == OK
    assert inst.lib.fmi2EnterInitializationMode(inst.c) == OK
    assert inst.lib.fmi2ExitInitializationMode(inst.c) == OK
    status = OK
    for _ in range(200):
        status = inst.step(H)
        if status != OK:
            break
    assert status == ERROR
    assert error_lines(log, inst.name, "fmi2DoStep", "diverged")
    assert inst.step(H) == ERROR  # error state: fmi2DoStep is not allowed any more
    assert error_lines(log, inst.name, "fmi2DoStep is not allowed in state error")
    assert inst.lib.fmi2Reset(inst.c) == OK
    inst.start(SMALL)
    assert inst.step(H) == OK
    assert 5e4 < inst.get_reals(["wheel[1].contactForce"])[0] < 2e5
    inst.free()


def test_largest_declared_track_is_small_in_memory(vt, log):
    # The largest N and K the variable ranges and the RK4 limit allow (solver.maxStep at its
    # 1e-8 s floor): the model's storage grows like N + K, so this stays a few MB.
    peak_before = F.proc_status_kib("VmHWM")
    values = {
        "track.sleeperCount": 10000,
        "track.modeCount": 40000,
        "solver.maxStep": 1e-8,
        "vehicle.initialPosition": 3.0,
    }
    assert attempt(vt, log, values, h=1e-8) == ("ran", OK, [])
    assert F.proc_status_kib("VmHWM") - peak_before < 100_000


def test_a_step_needing_too_many_rk4_steps_is_refused_not_run(vt, log):
    # 1 s at solver.maxStep = 1e-8 s would be 1e8 RK4 steps of a 40-mode track: refused at once.
    inst = Instance(vt, log, fresh_name("long"))
    inst.start({**SMALL, "solver.maxStep": 1e-8, "speed": 0.0})
    assert inst.step(1.0) == ERROR
    assert error_lines(log, inst.name, "fmi2DoStep")
    inst.free()


def sweep_values(kind, start):
    if kind in ("Integer", "Enumeration"):
        return BAD_INTEGERS
    if kind == "Boolean":
        return [True, False]  # a Boolean has no absurd value: both run
    return NON_FINITE + [0.0, -abs(start) if start else -1.0, 1e300, -1e300]


@pytest.mark.parametrize("model_name", ["VehicleTrack", "Track", "Vehicle"])
def test_every_parameter_with_absurd_values(unzipped, log, model_name):
    """Every parameter of every FMU with NaN, +-inf, 0, negative, +-1e300 (Integers: 0, -1,
    10**9, INT_MIN, INT_MAX). Each value is refused with the variable's name at the Set call or
    at fmi2ExitInitializationMode, or runs with finite outputs, or (huge stiff values) fails at
    the first step with a divergence message: never a crash, a hang or a huge allocation."""
    model = Model(unzipped[model_name])
    starts = parameter_starts(model)
    peak_before = F.proc_status_kib("VmHWM")
    count = 0
    for name in model.names("parameter"):
        kind = model.variables[name][1]
        for value in sweep_values(kind, starts[name]):
            phase, status, errors = attempt(model, log, {name: value})
            count += 1
            what = f"{model_name}: {name} = {value!r}"
            if kind == "Real" and not math.isfinite(value):
                assert phase == "set" and name in errors[0], (what, phase, errors)
            elif kind == "Integer" and name == "monitor.sleeper":
                # Any integer names a sleeper of the line (the window travels): it runs.
                assert phase == "ran" and status == OK, (what, phase, errors)
            elif kind == "Integer" and name == "detector.cribCount" and value == 0:
                # 0 cribs is no detector, the default: it runs.
                assert phase == "ran" and status == OK, (what, phase, errors)
            elif name.startswith("track.defect[") and name.endswith("].sleeper"):
                # 0 leaves the slot unused and any sleeper of the line may be defective: it
                # runs, or is refused (beyond the line's bound) with its name, as below.
                assert phase in ("ran", "set", "exit"), (what, phase, errors)
            elif name.startswith("track.defect["):
                # The slot's sleeper is 0 (unused) in this sweep, and an unused slot's values
                # are not read: it runs, or is refused with its name (non-finite values at
                # the Set call).
                assert phase in ("ran", "set", "exit"), (what, phase, errors)
            elif name == "track.profile.seed" and value >= 0:
                # Any seed from 0 up draws a profile: it runs.
                assert phase == "ran" and status == OK, (what, phase, errors)
            elif name == "track.profile.spectrum" and value == 0:
                # 0 is the enumeration's `none`, the default (a perfect rail): it runs.
                assert phase == "ran" and status == OK, (what, phase, errors)
            elif kind == "Boolean":
                assert phase == "ran" and status == OK, (what, phase, errors)
            elif kind in (
                "Integer",
                "Enumeration",
            ):  # every value in BAD_INTEGERS is outside the declared range or no item
                assert phase == "set" and name in errors[0], (what, phase, errors)
            elif value <= 0 and any(word in name for word in MUST_BE_POSITIVE):
                assert phase == "exit" and name in errors[0], (what, phase, errors)
            elif value < 0 and "Damping" in name:
                assert phase == "exit" and name in errors[0], (what, phase, errors)
            if phase in ("set", "exit"):
                assert status == ERROR and len(errors) == 1, (what, errors)
                assert phase == "set" or errors[0].startswith("fmi2ExitInitializationMode"), errors
                # The refusal names the variable, or for a geometry that does not fit, the
                # quantity that is out of bounds because of it.
                # (A wheel's polygon slots and the track's defect slots are passed without the
                # unused ones, so a refusal names the slot by its place among those in use.)
                polygon = name.split(".polygon[")[0] + ".polygon[" if ".polygon[" in name else None
                if name.startswith("track.defect["):
                    polygon = "track.defect["
                assert (
                    name in errors[0]
                    or "vehicle.initialPosition" in errors[0]
                    or "track.modeCount" in errors[0]
                    or (polygon is not None and polygon in errors[0])
                ), (what, errors)
            elif phase == "step":
                assert status == ERROR and len(errors) == 1 and "diverged" in errors[0], (
                    what,
                    errors,
                )
    assert F.proc_status_kib("VmHWM") - peak_before < 50_000
    # 7 values per Real, 2 per Boolean and 5 per Integer or Enumeration parameter.
    per_kind = {"Real": 7, "Boolean": 2}
    assert count == sum(per_kind.get(model.variables[n][1], 5) for n in model.names("parameter"))
    assert count >= 50


def parameter_starts(model):
    import xml.etree.ElementTree as ET

    root = ET.parse(model.dir / "modelDescription.xml").getroot()
    starts = {}
    for sv in root.find("ModelVariables"):
        child = next(iter(sv))
        start = child.get("start", "0")
        starts[sv.get("name")] = {"true": 1.0, "false": 0.0}.get(start, None)
        if starts[sv.get("name")] is None:
            starts[sv.get("name")] = float(start)
    return starts


# ============================================================================================
# 4. Non-finite inputs while stepping: refused, and the instance is as if it had never seen them.


@pytest.mark.parametrize(
    "model_name,name,value",
    [
        ("VehicleTrack", "speed", math.nan),
        ("VehicleTrack", "speed", math.inf),
        ("VehicleTrack", "acceleration", math.nan),
        ("VehicleTrack", "wheel[1].slipVelocity", -math.inf),
        ("Track", "wheel[1].treadDisplacement", math.inf),
        ("Track", "wheel[2].position", math.nan),
        ("Vehicle", "wheel[1].contactForce", -math.inf),
    ],
)
def test_bad_input_between_steps_changes_nothing(unzipped, log, model_name, name, value):
    model = Model(unzipped[model_name])
    small = SMALL_FOR[model_name]
    clean = Instance(model, log, fresh_name("clean")).start(small)
    dirty = Instance(model, log, fresh_name("dirty")).start(small)
    run_steps(clean, 3)
    run_steps(dirty, 3)
    saved = dirty.get_state()

    before = len(log.errors_of(dirty.name))
    status = dirty.lib.fmi2SetReal(dirty.c, vr_array([model.vr(name)]), 1, real_array([value]))
    assert status == ERROR
    errors = log.errors_of(dirty.name)[before:]
    assert len(errors) == 1 and errors[0][4].startswith("fmi2SetReal") and name in errors[0][4], (
        errors
    )
    # A non-finite derivative of the same input is refused the same way.
    if model.can_interpolate_inputs:
        status = dirty.lib.fmi2SetRealInputDerivatives(
            dirty.c, vr_array([model.vr(name)]), 1, int_array([1]), real_array([value])
        )
        assert status == ERROR and name in log.errors_of(dirty.name)[-1][4]

    # Good inputs afterwards: the same steps give bit-identical outputs.
    assert run_steps(dirty, 3) == run_steps(clean, 3)
    # Rollback to the state saved before the bad input, and the same steps again.
    assert dirty.lib.fmi2SetFMUstate(dirty.c, saved) == OK
    dirty.time -= 3 * H
    assert run_steps(dirty, 3) == outputs(clean)
    dirty.free_state(saved)
    clean.free()
    dirty.free()


def test_rollback_after_a_failed_step(vt, log):
    # The error state after a failed fmi2DoStep (wheel driven off the rail) is left with
    # fmi2SetFMUstate, and the run continues exactly like one that never failed.
    clean = Instance(vt, log, fresh_name("clean")).start(SMALL)
    failing = Instance(vt, log, fresh_name("fail")).start(SMALL)
    run_steps(clean, 2)
    run_steps(failing, 2)
    saved = failing.get_state()
    data = failing.serialize(saved)
    assert failing.set({"speed": RUNAWAY_SPEED}) == OK
    assert failing.lib.fmi2DoStep(failing.c, failing.time, FAILING_STEP, 1) == ERROR
    assert error_lines(log, failing.name, "fmi2DoStep", FAILING_STEP_MESSAGE)
    assert failing.step(H) == ERROR  # error state
    assert failing.lib.fmi2SetFMUstate(failing.c, saved) == OK
    expected = run_steps(clean, 4)
    assert run_steps(failing, 4) == expected
    # The same from the serialized bytes, on a third instance that never ran.
    third = Instance(vt, log, fresh_name("third"))
    restored = F.fmi2FMUstate()
    assert vt.lib.fmi2DeSerializeFMUstate(third.c, data, len(data), byref(restored)) == OK
    assert vt.lib.fmi2SetFMUstate(third.c, restored) == OK
    third.time = 2 * H
    assert run_steps(third, 4) == expected
    third.free_state(restored)
    failing.free_state(saved)
    for inst in (clean, failing, third):
        inst.free()
