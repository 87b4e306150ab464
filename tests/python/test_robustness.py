"""Robustness of the packaged FMUs at the C interface: every exported function in every state,
NULL and nonsense arguments, absurd parameters, non-finite inputs, threads, many life cycles,
log hygiene and random serialized states.

The binary is called through ctypes (fmi_ctypes.py), not fmpy: fmpy checks states and
arguments itself, and these tests must reach the binary with exactly what a careless or
hostile importer would pass. Expected outcomes come from FMI 2.0 (§2.1, the state table of
§4.2.4), written out here independently of the implementation's own state masks.

The tracks are small (N = K = 10 sleepers and modes, 6.6 m of rail, front wheel at 3 m) so that
the whole file runs in well under a minute.
"""

import ctypes
import math
import random
import shutil
import struct
import subprocess
import threading
import time
from ctypes import byref, c_char_p, c_double, c_int, c_size_t
from pathlib import Path

import pytest

import fmi_ctypes as F
from fmi_ctypes import DISCARD, ERROR, OK, Instance, Log, Model, int_array, real_array, vr_array

REPO_ROOT = Path(__file__).resolve().parents[2]

# A small track: rail (N + 1) * 0.6 m = 6.6 m long, front wheel at 3 m, the rear one 1.25 m
# behind it; the window travels with the vehicle.
SMALL = {
    "track.sleeperCount": 10,
    "track.modeCount": 10,
    "vehicle.initialPosition": 3.0,
    "monitor.sleeper": 5,
}
SMALL_TRACK = {"track.sleeperCount": 10, "track.modeCount": 10, "monitor.sleeper": 5}
H = 1e-3  # communication step used throughout (13 RK4 steps of 78 us)

# A speed set before the failing step, and that step: 1000 s needs more RK4 steps than one
# call may take, so fmi2DoStep refuses it with fmi2Error (the window travels: no speed drives
# the wheels off the rail).
RUNAWAY_SPEED = 100.0
FAILING_STEP = 1e3
FAILING_STEP_MESSAGE = "RK4 steps"


@pytest.fixture(scope="module")
def log():
    return Log()


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    root = tmp_path_factory.mktemp("robustness")
    return {m: F.extract(m, root / m) for m in ("VehicleTrack", "Vehicle", "Track")}


@pytest.fixture(scope="module")
def vt(unzipped):
    return Model(unzipped["VehicleTrack"])


@pytest.fixture(scope="module")
def track(unzipped):
    return Model(unzipped["Track"])


@pytest.fixture(scope="module")
def vehicle(unzipped):
    return Model(unzipped["Vehicle"])


_names = iter(range(10**9))


def fresh_name(prefix):
    """Unique instance names, so that log records of different cases never mix."""
    return f"{prefix}-{next(_names)}"


def error_lines(log, name, *needles):
    """The error log lines of `name` that contain every needle."""
    return [r for r in log.errors_of(name) if all(n in r[4] for n in needles)]


# ============================================================================================
# 1. Every exported function in every state (FMI 2.0 §4.2.4).

INST, INIT, STEP, TERM, ERR_STEP, ERR_INIT, RESET = (
    "instantiated",
    "initializationMode",
    "stepComplete",
    "terminated",
    "error after a failed step",
    "error after a failed initialization",
    "instantiated after fmi2Reset",
)
STATES = [INST, INIT, STEP, TERM, ERR_STEP, ERR_INIT, RESET]
# The name the FMU reports for each state in its "not allowed in state ..." messages.
STATE_NAMES = {
    INST: "instantiated",
    INIT: "initializationMode",
    STEP: "stepComplete",
    TERM: "terminated",
    ERR_STEP: "error",
    ERR_INIT: "error",
    RESET: "instantiated",
}


def reach(model, log, state):
    """A fresh instance in `state`, reached the way a master would."""
    inst = Instance(model, log, fresh_name("sm"), logging_on=False)
    if state == ERR_INIT:
        # Fewer rail modes than sleepers: accepted by SetInteger (within its declared range),
        # refused when the model is built (monitor.sleeper 50 marks the instance).
        assert inst.set({**SMALL, "monitor.sleeper": 50, "track.modeCount": 5}) == OK
        assert inst.lib.fmi2EnterInitializationMode(inst.c) == OK
        assert inst.lib.fmi2ExitInitializationMode(inst.c) == ERROR
        assert error_lines(log, inst.name, "fmi2ExitInitializationMode", "track.modeCount")
        return inst
    assert inst.set(SMALL) == OK
    if state == INST:
        return inst
    assert inst.lib.fmi2EnterInitializationMode(inst.c) == OK
    if state == INIT:
        return inst
    assert inst.lib.fmi2ExitInitializationMode(inst.c) == OK
    assert inst.step(H) == OK
    if state == STEP:
        return inst
    if state == TERM:
        assert inst.lib.fmi2Terminate(inst.c) == OK
    elif state == ERR_STEP:
        assert inst.set({"speed": RUNAWAY_SPEED}) == OK
        assert inst.lib.fmi2DoStep(inst.c, inst.time, FAILING_STEP, 1) == ERROR
        assert error_lines(log, inst.name, "fmi2DoStep", FAILING_STEP_MESSAGE)
    elif state == RESET:
        assert inst.lib.fmi2Reset(inst.c) == OK
    return inst


ALL = set(STATES)
GETTABLE = {INIT, STEP, TERM, ERR_STEP, ERR_INIT}
SETTABLE = {INST, INIT, STEP, RESET}
# FMI 2.0 §4.2.4, the table of allowed calls, for the states reachable here (stepInProgress,
# stepFailed and stepCanceled never occur: fmi2DoStep is synchronous).
ALLOWED = {
    "fmi2SetDebugLogging": ALL,
    "fmi2FreeInstance": ALL,
    "fmi2SetupExperiment": {INST, RESET},
    "fmi2EnterInitializationMode": {INST, RESET},
    "fmi2ExitInitializationMode": {INIT},
    "fmi2Terminate": {STEP},
    "fmi2Reset": ALL,
    "fmi2GetReal": GETTABLE,
    "fmi2GetInteger": GETTABLE,
    "fmi2GetBoolean": GETTABLE,
    "fmi2GetString": GETTABLE,
    "fmi2SetReal": SETTABLE,
    "fmi2SetInteger": SETTABLE,
    "fmi2SetBoolean": SETTABLE,
    "fmi2SetString": SETTABLE,
    "fmi2GetFMUstate": ALL,
    "fmi2SetFMUstate": ALL,
    "fmi2FreeFMUstate": ALL,
    "fmi2SerializedFMUstateSize": ALL,
    "fmi2SerializeFMUstate": ALL,
    "fmi2DeSerializeFMUstate": ALL,
    "fmi2GetDirectionalDerivative": GETTABLE,
    "fmi2SetRealInputDerivatives": SETTABLE,
    "fmi2GetRealOutputDerivatives": {STEP, TERM, ERR_STEP, ERR_INIT},
    "fmi2DoStep": {STEP},
    "fmi2CancelStep": set(),  # stepInProgress only
    "fmi2GetStatus": {STEP, TERM},
    "fmi2GetRealStatus": {STEP, TERM},
    "fmi2GetIntegerStatus": {STEP, TERM},
    "fmi2GetBooleanStatus": {STEP, TERM},
    "fmi2GetStringStatus": {STEP, TERM},
}


def own_state(inst, ctx):
    """An FMUstate of `inst` itself (legal in every state here), freed after the case."""
    state = inst.get_state()
    ctx["states"].append(state)
    return state


def own_serialized(inst, ctx):
    state = own_state(inst, ctx)
    data = inst.serialize(state)
    ctx["buffer"] = ctypes.create_string_buffer(data, len(data))
    return ctx["buffer"], len(data)


def serialize_args(inst, ctx):
    state = own_state(inst, ctx)
    size = len(inst.serialize(state))
    ctx["buffer"] = ctypes.create_string_buffer(size)
    return (inst.c, state, ctx["buffer"], size)


def deserialize_args(inst, ctx):
    buffer, size = own_serialized(inst, ctx)
    target = F.fmi2FMUstate()
    ctx["states"].append(target)
    return (inst.c, buffer, size, byref(target))


def free_state_args(inst, ctx):
    state = inst.get_state()
    ctx["states"].append(state)  # freed after the case if the call was refused
    return (inst.c, byref(state))


# (function, args factory, kind of outcome when allowed). The arguments are valid ones, so an
# allowed call has no reason to fail. Kinds other than OK are the standard's answers for what
# these FMUs do not have: Discard for status kinds that do not exist for a synchronous
# fmi2DoStep, Error for a feature the FMU does not declare.
def call_table(model):
    speed = model.vr("speed")
    out = model.vr("wheel[1].contactForce")
    sleeper = model.vr("monitor.sleeper")
    rows = [
        ("fmi2SetDebugLogging", lambda i, x: (i.c, 0, 0, None), OK),
        ("fmi2FreeInstance", lambda i, x: (i.c,), None),
        ("fmi2SetupExperiment", lambda i, x: (i.c, 0, 0.0, 0.0, 1, 1.0), OK),
        ("fmi2EnterInitializationMode", lambda i, x: (i.c,), OK),
        ("fmi2ExitInitializationMode", lambda i, x: (i.c,), OK),
        ("fmi2Terminate", lambda i, x: (i.c,), OK),
        ("fmi2Reset", lambda i, x: (i.c,), OK),
        ("fmi2GetReal", lambda i, x: (i.c, vr_array([out, speed]), 2, real_array([0, 0])), OK),
        ("fmi2GetInteger", lambda i, x: (i.c, vr_array([sleeper]), 1, int_array([0])), OK),
        # No Boolean or String variables exist: nvr = 0 with real buffers.
        ("fmi2GetBoolean", lambda i, x: (i.c, vr_array([0]), 0, int_array([0])), OK),
        ("fmi2GetString", lambda i, x: (i.c, vr_array([0]), 0, (c_char_p * 1)()), OK),
        ("fmi2SetReal", lambda i, x: (i.c, vr_array([speed]), 1, real_array([5.0])), OK),
        # monitor.sleeper is a fixed parameter: settable in instantiated and
        # initializationMode only (§4.2.4 rule 6), see OUTCOME_OVERRIDES.
        ("fmi2SetInteger", lambda i, x: (i.c, vr_array([sleeper]), 1, int_array([5])), OK),
        ("fmi2SetBoolean", lambda i, x: (i.c, vr_array([0]), 0, int_array([0])), OK),
        ("fmi2SetString", lambda i, x: (i.c, vr_array([0]), 0, (c_char_p * 1)()), OK),
        ("fmi2GetFMUstate", lambda i, x: (i.c, byref(x["new"])), OK),
        ("fmi2SetFMUstate", lambda i, x: (i.c, own_state(i, x)), OK),
        ("fmi2FreeFMUstate", free_state_args, OK),
        ("fmi2SerializedFMUstateSize", lambda i, x: (i.c, own_state(i, x), byref(c_size_t())), OK),
        ("fmi2SerializeFMUstate", serialize_args, OK),
        ("fmi2DeSerializeFMUstate", deserialize_args, OK),
        (
            "fmi2GetDirectionalDerivative",
            lambda i, x: (i.c, vr_array([out]), 1, vr_array([speed]), 1, real_array([1.0]), real_array([0.0])),
            OK,
        ),
        (
            "fmi2SetRealInputDerivatives",
            lambda i, x: (i.c, vr_array([speed]), 1, int_array([1]), real_array([0.5])),
            OK if model.can_interpolate_inputs else ERROR,
        ),
        (
            "fmi2GetRealOutputDerivatives",
            lambda i, x: (i.c, vr_array([out]), 1, int_array([1]), real_array([0.0])),
            OK if model.max_output_derivative_order >= 1 else ERROR,
        ),
        ("fmi2DoStep", lambda i, x: (i.c, i.time, H, 1), OK),
        ("fmi2CancelStep", lambda i, x: (i.c,), ERROR),
        ("fmi2GetStatus", lambda i, x: (i.c, 0, byref(c_int(-1))), DISCARD),  # fmi2DoStepStatus
        ("fmi2GetRealStatus", lambda i, x: (i.c, 2, byref(c_double(-1))), OK),  # LastSuccessfulTime
        ("fmi2GetIntegerStatus", lambda i, x: (i.c, 1, byref(c_int(-1))), DISCARD),  # no such kind
        ("fmi2GetBooleanStatus", lambda i, x: (i.c, 3, byref(c_int(-1))), OK),  # fmi2Terminated
        ("fmi2GetStringStatus", lambda i, x: (i.c, 1, byref(c_char_p())), DISCARD),  # PendingStatus
    ]
    return {name: (factory, outcome) for name, factory, outcome in rows}


# Allowed calls whose arguments are wrong for that particular state (not a state refusal):
# (function, state) -> (status, words of the logged reason).
OUTCOME_OVERRIDES = {
    ("fmi2SetInteger", STEP): (ERROR, "monitor.sleeper", "cannot be set in state stepComplete"),
    # No simulation was ever built, so there is nothing to differentiate.
    ("fmi2GetDirectionalDerivative", ERR_INIT): (ERROR, "no simulation"),
}


def state_cases():
    functions = list(ALLOWED)
    return [(f, s) for f in functions for s in STATES]


STATE_CASES = state_cases()


def test_the_state_table_covers_every_function_with_a_component():
    # Every exported function except the three without an fmi2Component argument.
    assert set(ALLOWED) == set(F.SIGNATURES) - {"fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2Instantiate"}
    assert len(STATE_CASES) == 31 * 7


@pytest.mark.parametrize("function,state", STATE_CASES, ids=[f"{f}-{s}" for f, s in STATE_CASES])
def test_every_function_in_every_state(vt, log, function, state):
    inst = reach(vt, log, state)
    factory, allowed_outcome = call_table(vt)[function]
    ctx = {"states": [], "new": F.fmi2FMUstate()}
    args = factory(inst, ctx)
    errors_before = len(log.errors_of(inst.name))
    status = getattr(vt.lib, function)(*args)
    new_errors = log.errors_of(inst.name)[errors_before:]

    if function == "fmi2FreeInstance":
        # void; the instance is gone: nothing may be logged as an error and the handle may not
        # be used any more.
        assert status is None and new_errors == []
        inst.c = None
        return

    if state in ALLOWED[function]:
        expected, *reason = OUTCOME_OVERRIDES.get((function, state), (allowed_outcome,))
    else:
        expected, reason = ERROR, [f"{function} is not allowed in state {STATE_NAMES[state]}"]
        if function == "fmi2CancelStep":
            reason = ["fmi2CancelStep", "not supported"]
    assert status == expected, (
        f"{function} in {state}: {F.STATUS_NAMES[status]}, expected {F.STATUS_NAMES[expected]}; "
        f"log: {new_errors}"
    )
    if expected == ERROR:
        # One logStatusError line naming the function (logging is off: errors are sent anyway).
        assert len(new_errors) == 1, new_errors
        _, _, category, fmt, message = new_errors[0]
        assert category == "logStatusError" and fmt == "%s"
        assert message.startswith(function), message
        for words in reason:
            assert words in message, message
    else:
        assert new_errors == [], new_errors

    if expected == OK:
        check_allowed_effect(vt, inst, function, state, args, ctx)
    elif state == STEP:
        # A refused call changes nothing: the instance still steps.
        assert inst.step(H) == OK, log.errors_of(inst.name)

    for fmu_state in ctx["states"] + [ctx["new"]]:
        if fmu_state.value and inst.c:
            inst.lib.fmi2FreeFMUstate(inst.c, byref(fmu_state))
    inst.free()


def check_allowed_effect(model, inst, function, state, args, ctx):
    """What an allowed call must have done, beyond returning fmi2OK."""
    lib = inst.lib
    if function == "fmi2GetReal":
        force, speed = args[3]
        assert speed == (RUNAWAY_SPEED if state == ERR_STEP else 19.444444444444446)
        if state in (STEP, TERM):
            assert 5e4 < force < 2e5  # near the static wheel load of 102.5 kN
    elif function == "fmi2GetInteger":
        assert args[3][0] == (50 if state == ERR_INIT else 5)
    elif function == "fmi2GetFMUstate":
        assert ctx["new"].value
    elif function == "fmi2FreeFMUstate":
        assert not ctx["states"][-1].value  # *FMUstate set to NULL
    elif function == "fmi2SerializedFMUstateSize":
        assert args[2]._obj.value > 100
    elif function == "fmi2SerializeFMUstate":
        assert ctx["buffer"].raw[:8] == b"RVTIFMU\0"
    elif function == "fmi2DeSerializeFMUstate":
        assert ctx["states"][-1].value
        assert lib.fmi2SetFMUstate(inst.c, ctx["states"][-1]) == OK
    elif function == "fmi2GetRealStatus":
        assert args[2]._obj.value == pytest.approx(inst.time, abs=1e-15)
    elif function == "fmi2GetBooleanStatus":
        assert args[2]._obj.value == 0  # the FMU never asks to stop
    elif function == "fmi2DoStep":
        inst.time += H
        assert lib.fmi2DoStep(inst.c, inst.time, H, 1) == OK
    elif function == "fmi2ExitInitializationMode":
        assert inst.step(H) == OK
    elif function == "fmi2Reset":
        # Back to instantiated with the start values: the default speed again.
        speed = real_array([0.0])
        assert lib.fmi2SetupExperiment(inst.c, 0, 0.0, 0.0, 0, 0.0) == OK
        assert lib.fmi2GetReal(inst.c, vr_array([model.vr("speed")]), 1, speed) == ERROR
    elif function == "fmi2Terminate":
        assert lib.fmi2DoStep(inst.c, inst.time, H, 1) == ERROR
    elif function == "fmi2GetDirectionalDerivative":
        assert math.isfinite(args[6][0])


def test_platform_and_version(vt):
    # No component, any time.
    assert vt.lib.fmi2GetTypesPlatform() == b"default"
    assert vt.lib.fmi2GetVersion() == b"2.0"


def test_only_fmi2_symbols_are_exported(vt):
    nm = shutil.which("nm")
    if nm is None:
        pytest.fail("nm (binutils) is not installed: tests/setup.sh installs it", pytrace=False)
    out = subprocess.run([nm, "-D", "--defined-only", str(vt.library_path)], capture_output=True, text=True, check=True)
    symbols = {line.split()[-1] for line in out.stdout.splitlines() if line.split()[1] in "TtDdBbRrVvWw"}
    assert set(F.SIGNATURES) <= symbols
    assert {s for s in symbols if not s.startswith("fmi2")} == set(), "exports beyond the fmi2 API"


# ============================================================================================
# 2. NULL pointers, empty calls, unknown value references, wrong types.


def pointer_cases(model):
    """(id, function, args factory on an instance in stepComplete, expected status, words of the
    logged reason). Every pointer argument of every function with a component is NULL once,
    with counts that make it matter (nvr = 1)."""
    speed, out, sleeper = model.vr("speed"), model.vr("wheel[1].contactForce"), model.vr("monitor.sleeper")
    one = lambda: vr_array([speed])  # noqa: E731
    cases = [
        ("SetDebugLogging categories", "fmi2SetDebugLogging", lambda i, x: (i.c, 1, 1, None), ERROR, "categories"),
        (
            "SetDebugLogging categories[0]",
            "fmi2SetDebugLogging",
            lambda i, x: (i.c, 1, 1, (c_char_p * 1)(None)),
            ERROR,
            "categories[0]",
        ),
    ]
    for getter, buffer in (
        ("fmi2GetReal", lambda: real_array([0])),
        ("fmi2GetInteger", lambda: int_array([0])),
        ("fmi2GetBoolean", lambda: int_array([0])),
        ("fmi2GetString", lambda: (c_char_p * 1)()),
    ):
        ref = sleeper if getter == "fmi2GetInteger" else speed
        cases += [
            (f"{getter} vr", getter, lambda i, x, b=buffer: (i.c, None, 1, b()), ERROR, "vr is NULL"),
            (f"{getter} value", getter, lambda i, x, r=ref: (i.c, vr_array([r]), 1, None), ERROR, "value is NULL"),
        ]
    for setter, buffer in (
        ("fmi2SetReal", lambda: real_array([1.0])),
        ("fmi2SetInteger", lambda: int_array([5])),
        ("fmi2SetBoolean", lambda: int_array([1])),
        ("fmi2SetString", lambda: (c_char_p * 1)(b"x")),
    ):
        cases += [
            (f"{setter} vr", setter, lambda i, x, b=buffer: (i.c, None, 1, b()), ERROR, "vr is NULL"),
            (f"{setter} value", setter, lambda i, x: (i.c, one(), 1, None), ERROR, "value is NULL"),
        ]
    cases += [
        ("GetFMUstate FMUstate", "fmi2GetFMUstate", lambda i, x: (i.c, None), ERROR, "FMUstate is NULL"),
        ("SetFMUstate FMUstate", "fmi2SetFMUstate", lambda i, x: (i.c, None), ERROR, "FMUstate is NULL"),
        # §2.1.8: freeing NULL (or a NULL *FMUstate) is ignored.
        ("FreeFMUstate FMUstate", "fmi2FreeFMUstate", lambda i, x: (i.c, None), OK, None),
        ("FreeFMUstate *FMUstate", "fmi2FreeFMUstate", lambda i, x: (i.c, byref(F.fmi2FMUstate())), OK, None),
        (
            "SerializedFMUstateSize FMUstate",
            "fmi2SerializedFMUstateSize",
            lambda i, x: (i.c, None, byref(c_size_t())),
            ERROR,
            "FMUstate is NULL",
        ),
        (
            "SerializedFMUstateSize size",
            "fmi2SerializedFMUstateSize",
            lambda i, x: (i.c, own_state(i, x), None),
            ERROR,
            "size is NULL",
        ),
        (
            "SerializeFMUstate FMUstate",
            "fmi2SerializeFMUstate",
            lambda i, x: (i.c, None, ctypes.create_string_buffer(64), 64),
            ERROR,
            "FMUstate is NULL",
        ),
        (
            "SerializeFMUstate serializedState",
            "fmi2SerializeFMUstate",
            lambda i, x: (i.c, own_state(i, x), None, len(i.serialize(x["states"][-1]))),
            ERROR,
            "serializedState is NULL",
        ),
        (
            "DeSerializeFMUstate serializedState",
            "fmi2DeSerializeFMUstate",
            lambda i, x: (i.c, None, 100, byref(x["new"])),
            ERROR,
            "serializedState is NULL",
        ),
        (
            "DeSerializeFMUstate FMUstate",
            "fmi2DeSerializeFMUstate",
            lambda i, x: (i.c, *own_serialized(i, x), None),
            ERROR,
            "FMUstate is NULL",
        ),
    ]
    dd = lambda i, nulled: tuple(  # noqa: E731
        None if k == nulled else a
        for k, a in enumerate(
            (i.c, vr_array([out]), 1, vr_array([speed]), 1, real_array([1.0]), real_array([0.0]))
        )
    )
    for position, what in ((1, "vUnknown_ref"), (3, "vKnown_ref"), (5, "dvKnown"), (6, "dvUnknown")):
        cases.append(
            (f"GetDirectionalDerivative {what}", "fmi2GetDirectionalDerivative", lambda i, x, p=position: dd(i, p), ERROR, f"{what} is NULL")
        )
    sid = lambda i, nulled: tuple(  # noqa: E731
        None if k == nulled else a for k, a in enumerate((i.c, one(), 1, int_array([1]), real_array([0.5])))
    )
    for position, what in ((1, "vr"), (3, "order"), (4, "value")):
        cases.append(
            (f"SetRealInputDerivatives {what}", "fmi2SetRealInputDerivatives", lambda i, x, p=position: sid(i, p), ERROR, f"{what} is NULL")
        )
        # Refused either way (maxOutputDerivativeOrder = 0), but NULLs must not be read first.
        cases.append(
            (f"GetRealOutputDerivatives {what}", "fmi2GetRealOutputDerivatives", lambda i, x, p=position: sid(i, p), ERROR, "fmi2GetRealOutputDerivatives")
        )
    for function, kind in (
        ("fmi2GetStatus", 0),
        ("fmi2GetRealStatus", 2),
        ("fmi2GetIntegerStatus", 1),
        ("fmi2GetBooleanStatus", 3),
        ("fmi2GetStringStatus", 1),
    ):
        cases.append((f"{function[4:]} value", function, lambda i, x, k=kind: (i.c, k, None), ERROR, "value is NULL"))
    return cases


def run_case(model, log, factory, function):
    inst = reach(model, log, STEP)
    ctx = {"states": [], "new": F.fmi2FMUstate()}
    args = factory(inst, ctx)
    before = len(log.errors_of(inst.name))
    status = getattr(model.lib, function)(*args)
    return inst, ctx, status, log.errors_of(inst.name)[before:]


def finish(inst, ctx):
    for fmu_state in ctx["states"] + [ctx["new"]]:
        if fmu_state.value:
            assert inst.lib.fmi2FreeFMUstate(inst.c, byref(fmu_state)) == OK
    inst.free()


POINTER_CASE_IDS = [case[0] for case in pointer_cases(type("M", (), {"vr": lambda self, n: 0})())]


@pytest.mark.parametrize("index", range(len(POINTER_CASE_IDS)), ids=POINTER_CASE_IDS)
def test_null_pointer_argument(vt, log, index):
    _, function, factory, expected, reason = pointer_cases(vt)[index]
    inst, ctx, status, errors = run_case(vt, log, factory, function)
    assert status == expected, errors
    if expected == ERROR:
        assert len(errors) == 1 and errors[0][4].startswith(function) and reason in errors[0][4], errors
    else:
        assert errors == []
    # Nothing was damaged: the instance still steps.
    assert inst.step(H) == OK
    finish(inst, ctx)


def test_null_component_in_every_function(vt, log):
    # No instance, so nothing to log to: fmi2Error (fmi2FreeInstance: a no-op), no crash.
    table = call_table(vt)
    helper = reach(vt, log, STEP)  # lends valid non-component arguments
    count = 0
    for function, (factory, _) in table.items():
        ctx = {"states": [], "new": F.fmi2FMUstate()}
        args = (None,) + tuple(factory(helper, ctx)[1:])
        status = getattr(vt.lib, function)(*args)
        assert status == (None if function == "fmi2FreeInstance" else ERROR), function
        count += 1
        finish_states(helper, ctx)
    assert count == 31
    assert helper.step(H) == OK
    helper.free()


def finish_states(inst, ctx):
    for fmu_state in ctx["states"] + [ctx["new"]]:
        if fmu_state.value:
            inst.lib.fmi2FreeFMUstate(inst.c, byref(fmu_state))


def test_free_instance_null_is_a_no_op(vt, log):
    # A live instance beside the NULL frees: it must not notice them.
    live = reach(vt, log, STEP)
    outputs = ["wheel[1].contactForce", "wheel[2].contactForce", "monitor.padForce"]
    before = live.get_reals(outputs)
    records = len(log.records)
    vt.lib.fmi2FreeInstance(None)
    vt.lib.fmi2FreeInstance(None)
    # Nothing to log to, so nothing is logged, under any instance's name.
    assert log.records[records:] == []
    # The live instance keeps its values, steps on, and frees normally.
    assert live.get_reals(outputs) == before
    assert live.step(H) == OK
    assert all(value > 0.0 for value in live.get_reals(outputs))
    live.free()
    # And the library still instantiates and runs new instances.
    again = reach(vt, log, STEP)
    assert again.step(H) == OK
    again.free()
    assert log.errors_of(live.name) == [] and log.errors_of(again.name) == []


def test_instantiate_with_null_arguments(vt, log):
    lib, guid = vt.lib, vt.guid.encode()
    uri = vt.resource_uri.encode()
    name = fresh_name("inst").encode()

    def instantiate(name, guid, uri, callbacks, fmu_type=F.CO_SIMULATION):
        return lib.fmi2Instantiate(name, fmu_type, guid, uri, callbacks, 0, 0)

    cb = byref(log.callbacks)
    assert instantiate(None, guid, uri, cb) is None
    assert instantiate(b"", guid, uri, cb) is None
    assert [r for r in log.records if r[1] == ERROR and "instanceName is NULL or empty" in r[4]]
    assert instantiate(name, None, uri, cb) is None
    assert error_lines(log, name.decode(), "fmi2Instantiate", "fmuGUID is NULL")
    assert instantiate(name, b"{not-a-guid}", uri, cb) is None
    assert error_lines(log, name.decode(), "fmi2Instantiate", "matches no model")
    assert instantiate(name, guid, uri, cb, fmu_type=0) is None  # fmi2ModelExchange
    assert error_lines(log, name.decode(), "fmi2Instantiate", "fmuType 0")
    assert instantiate(name, guid, uri, None) is None  # no callbacks: nothing to log with
    # A callback struct whose logger is NULL: refused or accepted, never called.
    silent = F.CallbackFunctions()
    assert instantiate(name, b"{not-a-guid}", uri, byref(silent)) is None
    c = instantiate(name, guid, uri, byref(silent))
    assert c
    # Errors with a NULL logger go nowhere, and must not crash.
    assert lib.fmi2DoStep(c, 0.0, H, 1) == ERROR
    lib.fmi2FreeInstance(c)
    # Some hosts pass no resource location: accepted.
    c = instantiate(name, guid, None, cb)
    assert c
    lib.fmi2FreeInstance(c)


def test_empty_calls_with_null_arrays_are_ok(vt, log):
    inst = reach(vt, log, STEP)
    lib, c = vt.lib, inst.c
    for function in ("fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
                     "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString"):
        assert getattr(lib, function)(c, None, 0, None) == OK, function
    assert lib.fmi2SetRealInputDerivatives(c, None, 0, None, None) == OK
    assert lib.fmi2GetDirectionalDerivative(c, None, 0, None, 0, None, None) == OK
    assert lib.fmi2SetDebugLogging(c, 0, 0, None) == OK
    # Not supported at all (maxOutputDerivativeOrder = 0), even when empty.
    assert lib.fmi2GetRealOutputDerivatives(c, None, 0, None, None) == ERROR
    assert log.errors_of(inst.name)[-1][4].startswith("fmi2GetRealOutputDerivatives")
    assert len(log.errors_of(inst.name)) == 1
    assert inst.step(H) == OK
    inst.free()


def test_unknown_value_references_and_wrong_types(vt, log):
    inst = reach(vt, log, STEP)
    lib, c = vt.lib, inst.c
    speed, sleeper, out = vt.vr("speed"), vt.vr("monitor.sleeper"), vt.vr("wheel[1].contactForce")
    unknown = len(vt.variables)
    cases = [
        # (function, vr, value buffer, words of the reason)
        ("fmi2GetReal", unknown, real_array([0]), f"unknown Real value reference {unknown}"),
        ("fmi2GetReal", 0xFFFFFFFF, real_array([0]), "unknown Real value reference 4294967295"),
        ("fmi2SetReal", unknown, real_array([1.0]), "unknown Real value reference"),
        ("fmi2GetInteger", unknown, int_array([0]), "unknown Integer value reference"),
        ("fmi2SetInteger", 0xFFFFFFFF, int_array([1]), "unknown Integer value reference"),
        ("fmi2SetInteger", speed, int_array([5]), "(speed) is a Real, not a Integer"),  # Integer on a Real
        ("fmi2GetInteger", out, int_array([0]), "is a Real, not a Integer"),
        ("fmi2GetReal", sleeper, real_array([0]), "(monitor.sleeper) is a Integer, not a Real"),  # Real on an Integer
        ("fmi2SetReal", sleeper, real_array([5.0]), "is a Integer, not a Real"),
        ("fmi2SetReal", out, real_array([5.0]), "is a output and cannot be set"),
    ]
    for vr in (speed, sleeper, out, unknown):
        cases += [
            ("fmi2GetBoolean", vr, int_array([0]), "Boolean"),
            ("fmi2SetBoolean", vr, int_array([1]), "Boolean"),
            ("fmi2GetString", vr, (c_char_p * 1)(), "String"),
            ("fmi2SetString", vr, (c_char_p * 1)(b"x"), "String"),
        ]
    for function, vr, buffer, words in cases:
        before = len(log.errors_of(inst.name))
        assert getattr(lib, function)(c, vr_array([vr]), 1, buffer) == ERROR, (function, vr)
        errors = log.errors_of(inst.name)[before:]
        assert len(errors) == 1 and errors[0][4].startswith(function) and words in errors[0][4], errors
    # A refused SetReal stores nothing, not even the valid values before the bad one.
    assert lib.fmi2SetReal(c, vr_array([speed, unknown]), 2, real_array([7.0, 1.0])) == ERROR
    assert inst.get_reals(["speed"]) == [19.444444444444446]
    assert inst.step(H) == OK
    inst.free()
    assert len(cases) == 26


# ============================================================================================
# 3. Absurd parameters: refused with the variable's name, never a huge allocation or a hang.

# Per model: what makes a small, valid set-up (Track's wheel positions are inputs; the
# wheelbase is 2 x 0.625 m).
SMALL_FOR = {
    "VehicleTrack": SMALL,
    "Track": {**SMALL_TRACK, "wheel[1].position": 3.0, "wheel[2].position": 1.75},
    "Vehicle": {"vehicle.initialPosition": 3.0},
}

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
            elif kind == "Boolean":
                assert phase == "ran" and status == OK, (what, phase, errors)
            elif kind in ("Integer", "Enumeration"):  # every value in BAD_INTEGERS is outside the declared range or no item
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
                assert name in errors[0] or "vehicle.initialPosition" in errors[0] or "track.modeCount" in errors[0], (what, errors)
            elif phase == "step":
                assert status == ERROR and len(errors) == 1 and "diverged" in errors[0], (what, errors)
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


def outputs(inst):
    return inst.get_reals(inst.model.names("output"))


def run_steps(inst, n, inputs=None):
    for _ in range(n):
        if inputs:
            assert inst.set(inputs) == OK
        assert inst.step(H) == OK, inst.log.errors_of(inst.name)
    return outputs(inst)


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
    assert len(errors) == 1 and errors[0][4].startswith("fmi2SetReal") and name in errors[0][4], errors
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


# ============================================================================================
# 5. Threads and several loads of one binary: no shared mutable state.

THREADS = 8
THREAD_STEPS = 300
THREAD_H = 5e-3  # 1.5 s simulated per instance, 20 m/s at most: the wheels stay on the 60.6 m rail


def thread_values(k):
    # Each instance different, so that any crosstalk shows in the numbers.
    return {"speed": 5.0 + 2.0 * k, "wheel[1].flat[1].depth": 2e-4 * (k + 1), "wheel[1].flat[1].length": 0.04}


def run_instance(model, log, k, trace=None):
    inst = Instance(model, log, fresh_name(f"thread{k}"))
    inst.start(thread_values(k))
    history = []
    started = time.perf_counter()
    for _ in range(THREAD_STEPS):
        assert inst.lib.fmi2DoStep(inst.c, inst.time, THREAD_H, 1) == OK
        inst.time += THREAD_H
        history.append(inst.get_reals(["wheel[1].contactForce", "monitor.padForce", "bogie.pitch"]))
    if trace is not None:
        trace[k] = (started, time.perf_counter())
    inst.free()
    return history


def test_eight_instances_on_eight_threads_match_sequential_runs(vt, log):
    sequential = [run_instance(vt, log, k) for k in range(THREADS)]
    # The flats make the runs differ from each other (else the comparison proves little).
    assert len({tuple(map(tuple, h)) for h in sequential}) == THREADS

    results, trace, failures = [None] * THREADS, [None] * THREADS, []
    barrier = threading.Barrier(THREADS)

    def worker(k):
        try:
            barrier.wait()
            results[k] = run_instance(vt, log, k, trace)
        except BaseException as error:  # reported below: an assert in a thread is not a failure
            failures.append((k, repr(error)))

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=120)
    assert not any(t.is_alive() for t in threads), "a thread hangs"
    assert failures == []
    for k in range(THREADS):
        assert results[k] == sequential[k], f"instance {k} differs when run concurrently"
    # They really ran at the same time: every run overlaps the others (ctypes releases the GIL
    # in each foreign call).
    latest_start = max(start for start, _ in trace)
    earliest_end = min(end for _, end in trace)
    assert latest_start < earliest_end


def test_two_loads_of_one_binary_do_not_share_state(unzipped, vt, log, tmp_path):
    # Two ctypes.CDLL of the same file (one dlopen handle, counted twice) and a copy of the
    # binary under another name (a second, separate load of the same code): instances with
    # different parameters, stepped interleaved, each equal to its solo run.
    second = Model(unzipped["VehicleTrack"])
    copy = tmp_path / "VehicleTrackCopy.so"
    shutil.copy(vt.library_path, copy)
    third = Model(unzipped["VehicleTrack"], library_path=copy)
    models = [vt, second, third]
    setups = [
        {**SMALL, "speed": 3.0},
        {**SMALL, "speed": 6.0, "wheel[1].flat[1].depth": 5e-4, "wheel[1].flat[1].length": 0.04},
        {**SMALL, "speed": 9.0, "vehicle.carBodyMass": 25000.0},
    ]
    names = ["wheel[1].contactForce", "wheel[2].contactForce", "monitor.ballastForce"]

    def solo(model, values):
        inst = Instance(model, log, fresh_name("solo")).start(values)
        history = [(inst.step(H), inst.get_reals(names))[1] for _ in range(40)]
        inst.free()
        return history

    expected = [solo(m, v) for m, v in zip(models, setups)]
    assert expected[0] != expected[1] != expected[2]
    instances = [Instance(m, log, fresh_name("mixed")).start(v) for m, v in zip(models, setups)]
    histories = [[], [], []]
    for _ in range(40):
        for inst, history in zip(instances, histories):
            assert inst.step(H) == OK
            history.append(inst.get_reals(names))
    assert histories == expected
    for inst in instances:
        inst.free()


# ============================================================================================
# 6. Many life cycles: no memory growth (resident memory here, valgrind in tests/leaks).

CYCLES = 1000


def life_cycle(model, log, k):
    """One full life: instantiate, initialize, step, FMU state round trip, a failing step, a
    rollback, free."""
    inst = Instance(model, log, f"cycle{k % 7}", logging_on=bool(k % 2))
    inst.start(SMALL)
    for _ in range(3):
        assert inst.step(H) == OK
    state = inst.get_state()
    data = inst.serialize(state)
    copy = F.fmi2FMUstate()
    assert model.lib.fmi2DeSerializeFMUstate(inst.c, data, len(data), byref(copy)) == OK
    assert inst.set({"speed": RUNAWAY_SPEED}) == OK
    assert model.lib.fmi2DoStep(inst.c, inst.time, FAILING_STEP, 1) == ERROR
    assert model.lib.fmi2SetFMUstate(inst.c, copy) == OK
    inst.free_state(state)
    inst.free_state(copy)
    inst.free()
    log.clear()  # the Python-side record list must not count as growth


def test_thousand_life_cycles_do_not_grow_resident_memory(vt):
    log = Log()
    for k in range(200):  # warm-up: allocator pools, lazily built tables, ctypes caches
        life_cycle(vt, log, k)
    start = F.rss_kib()
    for k in range(CYCLES):
        life_cycle(vt, log, k)
    growth = F.rss_kib() - start

    # Afterwards (so that freed calibration memory cannot hide a leak above): what one live
    # instance on this track costs, the scale a leak per cycle would show.
    before = F.rss_kib()
    alive = [Instance(vt, log, f"alive{k}").start(SMALL) for k in range(CYCLES)]
    per_instance_kib = (F.rss_kib() - before) / CYCLES
    for inst in alive:
        inst.free()

    # 256 KiB of slack (allocator noise): leaking one instance, or any per-cycle buffer of
    # that size, every 20 cycles would exceed it.
    slack_kib = 256
    assert slack_kib < CYCLES * per_instance_kib / 20, per_instance_kib
    assert growth < slack_kib, (
        f"resident memory grew by {growth} KiB over {CYCLES} cycles "
        f"(one live instance costs {per_instance_kib:.1f} KiB)"
    )


def test_valgrind_finds_no_leak_and_no_invalid_access():
    # tests/leaks/run.sh: 50 cycles of a C driver under memcheck (about 3 s).
    for tool in ("valgrind", "gcc", "unzip"):
        if shutil.which(tool) is None:
            pytest.fail(f"{tool} is not installed: tests/setup.sh installs it", pytrace=False)
    result = subprocess.run(
        [str(REPO_ROOT / "tests" / "leaks" / "run.sh"), "50"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert "ok: 50 cycles, no memory errors, nothing lost" in result.stdout


# ============================================================================================
# 7. Logging: categories, errors always, '%' passed safely.


def events_of(log, name):
    return [r for r in log.of(name) if r[2] == "logEvents"]


def set_debug_logging(inst, on, categories):
    array = (c_char_p * max(1, len(categories)))(*[c.encode() for c in categories])
    return inst.lib.fmi2SetDebugLogging(inst.c, 1 if on else 0, len(categories), array)


def test_log_categories_follow_set_debug_logging(vt, log):
    quiet = Instance(vt, log, fresh_name("quiet"), logging_on=False)
    loud = Instance(vt, log, fresh_name("loud"), logging_on=True)
    for inst in (quiet, loud):
        inst.start(SMALL)
    assert events_of(log, quiet.name) == []
    assert [r[4] for r in events_of(log, loud.name)] == [
        "fmi2Instantiate: instance of VehicleTrack created",
        "entered initialization mode",
        "initialized at t = 0",
    ]
    # Errors are always sent, with loggingOn = false too.
    assert quiet.lib.fmi2EnterInitializationMode(quiet.c) == ERROR
    assert [r[1:3] for r in log.of(quiet.name)] == [(ERROR, "logStatusError")]

    # logEvents alone: events yes, warnings (fmi2Discard of fmi2GetStatus) no.
    assert set_debug_logging(quiet, True, ["logEvents"]) == OK
    assert quiet.lib.fmi2GetStatus(quiet.c, 0, byref(c_int())) == DISCARD
    assert [r for r in log.of(quiet.name) if r[2] == "logStatusWarning"] == []
    assert quiet.lib.fmi2Terminate(quiet.c) == OK
    assert events_of(log, quiet.name)[-1][4] == "terminated at t = 0"
    # logStatusWarning on: the Discard is explained.
    assert set_debug_logging(quiet, True, ["logStatusWarning"]) == OK
    assert quiet.lib.fmi2GetStatus(quiet.c, 0, byref(c_int())) == DISCARD
    warnings = [r for r in log.of(quiet.name) if r[2] == "logStatusWarning"]
    assert len(warnings) == 1 and warnings[0][1] == DISCARD and "fmi2GetStatus" in warnings[0][4]

    # logAll off: nothing but errors.
    assert set_debug_logging(loud, False, ["logAll"]) == OK
    count = len(log.of(loud.name))
    assert loud.lib.fmi2GetStatus(loud.c, 0, byref(c_int())) == DISCARD
    assert loud.lib.fmi2Reset(loud.c) == OK
    assert len(log.of(loud.name)) == count
    assert loud.lib.fmi2DoStep(loud.c, 0.0, H, 1) == ERROR
    assert len(log.of(loud.name)) == count + 1 and log.of(loud.name)[-1][2] == "logStatusError"
    # No categories = all of them.
    assert set_debug_logging(loud, True, []) == OK
    assert loud.lib.fmi2EnterInitializationMode(loud.c) == OK
    assert events_of(log, loud.name)[-1][4] == "entered initialization mode"

    # An unknown category: fmi2Error, named, and the settings stay as they were.
    assert set_debug_logging(loud, False, ["logEvents", "logNoSuchThing"]) == ERROR
    assert error_lines(log, loud.name, "fmi2SetDebugLogging", 'unknown log category "logNoSuchThing"')
    # logEvents is still on (the refused call switched nothing off):
    assert loud.lib.fmi2ExitInitializationMode(loud.c) == OK
    assert events_of(log, loud.name)[-1][4] == "initialized at t = 0"
    for inst in (quiet, loud):
        inst.free()


PERCENT_NAME = "%s%n%s%n"


def test_percent_signs_are_passed_as_text(vt, log):
    # The instance name and texts the FMU quotes (a category name, a GUID) with printf
    # directives: the FMU must send them as the argument of "%s", never as the format.
    inst = Instance(vt, log, PERCENT_NAME, logging_on=True)
    assert set_debug_logging(inst, True, ["%n%n%s%x"]) == ERROR
    assert vt.lib.fmi2Instantiate(PERCENT_NAME.encode(), 1, b"{%n%s%n}", None, byref(log.callbacks), 0, 1) is None
    records = log.of(PERCENT_NAME)
    assert records and all(r[3] == "%s" for r in records)
    assert any('unknown log category "%n%n%s%x"' in r[4] for r in records)
    assert any("fmuGUID {%n%s%n} matches no model" in r[4] for r in records)
    inst.free()


def test_percent_signs_through_a_printf_logger(vt):
    # The same through fmpy's native logger proxy, which formats with vsnprintf like a C host:
    # a message passed as the format would crash or garble here. The proxy keeps one global
    # callable, so the process-wide capture of fmi_log.py is used.
    from fmi_log import LOG

    callbacks = ctypes.cast(ctypes.pointer(LOG.callbacks), ctypes.POINTER(F.CallbackFunctions))
    name = PERCENT_NAME + "-printf"
    c = vt.lib.fmi2Instantiate(name.encode(), 1, vt.guid.encode(), vt.resource_uri.encode(), callbacks, 0, 1)
    assert c
    category = (c_char_p * 1)(b"%n%n%s%x%%")
    assert vt.lib.fmi2SetDebugLogging(c, 1, 1, category) == ERROR
    vt.lib.fmi2FreeInstance(c)
    texts = [r[3] for r in LOG.of(name)]
    assert "fmi2Instantiate: instance of VehicleTrack created" in texts
    assert any('unknown log category "%n%n%s%x%%"' in t for t in texts), texts


# ============================================================================================
# 8. fmi2DeSerializeFMUstate with random and corrupted buffers.


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def with_checksum(body):
    return body + struct.pack("<Q", fnv1a64(body))


FUZZ_RANDOM, FUZZ_MUTATED, FUZZ_RESEALED = 1000, 1000, 2000


def test_deserialize_random_buffers_never_crashes(vt, log):
    rng = random.Random(20240611)
    inst = reach(vt, log, STEP)
    state = inst.get_state()
    valid = inst.serialize(state)
    inst.free_state(state)
    assert fnv1a64(valid[:-8]) == struct.unpack("<Q", valid[-8:])[0]  # the format we reseal
    reference = Instance(vt, log, fresh_name("ref")).start(SMALL)
    reference.step(H)

    def mutate(data):
        data = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            choice = rng.random()
            if choice < 0.5 and data:
                data[rng.randrange(len(data))] = rng.randrange(256)
            elif choice < 0.7 and data:
                del data[rng.randrange(len(data)) :]
            elif choice < 0.85:
                data[rng.randrange(len(data) + 1) : 0] = rng.randbytes(rng.randint(1, 16))
            elif len(data) >= 8:  # a plausible-looking count or float at a random place
                pos = rng.randrange(len(data) - 7)
                data[pos : pos + 8] = struct.pack(
                    "<Q", rng.choice([0, 1, 2**31, 2**32 - 1, 2**63, 2**64 - 1, len(valid)])
                ) if rng.random() < 0.5 else struct.pack("<d", rng.choice([math.nan, math.inf, -1e300, 0.0]))
        return bytes(data)

    buffers = [rng.randbytes(rng.randint(0, 2 * len(valid))) for _ in range(FUZZ_RANDOM // 2)]
    buffers += [valid[:8] + rng.randbytes(rng.randint(0, len(valid))) for _ in range(FUZZ_RANDOM // 2)]
    buffers += [mutate(valid) for _ in range(FUZZ_MUTATED)]
    # Resealed with a correct checksum, so that the parser gets past it and into the fields.
    buffers += [with_checksum(mutate(valid[:-8])) for _ in range(FUZZ_RESEALED)]
    accepted = refused = 0
    for data in buffers:
        target = F.fmi2FMUstate()
        status = vt.lib.fmi2DeSerializeFMUstate(inst.c, data, len(data), byref(target))
        assert status in (OK, ERROR)
        if status == OK:
            accepted += 1
            # Whatever passed every check is a usable state.
            assert target.value
            assert vt.lib.fmi2SetFMUstate(inst.c, target) == OK
            inst.free_state(target)
        else:
            refused += 1
            assert not target.value  # nothing allocated for a refused buffer
    assert accepted + refused == FUZZ_RANDOM + FUZZ_MUTATED + FUZZ_RESEALED
    assert refused > 0.9 * len(buffers)
    assert accepted > 0  # some resealed buffers pass every check: the deep paths ran
    # The instance is intact: restored to the valid state, it steps like the reference.
    restored = F.fmi2FMUstate()
    assert vt.lib.fmi2DeSerializeFMUstate(inst.c, valid, len(valid), byref(restored)) == OK
    assert vt.lib.fmi2SetFMUstate(inst.c, restored) == OK
    inst.time = H
    assert run_steps(inst, 3) == run_steps(reference, 3)
    inst.free_state(restored)
    inst.free()
    reference.free()


# ============================================================================================
# Nonsense scalar arguments and foreign FMU states (no NULLs, just wrong values).


def test_nonsense_scalar_arguments(vt, log):
    inst = reach(vt, log, STEP)
    lib, c = vt.lib, inst.c
    speed, out = vt.vr("speed"), vt.vr("wheel[1].contactForce")
    t = inst.time
    cases = [
        # (function, args, words of the reason)
        ("fmi2DoStep", (c, t, math.nan, 1), "communicationStepSize"),
        ("fmi2DoStep", (c, t, math.inf, 1), "communicationStepSize"),
        ("fmi2DoStep", (c, t, 0.0, 1), "communicationStepSize"),
        ("fmi2DoStep", (c, t, -H, 1), "communicationStepSize"),
        ("fmi2DoStep", (c, math.nan, H, 1), "currentCommunicationPoint"),
        ("fmi2DoStep", (c, t + 1.0, H, 1), "currentCommunicationPoint"),
        ("fmi2DoStep", (c, t - H, H, 1), "currentCommunicationPoint"),
        ("fmi2GetStatus", (c, 99, byref(c_int())), "unknown fmi2StatusKind 99"),
        ("fmi2GetRealStatus", (c, -1, byref(c_double())), "unknown fmi2StatusKind -1"),
        ("fmi2GetBooleanStatus", (c, 4, byref(c_int())), "unknown fmi2StatusKind 4"),
        ("fmi2SetRealInputDerivatives", (c, vr_array([speed]), 1, int_array([0]), real_array([1.0])), "order 0"),
        ("fmi2SetRealInputDerivatives", (c, vr_array([speed]), 1, int_array([3]), real_array([1.0])), "order 3"),
        ("fmi2SetRealInputDerivatives", (c, vr_array([out]), 1, int_array([1]), real_array([1.0])), "not an input"),
        ("fmi2SetRealInputDerivatives", (c, vr_array([speed]), 1, int_array([1]), real_array([math.nan])), "not finite"),
        (
            "fmi2GetDirectionalDerivative",
            (c, vr_array([speed]), 1, vr_array([speed]), 1, real_array([1.0]), real_array([0.0])),
            "unknowns must be outputs",
        ),
        (
            "fmi2GetDirectionalDerivative",
            (c, vr_array([out]), 1, vr_array([out]), 1, real_array([1.0]), real_array([0.0])),
            "knowns must be inputs",
        ),
        (
            "fmi2GetDirectionalDerivative",
            (c, vr_array([out]), 1, vr_array([speed]), 1, real_array([math.inf]), real_array([0.0])),
            "not finite",
        ),
        ("fmi2SetDebugLogging", (c, 1, 1, (c_char_p * 1)(b"\xff\xfe")), "unknown log category"),
    ]
    for function, args, words in cases:
        before = len(log.errors_of(inst.name))
        assert getattr(lib, function)(*args) == ERROR, (function, args)
        errors = log.errors_of(inst.name)[before:]
        assert len(errors) == 1 and errors[0][4].startswith(function) and words in errors[0][4], errors
    # None of them changed the instance: it steps from where it was.
    assert inst.step(H) == OK
    inst.free()

    fresh = Instance(vt, log, fresh_name("setup"))
    for start, stop_defined, stop, words in (
        (math.nan, 0, 0.0, "startTime"),
        (math.inf, 0, 0.0, "startTime"),
        (0.0, 1, -1.0, "stopTime"),
        (0.0, 1, math.nan, "stopTime"),
    ):
        assert lib.fmi2SetupExperiment(fresh.c, 0, 0.0, start, stop_defined, stop) == ERROR
        assert words in log.errors_of(fresh.name)[-1][4]
    # A step past a declared stop time is refused.
    assert lib.fmi2SetupExperiment(fresh.c, 0, 0.0, 0.0, 1, 2 * H) == OK
    fresh.start(SMALL, stop=2 * H)
    assert fresh.step(H) == OK and fresh.step(H) == OK
    assert fresh.step(H) == ERROR and "past the stop time" in log.errors_of(fresh.name)[-1][4]
    fresh.free()


def test_odd_resource_locations_are_accepted(vt, log):
    # A location that is no usable file URI is ignored with a warning: the FMUs need no
    # resources to run.
    for uri in (b"", b"http://example.com/x", b"file://%zz", b"not a uri", b"file:///does/not/exist"):
        name = fresh_name("uri")
        c = vt.lib.fmi2Instantiate(name.encode(), 1, vt.guid.encode(), uri, byref(log.callbacks), 0, 1)
        assert c, uri
        vt.lib.fmi2FreeInstance(c)
        assert log.errors_of(name) == []


def test_states_of_another_model_are_refused(vt, track, log):
    # One process, one binary, several FMUs: a Track state handed to a VehicleTrack instance.
    other = Instance(track, log, fresh_name("track")).start(SMALL_FOR["Track"])
    foreign = other.get_state()
    data = other.serialize(foreign)
    inst = reach(vt, log, STEP)
    lib, c = vt.lib, inst.c
    for function, args in (
        ("fmi2SetFMUstate", (c, foreign)),
        ("fmi2FreeFMUstate", (c, byref(foreign))),
        ("fmi2SerializedFMUstateSize", (c, foreign, byref(c_size_t()))),
        ("fmi2SerializeFMUstate", (c, foreign, ctypes.create_string_buffer(len(data)), len(data))),
        ("fmi2DeSerializeFMUstate", (c, data, len(data), byref(F.fmi2FMUstate()))),
    ):
        assert getattr(lib, function)(*args) == ERROR, function
        assert log.errors_of(inst.name)[-1][4].startswith(function)
    assert foreign.value  # not freed by the refused fmi2FreeFMUstate
    # Overwriting a foreign state in place (fmi2GetFMUstate with *FMUstate set) is refused too.
    assert lib.fmi2GetFMUstate(c, byref(foreign)) == ERROR
    assert inst.step(H) == OK
    other.free_state(foreign)
    other.free()
    inst.free()


def test_instance_name_is_passed_back_byte_for_byte(vt):
    # Hosts tell their instances' messages apart by the name they gave: it must come back
    # unchanged, also when it is not UTF-8 (e.g. Latin-1 from an older tool).
    raw = b"Wagen-\xe4\xf6\xfc-%s"
    got = []
    thunk = F.LOGGER_TYPE(lambda env, name, status, category, fmt, message: got.append(name))
    callbacks = F.CallbackFunctions()
    callbacks.logger = thunk
    c = vt.lib.fmi2Instantiate(raw, 1, vt.guid.encode(), None, byref(callbacks), 0, 1)
    assert c
    assert vt.lib.fmi2DoStep(c, 0.0, H, 1) == ERROR
    vt.lib.fmi2FreeInstance(c)
    assert vt.lib.fmi2Instantiate(raw, 1, b"{wrong}", None, byref(callbacks), 0, 1) is None
    assert len(got) >= 4 and set(got) == {raw}
