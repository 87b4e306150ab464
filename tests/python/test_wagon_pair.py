"""Wagon.fmu + Track4.fmu, WagonTrack.fmu's split pair, coupled by a master written here on
fmpy's FMU2Slave (the recommended scheme of examples/python/split_master.py, for four wheels)
against WagonTrack.fmu on MODEL.md's W1."""

import shutil
import tempfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
STEP = 78e-6  # s
W1_START = {"track.travelling": False}  # W1 is every FMU's default, on a fixed rail
W1_STOP = 0.25
WHEELS = range(1, 5)


def fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p fmu-build -- package`")
    return path


class Slave:
    def __init__(self, name):
        path = str(fmu(name))
        self.md = fmpy.read_model_description(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.dir = fmpy.extract(path, tempfile.mkdtemp(prefix=f"{name}_"))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        for key, value in W1_START.items():
            if key in self.vars:
                self.fmu.setBoolean([self.vars[key].valueReference], [value])

    def vr(self, field):
        return [self.vars[f"wheel[{j}].{field}"].valueReference for j in WHEELS]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run_pair():
    """Gauss-Seidel, vehicle first, the force extrapolated with its rate and the tread
    interpolated across the step; Track4's inputs refreshed before its force is read."""
    vehicle, track = Slave("Wagon"), Slave("Track4")
    v, t = vehicle.fmu, track.fmu
    v_force, v_tread, v_pos = vehicle.vr("contactForce"), vehicle.vr("treadDisplacement"), \
        vehicle.vr("position")
    t_force, t_tread, t_pos = track.vr("contactForce"), track.vr("treadDisplacement"), \
        track.vr("position")
    first = [1] * len(WHEELS)
    v.enterInitializationMode()
    v.exitInitializationMode()
    t.setReal(track.vr("staticLoad"), v.getReal(vehicle.vr("staticLoad")))
    t.enterInitializationMode()
    t.setReal(t_pos, v.getReal(v_pos))
    t.setReal(t_tread, v.getReal(v_tread))
    t.exitInitializationMode()
    v.setReal(v_force, t.getReal(t_force))
    forces = [t.getReal(t_force)]
    steps = int(round(W1_STOP / STEP))
    for n in range(steps):
        tn = n * STEP
        old_tread, old_pos = v.getReal(v_tread), v.getReal(v_pos)
        v.setReal(v_force, t.getReal(t_force))
        v.setRealInputDerivatives(v_force, first, t.getRealOutputDerivatives(t_force, first))
        v.doStep(tn, STEP)
        new_tread = v.getReal(v_tread)
        t.setReal(t_tread, old_tread)
        t.setRealInputDerivatives(t_tread, first,
                                  [(b - a) / STEP for a, b in zip(old_tread, new_tread)])
        t.setReal(t_pos, old_pos)
        t.doStep(tn, STEP)
        t.setReal(t_tread, new_tread)
        t.setReal(t_pos, v.getReal(v_pos))
        forces.append(t.getReal(t_force))
    vehicle.close()
    track.close()
    return np.array(forces)


def test_fmpy_validates_the_pair():
    for name in ("Wagon", "Track4"):
        assert validate_fmu(str(fmu(name))) == [], name


def test_the_pair_against_wagon_track_on_w1():
    split = run_pair()
    mono = fmpy.simulate_fmu(
        str(fmu("WagonTrack")), start_values=W1_START, stop_time=W1_STOP, step_size=STEP,
        output_interval=STEP, output=[f"wheel[{j}].contactForce" for j in WHEELS],
    )
    reference = np.column_stack([mono[f"wheel[{j}].contactForce"] for j in WHEELS])
    count = min(len(split), len(reference))
    split, reference = split[:count], reference[:count]
    # Both start in the same static equilibrium.
    np.testing.assert_allclose(split[0], reference[0], atol=1.0)
    # The impact on wheel 1 and its echo on wheel 2, as the monolithic wagon gives them.
    for j in (0, 1):
        peak, expected = split[:, j].max(), reference[:, j].max()
        assert abs(peak - expected) < 5e-3 * expected, (j + 1, peak, expected)
    assert abs(split[:, 0].min() - reference[:, 0].min()) < 0.02 * reference[:, 0].min()
    # The trailing bogie's wheels follow the monolithic wagon throughout.
    for j in (2, 3):
        worst = np.abs(split[:, j] - reference[:, j]).max()
        assert worst < 2e-3 * reference[0, j], (j + 1, worst)
