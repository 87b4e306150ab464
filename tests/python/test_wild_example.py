"""examples/wild/one_wagon.toml through `railvti wild` (docs/guide/wild.md "Example"): one
wagon at 80 km/h over an eight-crib detector, perfect and with a 1 mm flat on wheel 3."""

import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
SPEC = REPO_ROOT / "examples" / "wild" / "one_wagon.toml"
STATIC_WHEEL_LOAD = 102514.5  # N, every wheel of the wagon


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    fmu = REPO_ROOT / "target" / "fmu" / "WagonTrack.fmu"
    if not fmu.is_file():
        pytest.fail(f"{fmu} does not exist: run `cargo run --release -p fmu-build -- package`")
    out = tmp_path_factory.mktemp("wild-example")
    done = subprocess.run([sys.executable, "-m", "railvti", "wild", str(SPEC), "--out", str(out),
                           "--workers", "2", "--no-progress"], cwd=REPO_ROOT, text=True,
                          capture_output=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return {(r["pass"], r["wheel"]): r for r in pq.read_table(out / "wild.parquet").to_pylist()}


def test_perfect_wheels_flag_nothing(rows):
    for wheel in range(1, 5):
        row = rows[(1, wheel)]
        assert row["flat_depth"] == 0.0 and row["alarms"] == "", row
        assert abs(row["peak"] / STATIC_WHEEL_LOAD - 1) < 0.01, row


def test_a_1_mm_flat_at_80_kmh_flags_its_wheel(rows):
    flagged = {wheel for (number, wheel), row in rows.items() if number == 2 and row["alarms"]}
    assert flagged == {3}
    row = rows[(2, 3)]
    # The reading: the impact's contact force (some 510 kN) less the inertia of the rail
    # between the gauges, which the short impact accelerates downwards.
    assert abs(row["peak"] - 392.39e3) < 2e3, row
    assert row["alarms"] == ("US, in a shop (80 kips); Sweden, stop the train; "
                             "UK, action (NR/SP/TRK/0133)"), row
    # The wheels ahead of the flat (bogie 1) read their static load.
    for wheel in (1, 2):
        assert abs(rows[(2, wheel)]["dynamic_ratio"] - 1) < 0.01, rows[(2, wheel)]
