#!/usr/bin/env bash
# The FMI Compliance Checker (fmuCheck.linux64, the FMI project's own checker) on every packaged
# FMU, at the paper's 78 us and at 1 ms communication steps. Any error or warning, from the
# checker or logged by the FMU, fails the run.
#
#   usage: tests/fmucheck.sh [FMU_DIR]     (default target/fmu)
#   the checker binary is $FMUCHECK, by default the one tests/setup.sh builds into
#   .cache/fmucheck; without it this check fails.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
fmu_dir="${1:-target/fmu}"
checker="${FMUCHECK:-.cache/fmucheck/bin/fmuCheck.linux64}"

if [[ ! -x "$checker" ]]; then
    echo "FAILED: no FMI Compliance Checker at $checker: tests/setup.sh builds it" >&2
    echo "  (or set FMUCHECK to the path of fmuCheck.linux64)" >&2
    exit 1
fi

# Every FMU railvti generated in the folder: those shipped by default (one per
# modelDescription/*.xml, each of which must be there) and any other the packager wrote (a
# consist's). Other archives (the pythonfmu brake model of examples/brake, which needs a Python
# host) are not ours to check.
for xml in modelDescription/*.xml; do
    name="$(basename "$xml" .xml)"
    if [[ ! -f "$fmu_dir/$name.fmu" ]]; then
        echo "FAILED: no $name.fmu in $fmu_dir" >&2
        exit 1
    fi
done
fmus=()
for fmu in "$fmu_dir"/*.fmu; do
    if python3 -c 'import sys, zipfile
text = zipfile.ZipFile(sys.argv[1]).read("modelDescription.xml").decode()
sys.exit(0 if "generationTool=\"railvti " in text else 1)' "$fmu"; then
        fmus+=("$fmu")
    fi
done

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
for fmu in "${fmus[@]}"; do
    for step in 7.8e-5 1e-3; do
        name="$(basename "$fmu" .fmu)-$step"
        log="$work/$name.log"
        mkdir -p "$work/tmp-$name"
        # -l 3: report warnings and errors; -s: S1's duration rounded down to 0.25 s.
        set +e
        "$checker" -k cs -h "$step" -s 0.25 -l 3 -o "$work/$name.csv" -t "$work/tmp-$name" \
            "$fmu" >"$log" 2>&1
        rc=$?
        set -e
        # The summary spans several lines: "FMU reported: <n> warning(s) and error(s)",
        # "Checker reported: <n> Warning(s) <n> Error(s)".
        summary="$(sed -n '/FMU check summary/,$p' "$log" | tr -s '\n\t ' ' ')"
        rows=$(($(wc -l <"$work/$name.csv" 2>/dev/null || echo 1) - 1))
        problems="$(grep -E '\[(WARNING|ERROR|FATAL)\]' "$log" || true)"
        counts_ok=1
        [[ "$summary" == *"FMU reported: 0 warning(s) and error(s)"* ]] || counts_ok=0
        [[ "$summary" == *"Checker reported: 0 Warning(s) 0 Error(s)"* ]] || counts_ok=0
        if [[ $rc -ne 0 || $counts_ok -ne 1 || -n "$problems" || $rows -lt 10 ]]; then
            echo "FAILED: fmuCheck on $(basename "$fmu") at h = $step s (exit $rc, $rows output rows): $summary" >&2
            echo "$problems" | head -20 >&2
            tail -20 "$log" >&2
            failed=1
        else
            echo "fmuCheck $(basename "$fmu") h = $step s: $rows output rows; $summary"
        fi
    done
done
exit $failed
