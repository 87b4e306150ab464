"""The brake model on a wagon's four axles (examples/brake/WagonBrake.py) driving WagonTrack.fmu
through the master of examples/python/braking.py.

What these tests would catch: a brake model whose generalisation to n wheels changed its physics
(its analytic stop with the wagon's mass), a master that loses distance between the brake model
and the wagon, and a wagon whose load transfer under braking does not follow the statics of
MODEL.md "Wagons and trains" (the body's moment onto the leading bogie, each bogie's onto its
leading wheel), or that loses weight.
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

FMU = REPO_ROOT / "target" / "fmu" / "WagonTrack.fmu"
STEP = 78e-6
STATIC_LOAD = 102514.5

# A hard stop of some 65 m from 70 km/h: 3 m/s^2 after a 0.2 s cylinder lag, mu = 0.6, perfect
# wheels (WagonTrack.fmu's flat on wheel 1 removed), the wagon's load-transfer heights of the
# example. The trailing wheel, unloaded by
# some 20 %, needs an adhesion of 0.38 and rolls (at 5 m/s^2 it would need 0.76: it slides and
# the stop is longer, as it should be).
DEMAND = 3.0
HARD_STOP = dict(bm.WAGON_BRAKE, demandDeceleration=DEMAND, cylinderTimeConstant=0.2,
                 brakeStart=0.1, adhesionCoefficient=0.6)
STOP_TIME = 8.0
VEHICLE = dict(bm.WAGON_VEHICLE, **{"wheel[1].flat[1].depth": 0.0})


@pytest.fixture(scope="module")
def wagon_brake(tmp_path_factory):
    path = brake_build.build(tmp_path_factory.mktemp("brake"), "WagonBrake")
    problems = validate_fmu(str(path))
    assert problems == [], problems
    return path


@pytest.fixture(scope="module")
def hard_stop(wagon_brake):
    if not FMU.is_file():
        pytest.fail(f"{FMU} does not exist: run `cargo run --release -p fmu-build -- package`",
                    pytrace=False)
    side = bm.MonolithicSide(FMU, VEHICLE, STOP_TIME)
    try:
        return bm.run_braking(side, wagon_brake, HARD_STOP, STEP, STOP_TIME,
                              after_standstill=0.2)
    finally:
        side.close()


def test_the_wagon_brake_acts_on_four_wheels(wagon_brake):
    side = bm.MonolithicSide(FMU, {}, 0.1)
    try:
        assert side.wheels == (1, 2, 3, 4)
        run = bm.run_braking(side, wagon_brake, dict(HARD_STOP, brakeStart=0.0), STEP, 0.05)
    finally:
        side.close()
    assert run.slip.shape == (len(run.time), 4)
    assert run.contact_force.shape == (len(run.time), 4)
    # The brake model received the four contact forces (the static loads at the start).
    np.testing.assert_allclose(run.forces_given[1], [STATIC_LOAD] * 4, rtol=1e-6)


def test_the_braked_wagon_stops_at_the_analytic_distance(hard_stop):
    p = HARD_STOP
    t_stop, x_stop = analytic_stop(p["initialSpeed"], p["brakeStart"], p["demandDeceleration"],
                                   p["cylinderTimeConstant"])
    analytic = x_stop - p["initialSpeed"] * p["brakeStart"]
    print(f"stopping distance {hard_stop.stopping_distance():.4f} m, analytic {analytic:.4f} m")
    # Perfect wheels, mu far above the demand: every wheel rolls, the stop is the analytic one
    # to the communication step (78 us at 19.4 m/s: 1.5 mm of 65 m).
    assert hard_stop.stopping_distance() == pytest.approx(analytic, rel=5e-5)
    assert hard_stop.stop_time == pytest.approx(t_stop, abs=2 * STEP)
    # All four wheels travelled as far, and stand still afterwards.
    after = hard_stop.time >= hard_stop.stop_time
    travel = hard_stop.position[-1] - hard_stop.position[0]
    np.testing.assert_allclose(travel, travel[0], rtol=1e-12)
    assert np.ptp(hard_stop.position[after], axis=0).max() < 1e-6


def test_braking_moves_load_to_the_leading_bogie_and_wheels_as_the_statics_say(hard_stop):
    p = HARD_STOP
    start = p["brakeStart"] + 6 * p["cylinderTimeConstant"]
    acceleration, measured = bm.steady_braking(hard_stop, start, start + 1.0)
    analytic = bm.braked_loads(acceleration, VEHICLE)
    print("measured", np.round(measured, 1), "statics", np.round(analytic, 1))
    assert acceleration == pytest.approx(-DEMAND, rel=3e-3)
    # The transfer is large (wheel 1 carries half as much again as wheel 4) ...
    assert analytic[0] > 1.45 * analytic[3]
    # the leading bogie the heavier, and in each bogie its leading wheel:
    assert analytic[0] + analytic[1] > analytic[2] + analytic[3]
    assert analytic[0] > analytic[1] and analytic[2] > analytic[3]
    # ... the weight stays what it is, and each wheel carries what the statics say (the mean
    # over a second of the sleeper-passing ripple, which is some 0.1 % at any instant; the
    # means agree within a few newtons).
    assert measured.sum() == pytest.approx(4 * STATIC_LOAD, rel=1e-5)
    np.testing.assert_allclose(measured, analytic, rtol=1e-4)
    # Without braking the four loads are the static one (the statics at a = 0).
    np.testing.assert_allclose(bm.braked_loads(0.0, VEHICLE), [STATIC_LOAD] * 4, rtol=1e-12)
    np.testing.assert_allclose(hard_stop.contact_force[0], [STATIC_LOAD] * 4, rtol=1e-6)
