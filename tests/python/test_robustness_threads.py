"""Robustness at the C interface: instances on several threads and several loads of one binary
share no mutable state (see robustness.py)."""

import shutil
import threading
import time

from robustness import (
    SMALL,
    H,
    fresh_name,
)

from fmi_ctypes import OK, Instance, Model

# ============================================================================================
# 5. Threads and several loads of one binary: no shared mutable state.

THREADS = 8
THREAD_STEPS = 300
THREAD_H = 5e-3  # 1.5 s simulated per instance, 20 m/s at most: the wheels stay on the 60.6 m rail


def thread_values(k):
    # Each instance different, so that any crosstalk shows in the numbers.
    return {
        "speed": 5.0 + 2.0 * k,
        "wheel[1].flat[1].depth": 2e-4 * (k + 1),
        "wheel[1].flat[1].length": 0.04,
    }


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
