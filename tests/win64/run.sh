#!/usr/bin/env bash
# The win64 binaries of every packaged FMU, run here under Wine:
#   1. each DLL's export table holds exactly the FMI 2.0 co-simulation functions, and it
#      imports only Windows' own DLLs (no libgcc, winpthread or libstdc++ DLL to ship);
#   2. tests/win64/driver.c, built with mingw-w64 for win64 and with gcc for linux64, runs
#      every FMU (and each .ssp's FMUs coupled) through its whole life cycle, S1 and S4 at once
#      on two instances each; the win64 and linux64 communication points are compared
#      (tests/win64/compare.py);
#   3. the driver's robustness cases (refused arguments, wrong-state calls, fuzzed serialized
#      states) against every win64 binary;
#   4. the FMI Compliance Checker built for win64 (../shared/tools/fmucheck/build-win64.sh,
#      cached in .cache/fmucheck-win64) under Wine on every FMU at 78 us and 1 ms, with the
#      same pass rule as tests/fmucheck.sh: 0 warnings, 0 errors.
# Wine's prefix lives in .cache/wine (ignored by git). Wine 8 lacks bcryptprimitives.dll,
# whose ProcessPrng Rust's std imports: tests/win64/processprng.c is built as a test-only
# stand-in beside the test executables (never shipped in an FMU).
#
#   usage: tests/win64/run.sh [FMU_DIR]     (default target/fmu; tests/win64/tools.sh installs
#                                            the tools; about 2 minutes, 1 more the first time)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root="$(pwd)"
fmu_dir="$(cd "${1:-target/fmu}" && pwd)"
start=$SECONDS
printf '\n==== win64 binaries under Wine (tests/win64/run.sh) ====\n'

for tool in x86_64-w64-mingw32-gcc x86_64-w64-mingw32-objdump wine wineserver gcc python3; do
    command -v "$tool" >/dev/null || {
        echo "FAILED: $tool is not installed (bash tests/win64/tools.sh installs it)" >&2
        exit 1
    }
done

export WINEPREFIX="$root/.cache/wine" WINEARCH=win64 WINEDEBUG=-all
# No Mono or Gecko installer dialogs when the prefix is made.
export WINEDLLOVERRIDES="mscoree=;mshtml="
work="$(mktemp -d)"
cleanup() {
    wineserver -k 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$WINEPREFIX"
wineserver -p 30 # one server for all the runs below, ended by cleanup

# ---- unpack: every FMU that carries a win64 binary, under a folder name with a space --------
unpacked="$work/unpacked FMUs"
mkdir -p "$unpacked" "$work/bin"
fmus=()
for fmu in "$fmu_dir"/*.fmu; do
    name="$(basename "$fmu" .fmu)"
    python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' \
        "$fmu" "$unpacked/$name"
    if compgen -G "$unpacked/$name/binaries/win64/*.dll" >/dev/null; then
        fmus+=("$name")
    else
        rm -rf "${unpacked:?}/$name" # not one of ours (a pythonfmu example has no win64)
    fi
done
if [[ ${#fmus[@]} -eq 0 ]]; then
    echo "FAILED: no FMU in $fmu_dir has a binaries/win64 DLL" \
        "(cargo run --release -p fmu-build -- package)" >&2
    exit 1
fi
echo "FMUs with a win64 binary: ${fmus[*]}"

# ---- 1. export table and imported DLLs ---------------------------------------------------
fmi2_functions="CancelStep DeSerializeFMUstate DoStep EnterInitializationMode
ExitInitializationMode FreeFMUstate FreeInstance GetBoolean GetBooleanStatus
GetDirectionalDerivative GetFMUstate GetInteger GetIntegerStatus GetReal
GetRealOutputDerivatives GetRealStatus GetStatus GetString GetStringStatus GetTypesPlatform
GetVersion Instantiate Reset SerializeFMUstate SerializedFMUstateSize SetBoolean
SetDebugLogging SetFMUstate SetInteger SetReal SetRealInputDerivatives SetString
SetupExperiment Terminate"
expected_exports="$(for f in $fmi2_functions; do echo "fmi2$f"; done | sort)"
# Windows' own DLLs (and its API sets); anything else would have to ship beside the DLL.
system_dlls='^(kernel32|ntdll|msvcrt|ucrtbase|advapi32|bcrypt|bcryptprimitives|userenv|ws2_32|secur32|shell32|user32|ole32|api-ms-win-[a-z0-9-]+)\.dll$'
failed=0
for name in "${fmus[@]}"; do
    dll="$unpacked/$name/binaries/win64/$name.dll"
    x86_64-w64-mingw32-objdump -p "$dll" >"$work/$name.objdump"
    exports="$(sed -n '/^\[Ordinal\/Name Pointer\] Table/,/^$/p' "$work/$name.objdump" |
        sed -n 's/^\s*\[ *[0-9]*\] \(.*\)$/\1/p' | sort)"
    imports="$(sed -n 's/^\s*DLL Name: \(.*\)$/\1/p' "$work/$name.objdump" | tr 'A-Z' 'a-z' | sort -u)"
    if [[ "$exports" != "$expected_exports" ]]; then
        echo "FAILED: $name.dll exports differ from the FMI 2.0 co-simulation functions:" >&2
        diff <(echo "$expected_exports") <(echo "$exports") >&2 || true
        failed=1
    fi
    foreign="$(echo "$imports" | grep -Ev "$system_dlls" || true)"
    if [[ -n "$foreign" ]]; then
        echo "FAILED: $name.dll imports DLLs that are not Windows' own: $foreign" >&2
        failed=1
    fi
    echo "$name.dll: exports the $(echo "$exports" | wc -l) fmi2 functions and nothing else;" \
        "imports $(echo "$imports" | tr '\n' ' ')"
done
[[ $failed -eq 0 ]] || exit 1

# ---- the drivers and the test-only ProcessPrng stand-in ----------------------------------
x86_64-w64-mingw32-gcc -std=c11 -O2 -Wall -Wextra -Werror -static -o "$work/bin/driver.exe" \
    tests/win64/driver.c
x86_64-w64-mingw32-gcc -O2 -Wall -Wextra -Werror -shared -o "$work/bin/bcryptprimitives.dll" \
    tests/win64/processprng.c -ladvapi32
gcc -std=c11 -D_GNU_SOURCE -O2 -Wall -Wextra -Werror -o "$work/bin/driver" tests/win64/driver.c \
    -ldl -lm
win_driver() { wine "$work/bin/driver.exe" "$@"; }

plan() { # plan <platform> <name> <FMU>...: writes $work/<name>-<platform>.plan
    local platform="$1" name="$2"
    shift 2
    local dirs=()
    for fmu in "$@"; do dirs+=("$unpacked/$fmu"); done
    python3 tests/win64/plan.py "$platform" "$work/$name-$platform.plan" "${dirs[@]}"
}

# ---- 2. life cycle on both platforms, compared -------------------------------------------
"$work/bin/driver" libm "$work/libm-linux64.bin"
(cd "$work" && win_driver libm 'libm-win64.bin')
cases=()
for name in "${fmus[@]}"; do cases+=("$name:$name"); done
# Each SSP's FMUs coupled by variable name, in the order of its components.
for ssp in "$fmu_dir"/*.ssp; do
    [[ -f "$ssp" ]] || continue
    members="$(python3 - "$ssp" <<'PY'
import sys, zipfile, xml.etree.ElementTree as ET
ssd = ET.fromstring(zipfile.ZipFile(sys.argv[1]).read("SystemStructure.ssd"))
print(" ".join(c.get("source").rsplit("/", 1)[-1].removesuffix(".fmu")
               for c in ssd.iter("{http://ssp-standard.org/SSP1/SystemStructureDescription}Component")))
PY
)"
    cases+=("$(basename "$ssp" .ssp):$members")
done
for entry in "${cases[@]}"; do
    label="${entry%%:*}"
    read -r -a members <<<"${entry#*:}"
    for member in "${members[@]}"; do
        [[ -d "$unpacked/$member" ]] || { echo "FAILED: $label needs $member.fmu" >&2; exit 1; }
    done
    for platform in linux64 win64; do plan "$platform" "$label" "${members[@]}"; done
    "$work/bin/driver" lifecycle "$work/$label-linux64.plan" "$work/$label-linux64.rec" \
        >"$work/$label-linux64.out" 2>"$work/$label-linux64.err" ||
        { cat "$work/$label-linux64.out" "$work/$label-linux64.err" >&2; exit 1; }
    win_driver lifecycle "$work/$label-win64.plan" "$work/$label-win64.rec" \
        >"$work/$label-win64.out" 2>"$work/$label-win64.err" ||
        { cat "$work/$label-win64.out" "$work/$label-win64.err" >&2; exit 1; }
    tr -d '\r' <"$work/$label-win64.out"
    python3 tests/win64/compare.py "$work/$label-linux64.rec" "$work/$label-win64.rec" "$label" \
        "$work/libm-linux64.bin" "$work/libm-win64.bin"
done

# ---- 3. robustness against every win64 binary --------------------------------------------
plan win64 all "${fmus[@]}"
if ! win_driver robust "$work/all-win64.plan" >"$work/robust.out" 2>"$work/robust.err"; then
    tr -d '\r' <"$work/robust.out"
    grep -v '^  \[' "$work/robust.err" >&2 || true
    echo "FAILED: robustness cases against the win64 binaries" >&2
    exit 1
fi
tr -d '\r' <"$work/robust.out"

# ---- 4. the FMI Compliance Checker for win64 ---------------------------------------------
# The checker's sources sit beside the repository (as for .ci/run) or where
# FMUCHECK_SOURCES says.
checker_sources="${FMUCHECK_SOURCES:-../shared/tools/fmucheck}"
if [[ ! -f "$checker_sources/build-win64.sh" ]]; then
    echo "FMI Compliance Checker for win64: SKIPPED (no $checker_sources/build-win64.sh;" \
        "set FMUCHECK_SOURCES to the folder of the checker's sources)"
    printf -- '---- win64 under Wine: ok without the checker (%d s)\n' "$((SECONDS - start))"
    exit 0
fi
checker="$(bash "$checker_sources/build-win64.sh" .cache/fmucheck-win64 | tail -n 1)"
cp "$work/bin/bcryptprimitives.dll" "$(dirname "$checker")/"
# tests/fmucheck.sh calls $FMUCHECK with host paths: this wrapper hands Wine's names of them
# (drive Z: is the host's /) to the Windows checker, and its report back without the CRs.
cat >"$work/bin/fmucheck-wine" <<EOF
#!/usr/bin/env bash
set -o pipefail
args=()
for arg in "\$@"; do
    [[ "\$arg" == /* ]] && arg="Z:\${arg//\\//\\\\}"
    args+=("\$arg")
done
wine "$checker" "\${args[@]}" 2>&1 | tr -d '\r'
EOF
chmod +x "$work/bin/fmucheck-wine"
mkdir -p "$work/checked"
for name in "${fmus[@]}"; do cp "$fmu_dir/$name.fmu" "$work/checked/"; done
echo "FMI Compliance Checker for win64 (fmuCheck.win64.exe under Wine):"
FMUCHECK="$work/bin/fmucheck-wine" bash tests/fmucheck.sh "$work/checked"

printf -- '---- win64 under Wine: ok (%d s)\n' "$((SECONDS - start))"
