#!/usr/bin/env bash
# S1 through VehicleTrack.fmu's win64 binary under Wine against its linux64 binary, both
# driven by tests/win64/driver.c (`bench`: instantiate, initialize, 3 923 steps of 78 us,
# free, timed inside the process so Wine's start-up is not counted). The two platforms
# alternate, BATCHES times each, ROUNDS runs per batch; prints the best and the median run.
#
#   usage: tests/win64/bench.sh [FMU_DIR] [BATCHES] [ROUNDS]   (defaults target/fmu 5 10)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root="$(pwd)"
fmu_dir="$(cd "${1:-target/fmu}" && pwd)"
batches="${2:-5}"
rounds="${3:-10}"
export WINEPREFIX="$root/.cache/wine" WINEARCH=win64 WINEDEBUG=-all WINEDLLOVERRIDES="mscoree=;mshtml="
work="$(mktemp -d)"
cleanup() {
    wineserver -k 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$WINEPREFIX" "$work/bin"
wineserver -p 30
python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' \
    "$fmu_dir/VehicleTrack.fmu" "$work/VehicleTrack"
x86_64-w64-mingw32-gcc -std=c11 -O2 -static -o "$work/bin/driver.exe" tests/win64/driver.c \
    tests/win64/robustness.c
x86_64-w64-mingw32-gcc -O2 -shared -o "$work/bin/bcryptprimitives.dll" tests/win64/processprng.c \
    -ladvapi32
gcc -std=c11 -D_GNU_SOURCE -O2 -o "$work/bin/driver" tests/win64/driver.c tests/win64/robustness.c \
    -ldl -lm
for platform in linux64 win64; do
    python3 tests/win64/plan.py "$platform" "$work/$platform.plan" "$work/VehicleTrack"
done
for ((batch = 0; batch < batches; batch++)); do
    "$work/bin/driver" bench "$work/linux64.plan" "$rounds" >>"$work/linux64.out"
    wine "$work/bin/driver.exe" bench "$work/win64.plan" "$rounds" | tr -d '\r' >>"$work/win64.out"
done
python3 - "$work/linux64.out" "$work/win64.out" <<'PY'
import re, statistics, sys
figures = {}
for path, platform in zip(sys.argv[1:], ["linux64", "win64"]):
    walls = [float(m.group(1)) for m in re.finditer(r"round \d+: ([0-9.]+) s wall", open(path).read())]
    steps = int(re.search(r"for (\d+) steps", open(path).read()).group(1))
    figures[platform] = (min(walls), statistics.median(walls), len(walls), steps)
print("| binary | runs | best (s) | median (s) | median per step (us) |")
print("|---|---|---|---|---|")
for platform, (best, median, runs, steps) in figures.items():
    print(f"| {platform} | {runs} | {best:.4f} | {median:.4f} | {1e6 * median / steps:.2f} |")
ratio = figures["win64"][1] / figures["linux64"][1]
print(f"\nwin64 under Wine / linux64, medians: {ratio:.3f}")
PY
