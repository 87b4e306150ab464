"""MODEL.md's scenarios as the Python package and every Python test read them: the package's
scenarios.json, generated from the library (`fmu-build scenarios`; fmu-build/tests/
scenarios_json.rs fails if it drifts), holds MODEL.md's values and names only parameters of
VehicleTrack.fmu, whose defaults are S1."""

import json
import math

import pytest

from railvti import model
from railvti.model import SCENARIOS, scenario, static_wheel_load

from conftest import REPO_ROOT


def test_the_installed_package_reads_the_committed_json():
    committed = json.loads((REPO_ROOT / "python" / "railvti" / "scenarios.json").read_text())
    assert [s["name"] for s in committed["scenarios"]] == list(SCENARIOS) == ["S1", "S2", "S3",
                                                                              "S4"]
    for entry in committed["scenarios"]:
        case = scenario(entry["name"])
        assert case.start == entry["start"]
        assert case.stop_time == entry["stop_time"]


def test_start_values_are_parameters_of_the_fmu_and_s1_is_its_default(model_description):
    variables = {v.name: v for v in model_description.modelVariables}
    for case in SCENARIOS.values():
        for name in case.start:
            assert variables[name].causality in ("parameter", "input"), name
    for name, value in scenario("S1").start.items():
        assert float(variables[name].start) == value, name


def test_scenarios_hold_model_md_values():
    s1, s4 = scenario("S1"), scenario("S4")
    assert s1.start["speed"] == pytest.approx(70 / 3.6, rel=1e-15)
    assert s4.start["speed"] == pytest.approx(27 / 3.6, rel=1e-15)
    assert s4.stop_time == 0.25
    assert (s4.start["wheel[1].flat[1].depth"], s4.start["wheel[1].flat[1].length"],
            s4.start["wheel[1].flat[1].position"]) == (1e-3, 0.0528, 0.5)
    assert s4.start["wheel[2].flat[1].depth"] == 0.0
    # S1: the rear flat's centre meets the rail above sleeper 22 on its second passage, and
    # the run ends when the rear wheel is 1.5 m past that sleeper.
    rear_start = model.INITIAL_POSITION - model.WHEELBASE
    centre = (rear_start + s1.start["wheel[2].flat[1].position"]
              + s1.start["wheel[2].flat[1].length"] / 2 + 2 * math.pi * model.WHEEL_RADIUS)
    assert centre == pytest.approx(22 * model.SLEEPER_SPACING, abs=1e-12)
    assert s1.stop_time * s1.start["speed"] == pytest.approx(13.2 + 1.5 - rear_start,
                                                             abs=1e-12)
    # S1-S3: the same flat under the three static wheel loads of MODEL.md.
    loads = [static_wheel_load(scenario(n).start["vehicle.carBodyMass"])
             for n in ("S1", "S2", "S3")]
    assert loads == pytest.approx([102514.5, 82e3, 63e3], rel=1e-12)
    assert scenario("s2").description.startswith("W = 82 kN, 70 km/h, rear flat 0.4 mm x 52 mm")


def test_a_caller_cannot_change_the_scenarios():
    start = scenario("S4").start
    start["speed"] = 1.0
    assert scenario("S4").start["speed"] == 7.5
    with pytest.raises(ValueError, match="unknown scenario 'S9'"):
        scenario("S9")


def _size_of_an_absent_flat(start, name):
    """The length or position of a flat of depth 0, which is no flat whatever its size."""
    flat, _, field = name.rpartition(".")
    return field in ("length", "position") and start.get(f"{flat}.depth") == 0.0


def test_copies_that_cannot_import_the_package_agree(model_description):
    """The copyable split master (examples/python/split_master.py, standalone by design) and
    the example sweep spec write S4 and S1's flat out: they must be the scenarios' values."""
    import sys
    import tomllib

    sys.path.insert(0, str(REPO_ROOT / "examples" / "python"))
    import split_master

    defaults = {v.name: v.start for v in model_description.modelVariables}
    s4 = scenario("S4")
    for name, value in s4.start.items():
        if name in split_master.S4:
            assert split_master.S4[name] == value, name
        elif not _size_of_an_absent_flat(s4.start, name):
            assert float(defaults[name]) == value, name  # left at the FMU's default
    assert set(split_master.S4) <= set(s4.start)
    assert split_master.S4_STOP == s4.stop_time

    spec = tomllib.loads((REPO_ROOT / "examples" / "sweeps" / "impact_load.toml").read_text())
    s1 = scenario("S1").start
    for name in ("wheel[2].flat[1].length", "wheel[2].flat[1].position"):
        assert spec["start"][name] == s1[name], name
