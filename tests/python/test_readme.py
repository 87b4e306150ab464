"""What README.md says about using the FMUs holds: its fmpy snippet runs from any folder with
the FMU folder as its argument and prints the figures it states, the copyable split master
takes its FMU folder as argument from any folder, and the statement on communication-step
independence is the one measured here through fmpy."""

import re
import subprocess
import sys
from pathlib import Path

from fmpy import simulate_fmu

from railvti.model import scenario

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = REPO_ROOT / "target" / "fmu"
S4_START = scenario("S4").start


def readme_snippet():
    text = (REPO_ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Using the FMUs from fmpy", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_fmpy_snippet_runs_from_any_folder(tmp_path):
    script = tmp_path / "s1_s4.py"
    script.write_text(readme_snippet(), encoding="utf-8")
    run = subprocess.run(
        [sys.executable, str(script), str(FMU_DIR)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, run.stderr
    s1_rear_peak, s4_front_peak = (float(line) for line in run.stdout.split())
    # The figures the snippet's comments state.
    assert abs(s1_rear_peak - 181.7e3) < 0.05e3
    assert abs(s4_front_peak - 221.6e3) < 0.05e3


def test_split_master_takes_its_fmu_folder_from_any_folder(tmp_path):
    master = REPO_ROOT / "examples" / "python" / "split_master.py"
    missing = tmp_path / "no-fmus-here"
    run = subprocess.run(
        [sys.executable, str(master), str(missing)],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
    )
    # It looked where it was told: the three FMUs are missing there, and it says so.
    assert run.returncode != 0
    for name in ("Vehicle.fmu", "Track.fmu", "VehicleTrack.fmu"):
        assert str(missing / name) in run.stderr, run.stderr


def test_step_independence_as_the_readme_states_it():
    fmu = str(FMU_DIR / "VehicleTrack.fmu")
    fine = simulate_fmu(fmu, start_values=S4_START, stop_time=0.25, output_interval=78e-6)
    coarse = simulate_fmu(fmu, start_values=S4_START, stop_time=0.25, output_interval=1e-3)
    f, c = fine["wheel[1].contactForce"], coarse["wheel[1].contactForce"]
    common = [
        (int(round(t / 78e-6)), j)
        for j, t in enumerate(coarse["time"])
        if abs(fine["time"][int(round(t / 78e-6))] - t) < 1e-9
    ]
    # Every 39 ms: 0, 39, ..., 234 ms.
    assert len(common) == 7
    relative = [abs(f[i] - c[j]) / abs(c[j]) for i, j in common]
    assert max(relative) < 5e-8
    away_from_impact = [r for (i, j), r in zip(common, relative)
                        if abs(coarse["time"][j] - 0.078) > 1e-6]
    assert max(away_from_impact) < 1e-8
    # Not to round-off: the sub-step grids differ.
    assert max(relative) > 1e-12
    # The 1 ms grid samples the impact peak about 2 % low.
    assert abs(f.max() - 221.6e3) < 0.05e3 and abs(c.max() - 217.4e3) < 0.05e3
