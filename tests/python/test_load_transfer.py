"""Braking and traction inputs of VehicleTrack.fmu and Vehicle.fmu through fmpy: the load
transfer's check values of the model contract, its sign under traction, the rule that the load
transfer follows `acceleration` alone (never a derivative of `speed`), zero heights and zero
slip giving the FMU's results bit for bit, and a locked wheel's flat held at the contact.
"""

import shutil
import tempfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from railvti.model import scenario

from conftest import REPO_ROOT

FMU_DIR = REPO_ROOT / "target" / "fmu"
STEP = 78e-6
STATIC_LOAD = 102514.5  # N
P_FRONT, P_REAR = 106872.1, 98156.9  # N, MODEL.md: a = -1 m/s^2, h_p = 0.28 m, h_t = 0.03 m
HEIGHTS = {"vehicle.pivotHeight": 0.28, "vehicle.bogieCentreHeight": 0.03}
PERFECT = {f"wheel[{j}].flat[{m}].depth": 0.0 for j in (1, 2) for m in (1, 2, 3)}


class Fmu:
    def __init__(self, name, start):
        path = FMU_DIR / f"{name}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`",
                        pytrace=False)
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.dir = extract(str(path), tempfile.mkdtemp())
        self.f = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.f.instantiate()
        self.f.setupExperiment(startTime=0.0)
        for k, v in start.items():
            self.f.setReal([self.vr[k]], [float(v)])
        self.f.enterInitializationMode()
        self.f.exitInitializationMode()
        self.t = 0.0

    def get(self, *names):
        return self.f.getReal([self.vr[n] for n in names])

    def set(self, name, value, rate=None):
        self.f.setReal([self.vr[name]], [value])
        if rate is not None:
            self.f.setRealInputDerivatives([self.vr[name]], [1], [rate])

    def step(self, h=STEP):
        self.f.doStep(self.t, h)
        self.t += h

    def close(self):
        self.f.terminate()
        self.f.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def forces(fmu):
    return fmu.get("wheel[1].contactForce", "wheel[2].contactForce")


@pytest.mark.parametrize("acceleration, expected", [(-1.0, (P_FRONT, P_REAR)),
                                                    (1.0, (P_REAR, P_FRONT))])
def test_check_values_under_a_constant_acceleration(acceleration, expected):
    """Braking moves 4357.6 N to the front wheel, traction as much to the rear; the state at
    initialization is the steady braked (driven) equilibrium, and stays so at standstill."""
    fmu = Fmu("VehicleTrack", {**PERFECT, **HEIGHTS, "speed": 0.0, "acceleration": acceleration})
    try:
        for got, want in zip(forces(fmu), expected):
            assert got == pytest.approx(want, rel=1e-4)
        for _ in range(641):  # 0.05 s
            fmu.set("acceleration", acceleration)
            fmu.step()
        for got, want in zip(forces(fmu), expected):
            assert got == pytest.approx(want, rel=1e-4)
    finally:
        fmu.close()


def test_load_transfer_follows_acceleration_not_the_speed_derivative():
    """A master that drives only `speed` (with a derivative of -1 m/s^2) gets no load
    transfer; setting `acceleration` as well gives it."""
    runs = {}
    for label, with_acceleration in (("speed only", False), ("speed and acceleration", True)):
        fmu = Fmu("VehicleTrack", {**PERFECT, **HEIGHTS})
        try:
            v = fmu.get("speed")[0] if "speed" in fmu.vr else 70 / 3.6
            v = 70 / 3.6
            for n in range(1282):  # 0.1 s
                fmu.set("speed", v - n * STEP, -1.0)
                if with_acceleration:
                    fmu.set("acceleration", -1.0)
                fmu.step()
            runs[label] = forces(fmu)
        finally:
            fmu.close()
    front, rear = runs["speed only"]
    assert abs(front - rear) < 0.01 * (P_FRONT - P_REAR)
    front, rear = runs["speed and acceleration"]
    # Braking set in at once from the unbraked equilibrium: the bogie pitch rings about the
    # new equilibrium; the mean transfer is there.
    assert (front - rear) == pytest.approx(P_FRONT - P_REAR, rel=0.5)


def record(fmu, names, steps, drive=None):
    rows = []
    for n in range(steps):
        if drive is not None:
            drive(fmu, n)
        fmu.step()
        rows.append(fmu.get(*names))
    return np.array(rows)


S1_STEPS = 3923  # 0.306 s: S1's two flat passages
S_SCENARIOS = {
    "S1": (scenario("S1").start, S1_STEPS),
    "S2": (scenario("S2").start, 2000),
    "S3": (scenario("S3").start, 2000),
    "S4": (scenario("S4").start, 3205),
}


@pytest.mark.parametrize("scenario", list(S_SCENARIOS))
def test_zero_slip_and_zero_heights_are_bit_identical(scenario):
    """S1-S4 with the slip velocities set to 0 (with zero derivatives) and an acceleration set
    while both heights are 0: every output bit for bit as when those inputs are never touched."""
    start, steps = S_SCENARIOS[scenario]
    names = ["wheel[1].contactForce", "wheel[2].contactForce", "wheel[1].bearingForce",
             "wheel[2].bearingForce", "bogie.pitch", "monitor.padForce", "wheel[1].rolledDistance",
             "wheel[2].rolledDistance", "wheel[1].position"]
    plain = Fmu("VehicleTrack", start)
    try:
        reference = record(plain, names, steps)
    finally:
        plain.close()

    def drive(fmu, n):
        for j in (1, 2):
            fmu.set(f"wheel[{j}].slipVelocity", 0.0, 0.0)
        fmu.set("acceleration", -1.5, 0.0)

    driven = Fmu("VehicleTrack", {**start, "acceleration": -1.5})
    try:
        result = record(driven, names, steps, drive)
    finally:
        driven.close()
    assert np.array_equal(reference.view(np.uint64), result.view(np.uint64))
    # Rolling: each wheel's rolled distance is the distance travelled.
    x0 = 10.0
    np.testing.assert_allclose(reference[:, 6], reference[:, 8] - x0, rtol=0, atol=1e-12)


def test_locked_wheel_holds_its_flat_at_the_contact():
    """The rear wheel locked (slip velocity = speed) with its flat's middle at the contact:
    no impact while it slides; released, the flat strikes."""
    circumference = 2 * np.pi * 0.42
    v = 70 / 3.6
    start = {"wheel[2].flat[1].position": (-0.026) % circumference, "speed": v,
             "wheel[2].slipVelocity": v}
    fmu = Fmu("VehicleTrack", start)
    try:
        def locked(f, n):
            f.set("wheel[2].slipVelocity", v)
        rows = record(fmu, ["wheel[2].contactForce", "wheel[2].flatDepth",
                            "wheel[2].rolledDistance"], 2564, locked)  # 0.2 s
        assert np.all(rows[:, 1] == 4e-4)
        assert np.all(rows[:, 2] == 0.0)
        deviation = np.abs(rows[:, 0] - STATIC_LOAD).max() / STATIC_LOAD
        print(f"locked: largest deviation {100 * deviation:.3f} % of the static load")
        assert deviation < 0.01

        def released(f, n):
            f.set("wheel[2].slipVelocity", 0.0)
        rows = record(fmu, ["wheel[2].contactForce"], 641, released)  # 0.05 s
        print(f"released: peak {rows[:, 0].max() / 1e3:.2f} kN")
        assert rows[:, 0].max() > 1.3 * STATIC_LOAD
    finally:
        fmu.close()


def test_vehicle_fmu_static_loads_hold_the_transfer():
    """Vehicle.fmu's calculated static loads (what Track.fmu starts under) carry the transfer
    of the acceleration at initialization."""
    fmu = Fmu("Vehicle", {**HEIGHTS, "acceleration": -1.0})
    try:
        loads = fmu.get("wheel[1].staticLoad", "wheel[2].staticLoad")
        assert loads[0] == pytest.approx(P_FRONT, rel=1e-4)
        assert loads[1] == pytest.approx(P_REAR, rel=1e-4)
    finally:
        fmu.close()
