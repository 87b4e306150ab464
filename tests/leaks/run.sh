#!/usr/bin/env bash
# Memory check of the FMI life cycle under valgrind: builds tests/leaks/cycle.c, extracts
# target/fmu/VehicleTrack.fmu and runs the driver (instantiate / initialize / step / FMU state /
# serialize / failing step / rollback / reset / free, on a 10-sleeper, 10-mode track) under
# memcheck, once with 1 cycle and once with CYCLES (default 50).
#
# Fails when valgrind reports any memory error (invalid read/write, use of uninitialised
# values, bad free), any "definitely" or "indirectly lost" byte, or when the memory still
# reachable at exit grows with the number of cycles (a leak into a global). Memory still
# reachable at exit that does not grow (Rust std's and the model tables' one-time statics) is
# fine.
#
# usage: tests/leaks/run.sh [CYCLES]      (needs gcc, valgrind, unzip; ~2 s for 50 cycles)
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/../.."
cycles="${1:-50}"
fmu="target/fmu/VehicleTrack.fmu"
for tool in gcc valgrind unzip; do
    command -v "$tool" >/dev/null || { echo "run.sh: $tool is not installed" >&2; exit 2; }
done
[[ -f "$fmu" ]] || { echo "run.sh: $fmu is missing: cargo run --release -p fmu-build -- package" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
unzip -q "$fmu" -d "$work/fmu"
guid="$(sed -n 's/.*<fmiModelDescription[^>]* guid="\([^"]*\)".*/\1/p' "$work/fmu/modelDescription.xml")"
[[ -n "$guid" ]] || { echo "run.sh: no guid in modelDescription.xml" >&2; exit 2; }
# The value references the driver uses, from the model description (they move when variables
# are added).
vr() {
    grep -F "name=\"$1\" valueReference=" "$work/fmu/modelDescription.xml" |
        sed -n 's/.* valueReference="\([0-9]*\)".*/\1/p' | head -n 1 | grep . ||
        { echo "run.sh: no variable $1 in modelDescription.xml" >&2; exit 2; }
}
defines=(
    -DVR_SLEEPER_COUNT="$(vr track.sleeperCount)" -DVR_MODE_COUNT="$(vr track.modeCount)"
    -DVR_MONITOR="$(vr monitor.sleeper)" -DVR_POSITION="$(vr vehicle.initialPosition)"
    -DVR_SPEED="$(vr speed)" -DVR_FRONT_FORCE="$(vr 'wheel[1].contactForce')"
    -DVR_REAR_FORCE="$(vr 'wheel[2].contactForce')" -DVR_PAD_FORCE="$(vr monitor.padForce)"
)
gcc -std=c11 -D_GNU_SOURCE -O1 -g -Wall -Wextra -Werror "${defines[@]}" -o "$work/cycle" \
    tests/leaks/cycle.c -ldl

run() {  # run <cycles> <log file>: the driver under memcheck
    valgrind --quiet --leak-check=full --show-leak-kinds=definite,indirect,possible \
        --errors-for-leak-kinds=definite,indirect --error-exitcode=99 --log-file="$2" \
        "$work/cycle" "$work/fmu/binaries/linux64/VehicleTrack.so" "$guid" \
        "file://$work/fmu/resources" "$1"
}

reachable() {  # bytes still reachable at exit, from valgrind's summary (0 if none)
    valgrind --leak-check=full "$work/cycle" "$work/fmu/binaries/linux64/VehicleTrack.so" "$guid" \
        "file://$work/fmu/resources" "$1" 2>&1 >/dev/null |
        sed -n 's/.*still reachable: \([0-9,]*\) bytes.*/\1/p' | tr -d , | grep . || echo 0
}

status=0
if ! run "$cycles" "$work/memcheck.log"; then
    echo "FAILED: valgrind memcheck found errors or leaks in $cycles cycles:" >&2
    cat "$work/memcheck.log" >&2
    status=1
fi
one="$(reachable 1)"
many="$(reachable "$cycles")"
echo "still reachable at exit: $one bytes after 1 cycle, $many bytes after $cycles cycles"
if [[ "$one" != "$many" ]]; then
    echo "FAILED: memory still reachable at exit grows with the number of cycles" >&2
    status=1
fi
[[ $status -eq 0 ]] && echo "ok: $cycles cycles, no memory errors, nothing lost"
exit $status
