#!/usr/bin/env bash
# What the test suite needs beyond a Rust toolchain and Python 3.11 with pip, installed on a
# fresh Debian machine (the first part of tests/run_all.sh):
#   - valgrind, gcc, unzip: the FMI life cycle under memcheck (tests/leaks/run.sh);
#   - nm (binutils): the check that the binary exports the fmi2 functions only;
#   - the venv module of Python (python3-venv): the suite's own environment, .venv;
#   - cmake, make, gcc: the FMI Compliance Checker, built from its sources in
#     $FMUCHECK_SOURCES (default ../shared/tools/fmucheck) into .cache/fmucheck (ignored by
#     git), where tests/fmucheck.sh finds it; not built when FMUCHECK names a checker binary.
# Missing tools are installed with apt-get (through sudo when not root), cmake from PyPI where
# apt-get cannot install it. Whatever is still missing then fails the run, by name: no test is
# skipped for want of a tool.
#
#   usage: tests/setup.sh        (PYTHON chooses the interpreter, as for tests/run_all.sh)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
python="${PYTHON:-python3}"

# Each tool the tests run, the check that it is there and the Debian packages that bring it.
tools=(valgrind nm unzip gcc make cmake venv)
declare -A packages=(
    [valgrind]="valgrind" [nm]="binutils" [unzip]="unzip" [gcc]="gcc libc6-dev"
    [make]="make" [cmake]="cmake" [venv]="python3-venv"
)
present() {
    case "$1" in
        venv) "$python" -c 'import ensurepip, venv' >/dev/null 2>&1 ;;
        *) command -v "$1" >/dev/null ;;
    esac
}
missing() {
    local tool
    for tool in "${tools[@]}"; do
        present "$tool" || echo "$tool"
    done
}

mapfile -t absent < <(missing)
if ((${#absent[@]})); then
    wanted=()
    for tool in "${absent[@]}"; do
        read -r -a names <<<"${packages[$tool]}"
        wanted+=("${names[@]}")
    done
    echo "installing ${wanted[*]} with apt-get (missing: ${absent[*]})"
    sudo_if_needed=()
    [[ $(id -u) -eq 0 ]] || sudo_if_needed=(sudo)
    if ! { "${sudo_if_needed[@]}" apt-get update -qq &&
        "${sudo_if_needed[@]}" env DEBIAN_FRONTEND=noninteractive \
            apt-get install -y -qq --no-install-recommends "${wanted[@]}"; } >/dev/null 2>&1; then
        echo "apt-get could not install ${wanted[*]}"
    fi
fi
if ! present cmake; then
    # No Debian packages reachable (or no sudo): the cmake wheel from PyPI, in a virtual
    # environment of its own under the ignored .cache folder. CMake 4 no longer configures
    # the checker's 2017-era CMakeLists (minimum version < 3.5).
    echo "installing cmake from PyPI into .cache/cmake-venv"
    "$python" -m venv .cache/cmake-venv &&
        .cache/cmake-venv/bin/python -m pip install --disable-pip-version-check -q \
            "cmake>=3.18,<4" || true
    export PATH="$PWD/.cache/cmake-venv/bin:$PATH"
fi
mapfile -t absent < <(missing)
if ((${#absent[@]})); then
    for tool in "${absent[@]}"; do
        echo "FAILED: $tool is not installed (Debian: apt-get install ${packages[$tool]})" >&2
    done
    exit 1
fi
echo "tools: ${tools[*]}: installed"

# The FMI Compliance Checker (tests/fmucheck.sh).
if [[ -n "${FMUCHECK:-}" ]]; then
    if [[ ! -x "$FMUCHECK" ]]; then
        echo "FAILED: FMUCHECK=$FMUCHECK is not an executable" >&2
        exit 1
    fi
    echo "FMI Compliance Checker: $FMUCHECK (FMUCHECK)"
    exit 0
fi
sources="${FMUCHECK_SOURCES:-../shared/tools/fmucheck}"
if [[ ! -f "$sources/build.sh" ]]; then
    echo "FAILED: no sources of the FMI Compliance Checker: $sources/build.sh does not exist" >&2
    echo "  (set FMUCHECK_SOURCES to the folder of build.sh, or FMUCHECK to fmuCheck.linux64)" >&2
    exit 1
fi
checker="$(bash "$sources/build.sh" .cache/fmucheck | tail -n 1)"
echo "FMI Compliance Checker: $checker"
