"""FMU states and directional derivatives of the packaged FMUs through fmpy (FMI 2.0 §2.1.8,
§2.1.9): get/set and serialize/deserialize continue bit-identically, bytes of another model are
refused, Track's directional derivatives match finite differences."""

import math
from pathlib import Path

import fmpy
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
MODELS = ["VehicleTrack", "Vehicle", "Track", "WagonTrack", "Wagon", "Track4"]


class Slave:
    """One instance of a packaged FMU, small track sizes, initialized."""

    def __init__(self, model, unzip_dir, name="instance"):
        path = FMU_DIR / f"{model}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`")
        self.md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.reals = [v.valueReference for v in self.md.modelVariables if v.type == "Real"]
        self.inputs = [
            (v.valueReference, float(v.start))
            for v in self.md.modelVariables
            if v.causality == "input" and v.type == "Real"
        ]
        self.h = float(self.md.defaultExperiment.stepSize)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzip_dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()

    def initialize(self, modes=30, method=1):
        if "track.sleeperCount" in self.vr:
            self.fmu.setInteger(
                [self.vr["track.sleeperCount"], self.vr["track.modeCount"],
                 self.vr["monitor.sleeper"]],
                [30, modes, 15],
            )
            self.fmu.setInteger([self.vr["solver.method"]], [method])
            if "vehicle.carLength" in self.vr:
                # A wagon's wheels (13.45 m apart) on the 30 sleepers' 18.6 m of rail.
                self.fmu.setReal([self.vr["vehicle.initialPosition"]], [16.0])
        self.fmu.setupExperiment(startTime=0.0, stopTime=1.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set_inputs(self, k):
        for position, (vr, start) in enumerate(self.inputs):
            amplitude = 1e-3 * abs(start) + 1e-6
            self.fmu.setReal([vr], [start + amplitude * math.sin(0.3 * k + position)])

    def run(self, first, count):
        trace = []
        for k in range(first, first + count):
            self.set_inputs(k)
            self.fmu.doStep(k * self.h, self.h)
            trace.append(self.fmu.getReal(self.reals))
        return trace

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    dirs = {}
    for model in MODELS:
        path = FMU_DIR / f"{model}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`")
        dirs[model] = fmpy.extract(str(path), str(tmp_path_factory.mktemp(model)))
    return dirs


def test_capabilities_are_declared():
    for model in MODELS:
        cs = fmpy.read_model_description(str(FMU_DIR / f"{model}.fmu")).coSimulation
        assert (cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
                and cs.providesDirectionalDerivative)


@pytest.mark.parametrize("model", MODELS)
def test_get_set_and_serialize_continue_identically(model, unzipped):
    a = Slave(model, unzipped[model], "a")
    a.initialize()
    a.run(0, 20)
    state = a.fmu.getFMUState()
    data = a.fmu.serializeFMUstate(state)
    assert bytes(data[:8]) == b"RVTIFMU\0"
    first = a.run(20, 30)
    a.fmu.setFMUState(state)
    assert a.run(20, 30) == first

    b = Slave(model, unzipped[model], "b")
    restored = b.fmu.deSerializeFMUstate(data)
    b.fmu.setFMUState(restored)
    assert b.run(20, 30) == first
    b.fmu.freeFMUState(restored)
    a.fmu.freeFMUState(state)
    a.free()
    b.free()


def test_bytes_of_another_model_are_refused(unzipped):
    vehicle = Slave("Vehicle", unzipped["Vehicle"], "vehicle")
    vehicle.initialize()
    state = vehicle.fmu.getFMUState()
    data = vehicle.fmu.serializeFMUstate(state)
    track = Slave("Track", unzipped["Track"], "track")
    with pytest.raises(FMICallException):
        track.fmu.deSerializeFMUstate(data)
    corrupted = bytearray(data)
    corrupted[len(corrupted) // 2] ^= 0x10
    with pytest.raises(FMICallException):
        vehicle.fmu.deSerializeFMUstate(bytes(corrupted))
    vehicle.fmu.freeFMUState(state)
    vehicle.free()
    track.fmu.freeInstance()


# rk4 with K = N, and the exponential scheme (solver.method = 2) with K = 3N, beyond RK4's
# stability at the default step.
@pytest.mark.parametrize("modes, method", [(30, 1), (90, 2)])
def test_track_directional_derivatives_match_finite_differences(unzipped, modes, method):
    track = Slave("Track", unzipped["Track"], "track")
    track.initialize(modes, method)
    track.run(0, 10)
    force = track.vr["wheel[1].contactForce"]
    for known, eps in [("wheel[1].treadDisplacement", 1e-9), ("wheel[1].position", 1e-6)]:
        vr = track.vr[known]
        (exact,) = track.fmu.getDirectionalDerivative([force], [vr], [1.0])
        (value,) = track.fmu.getReal([vr])
        track.fmu.setReal([vr], [value + eps])
        (plus,) = track.fmu.getReal([force])
        track.fmu.setReal([vr], [value - eps])
        (minus,) = track.fmu.getReal([force])
        track.fmu.setReal([vr], [value])
        difference = (plus - minus) / (2 * eps)
        assert exact != 0.0, known
        assert exact == pytest.approx(difference, rel=1e-5, abs=1e-6), known
    track.free()
