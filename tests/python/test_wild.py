"""`railvti wild`: a train over a wheel impact load detector, per wheel (docs/guide/wild.md).

One run of the command through its command line (an embedded Dask cluster of two workers):
VehicleTrack.fmu's quarter car at 5 and 27 km/h, perfect and with a 1 mm flat on the rear
wheel that strikes between the first crib's gauges."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq
import pytest

from railvti.spec import SpecError
from railvti.wild import DEFAULT_ALARMS, WildSpec, attribute, crib_gauges

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU = REPO_ROOT / "target" / "fmu" / "VehicleTrack.fmu"
STATIC_WHEEL_LOAD = 102514.5  # N, MODEL.md (M_c = 19 400 kg, the quarter car)
COLUMNS = ["pass", "speed_kmh", "flat_depth", "flat_length", "wheel", "samples", "static_load",
           "peak", "mean", "dynamic_ratio", "alarms"]

# The front wheel starts at 10 m, the rear one at 8.75 m. Cribs from 13.2 m: crib 1's gauges
# at 13.35 and 13.65 m. The rear wheel's flat first touches at x = 8.75 + 4.65 = 13.4 m; its
# impact (S4's, 4-5 cm on at 27 km/h) falls between crib 1's gauges. The front wheel has
# passed the detector before.
SPEC = f"""
fmu = "{FMU}"
speed = [5.0, 27.0]
step = 5e-4

[detector]
position = 13.2
cribs = 2

[[flat]]
wheel = 2
depth = [0.0, 1e-3]
length = [0.0528, 0.0528]
position = 4.65
"""


def run_cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "railvti", *map(str, args)], text=True,
                          capture_output=True, timeout=timeout)


@pytest.fixture(scope="module")
def wild(tmp_path_factory):
    if not FMU.is_file():
        pytest.fail(f"{FMU} does not exist: run `cargo run --release -p fmu-build -- package`")
    folder = tmp_path_factory.mktemp("wild")
    spec = folder / "wild.toml"
    spec.write_text(SPEC)
    done = run_cli("wild", spec, "--out", folder / "out", "--workers", 2, "--no-progress")
    assert done.returncode == 0, done.stderr
    table = pq.read_table(folder / "out" / "wild.parquet").to_pylist()
    return folder / "out", done.stdout, {(r["pass"], r["wheel"]): r for r in table}


def test_a_perfect_wheel_pass_reads_every_static_load_with_no_alarm(wild):
    _, stdout, rows = wild
    # Passes in order: (5 km/h, perfect), (5 km/h, flat), (27 km/h, perfect), (27, flat).
    for wheel in (1, 2):
        row = rows[(1, wheel)]
        assert row["speed_kmh"] == 5.0 and row["flat_depth"] == 0.0
        assert abs(row["static_load"] - STATIC_WHEEL_LOAD) < 0.05
        # 2 cribs x 0.3 m between the gauges at 1.39 m/s, sampled every 0.5 ms.
        assert row["samples"] > 800, row
        assert abs(row["peak"] / STATIC_WHEEL_LOAD - 1) < 0.01, row
        assert abs(row["mean"] / STATIC_WHEEL_LOAD - 1) < 0.01, row
        assert 1.0 <= row["dynamic_ratio"] < 1.01, row
        assert row["alarms"] == "", row
    assert "pass" in stdout and "102.51" in stdout


def test_a_flat_flags_its_wheel_only(wild):
    _, _, rows = wild
    flat, other = rows[(4, 2)], rows[(4, 1)]
    assert flat["speed_kmh"] == 27.0 and flat["flat_depth"] == 1e-3
    # S4's impact (221.6 kN contact force peak, 1 mm flat at 27 km/h) plus the rail's inertia:
    # above the UK's 200 kN action level, below the others.
    assert 2.0 < flat["dynamic_ratio"] < 2.5, flat
    assert flat["alarms"] == "UK, action (NR/SP/TRK/0133)", flat
    assert other["flat_depth"] == 0.0 and other["alarms"] == ""
    assert abs(other["dynamic_ratio"] - 1) < 0.01, other
    # The same wheel without its flat, at the same speed, reads its static load.
    assert abs(rows[(3, 2)]["dynamic_ratio"] - 1) < 0.01, rows[(3, 2)]


def test_csv_and_parquet_hold_one_row_per_pass_and_wheel(wild):
    out, _, rows = wild
    parquet = pq.read_table(out / "wild.parquet")
    csv = pa_csv.read_csv(out / "wild.csv")
    assert parquet.column_names == COLUMNS and csv.column_names == COLUMNS
    assert parquet.num_rows == csv.num_rows == 8 == len(rows)
    np.testing.assert_allclose(csv.column("peak").to_numpy(), parquet.column("peak").to_numpy())
    assert (out / "wild.png").stat().st_size > 0
    svg = (out / "wild.svg").read_text()
    for number in range(1, 5):
        assert f"pass {number} peak" in svg


def test_a_reading_belongs_to_the_wheel_between_the_gauges():
    gauges = crib_gauges(13.2, 2, 0.25)
    np.testing.assert_allclose(gauges, [(13.35, 13.65), (13.95, 14.25)])
    positions = np.array([[13.5, 13.7, 14.0], [12.0, 12.2, 13.4]])
    readings = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    per_wheel = attribute(positions, readings, gauges)
    assert list(per_wheel[0]) == [1.0, 6.0]  # crib 1 at 13.5 m, crib 2 at 14.0 m
    assert list(per_wheel[1]) == [3.0]  # crib 1 at 13.4 m


@pytest.mark.parametrize("text,words", [
    ("speed = 80.0", "give the FMU"),
    (f'fmu = "{FMU}"', "give the speed"),
    (f'fmu = "{FMU}"\nspeed = 80.0\n[detector]\ncribs = 17', "cribs: a whole number 1 to 16"),
    (f'fmu = "{FMU}"\nspeed = -1.0', "speed: must be > 0"),
    (f'fmu = "{FMU}"\nspeed = 80.0\n[[flat]]\nwheel = 1\ndepth = [1e-3, 2e-3]\nlength = 0.05',
     "2 depths but 1 lengths"),
    (f'fmu = "{FMU}"\nspeed = 80.0\n[start]\n"detector.cribCount" = 3', "set by the spec"),
    (f'fmu = "{FMU}"\nspeed = 80.0\ncolour = "red"', "unknown keys ['colour']"),
])
def test_a_bad_spec_is_refused_with_what_to_fix(text, words):
    with pytest.raises(SpecError, match=None) as error:
        WildSpec.from_toml(text)
    assert words in str(error.value)


def test_the_command_names_a_bad_spec_and_a_wheel_the_train_lacks(tmp_path):
    spec = tmp_path / "bad.toml"
    spec.write_text(f'fmu = "{FMU}"\nspeed = 80.0\n[[flat]]\nwheel = 5\ndepth = 1e-3\n'
                    "length = 0.05\n")
    done = run_cli("wild", spec, "--out", tmp_path / "out", timeout=120)
    assert done.returncode == 2
    assert "[[flat]] wheel 5: the FMU's train has 2 wheels" in done.stderr, done.stderr
    spec.write_text("speed = [80.0\n")
    done = run_cli("wild", spec, "--out", tmp_path / "out", timeout=120)
    assert done.returncode == 2 and "not valid TOML" in done.stderr, done.stderr


def test_the_default_alarm_levels():
    assert DEFAULT_ALARMS == {
        "US, in service (90 kips)": 400e3,
        "US, in a shop (80 kips)": 356e3,
        "Sweden, stop the train": 350e3,
        "UK, action (NR/SP/TRK/0133)": 200e3,
    }
