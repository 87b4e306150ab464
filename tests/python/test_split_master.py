"""Vehicle.fmu + Track.fmu coupled by the fmpy master of examples/python/split_master.py,
checked against VehicleTrack.fmu (the same model integrated as one system) at the same
communication step.

What a wrong split would get wrong: a coupling scheme that does not converge, a track datum
that depends on the vehicle's reference, a static load or initial state that differ between
the halves (the perfect wheel would bounce), or wheel positions / flat phases that drift apart
when the speed changes.
"""

import sys
import time
from pathlib import Path

import numpy as np
import pytest
from fmpy.validation import validate_fmu

REPO_ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT / "examples" / "python"))

import split_master as sm  # noqa: E402  (needs the path above)

FMU_DIR = REPO_ROOT / "target" / "fmu"
PAPER_STEP = 78e-6  # s
STATIC_WHEEL_LOAD = 102514.5  # N, MODEL.md: ((M_c + M_t)/2 + M_w) g for Table 1

# S4 (MODEL.md): 1 mm x 52.8 mm flat on the front wheel, 27 km/h. The impact is at 0.0727 s,
# so 0.1 s covers it for the convergence study.
S4 = sm.S4
S4_STOP = sm.S4_STOP
S4_IMPACT_STOP = 0.1
# S1 (MODEL.md) is the FMUs' default parameter set: rear flat 0.4 mm x 52 mm, 70 km/h.
S1 = {}
S1_STOP = 0.306

PERFECT_WHEELS = {f"wheel[{j}].flat[{m}].depth": 0.0 for j in (1, 2) for m in (1, 2, 3)}
KMH = 1 / 3.6


def fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(
            f"{path} does not exist: build it first with "
            "`cargo run --release -p fmu-build -- package` (tests/run_all.sh does this)",
            pytrace=False,
        )
    return path


@pytest.fixture(scope="module")
def paths():
    return {name: fmu(name) for name in ("Vehicle", "Track", "VehicleTrack")}


_MONOLITHIC = {}


def monolithic(paths, start_values, stop, step, key):
    """VehicleTrack.fmu runs are shared between tests (the reference does not change)."""
    if key not in _MONOLITHIC:
        _MONOLITHIC[key] = sm.run_monolithic(paths["VehicleTrack"], start_values, stop, step)
    return _MONOLITHIC[key]


def split(paths, start_values, stop, step, scheme="recommended", **kwargs):
    return sm.run_split(
        paths["Vehicle"], paths["Track"], start_values, stop, step, scheme, **kwargs
    )


def assert_matches_monolithic(run, ref, what):
    assert np.array_equal(run.time, ref.time), f"{what}: different communication points"
    for w, name in ((0, "front"), (1, "rear")):
        peak = ref.contact_force[:, w].max()
        peak_err = abs(run.contact_force[:, w].max() - peak) / peak
        assert peak_err <= 5e-3, (
            f"{what}: peak {name} contact force {run.contact_force[:, w].max():.1f} N vs "
            f"{peak:.1f} N monolithic ({100 * peak_err:.3f} % > 0.5 %)"
        )
        rms = np.sqrt(np.mean((run.contact_force[:, w] - ref.contact_force[:, w]) ** 2))
        assert rms <= 1e-2 * peak, (
            f"{what}: RMS {name} contact-force difference {rms:.1f} N is more than 1 % of the "
            f"peak {peak:.1f} N"
        )


# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["Vehicle", "Track"])
def test_fmpy_validation_finds_no_problem(name):
    # Schema, variable rules, ModelStructure (an output's dependencies decide whether masters
    # see an algebraic loop between the two FMUs).
    problems = validate_fmu(str(fmu(name)))
    assert problems == [], "\n".join(problems)


def test_recommended_scheme_reproduces_s4(paths):
    ref = monolithic(paths, S4, S4_STOP, PAPER_STEP, "S4")
    run = split(paths, S4, S4_STOP, PAPER_STEP)
    # The reference itself must be S4 (MODEL.md: peak P_1 = 221.6 kN at 0.0727 s), otherwise
    # this comparison would prove nothing about the scenario.
    assert ref.contact_force[:, 0].max() == pytest.approx(221.6e3, rel=2e-3)
    assert ref.time[ref.contact_force[:, 0].argmax()] == pytest.approx(0.0727, abs=5e-4)
    assert_matches_monolithic(run, ref, "S4, recommended, 78 us")


def test_recommended_scheme_with_the_exponential_track(paths):
    # Track.fmu and VehicleTrack.fmu with solver.method = exponential and K = 4N at 78 us (a
    # mode count RK4 refuses at that step); Vehicle.fmu has no such parameter.
    start = {**S4, "solver.method": 2, "track.modeCount": 400}
    ref = monolithic(paths, start, 0.1, PAPER_STEP, "S4-exponential")
    run = split(paths, start, 0.1, PAPER_STEP)
    assert ref.contact_force[:, 0].max() == pytest.approx(219.97e3, rel=1e-3)
    assert_matches_monolithic(run, ref, "S4, exponential track, recommended, 78 us")


def test_recommended_scheme_reproduces_s1(paths):
    ref = monolithic(paths, S1, S1_STOP, PAPER_STEP, "S1")
    run = split(paths, S1, S1_STOP, PAPER_STEP)
    # The rear flat makes the rear peak well above the static load: a real impact is compared.
    assert ref.contact_force[:, 1].max() > 1.5 * STATIC_WHEEL_LOAD
    assert_matches_monolithic(run, ref, "S1, recommended, 78 us")


def test_every_scheme_converges_with_the_communication_step(paths, capsys):
    # The iterative scheme is at the round-off level of the comparison from 78 us on, where a
    # strict decrease is no property of it; test_iterative_scheme_matches_vehicle_track bounds it.
    steps = (312e-6, 156e-6, 78e-6, 39e-6)
    errors = {scheme: [] for scheme in sm.EXPLICIT_SCHEMES}
    seconds = {scheme: 0.0 for scheme in sm.EXPLICIT_SCHEMES}
    for h in steps:
        ref = monolithic(paths, S4, S4_IMPACT_STOP, h, ("S4 impact", h))
        for scheme in sm.EXPLICIT_SCHEMES:
            start = time.perf_counter()
            run = split(paths, S4, S4_IMPACT_STOP, h, scheme)
            seconds[scheme] += time.perf_counter() - start
            errors[scheme].append(sm.peak_error(run, ref))

    lines = ["", "S4 peak front contact force, split vs VehicleTrack.fmu at the same step"]
    header = "".join(f"{h * 1e6:>10.0f} us" for h in steps)
    lines.append(f"{'scheme':<14s}{header}   run time")
    for scheme in sm.EXPLICIT_SCHEMES:
        lines.append(
            f"{scheme:<14s}"
            + "".join(f"{100 * e:>+12.3f}%" for e in errors[scheme])
            + f"   {seconds[scheme]:.2f} s"
        )
    with capsys.disabled():  # the table is part of the suite's output, also without -s
        print("\n".join(lines))

    for scheme, errs in errors.items():
        magnitudes = [abs(e) for e in errs]
        assert all(b < a for a, b in zip(magnitudes, magnitudes[1:])), (
            f"{scheme}: the peak error does not decrease with the step: "
            + ", ".join(f"{h * 1e6:.0f} us {100 * e:+.3f} %" for h, e in zip(steps, errs))
        )
    # The recommended scheme is second order (linear extrapolation of the force and linear
    # interpolation of the tread): each halving of the step cuts its error by about 4.
    rec = [abs(e) for e in errors["recommended"]]
    assert all(b < a / 3 for a, b in zip(rec, rec[1:])), f"recommended: {errors['recommended']}"
    # At the paper's step the choice of scheme matters: the held-input schemes are far off.
    i78 = steps.index(78e-6)
    assert abs(errors["recommended"][i78]) < 5e-3
    assert abs(errors["gauss-seidel"][i78]) > 2 * abs(errors["recommended"][i78])
    assert abs(errors["jacobi"][i78]) > 2 * abs(errors["gauss-seidel"][i78])


@pytest.mark.parametrize(
    "tread_offset, car_body_mass, static_load",
    [
        (0.0, None, STATIC_WHEEL_LOAD),
        (1e-3, None, STATIC_WHEEL_LOAD),
        # MODEL.md: M_c = 15217.6 kg gives W = 82 kN. Track's own default static load is
        # Table 1's, so only this case shows that the vehicle's load reaches Track's
        # equilibrium (a master that skips the transfer starts 25 % off).
        (0.0, 15217.6, 82e3),
    ],
)
def test_perfect_wheels_stay_at_the_static_load(paths, tread_offset, car_body_mass, static_load):
    # MODEL.md: from the quasi-static moving start a perfect wheel at 70 km/h stays within
    # 0.5 % of the static load. Track takes its datum from the tread at initialization, so a
    # vehicle that measures its tread from another reference (+1 mm here) changes nothing.
    start = dict(PERFECT_WHEELS, speed=70 * KMH)
    if car_body_mass is not None:
        start["vehicle.carBodyMass"] = car_body_mass
    run = split(paths, start, 0.1, PAPER_STEP, tread_offset=tread_offset)
    assert run.time[-1] == pytest.approx(0.1)
    deviation = np.abs(run.contact_force / static_load - 1).max(axis=0)
    assert np.all(deviation <= 5e-3), (
        f"tread offset {tread_offset} m, static load {static_load} N: contact force deviates "
        f"by {100 * deviation[0]:.3f} % (front), {100 * deviation[1]:.3f} % (rear)"
    )
    # The wheels do roll: 70 km/h for 0.1 s.
    assert run.position[-1, 0] - run.position[0, 0] == pytest.approx(70 * KMH * 0.1, rel=1e-9)


def flat_passages(run, w):
    """(first, last) communication times of each contiguous stretch with a flat in contact."""
    on = run.flat_depth[:, w] > 0
    edges = np.flatnonzero(np.diff(on.astype(int)))
    starts = [i + 1 for i in edges if not on[i]]
    ends = [i for i in edges if on[i]]
    if on[0]:
        starts.insert(0, 0)
    if on[-1]:
        ends.append(len(on) - 1)
    return list(zip(starts, ends))


def test_deceleration_keeps_positions_and_flat_phase_consistent(paths):
    # 70 -> 30 km/h in 0.25 s, the speed and its derivative given to every FMU at every step.
    # Flats on both wheels: S4's front flat (passes twice) and S1's rear flat.
    v0, v1, stop = 70 * KMH, 30 * KMH, 0.25
    accel = (v1 - v0) / stop

    def speed(t):
        return v0 + accel * t, accel

    start = {
        "wheel[1].flat[1].depth": 1e-3,
        "wheel[1].flat[1].length": 0.0528,
        "wheel[1].flat[1].position": 0.5,
    }
    h = PAPER_STEP
    run = split(paths, start, stop, h, speed=speed)
    ref = sm.run_monolithic(paths["VehicleTrack"], start, stop, h, speed=speed)

    # Positions: the same polynomial x_n + v tau + a tau^2/2 in every FMU, and the exact one.
    assert np.abs(run.position - ref.position).max() <= 1e-9
    x1 = 10.0 + v0 * run.time + accel * run.time**2 / 2
    assert np.abs(run.position[:, 0] - x1).max() <= 1e-9, "the speed derivative was not used"
    assert np.abs(run.position[:, 1] - (x1 - 1.25)).max() <= 1e-9

    # Flat phase: every passage starts and ends at the same communication point (within one
    # step), and the impact (largest contact force from the passage start to 10 ms after its
    # end) is at the same time within one step.
    for w, name in ((0, "front"), (1, "rear")):
        mine, theirs = flat_passages(run, w), flat_passages(ref, w)
        expected = 2 if w == 0 else 1
        assert len(theirs) == expected, f"{name}: {len(theirs)} flat passages in the reference"
        assert len(mine) == len(theirs), f"{name}: {len(mine)} vs {len(theirs)} flat passages"
        for (a, b), (c, d) in zip(mine, theirs):
            assert abs(run.time[a] - ref.time[c]) <= h * (1 + 1e-9)
            assert abs(run.time[b] - ref.time[d]) <= h * (1 + 1e-9)
            window = (ref.time >= ref.time[c]) & (ref.time <= ref.time[d] + 0.01)
            t_mine = run.time[window][run.contact_force[window, w].argmax()]
            t_ref = ref.time[window][ref.contact_force[window, w].argmax()]
            assert abs(t_mine - t_ref) <= h * (1 + 1e-9), (
                f"{name} impact at {t_mine:.6f} s split, {t_ref:.6f} s monolithic"
            )
        assert np.abs(run.flat_depth[:, w] - ref.flat_depth[:, w]).max() <= 1e-9
    assert_matches_monolithic(run, ref, "deceleration 70 -> 30 km/h, recommended, 78 us")


def test_iterative_scheme_matches_vehicle_track(paths, capsys):
    # Strong coupling with state rollback: at the paper's step the peaks of both wheels must
    # agree with VehicleTrack.fmu within 0.1 %, at four times the step within 1 % (the
    # explicit recommended scheme is about 5 % off on S4 there). S1 runs its full 0.306 s.
    limits = {78e-6: 1e-3, 156e-6: 1e-2, 312e-6: 1e-2}
    lines = [
        "",
        "iterative scheme, peak contact force vs VehicleTrack.fmu at the same step",
        f"{'scenario':<9s}{'step':>8s}{'error P1':>11s}{'error P2':>11s}"
        f"{'iterations mean / max':>24s}{'run time':>10s}",
    ]
    failures = []
    for name, start, stop in (("S1", S1, S1_STOP), ("S4", S4, S4_STOP)):
        for h, limit in limits.items():
            ref = monolithic(paths, start, stop, h, name if h == PAPER_STEP else (name, h))
            # The flatted wheel's reference peak is an impact, far above the static load.
            assert ref.contact_force.max() > 1.5 * STATIC_WHEEL_LOAD, name
            begin = time.perf_counter()
            run = split(paths, start, stop, h, "iterative")
            seconds = time.perf_counter() - begin
            assert np.array_equal(run.time, ref.time)
            assert run.iterations is not None and len(run.iterations) == len(run.time) - 1
            errors = [
                abs(run.contact_force[:, w].max() - ref.contact_force[:, w].max())
                / ref.contact_force[:, w].max()
                for w in (0, 1)
            ]
            mean, most = run.iterations.mean(), run.iterations.max()
            lines.append(
                f"{name:<9s}{h * 1e6:>5.0f} us{100 * errors[0]:>10.4f}%{100 * errors[1]:>10.4f}%"
                f"{mean:>17.2f} / {most:<4d}{seconds:>9.2f} s"
            )
            for wheel_name, error in zip(("P1", "P2"), errors):
                if not error <= limit:  # NaN fails too
                    failures.append(
                        f"{name} at {h * 1e6:.0f} us: peak {wheel_name} off by "
                        f"{100 * error:.4f} % (limit {100 * limit:.1f} %)"
                    )
            # About two passes per step; many more would cost more than a finer explicit step.
            if not (mean < 4 and most <= 8):
                failures.append(f"{name} at {h * 1e6:.0f} us: {mean:.2f} / {most} iterations")
    with capsys.disabled():  # the table is part of the suite's output, also without -s
        print("\n".join(lines))
    assert not failures, "\n".join(failures + lines)


def test_iterative_scheme_with_decelerating_speed(paths):
    # The speed and its derivative are given again after every rollback: a master that left
    # them to the restored state would still agree, one that lost them would move the wheels
    # at the wrong speed and the flat would hit elsewhere.
    v0, v1, stop = 70 * KMH, 30 * KMH, 0.25
    accel = (v1 - v0) / stop

    def speed(t):
        return v0 + accel * t, accel

    run = split(paths, S1, stop, PAPER_STEP, "iterative", speed=speed)
    ref = sm.run_monolithic(paths["VehicleTrack"], S1, stop, PAPER_STEP, speed=speed)
    assert np.abs(run.position - ref.position).max() <= 1e-9
    assert np.abs(run.flat_depth - ref.flat_depth).max() <= 1e-9
    for w in (0, 1):
        peak = ref.contact_force[:, w].max()
        assert abs(run.contact_force[:, w].max() - peak) / peak <= 1e-3


@pytest.mark.parametrize("step", [PAPER_STEP, 312e-6])
def test_reading_track_before_resetting_its_inputs_equals_resetting_first(paths, step):
    # FMI.md "Inputs across a step": after fmi2DoStep, Track's contact force is evaluated with
    # its inputs extrapolated to the step's end. A Gauss-Seidel master that reads it before
    # giving Track the vehicle's new tread and position therefore gets the same forces as one
    # that sets them first (the recommended scheme's tread slope (u_n+1 - u_n)/h lands on
    # u_n+1; the wheels move with the speed). S4, through the impact.
    first = split(paths, S4, S4_IMPACT_STOP, step)
    read_before = split(paths, S4, S4_IMPACT_STOP, step, refresh_track_inputs=False)
    peak = first.contact_force.max()
    worst = np.max(np.abs(read_before.contact_force - first.contact_force)) / peak
    print(f"S4 at {step * 1e6:.0f} us: read before re-setting vs after, {worst:.2e} of the peak")
    assert worst < 1e-9
