"""Robustness at the C interface: log categories follow fmi2SetDebugLogging, errors are always
logged, and '%' in names reaches the logger as text (see robustness.py)."""

import ctypes
from ctypes import byref, c_char_p, c_int

from robustness import (
    SMALL,
    H,
    error_lines,
    fresh_name,
)

import fmi_ctypes as F
from fmi_ctypes import DISCARD, ERROR, OK, Instance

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
    assert error_lines(
        log, loud.name, "fmi2SetDebugLogging", 'unknown log category "logNoSuchThing"'
    )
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
    assert (
        vt.lib.fmi2Instantiate(
            PERCENT_NAME.encode(), 1, b"{%n%s%n}", None, byref(log.callbacks), 0, 1
        )
        is None
    )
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
    c = vt.lib.fmi2Instantiate(
        name.encode(), 1, vt.guid.encode(), vt.resource_uri.encode(), callbacks, 0, 1
    )
    assert c
    category = (c_char_p * 1)(b"%n%n%s%x%%")
    assert vt.lib.fmi2SetDebugLogging(c, 1, 1, category) == ERROR
    vt.lib.fmi2FreeInstance(c)
    texts = [r[3] for r in LOG.of(name)]
    assert "fmi2Instantiate: instance of VehicleTrack created" in texts
    assert any('unknown log category "%n%n%s%x%%"' in t for t in texts), texts
