"""The pythonfmu brake model (examples/brake) and its coupling master (examples/python/braking.py).

The brake FMU is built here, by pythonfmu from the suite's own environment, as a supplier would
build it. What these tests would catch: a brake model whose integration or lag is wrong
(analytic stopping distance), a master that loses distance between the brake model and the
vehicle (the vehicle's travel against the same value), an adhesion limit that does not follow
the contact forces it receives (mu * sum P_j through the flat impacts), and a split
Vehicle.fmu + Track.fmu coupling that disagrees with VehicleTrack.fmu under braking.
"""

import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy.validation import validate_fmu

REPO_ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO_ROOT / "examples" / "python"))
sys.path.insert(0, str(REPO_ROOT / "examples" / "brake"))

import braking as bm  # noqa: E402
import build as brake_build  # noqa: E402
from BrakeModel import analytic_stop  # noqa: E402

from split_master import Slave  # noqa: E402

FMU_DIR = REPO_ROOT / "target" / "fmu"
STEP = 78e-6
V0 = 70 / 3.6


def fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`",
                    pytrace=False)
    return path


@pytest.fixture(scope="module")
def brake_fmu(tmp_path_factory):
    path = brake_build.build(tmp_path_factory.mktemp("brake"))
    problems = validate_fmu(str(path))
    assert problems == [], problems
    return path


# A hard stop of some 40 m (it would fit even the fixed Table 1 rail): 5 m/s^2 after a 0.2 s
# cylinder lag, mu = 0.6 (rolling).
HARD_STOP = dict(bm.S5_BRAKE, demandDeceleration=5.0, cylinderTimeConstant=0.2, brakeStart=0.1,
                 adhesionCoefficient=0.6)


def test_brake_model_alone_matches_its_analytic_stop(brake_fmu):
    """Constant contact forces, communication steps of 1 ms (10 RK4 sub-steps each): the
    stopping instant and distance of a constant demand behind the first-order lag."""
    brake = Slave(brake_fmu, "brake")
    try:
        f = brake.fmu
        f.setupExperiment(startTime=0.0)
        brake.set_start_values(bm.S5_BRAKE)
        f.enterInitializationMode()
        f.exitInitializationMode()
        speed, distance = brake.vr(["speed", "distance"])
        t, h = 0.0, 1e-3
        while f.getReal([speed])[0] > 0.0:
            f.doStep(t, h)
            t += h
            assert t < 30.0
        stop_distance = f.getReal([distance])[0]
    finally:
        brake.close()
    p = bm.S5_BRAKE
    t_stop, x_stop = analytic_stop(p["initialSpeed"], p["brakeStart"], p["demandDeceleration"],
                                   p["cylinderTimeConstant"])
    # No lag: v0/a + t_b; the lag adds tau to the stopping time.
    assert t_stop == pytest.approx(0.5 + V0 / 1.0 + 0.5, rel=1e-12)
    # Standstill falls inside the last step taken.
    assert t - h < t_stop <= t + 1e-9
    assert stop_distance == pytest.approx(x_stop, rel=1e-9)


def test_coupled_stopping_distance_through_vehicle_track(brake_fmu):
    side = bm.MonolithicSide(fmu("VehicleTrack"), {}, 10.0)
    try:
        run = bm.run_braking(side, brake_fmu, HARD_STOP, STEP, 10.0, after_standstill=0.1)
    finally:
        side.close()
    p = HARD_STOP
    t_stop, x_stop = analytic_stop(p["initialSpeed"], p["brakeStart"], p["demandDeceleration"],
                                   p["cylinderTimeConstant"])
    analytic = x_stop - p["initialSpeed"] * p["brakeStart"]
    print(f"stopping distance {run.stopping_distance():.4f} m (vehicle), "
          f"{run.brake_distance[-1] - V0 * p['brakeStart']:.4f} m (brake), "
          f"analytic {analytic:.4f} m")
    # Not exactly the analytic value: where the flat unloads a wheel (down to loss of contact)
    # it slides for a moment, and the rail's sliding force mu P_j through the impact's peak
    # brakes a little harder than the rolling wheel would.
    assert run.stopping_distance() == pytest.approx(analytic, rel=5e-3)
    assert run.stop_time == pytest.approx(t_stop, rel=5e-3)
    # The wheels stand still after the stop.
    assert np.ptp(run.position[run.time >= run.stop_time, 0]) < 1e-6


# Demand above adhesion: 2 m/s^2 against mu = 0.08 (about 0.8 m/s^2), brake applied at once with
# a short lag, over the first two passages of S1's flat (t = 0.094 s and 0.230 s).
SLIDING = dict(bm.S5_BRAKE, demandDeceleration=2.0, cylinderTimeConstant=0.01, brakeStart=0.0,
               adhesionCoefficient=0.08)
SLIDING_STOP = 0.3


@pytest.fixture(scope="module")
def sliding_runs(brake_fmu):
    runs = {}
    side = bm.MonolithicSide(fmu("VehicleTrack"), {}, SLIDING_STOP)
    try:
        runs["mono"] = bm.run_braking(side, brake_fmu, SLIDING, STEP, SLIDING_STOP)
    finally:
        side.close()
    side = bm.SplitSide(fmu("Vehicle"), fmu("Track"), {}, SLIDING_STOP)
    try:
        runs["split"] = bm.run_braking(side, brake_fmu, SLIDING, STEP, SLIDING_STOP)
    finally:
        side.close()
    return runs


def test_brake_force_follows_adhesion_through_the_impacts(sliding_runs):
    run = sliding_runs["mono"]
    mu = SLIDING["adhesionCoefficient"]
    available = mu * run.forces_given.sum(axis=1)
    sliding = (run.slip > 0.0).all(axis=1)
    # Once the cylinder exceeds the adhesion both wheels slide and stay sliding (WSP cycles).
    late = run.time > 0.03
    assert sliding[late].all()
    np.testing.assert_allclose(run.brake_force[late], available[late], rtol=1e-12)
    # The flat's impact: the contact forces dip (the wheel unloads) then peak, and the brake
    # force with them.
    total = run.forces_given.sum(axis=1)
    static = total[0]
    impact = (run.time > 0.08) & (run.time < 0.12)
    assert total[impact].min() < 0.8 * static and total[impact].max() > 1.4 * static
    assert run.brake_force[impact].min() == pytest.approx(mu * total[impact].min(), rel=1e-12)
    assert run.brake_force[impact].max() == pytest.approx(mu * total[impact].max(), rel=1e-12)
    # The car decelerates at about mu g (plus the wheels' rotating inertia at work).
    assert -run.acceleration[late].mean() == pytest.approx(mu * 9.81 * 205029 / 9.81 / 20900,
                                                           rel=0.05)


def test_split_agrees_with_vehicle_track_under_braking(sliding_runs):
    mono, split = sliding_runs["mono"], sliding_runs["split"]
    a = bm.flat_passages(mono, 1)
    b = bm.flat_passages(split, 1)
    assert len(a) == len(b) == 2
    for pa, pb in zip(a, b):
        print(f"peak {pa['peak'] / 1e3:.2f} kN (VehicleTrack) vs {pb['peak'] / 1e3:.2f} kN "
              f"(split) at {pa['speed'] * 3.6:.2f} km/h")
        assert pb["peak"] == pytest.approx(pa["peak"], rel=5e-3)
        assert pb["time"] == pytest.approx(pa["time"], abs=2 * STEP)
