"""Robustness at the C interface: fmi2DeSerializeFMUstate with random and corrupted buffers,
nonsense scalar arguments, odd resource locations and FMU states of another model (see
robustness.py)."""

import ctypes
import math
import random
import struct
from ctypes import byref, c_char_p, c_double, c_int, c_size_t

from robustness import (
    SMALL,
    SMALL_FOR,
    STEP,
    H,
    fresh_name,
    reach,
    run_steps,
)

import fmi_ctypes as F
from fmi_ctypes import ERROR, OK, Instance, int_array, real_array, vr_array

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
                data[pos : pos + 8] = (
                    struct.pack(
                        "<Q", rng.choice([0, 1, 2**31, 2**32 - 1, 2**63, 2**64 - 1, len(valid)])
                    )
                    if rng.random() < 0.5
                    else struct.pack("<d", rng.choice([math.nan, math.inf, -1e300, 0.0]))
                )
        return bytes(data)

    buffers = [rng.randbytes(rng.randint(0, 2 * len(valid))) for _ in range(FUZZ_RANDOM // 2)]
    buffers += [
        valid[:8] + rng.randbytes(rng.randint(0, len(valid))) for _ in range(FUZZ_RANDOM // 2)
    ]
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
        (
            "fmi2SetRealInputDerivatives",
            (c, vr_array([speed]), 1, int_array([0]), real_array([1.0])),
            "order 0",
        ),
        (
            "fmi2SetRealInputDerivatives",
            (c, vr_array([speed]), 1, int_array([3]), real_array([1.0])),
            "order 3",
        ),
        (
            "fmi2SetRealInputDerivatives",
            (c, vr_array([out]), 1, int_array([1]), real_array([1.0])),
            "not an input",
        ),
        (
            "fmi2SetRealInputDerivatives",
            (c, vr_array([speed]), 1, int_array([1]), real_array([math.nan])),
            "not finite",
        ),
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
            (
                c,
                vr_array([out]),
                1,
                vr_array([speed]),
                1,
                real_array([math.inf]),
                real_array([0.0]),
            ),
            "not finite",
        ),
        ("fmi2SetDebugLogging", (c, 1, 1, (c_char_p * 1)(b"\xff\xfe")), "unknown log category"),
    ]
    for function, args, words in cases:
        before = len(log.errors_of(inst.name))
        assert getattr(lib, function)(*args) == ERROR, (function, args)
        errors = log.errors_of(inst.name)[before:]
        assert len(errors) == 1 and errors[0][4].startswith(function) and words in errors[0][4], (
            errors
        )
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
    for uri in (
        b"",
        b"http://example.com/x",
        b"file://%zz",
        b"not a uri",
        b"file:///does/not/exist",
    ):
        name = fresh_name("uri")
        c = vt.lib.fmi2Instantiate(
            name.encode(), 1, vt.guid.encode(), uri, byref(log.callbacks), 0, 1
        )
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
