"""Build the brake model examples/brake/BrakeModel.py into FMUs with pythonfmu (PyPI):
BrakeModel.fmu (the quarter car's two wheels) and WagonBrake.fmu (a wagon's four axles).

    python examples/brake/build.py [DEST]        # default DEST: target/fmu

BrakeModel.fmu is the same as ``pythonfmu build -f examples/brake/BrakeModel.py -d target/fmu``.
WagonBrake.fmu is built from a copy of BrakeModel.py with its class renamed and its two class
attributes ``wheel_count`` and ``default_mass`` set for a wagon (4 wheels, 41 800 kg): one source
for the physics, and a script that imports nothing of its own, since pythonfmu 0.6 does not
instantiate a model twice in one process when it imports a project file (the second
fmi2Instantiate fails or crashes the process; compare pythonfmu issue #228). It prints the
paths of the FMUs it wrote. The FMUs run in any host that embeds or is a CPython with pythonfmu
installed (fmpy in such an interpreter; the Rust master of fmu-build cannot load them).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


# Each model: its class name and the class attributes that differ from BrakeModel.py's.
MODELS = {
    "BrakeModel": {},
    "WagonBrake": {"wheel_count": "4", "default_mass": "41800.0"},
}


def model_source(model: str) -> str:
    """The script of one model (a key of MODELS): BrakeModel.py with its class renamed and its
    attributes set; every change must apply exactly once."""
    source = (HERE / "BrakeModel.py").read_text(encoding="utf-8")
    changes = {"class BrakeModel(Fmi2Slave):": f"class {model}(Fmi2Slave):"}
    for attribute, value in MODELS[model].items():
        line = next((line for line in source.splitlines()
                     if line.startswith(f"    {attribute} = ")), None)
        if line is None:
            raise RuntimeError(f"BrakeModel.py has no class attribute {attribute}")
        changes[line] = f"    {attribute} = {value}"
    for old, new in changes.items():
        if source.count(old) != 1:
            raise RuntimeError(f"BrakeModel.py holds {old!r} {source.count(old)} times, not once")
        source = source.replace(old, new)
    return source


def build(dest: Path = ROOT / "target" / "fmu", model: str = "BrakeModel") -> Path:
    """Build one model (a key of MODELS) into DEST; returns the FMU's path."""
    if model not in MODELS:
        raise ValueError(f"no brake model {model!r}: one of {', '.join(MODELS)}")
    dest.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        script = Path(work) / f"{model}.py"
        script.write_text(model_source(model), encoding="utf-8")
        subprocess.run(
            [sys.executable, "-m", "pythonfmu", "build", "-f", str(script), "-d", str(dest)],
            check=True,
            cwd=work,
            stdout=subprocess.DEVNULL,
        )
    fmu = dest / f"{model}.fmu"
    if not fmu.is_file():
        raise RuntimeError(f"pythonfmu did not write {fmu}")
    return fmu


if __name__ == "__main__":
    destination = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "target" / "fmu"
    for name in MODELS:
        print(build(destination, name))
