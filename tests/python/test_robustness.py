"""Robustness of the packaged FMUs at the C interface, the life cycle: every exported function
in every state (the state table of FMI 2.0 §4.2.4), the exported symbols, and many life cycles
without memory growth or leaks. The other themes are in test_robustness_*.py; what they share
is in robustness.py.
"""

import math
import shutil
import subprocess
from ctypes import byref

import pytest
from robustness import (
    ERR_INIT,
    ERR_STEP,
    FAILING_STEP,
    INIT,
    INST,
    REPO_ROOT,
    RESET,
    RUNAWAY_SPEED,
    SMALL,
    STATE_NAMES,
    STATES,
    STEP,
    TERM,
    H,
    call_table,
    reach,
)

import fmi_ctypes as F
from fmi_ctypes import ERROR, OK, Instance, Log, real_array, vr_array

# ============================================================================================
# 1. Every exported function in every state (FMI 2.0 §4.2.4).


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
    assert set(ALLOWED) == set(F.SIGNATURES) - {
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2Instantiate",
    }
    assert len(STATE_CASES) == 31 * 7


@pytest.fixture(params=["VehicleTrack", "consist"])
def state_model(request):
    """The FMUs the state table is checked on: VehicleTrack.fmu, and a consist FMU (built from
    its resources at instantiation by the same generic FMI layer)."""
    return request.getfixturevalue("vt" if request.param == "VehicleTrack" else "consist")


@pytest.mark.parametrize("function,state", STATE_CASES, ids=[f"{f}-{s}" for f, s in STATE_CASES])
def test_every_function_in_every_state(state_model, log, function, state):
    vt = state_model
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
    out = subprocess.run(
        [nm, "-D", "--defined-only", str(vt.library_path)],
        capture_output=True,
        text=True,
        check=True,
    )
    symbols = {
        line.split()[-1] for line in out.stdout.splitlines() if line.split()[1] in "TtDdBbRrVvWw"
    }
    assert set(F.SIGNATURES) <= symbols
    assert {s for s in symbols if not s.startswith("fmi2")} == set(), "exports beyond the fmi2 API"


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
            pytest.fail(f"{tool} is not installed", pytrace=False)
    result = subprocess.run(
        [str(REPO_ROOT / "tests" / "leaks" / "run.sh"), "50"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stdout + result.stderr
    assert "ok: 50 cycles, no memory errors, nothing lost" in result.stdout
