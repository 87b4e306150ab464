"""The FMUs of a consist file (`fmu-build package --consist examples/consists/three_wagons.toml`,
which tests/run_all.sh runs into target/fmu): ThreeWagons.fmu and its split pair
ThreeWagonsVehicle.fmu + ThreeWagonsTrack.fmu validate in fmpy, ThreeWagons.fmu gives MODEL.md's
W2 at its start values and its split pair coupled by a master agrees with it, and the binary
refuses, with a logged error naming the file, an
instance whose resources hold no usable consist file (called through ctypes as a careless host
would: no resource location, a missing, corrupt or edited consist.toml)."""

import shutil
import tempfile
from ctypes import byref
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

import fmi_ctypes as F
from fmi_ctypes import ERROR, OK, Instance, Log, Model

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
CONSIST = "ThreeWagons"
CONSIST_FMUS = [CONSIST, f"{CONSIST}Vehicle", f"{CONSIST}Track"]
STEP = 78e-6  # s, RK4's step of the check values
# MODEL.md W2 (three wagons, a 0.4 mm x 52 mm flat on wheel 7, 70 km/h, N = K = 200 on a fixed
# rail, front wheel at 80 m): the consist file's start values.
W2_STOP = 0.3
W2 = {"P7 peak": 181.51e3, "P7 min": 16.41e3, "P8 peak": 130.06e3}
STATIC_WHEEL_LOAD = 102514.5  # N
CHECK_TOLERANCE = 5e-3  # as tests/model_wagons.rs holds W2


def fmu(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(
            f"{path} does not exist: run `cargo run --release -p fmu-build -- package --consist "
            "examples/consists/three_wagons.toml`"
        )
    return path


@pytest.mark.parametrize("name", CONSIST_FMUS)
def test_fmpy_validation_finds_no_problem(name):
    problems = validate_fmu(str(fmu(name)))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("name", CONSIST_FMUS)
def test_the_archive_carries_the_consist_file(name, tmp_path):
    unzipped = Path(fmpy.extract(str(fmu(name)), str(tmp_path / name)))
    stored = (unzipped / "resources" / "consist.toml").read_text()
    assert stored == (REPO_ROOT / "examples" / "consists" / "three_wagons.toml").read_text()
    md = fmpy.read_model_description(str(fmu(name)))
    wheels = [v.name for v in md.modelVariables if v.name.endswith(".staticLoad")]
    assert len(wheels) == 12


def test_three_wagons_gives_w2_at_its_start_values():
    result = fmpy.simulate_fmu(
        str(fmu(CONSIST)),
        stop_time=W2_STOP,
        step_size=STEP,
        output_interval=STEP,
        output=["wheel[7].contactForce", "wheel[8].contactForce", "wheel[7].staticLoad"],
    )
    p7, p8 = result["wheel[7].contactForce"], result["wheel[8].contactForce"]
    for value, key in [(p7.max(), "P7 peak"), (p7.min(), "P7 min"), (p8.max(), "P8 peak")]:
        assert value == pytest.approx(W2[key], rel=CHECK_TOLERANCE), key
    assert result["wheel[7].staticLoad"][0] == pytest.approx(STATIC_WHEEL_LOAD, abs=0.1)


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    return F.extract(CONSIST, tmp_path_factory.mktemp("consist") / CONSIST)


def refused(model, log, name, uri, *needles):
    """fmi2Instantiate with resource location `uri` returns NULL and logs an error holding
    every one of `needles`."""
    c = model.lib.fmi2Instantiate(
        name.encode(), F.CO_SIMULATION, model.guid.encode(), uri, byref(log.callbacks), 0, 0
    )
    assert not c, f"{name}: instantiated"
    errors = [r[4] for r in log.errors_of(name)]
    assert any(all(n in e for n in needles) for e in errors), f"{name}: {errors}"
    assert all(r[1] == ERROR for r in log.of(name))


def test_unusable_consist_files_are_refused_naming_the_file(unzipped, tmp_path):
    log = Log()
    model = Model(unzipped)
    # The archive as packaged instantiates, steps and frees.
    with Instance(model, log, "good") as good:
        good.start()
        assert good.step(1e-3) == OK
        assert good.get_reals(["wheel[12].staticLoad"])[0] == pytest.approx(
            STATIC_WHEEL_LOAD, abs=0.1)
    refused(model, log, "no-location", None, "no usable fmuResourceLocation", model.guid)
    for case, edit, needle in [
        ("missing", None, "consist.toml is missing"),
        ("corrupt", lambda text: text.replace("[[cars]]", "[[cars]", 1), "consist.toml: line "),
        ("invalid", lambda text: text.replace("depth = 0.4e-3", "depth = -0.4e-3"),
         "consist.toml: wheel[7].flat[1].depth"),
        ("edited", lambda text: text.replace("depth = 0.4e-3", "depth = 0.5e-3"),
         "do not belong together"),
    ]:
        resources = tmp_path / case / "resources"
        shutil.copytree(unzipped / "resources", resources)
        consist = resources / "consist.toml"
        if edit is None:
            consist.unlink()
        else:
            consist.write_text(edit(consist.read_text()))
        refused(model, log, case, resources.resolve().as_uri().encode(), needle, model.guid)


WHEELS = range(1, 13)


class Slave:
    """One FMU through fmpy's FMU2Slave, at its start values (the consist file's)."""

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

    def vr(self, field):
        return [self.vars[f"wheel[{j}].{field}"].valueReference for j in WHEELS]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run_pair(stop):
    """The master of tests/python/test_wagon_pair.py for twelve wheels: Gauss-Seidel, vehicle
    first, the force extrapolated with its rate and the tread interpolated across the step."""
    vehicle, track = Slave(f"{CONSIST}Vehicle"), Slave(f"{CONSIST}Track")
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
    forces = [t.getReal(t_force)]
    for n in range(int(round(stop / STEP))):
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


def test_the_split_pair_agrees_with_the_monolithic_fmu_on_w2():
    split = run_pair(W2_STOP)
    mono = fmpy.simulate_fmu(
        str(fmu(CONSIST)), stop_time=W2_STOP, step_size=STEP, output_interval=STEP,
        output=[f"wheel[{j}].contactForce" for j in WHEELS],
    )
    reference = np.column_stack([mono[f"wheel[{j}].contactForce"] for j in WHEELS])
    count = min(len(split), len(reference))
    split, reference = split[:count], reference[:count]
    # The same static equilibrium, every wheel.
    np.testing.assert_allclose(split[0], reference[0], atol=1.0)
    # The impact on wheel 7 (car 2, bogie 2 leading) and its echo on wheel 8, as the monolithic
    # consist gives them, and the pair's own peak is W2's.
    for j in (7, 8):
        peak, expected = split[:, j - 1].max(), reference[:, j - 1].max()
        assert abs(peak - expected) < 5e-3 * expected, (j, peak, expected)
    assert split[:, 6].max() == pytest.approx(W2["P7 peak"], rel=CHECK_TOLERANCE)
    assert abs(split[:, 6].min() - reference[:, 6].min()) < 0.02 * reference[:, 6].min()
    # The other cars' wheels follow the monolithic consist throughout.
    for j in (1, 2, 3, 4, 11, 12):
        worst = np.abs(split[:, j - 1] - reference[:, j - 1]).max()
        assert worst < 2e-3 * reference[0, j - 1], (j, worst)
