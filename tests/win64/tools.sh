#!/usr/bin/env bash
# Installs what the win64 part of the suite needs, with apt-get, where it is missing:
#   rustc-web cargo-web rust-web-src   Debian's Rust 1.96 and its standard library's source,
#                                      which `fmu-build package` cross-builds the win64 DLL with
#                                      (-Zbuild-std; std is then cached in .cache/win64)
#   gcc-mingw-w64-x86-64               the MinGW-w64 linker and C compiler (the DLL, the driver)
#   g++-mingw-w64-x86-64 cmake         the FMI Compliance Checker for win64
#   wine wine64                        runs the win64 binaries here
#   gcc                                the same driver for linux64
# A machine with rustup's x86_64-pc-windows-gnu target installed needs no Debian Rust.
#
#   usage: tests/win64/tools.sh        (as root, or with sudo; does nothing when all is there)
set -euo pipefail

packages=()
need() { packages+=("$@"); }
command -v x86_64-w64-mingw32-gcc >/dev/null || need gcc-mingw-w64-x86-64
command -v x86_64-w64-mingw32-g++ >/dev/null || need g++-mingw-w64-x86-64
command -v gcc >/dev/null || need gcc
command -v cmake >/dev/null || need cmake
command -v wine >/dev/null || need wine wine64
[[ -x /usr/lib/wine/wine64 ]] || need wine64
rustup_libdir="$(rustc --print target-libdir --target x86_64-pc-windows-gnu 2>/dev/null || true)"
if [[ -z "$rustup_libdir" ]] || ! compgen -G "$rustup_libdir/libstd-*.rlib" >/dev/null; then
    [[ -x /usr/bin/rustc ]] || need rustc-web
    [[ -x /usr/bin/cargo ]] || need cargo-web
    [[ -f /usr/lib/rustlib/src/rust/library/std/Cargo.toml ]] || need rust-web-src
fi
[[ ${#packages[@]} -eq 0 ]] && exit 0

# Each package once, in order.
mapfile -t packages < <(printf '%s\n' "${packages[@]}" | awk '!seen[$0]++')
echo "win64 tools: installing ${packages[*]} (apt-get)"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
sudo_if_needed=""
[[ $(id -u) -eq 0 ]] || sudo_if_needed="sudo"
if ! command -v apt-get >/dev/null ||
    ! { $sudo_if_needed apt-get update -qq &&
        DEBIAN_FRONTEND=noninteractive $sudo_if_needed apt-get install -y -qq "${packages[@]}"; } \
        >"$log" 2>&1; then
    tail -20 "$log" 2>/dev/null >&2 || true
    echo "FAILED: could not install the Debian packages ${packages[*]}; install them, or" \
        "build without win64: cargo run --release -p fmu-build -- package --platforms linux64" >&2
    exit 1
fi
