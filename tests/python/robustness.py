"""What the robustness tests (test_robustness*.py) share: small set-ups, the module-scoped
FMU fixtures (registered in conftest.py), fresh instance names, log searches, the states of
FMI 2.0 §4.2.4 reached as a master would, and the table of every call with valid arguments.

The binary is called through ctypes (fmi_ctypes.py), not fmpy: fmpy checks states and
arguments itself, and these tests must reach the binary with exactly what a careless or
hostile importer would pass. Expected outcomes come from FMI 2.0 (§2.1, the state table of
§4.2.4), written out here independently of the implementation's own state masks.

The tracks are small (N = K = 10 sleepers and modes, 6.6 m of rail, front wheel at 3 m) so that
the robustness tests run in well under a minute.
"""

import ctypes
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
# The consist FMU of CI and its set-up: its own defaults (MODEL.md W2's three wagons on a fixed
# rail of 200 sleepers, the smallest that holds them), the monitor at sleeper 5 as SMALL's.
CONSIST = "ThreeWagons"
SETUPS = {CONSIST: {"monitor.sleeper": 5}}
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


@pytest.fixture(scope="module")
def consist(tmp_path_factory):
    """ThreeWagons.fmu, the FMU `fmu-build package --consist examples/consists/three_wagons.toml`
    writes beside the others: a model the binary builds from its resources at instantiation."""
    root = tmp_path_factory.mktemp("robustness-consist")
    return Model(F.extract(CONSIST, root / CONSIST))


_names = iter(range(10**9))


def fresh_name(prefix):
    """Unique instance names, so that log records of different cases never mix."""
    return f"{prefix}-{next(_names)}"


def error_lines(log, name, *needles):
    """The error log lines of `name` that contain every needle."""
    return [r for r in log.errors_of(name) if all(n in r[4] for n in needles)]


# The states of FMI 2.0 §4.2.4 that these FMUs can be in, reached as a master would.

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
    """A fresh instance in `state`, reached the way a master would (VehicleTrack.fmu on its
    small track, a consist FMU with its own set-up of SETUPS)."""
    setup = SETUPS.get(model.identifier, SMALL)
    inst = Instance(model, log, fresh_name("sm"), logging_on=False)
    if state == ERR_INIT:
        # Fewer rail modes than sleepers: accepted by SetInteger (within its declared range),
        # refused when the model is built (monitor.sleeper 50 marks the instance).
        assert inst.set({**setup, "monitor.sleeper": 50, "track.modeCount": 5}) == OK
        assert inst.lib.fmi2EnterInitializationMode(inst.c) == OK
        assert inst.lib.fmi2ExitInitializationMode(inst.c) == ERROR
        assert error_lines(log, inst.name, "fmi2ExitInitializationMode", "track.modeCount")
        return inst
    assert inst.set(setup) == OK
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
            lambda i, x: (
                i.c,
                vr_array([out]),
                1,
                vr_array([speed]),
                1,
                real_array([1.0]),
                real_array([0.0]),
            ),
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


# Per model: what makes a small, valid set-up (Track's wheel positions are inputs; the
# wheelbase is 2 x 0.625 m).
SMALL_FOR = {
    "VehicleTrack": SMALL,
    "Track": {**SMALL_TRACK, "wheel[1].position": 3.0, "wheel[2].position": 1.75},
    "Vehicle": {"vehicle.initialPosition": 3.0},
}


def outputs(inst):
    return inst.get_reals(inst.model.names("output"))


def run_steps(inst, n, inputs=None):
    for _ in range(n):
        if inputs:
            assert inst.set(inputs) == OK
        assert inst.step(H) == OK, inst.log.errors_of(inst.name)
    return outputs(inst)
