"""Shared fixtures: the packaged VehicleTrack FMU, its model description and an extracted copy."""

from pathlib import Path

import fmpy
import pytest

# The robustness tests' module-scoped fixtures (log, unzipped, vt, track, vehicle, consist).
from robustness import consist, log, track, unzipped, vehicle, vt  # noqa: F401

REPO_ROOT = Path(__file__).resolve().parents[2]
FMU_PATH = REPO_ROOT / "target" / "fmu" / "VehicleTrack.fmu"


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    """Path of the packaged monolithic FMU.

    A missing FMU is a failure, never a skip: a suite that silently skips its FMU tests would
    pass on a machine where nothing was built.
    """
    if not FMU_PATH.is_file():
        pytest.fail(
            f"{FMU_PATH} does not exist: build it first with "
            "`cargo run --release -p fmu-build -- package` (tests/run_all.sh does this)",
            pytrace=False,
        )
    return FMU_PATH


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return fmpy.read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def value_refs(model_description) -> dict:
    """Variable name -> value reference."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def unzip_dir(fmu_path, tmp_path_factory) -> str:
    """One extraction of the FMU shared by the tests that drive FMU2Slave directly."""
    return fmpy.extract(str(fmu_path), str(tmp_path_factory.mktemp("VehicleTrack")))
