#!/usr/bin/env bash
# The whole test suite in one command, for a fresh Debian machine with only a Rust toolchain and
# Python 3.11 + pip installed. Each part is one line at the end of this file:
#   - the tools the tests need and the FMI Compliance Checker (tests/setup.sh installs and
#     builds what is missing, or fails naming it: no test is skipped for want of a tool);
#   - build and package the FMUs (target/fmu/*.fmu) and the SSP, which the other tests load;
#   - the Rust tests of the workspace;
#   - a private Python environment (.venv, ignored by git) with pinned fmpy, pytest and the
#     studies package of python/ (Dask, pyarrow, matplotlib);
#   - ruff on the Python code (ruff.toml), a few seconds, its findings naming file and line;
#   - the Python tests, which drive the packaged FMUs through fmpy as a real importer would;
#   - the FMI Compliance Checker on every FMU at 78 us and 1 ms (tests/fmucheck.sh).
# Any failure stops the run with a non-zero exit code, naming the part. Set PYTHON to choose
# the interpreter, FMUCHECK or FMUCHECK_SOURCES for the checker (see tests/setup.sh).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="$(pwd)"
python="${PYTHON:-python3}"
venv_python="$root/.venv/bin/python"
suite_start=$SECONDS
number=0
current="setup"

trap 'status=$?; [[ $status -eq 0 ]] || echo "FAILED: $current (exit status $status)" >&2' EXIT

# part <title> <command...>: runs one part of the suite, timed; a failure ends the run.
part() {
    current="$1"
    shift
    number=$((number + 1))
    printf '\n==== %d. %s (%s) ====\n' "$number" "$current" "$*"
    local start=$SECONDS
    "$@"
    printf -- '---- %s: ok (%d s)\n' "$current" "$((SECONDS - start))"
}

python_environment() {
    [[ -x "$venv_python" ]] || "$python" -m venv "$root/.venv"
    "$venv_python" -m pip install --disable-pip-version-check -q -r tests/python/requirements.txt
    # The studies package (`railvti sweep | plot | report`), rebuilt from python/ on every run.
    "$venv_python" -m pip install --disable-pip-version-check -q --no-build-isolation \
        --force-reinstall --no-deps ./python
    "$venv_python" -m pip list --disable-pip-version-check 2>/dev/null |
        grep -iE '^(fmpy|pytest|numpy|dask|distributed|pyarrow|matplotlib|railvti) '
}

# cargo fmt and cargo clippy come with rustup's default profile; a toolchain without them
# fails here, naming what to install, rather than skipping the check.
rust_style() {
    for tool in fmt clippy; do
        cargo "$tool" --version >/dev/null 2>&1 || {
            echo "cargo $tool is missing: rustup component add ${tool/fmt/rustfmt}" >&2
            return 1
        }
    done
    cargo fmt --all -- --check
    cargo clippy --workspace --all-targets --release -- -D warnings
}

python_tests() {
    local status=0
    # The cache plugin is off so that a run leaves no .pytest_cache in the work tree.
    "$venv_python" -m pytest tests/python -q -p no:cacheprovider || status=$?
    if [[ $status -eq 5 ]]; then
        # pytest exits with 5 when it collected nothing: a suite that runs no test proves nothing.
        echo "pytest collected no tests in tests/python" >&2
        return 1
    fi
    return "$status"
}

part "tools and the FMI Compliance Checker" bash tests/setup.sh
part "the win64 cross toolchain and Wine" bash tests/win64/tools.sh
# `ssp` packages the three FMUs first, then writes target/fmu/VehicleTrack-split.ssp.
part "package the FMUs and the SSP" cargo run --release -p fmu-build -- ssp
# The FMUs of a consist file beside them (ThreeWagons.fmu and its split pair): the checks below
# pick up every railvti FMU of the folder.
part "package the 3-wagon consist FMUs" \
    cargo run --release -p fmu-build -- package --consist examples/consists/three_wagons.toml
# The five-wagon consist of examples/consists/, which examples/wild/five_wagons.toml runs, in a
# folder of its own: the checks of every FMU in target/fmu run the 3-wagon one.
part "package the five-wagon consist" \
    cargo run --release -p fmu-build -- package --consist examples/consists/five_wagons.toml \
    --out target/fmu/consists
part "Rust tests" cargo test --workspace --release
part "Rust formatting and lints" rust_style
part "Python environment" python_environment
part "Python lint (ruff)" "$venv_python" -m ruff check python tests examples
part "Python tests through fmpy" python_tests
part "FMI Compliance Checker" bash tests/fmucheck.sh target/fmu

part "win64 binaries under Wine, against linux64" bash tests/win64/run.sh target/fmu

current="summary"
printf '\n==== All tests passed (%d s) ====\n' "$((SECONDS - suite_start))"
