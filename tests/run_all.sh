#!/usr/bin/env bash
# The whole test suite in one command, for a fresh machine with only a Rust toolchain and
# Python 3.11 + pip installed:
#   1. build and package the FMUs (target/fmu/*.fmu), which the Python tests load;
#   2. the Rust tests of the workspace;
#   3. a private Python environment (.venv, ignored by git) with pinned fmpy, pytest and the
#      studies package of python/ (Dask, pyarrow, matplotlib);
#   4. the Python tests, which drive the packaged FMU through fmpy as a real importer would;
#   5. the FMI Compliance Checker on every FMU at 78 us and 1 ms (tests/fmucheck.sh), when
#      FMUCHECK names the fmuCheck.linux64 binary (.ci/run builds it); skipped otherwise.
# Any failure stops the run with a non-zero exit code. Set PYTHON to choose the interpreter.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="$(pwd)"
python="${PYTHON:-python3}"
suite_start=$SECONDS

heading() {
    printf '\n==== %s ====\n' "$*"
}

part_done() {
    printf -- '---- %s: ok (%d s)\n' "$1" "$((SECONDS - $2))"
}

bash tests/win64/tools.sh # the win64 cross toolchain and Wine (apt-get, where missing)
heading "1/5 Build and package the FMUs and the SSP (cargo run --release -p fmu-build -- ssp)"
t=$SECONDS
# `ssp` packages the three FMUs first, then writes target/fmu/VehicleTrack-split.ssp.
cargo run --release -p fmu-build -- ssp
part_done "package" "$t"

heading "2/5 Rust tests (cargo test --workspace --release)"
t=$SECONDS
cargo test --workspace --release
part_done "cargo test" "$t"

heading "3/5 Python environment (.venv, tests/python/requirements.txt)"
t=$SECONDS
if [[ ! -x "$root/.venv/bin/python" ]]; then
    "$python" -m venv "$root/.venv"
fi
"$root/.venv/bin/python" -m pip install --disable-pip-version-check -q -r tests/python/requirements.txt
# The studies package (`railvti sweep | plot | report`), rebuilt from python/ on every run.
"$root/.venv/bin/python" -m pip install --disable-pip-version-check -q --no-build-isolation \
    --force-reinstall --no-deps ./python
"$root/.venv/bin/python" -m pip list --disable-pip-version-check 2>/dev/null \
    | grep -iE '^(fmpy|pytest|numpy|dask|distributed|pyarrow|matplotlib|railvti) '
part_done "python environment" "$t"

heading "4/5 Python tests through fmpy (pytest tests/python)"
t=$SECONDS
# The cache plugin is off so that a run leaves no .pytest_cache in the work tree.
set +e
"$root/.venv/bin/python" -m pytest tests/python -q -p no:cacheprovider
rc=$?
set -e
if [[ $rc -eq 5 ]]; then
    # pytest exits with 5 when it collected nothing: a suite that runs no test proves nothing.
    echo "FAILED: pytest collected no tests in tests/python" >&2
    exit 1
elif [[ $rc -ne 0 ]]; then
    echo "FAILED: pytest exited with status $rc" >&2
    exit "$rc"
fi
part_done "pytest" "$t"

heading "5/5 FMI Compliance Checker (tests/fmucheck.sh, FMUCHECK=${FMUCHECK:-unset})"
t=$SECONDS
bash tests/fmucheck.sh target/fmu
part_done "fmuCheck" "$t"
bash tests/win64/run.sh target/fmu # the win64 binaries under Wine, against linux64

heading "All tests passed ($((SECONDS - suite_start)) s)"
