"""Writes the plan of tests/win64/driver.c from unpacked FMUs.

usage: plan.py linux64|win64 OUT UNPACKED_FMU_DIR...

For each FMU: its model identifier, GUID, the path of its binary for the platform, the
`fmuResourceLocation` URI of its resources folder in that platform's form (`file:///Z:/...` on
Wine, which maps the drive Z: onto /) and `resources` when the binary builds it from them (a
consist file's FMU) or `-`, then every variable (value reference, type, causality,
name). Then the two scenarios the driver runs at once: S1 (the defaults, until the default
experiment's stop time) and S4 (MODEL.md: a 1 mm x 52.8 mm flat on the front wheel at
27 km/h, 0.25 s); a scenario's values are set on every FMU that has the variable.
"""

import sys
import urllib.parse
import xml.etree.ElementTree as ElementTree
from pathlib import Path

S4 = {
    "wheel[1].flat[1].depth": 1e-3,
    "wheel[1].flat[1].length": 0.0528,
    "wheel[1].flat[1].position": 0.5,
    "wheel[2].flat[1].depth": 0.0,
    "speed": 27 / 3.6,
}
S4_STOP = 0.25
TYPES = {"Real": "R", "Integer": "I", "Enumeration": "I", "Boolean": "B"}


def windows_path(path: Path) -> str:
    """Wine's name of a host path: drive Z: is the root of the host's file system."""
    return "Z:" + str(path.resolve()).replace("/", "\\")


def resource_uri(path: Path, platform: str) -> str:
    text = str(path.resolve())
    if platform == "win64":
        text = "/Z:" + text
    return "file://" + urllib.parse.quote(text, safe="/:")


def main() -> None:
    platform, out, fmu_dirs = sys.argv[1], Path(sys.argv[2]), [Path(d) for d in sys.argv[3:]]
    extension = {"linux64": "so", "win64": "dll"}[platform]
    lines = []
    stop_time = None
    for fmu_dir in fmu_dirs:
        root = ElementTree.parse(fmu_dir / "modelDescription.xml").getroot()
        identifier = root.find("CoSimulation").get("modelIdentifier")
        binary = fmu_dir / "binaries" / platform / f"{identifier}.{extension}"
        if not binary.is_file():
            sys.exit(f"plan.py: {binary} is missing")
        binary_name = windows_path(binary) if platform == "win64" else str(binary.resolve())
        # A consist file's FMU: the binary builds it from resources/consist.toml.
        built_from = "resources" if (fmu_dir / "resources" / "consist.toml").is_file() else "-"
        lines.append(
            "\t".join(
                ["fmu", identifier, root.get("guid"), binary_name,
                 resource_uri(fmu_dir / "resources", platform), built_from]
            )
        )
        for variable in root.iter("ScalarVariable"):
            kind = next(child.tag for child in variable if child.tag in TYPES)
            lines.append(
                "\t".join(
                    ["var", variable.get("valueReference"), TYPES[kind],
                     variable.get("causality", "local"), variable.get("name")]
                )
            )
        experiment = root.find("DefaultExperiment")
        stop_time = stop_time or float(experiment.get("stopTime"))
    lines.append(f"scenario\tS1\t{stop_time!r}")
    lines.append(f"scenario\tS4\t{S4_STOP!r}")
    lines.extend(f"set\t{name}\t{value!r}" for name, value in S4.items())
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
