"""The track-class study (examples/sweeps/track_class.toml): a sweep over the FRA classes of a
generated rail-top profile, with the RMS of the dynamic contact force (`[outputs] rms`).

What these tests would catch: an `rms` column that is not the RMS of the departure from the
static start (the synthetic run), a spectrum the sweep does not reach (it is an Enumeration of
the FMU), and a profile whose roughness does not follow its class: FRA class 1 is the roughest,
6 the smoothest (MODEL.md "Real track": A_v falls from 1.2107 to 0.0339 cm^2 rad/m), so the
dynamic contact force must fall with the class, and on a perfect rail it is only the
sleeper-passing ripple."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from railvti.fmu import Run
from railvti.spec import Spec
from railvti.sweep import summarize

REPO_ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = REPO_ROOT / "examples" / "sweeps" / "track_class.toml"
FORCE = "wheel[1].contactForce"
STATIC_WHEEL_LOAD = 102514.5
# MODEL.md "Real track": A_v of the FRA classes (cm^2 rad/m).
FRA_AV = {1: 1.2107, 2: 1.0181, 3: 0.6816, 4: 0.5376, 5: 0.2095, 6: 0.0339}


def test_rms_is_the_rms_of_the_departure_from_the_start():
    run = Run(names=["a", "b"], times=np.arange(4.0),
              values=np.array([[5.0, 0.0], [6.0, 1.0], [4.0, -1.0], [6.0, 1.0]]))
    result = summarize(run, ["a"], [], ["a", "b"])
    assert result["rms:a"] == pytest.approx(np.sqrt(3 / 4), rel=1e-15)
    assert result["rms:b"] == pytest.approx(np.sqrt(3 / 4), rel=1e-15)
    assert result["peak:a"] == 6.0


def test_the_example_is_six_classes_by_four_speeds():
    spec = Spec.from_file(EXAMPLE)
    assert spec.grid["track.profile.spectrum"] == [1, 2, 3, 4, 5, 6]
    assert len(spec.grid["speed"]) == 4
    assert spec.rms == [FORCE] and spec.peak == [FORCE]
    assert f"rms:{FORCE}" in spec.result_columns


@pytest.fixture(scope="module")
def classes(fmu_path, tmp_path_factory):
    """The example's study cut short: classes none, 1, 4 and 6 at 80 km/h over 0.6 s."""
    folder = tmp_path_factory.mktemp("track_class")
    text = EXAMPLE.read_text()
    text = text.replace('fmu = "target/fmu/VehicleTrack.fmu"', f'fmu = "{fmu_path}"')
    text = text.replace("stop_time = 3.0", "stop_time = 0.6")
    text = text.replace('"track.profile.spectrum" = [1, 2, 3, 4, 5, 6]',
                        '"track.profile.spectrum" = [0, 1, 4, 6]')
    text = text.replace("speed = [11.11, 16.67, 22.22, 33.33]", "speed = [22.22]")
    spec = folder / "spec.toml"
    spec.write_text(text)
    done = subprocess.run([sys.executable, "-m", "railvti", "sweep", str(spec), "--out",
                           str(folder / "out"), "--workers", "2", "--no-progress"],
                          text=True, capture_output=True, timeout=600)
    assert done.returncode == 0, done.stderr
    table = pq.read_table(folder / "out" / "results.parquet").to_pylist()
    assert all(row["status"] == "ok" for row in table), table
    return {int(row["track.profile.spectrum"]): row for row in table}


def test_the_dynamic_force_falls_with_the_track_class(classes):
    rms = {c: classes[c][f"rms:{FORCE}"] for c in classes}
    print({c: round(v) for c, v in rms.items()})
    # Rougher class, larger dynamic force; the perfect rail only its sleeper ripple.
    assert rms[1] > rms[4] > rms[6] > rms[0]
    assert rms[0] < 0.01 * STATIC_WHEEL_LOAD
    assert rms[1] > 0.05 * STATIC_WHEEL_LOAD
    # The classes' spectra differ only by A_v, and one seed draws the same phases for each:
    # the profiles are one shape scaled by sqrt(A_v), and so, but for the Hertz spring's
    # curvature, is the dynamic force.
    for rough, smooth in ((1, 6), (4, 6), (1, 4)):
        ratio = np.sqrt(FRA_AV[rough] / FRA_AV[smooth])
        assert rms[rough] / rms[smooth] == pytest.approx(ratio, rel=0.03), (rough, smooth)
    for c in (1, 4, 6):
        assert classes[c][f"peak:{FORCE}"] > STATIC_WHEEL_LOAD + rms[c]
        assert classes[c][f"min:{FORCE}"] < STATIC_WHEEL_LOAD - rms[c]
