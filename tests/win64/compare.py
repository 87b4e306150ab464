"""Compares the communication points the driver wrote for linux64 and for win64.

usage: compare.py LINUX_RECORD WIN64_RECORD LABEL [LINUX_LIBM WIN64_LIBM]

Both records hold, for every scenario and step, the time and every output as IEEE 754 bits
(tests/win64/driver.c). The same rows must be there. Bit-identical values pass at once. Values
that differ pass when they are within TOLERANCE of the output's largest magnitude over the run,
and the summary says how close they are: the two binaries run the same Rust code, but sin,
cos, tan, exp and pow come from each platform's C library (glibc on Linux, msvcrt on Windows,
Wine's own msvcrt here), which round some results one unit in the last place apart; the
optional LIBM files (`driver libm` on each platform) count how many of those results differ.
"""

import struct
import sys
from pathlib import Path

# Round-off of a few ulps, carried through a damped system, stays many orders of magnitude
# below this; a wrong calling convention, ABI or build would not.
TOLERANCE = 1e-9


def read(path: Path):
    header, rows = None, {}
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            header = line.split()[4:]
            continue
        fields = line.split()
        values = [struct.unpack(">d", bytes.fromhex(field))[0] for field in fields[2:]]
        rows[(fields[0], int(fields[1]))] = values
    if header is None or not rows:
        sys.exit(f"compare.py: {path} holds no record")
    return header, rows


def libm_summary(linux: Path, win64: Path) -> str:
    names = ["sin", "cos", "tan", "exp", "pow"]
    a, b = linux.read_bytes(), win64.read_bytes()
    count = min(len(a), len(b)) // (8 * len(names))
    parts = []
    for j, name in enumerate(names):
        differ = sum(
            struct.unpack_from("<q", a, (i * len(names) + j) * 8)
            != struct.unpack_from("<q", b, (i * len(names) + j) * 8)
            for i in range(count)
        )
        parts.append(f"{name} {differ}")
    return f"C library results that differ between the platforms, of {count} each: " + ", ".join(
        parts
    )


def main() -> None:
    linux_path, win64_path, label = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3]
    header, linux = read(linux_path)
    header_win, win64 = read(win64_path)
    if header != header_win or linux.keys() != win64.keys():
        sys.exit(f"FAILED {label}: the two records do not have the same outputs and steps")
    names = ["time"] + header
    peaks = [0.0] * len(names)
    for values in linux.values():
        peaks = [max(p, abs(v)) for p, v in zip(peaks, values)]
    differing_rows = differing_values = 0
    worst = 0.0
    worst_at = ""
    failures = []
    for key, values in linux.items():
        other = win64[key]
        if values == other:
            continue
        differing_rows += 1
        for name, peak, x, y in zip(names, peaks, values, other):
            if x == y:
                continue
            differing_values += 1
            relative = abs(x - y) / peak if peak > 0 else float("inf")
            if relative > worst:
                worst, worst_at = relative, f"{name} at {key[0]} step {key[1]}: {x!r} / {y!r}"
            if not relative <= TOLERANCE:
                failures.append(f"{name} at {key[0]} step {key[1]}: {x!r} (linux64) {y!r} (win64)")
    total_values = len(linux) * len(names)
    if differing_rows == 0:
        print(f"{label}: linux64 and win64 bit-identical at all {len(linux)} communication points")
    else:
        print(
            f"{label}: {differing_values} of {total_values} values ({differing_rows} of "
            f"{len(linux)} communication points) differ between linux64 and win64; the largest "
            f"difference is {worst:.2e} of the output's peak ({worst_at})"
        )
        if len(sys.argv) > 5:
            print("  why: " + libm_summary(Path(sys.argv[4]), Path(sys.argv[5])))
    if failures:
        print(f"FAILED {label}: {len(failures)} values beyond {TOLERANCE:g} of their peak:")
        print("\n".join(failures[:10]))
        sys.exit(1)


if __name__ == "__main__":
    main()
