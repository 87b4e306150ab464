"""Robustness at the C interface: NULL pointers, empty calls, unknown value references and
wrong types, through ctypes (see robustness.py)."""

import ctypes
from ctypes import byref, c_char_p, c_size_t

import pytest
from robustness import (
    STEP,
    H,
    call_table,
    error_lines,
    fresh_name,
    own_serialized,
    own_state,
    reach,
)

import fmi_ctypes as F
from fmi_ctypes import ERROR, OK, int_array, real_array, vr_array

# ============================================================================================
# 2. NULL pointers, empty calls, unknown value references, wrong types.


def pointer_cases(model):
    """(id, function, args factory on an instance in stepComplete, expected status, words of the
    logged reason). Every pointer argument of every function with a component is NULL once,
    with counts that make it matter (nvr = 1)."""
    speed, out, sleeper = (
        model.vr("speed"),
        model.vr("wheel[1].contactForce"),
        model.vr("monitor.sleeper"),
    )
    one = lambda: vr_array([speed])  # noqa: E731
    cases = [
        (
            "SetDebugLogging categories",
            "fmi2SetDebugLogging",
            lambda i, x: (i.c, 1, 1, None),
            ERROR,
            "categories",
        ),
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
            (
                f"{getter} vr",
                getter,
                lambda i, x, b=buffer: (i.c, None, 1, b()),
                ERROR,
                "vr is NULL",
            ),
            (
                f"{getter} value",
                getter,
                lambda i, x, r=ref: (i.c, vr_array([r]), 1, None),
                ERROR,
                "value is NULL",
            ),
        ]
    for setter, buffer in (
        ("fmi2SetReal", lambda: real_array([1.0])),
        ("fmi2SetInteger", lambda: int_array([5])),
        ("fmi2SetBoolean", lambda: int_array([1])),
        ("fmi2SetString", lambda: (c_char_p * 1)(b"x")),
    ):
        cases += [
            (
                f"{setter} vr",
                setter,
                lambda i, x, b=buffer: (i.c, None, 1, b()),
                ERROR,
                "vr is NULL",
            ),
            (f"{setter} value", setter, lambda i, x: (i.c, one(), 1, None), ERROR, "value is NULL"),
        ]
    cases += [
        (
            "GetFMUstate FMUstate",
            "fmi2GetFMUstate",
            lambda i, x: (i.c, None),
            ERROR,
            "FMUstate is NULL",
        ),
        (
            "SetFMUstate FMUstate",
            "fmi2SetFMUstate",
            lambda i, x: (i.c, None),
            ERROR,
            "FMUstate is NULL",
        ),
        # §2.1.8: freeing NULL (or a NULL *FMUstate) is ignored.
        ("FreeFMUstate FMUstate", "fmi2FreeFMUstate", lambda i, x: (i.c, None), OK, None),
        (
            "FreeFMUstate *FMUstate",
            "fmi2FreeFMUstate",
            lambda i, x: (i.c, byref(F.fmi2FMUstate())),
            OK,
            None,
        ),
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
    for position, what in (
        (1, "vUnknown_ref"),
        (3, "vKnown_ref"),
        (5, "dvKnown"),
        (6, "dvUnknown"),
    ):
        cases.append(
            (
                f"GetDirectionalDerivative {what}",
                "fmi2GetDirectionalDerivative",
                lambda i, x, p=position: dd(i, p),
                ERROR,
                f"{what} is NULL",
            )
        )
    sid = lambda i, nulled: tuple(  # noqa: E731
        None if k == nulled else a
        for k, a in enumerate((i.c, one(), 1, int_array([1]), real_array([0.5])))
    )
    for position, what in ((1, "vr"), (3, "order"), (4, "value")):
        cases.append(
            (
                f"SetRealInputDerivatives {what}",
                "fmi2SetRealInputDerivatives",
                lambda i, x, p=position: sid(i, p),
                ERROR,
                f"{what} is NULL",
            )
        )
        # Refused either way (maxOutputDerivativeOrder = 0), but NULLs must not be read first.
        cases.append(
            (
                f"GetRealOutputDerivatives {what}",
                "fmi2GetRealOutputDerivatives",
                lambda i, x, p=position: sid(i, p),
                ERROR,
                "fmi2GetRealOutputDerivatives",
            )
        )
    for function, kind in (
        ("fmi2GetStatus", 0),
        ("fmi2GetRealStatus", 2),
        ("fmi2GetIntegerStatus", 1),
        ("fmi2GetBooleanStatus", 3),
        ("fmi2GetStringStatus", 1),
    ):
        cases.append(
            (
                f"{function[4:]} value",
                function,
                lambda i, x, k=kind: (i.c, k, None),
                ERROR,
                "value is NULL",
            )
        )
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
        assert len(errors) == 1 and errors[0][4].startswith(function) and reason in errors[0][4], (
            errors
        )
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
    for function in (
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
    ):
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
        (
            "fmi2SetInteger",
            speed,
            int_array([5]),
            "(speed) is a Real, not a Integer",
        ),  # Integer on a Real
        ("fmi2GetInteger", out, int_array([0]), "is a Real, not a Integer"),
        (
            "fmi2GetReal",
            sleeper,
            real_array([0]),
            "(monitor.sleeper) is a Integer, not a Real",
        ),  # Real on an Integer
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
        assert len(errors) == 1 and errors[0][4].startswith(function) and words in errors[0][4], (
            errors
        )
    # A refused SetReal stores nothing, not even the valid values before the bad one.
    assert lib.fmi2SetReal(c, vr_array([speed, unknown]), 2, real_array([7.0, 1.0])) == ERROR
    assert inst.get_reals(["speed"]) == [19.444444444444446]
    assert inst.step(H) == OK
    inst.free()
    assert len(cases) == 26
