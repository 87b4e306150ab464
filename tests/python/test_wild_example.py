"""examples/wild/ through `railvti wild` (docs/guide/wild.md "Example"): one wagon and five
wagons at 80 km/h over an eight-crib detector, perfect and with a 1 mm flat on one wheel
(wheel 3 of the wagon, wheel 11 of the train, each the leading wheel of a second bogie)."""

import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = REPO_ROOT / "examples" / "wild"
STATIC_WHEEL_LOAD = 102514.5  # N, every wheel of the wagons
# The example, its FMU, how that is built, the wheels and the flat's wheel.
# (The five wagons in a folder of their own: the checks of every FMU in target/fmu do not run
# them.)
CASES = {
    "one_wagon": ("WagonTrack.fmu", "cargo run --release -p fmu-build -- package", 4, 3),
    "five_wagons": ("consists/FiveWagons.fmu", "cargo run --release -p fmu-build -- package "
                    "--consist examples/consists/five_wagons.toml --out target/fmu/consists",
                    20, 11),
}


def run_example(name, out):
    fmu_name, build, _, _ = CASES[name]
    fmu = REPO_ROOT / "target" / "fmu" / fmu_name
    if not fmu.is_file():
        pytest.fail(f"{fmu} does not exist: run `{build}` (tests/run_all.sh does)")
    spec = EXAMPLES / f"{name}.toml"
    done = subprocess.run([sys.executable, "-m", "railvti", "wild", str(spec), "--out", str(out),
                           "--workers", "2", "--no-progress"], cwd=REPO_ROOT, text=True,
                          capture_output=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return {(r["pass"], r["wheel"]): r for r in pq.read_table(out / "wild.parquet").to_pylist()}


@pytest.fixture(scope="module", params=list(CASES))
def example(request, tmp_path_factory):
    name = request.param
    return name, run_example(name, tmp_path_factory.mktemp(f"wild-{name}"))


def test_perfect_wheels_flag_nothing(example):
    name, rows = example
    _, _, wheels, _ = CASES[name]
    for wheel in range(1, wheels + 1):
        row = rows[(1, wheel)]
        assert row["flat_depth"] == 0.0 and row["alarms"] == "", row
        assert row["samples"] > 100, row  # every wheel crossed the detector
        assert abs(row["peak"] / STATIC_WHEEL_LOAD - 1) < 0.001, row


# The peak reading of the flat's wheel: the impact's contact force (some 515 kN) less the
# inertia of the rail between the gauges, which the short impact accelerates downwards.
FLAT_READING = {"one_wagon": 392.39e3, "five_wagons": 390.84e3}


def test_a_1_mm_flat_at_80_kmh_flags_its_wheel(example):
    name, rows = example
    _, _, wheels, flat_wheel = CASES[name]
    flagged = {wheel for (number, wheel), row in rows.items() if number == 2 and row["alarms"]}
    assert flagged == {flat_wheel}
    row = rows[(2, flat_wheel)]
    assert abs(row["peak"] - FLAT_READING[name]) < 2e3, row
    assert row["alarms"] == ("US, in a shop (80 kips); Sweden, stop the train; "
                             "UK, action (NR/SP/TRK/0133)"), row
    # The trailing wheel of the same bogie is shaken, not flagged (below 200 kN).
    assert 1.5 < rows[(2, flat_wheel + 1)]["dynamic_ratio"] < 1.95, rows[(2, flat_wheel + 1)]
    # The other wheels read within 7 % of their static load.
    others = [r["dynamic_ratio"] for (n, j), r in rows.items()
              if n == 2 and j not in (flat_wheel, flat_wheel + 1)]
    assert len(others) == wheels - 2 and max(others) < 1.07, others
