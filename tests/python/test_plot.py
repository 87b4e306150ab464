"""`railvti plot`: what is drawn is the data, in the labelled display units.

The series are read back from the figure (each line's x and y data, found by its gid, which
also goes into the SVG) and compared with the numbers they come from.
"""

import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from railvti import plot
from railvti.fmu import LoadedFmu
from railvti.model import scenario


def lines_by_gid(figure):
    return {line.get_gid(): line for ax in figure.axes for line in ax.get_lines()}


def svg_gids(path):
    return {e.get("id") for e in ET.parse(path).iter() if e.get("id")}


@pytest.fixture(scope="module")
def s4_run(fmu_path, tmp_path_factory):
    loaded = LoadedFmu.from_path(fmu_path, tmp_path_factory.mktemp("plot-fmu"))
    start = scenario("S4").start
    names = ["wheel[1].contactForce", "wheel[2].contactForce", "wheel[1].displacement"]
    return loaded.run(start, 0.1, 78e-6, names), names


def test_history_from_a_csv_draws_the_data_in_kN_and_mm(s4_run, tmp_path):
    run, names = s4_run
    csv = tmp_path / "S4.csv"
    header = ",".join(["time"] + names)
    np.savetxt(csv, np.column_stack([run.times, run.values]), delimiter=",", header=header,
               comments="", fmt="%.17g")
    done = subprocess.run([sys.executable, "-m", "railvti", "plot", "history", csv,
                           "--y", *names, "--out", tmp_path / "fig.png"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "fig.png").stat().st_size > 10_000
    assert set(names) <= svg_gids(tmp_path / "fig.svg")

    figure = plot.history(plot.read_csv(csv), names)
    drawn = lines_by_gid(figure)
    assert set(drawn) == set(names)
    for j, name in enumerate(names):
        scale = 1e-3 if name.endswith("Force") else 1e3
        np.testing.assert_array_equal(drawn[name].get_xdata(), run.times)
        np.testing.assert_allclose(drawn[name].get_ydata(), run.values[:, j] * scale,
                                   rtol=1e-15, atol=0)
    labels = [ax.get_ylabel() for ax in figure.axes]
    assert labels == ["contact force (kN)", "displacement (mm)"]
    assert figure.axes[-1].get_xlabel() == "time (s)"
    # The S4 impact is on the drawn front-wheel line: MODEL.md's 221.6 kN.
    assert abs(max(drawn["wheel[1].contactForce"].get_ydata()) - 221.6) < 0.5


def test_history_of_a_scenario_run(tmp_path):
    done = subprocess.run([sys.executable, "-m", "railvti", "plot", "history", "--scenario",
                           "S4", "--stop-time", "0.05", "--out", tmp_path / "s4"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert {"wheel[1].contactForce", "wheel[2].contactForce"} <= svg_gids(tmp_path / "s4.svg")
    assert (tmp_path / "s4.png").exists()


ROWS = [
    {"case": i, "speed": v, "wheel[2].flat[1].depth": d, "status": "ok", "error": None,
     "peak:wheel[2].contactForce": 1e5 + 1e3 * v + 1e8 * d}
    for i, (v, d) in enumerate((v, d) for v in (25.0, 15.0, 20.0) for d in (2e-4, 4e-4))
] + [{"case": 6, "speed": 30.0, "wheel[2].flat[1].depth": 4e-4, "status": "error",
      "error": "boom", "peak:wheel[2].contactForce": None}]


def test_sweep_plot_draws_one_line_per_value_sorted_in_display_units():
    figure = plot.sweep(ROWS, "speed", "peak:wheel[2].contactForce",
                        by="wheel[2].flat[1].depth")
    ax = figure.axes[0]
    assert ax.get_xlabel() == "speed (km/h)"
    assert ax.get_ylabel() == "peak:wheel[2].contactForce (kN)"
    lines = ax.get_lines()
    assert [line.get_label() for line in lines] == [
        "wheel[2].flat[1].depth = 0.2 mm", "wheel[2].flat[1].depth = 0.4 mm"]
    for line, depth in zip(lines, (2e-4, 4e-4)):
        speeds = np.array([15.0, 20.0, 25.0])  # the failed 30 m/s case is not drawn
        np.testing.assert_allclose(line.get_xdata(), speeds * 3.6, rtol=1e-15)
        np.testing.assert_allclose(line.get_ydata(), (1e5 + 1e3 * speeds + 1e8 * depth) / 1e3,
                                   rtol=1e-15)


def test_sweep_plot_refuses_to_mix_cases_and_filters_with_where(tmp_path):
    with pytest.raises(ValueError, match=r"wheel\[2\]\.flat\[1\]\.depth also vary"):
        plot.sweep(ROWS, "speed", "peak:wheel[2].contactForce")
    figure = plot.sweep(ROWS, "speed", "peak:wheel[2].contactForce",
                        where={"wheel[2].flat[1].depth": 4e-4})
    (line,) = figure.axes[0].get_lines()
    np.testing.assert_allclose(line.get_ydata(), [155.0, 160.0, 165.0], rtol=1e-14)
    paths = plot.save(figure, tmp_path / "sweep.svg")
    assert [p.suffix for p in paths] == [".png", ".svg"]
    assert "peak:wheel[2].contactForce" in svg_gids(paths[1])
