"""python/pyproject.toml: the version is written once (railvti/__init__.py) and every dependency
once, and the installed package carries its data (scenarios.json)."""

import importlib.metadata
import re
import tomllib
from importlib import resources

import railvti

from conftest import REPO_ROOT

PYPROJECT = REPO_ROOT / "python" / "pyproject.toml"


def test_version_is_single_sourced():
    project = tomllib.loads(PYPROJECT.read_text())["project"]
    assert "version" not in project and project["dynamic"] == ["version"]
    init = (REPO_ROOT / "python" / "railvti" / "__init__.py").read_text()
    (written,) = re.findall(r'^__version__ = "([^"]+)"$', init, re.M)
    assert railvti.__version__ == written == importlib.metadata.version("railvti")


def test_every_dependency_is_named_once():
    dependencies = tomllib.loads(PYPROJECT.read_text())["project"]["dependencies"]
    names = [re.match(r"[A-Za-z0-9_.-]+", d).group(0).lower() for d in dependencies]
    assert len(names) == len(set(names)), names
    # distributed comes with dask's extra, not as a second requirement.
    assert "distributed" not in names and any(d.startswith("dask[distributed]")
                                              for d in dependencies)
    required = importlib.metadata.requires("railvti")
    assert sum(r.startswith("dask[distributed]") for r in required) == 1


def test_the_installed_package_ships_the_scenarios():
    assert resources.files("railvti").joinpath("scenarios.json").is_file()
