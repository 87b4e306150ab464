"""Build examples/brake/BrakeModel.py into an FMU with pythonfmu (PyPI).

    python examples/brake/build.py [DEST]        # default DEST: target/fmu

is the same as ``pythonfmu build -f examples/brake/BrakeModel.py -d target/fmu``; it prints the
path of the FMU it wrote. The FMU runs in any host that embeds or is a CPython with pythonfmu
installed (fmpy in such an interpreter; the Rust master of fmu-build cannot load it).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def build(dest: Path = ROOT / "target" / "fmu") -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    subprocess.run(
        [sys.executable, "-m", "pythonfmu", "build", "-f", str(HERE / "BrakeModel.py"),
         "-d", str(dest)],
        check=True,
        cwd=HERE,
        stdout=subprocess.DEVNULL,
    )
    fmu = dest / "BrakeModel.fmu"
    if not fmu.is_file():
        raise RuntimeError(f"pythonfmu did not write {fmu}")
    return fmu


if __name__ == "__main__":
    print(build(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "target" / "fmu"))
