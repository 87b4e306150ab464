//! The win64 binary, cross-built on Linux for `x86_64-pc-windows-gnu` (the MinGW-w64 ABI,
//! linked by `x86_64-w64-mingw32-gcc`; the DLL imports only Windows' own DLLs).
//!
//! Two toolchains can do it, tried in this order:
//! 1. rustup's, when its standard library for the target is installed
//!    (`rustup target add x86_64-pc-windows-gnu`): a plain `cargo build --target`;
//! 2. Debian's `rustc-web` / `cargo-web` with the standard library's source (`rust-web-src`):
//!    cargo's `-Zbuild-std=std,panic_unwind` builds std for the target first. `-Z` options are
//!    unstable, so that one cargo command (and only it) runs with `RUSTC_BOOTSTRAP=1`; std's
//!    own crates come from crates.io. The target directory is `.cache/win64/target` (ignored by
//!    git), so std is built once per machine (about 3.5 minutes on 2 cores), then reused.
//!
//! Without either, the error names the Debian packages to install (or `--platforms linux64`).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::package::WIN64;

/// Debian's packages that give this module a win64 toolchain.
pub const DEBIAN_PACKAGES: &str = "rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64";

/// The linker cargo calls for `x86_64-pc-windows-gnu` (rustc's default for the target).
const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";

/// Debian's toolchain (`rustc-web`, `cargo-web`): its own rustc and cargo in /usr/bin, beside
/// rustup's proxies in ~/.cargo/bin that take precedence on PATH.
const DEBIAN_RUSTC: &str = "/usr/bin/rustc";
const DEBIAN_CARGO: &str = "/usr/bin/cargo";

/// How the DLL gets built.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Toolchain {
    /// The cargo running this program, with rustup's std for the target installed.
    Rustup { cargo: String },
    /// Debian's rustc and cargo, building std from its source.
    DebianBuildStd { cargo: PathBuf, rustc: PathBuf },
}

fn missing_toolchain(what: &str) -> String {
    format!(
        "win64: {what}. Install Debian's packages with \
         `apt-get install {DEBIAN_PACKAGES}` (or rustup's target: `rustup target add {}` and \
         gcc-mingw-w64-x86-64), or package only this platform: \
         `cargo run --release -p fmu-build -- package --platforms linux64`",
        WIN64.target
    )
}

fn runs(program: &str, args: &[&str]) -> bool {
    Command::new(program)
        .args(args)
        .output()
        .is_ok_and(|output| output.status.success())
}

/// Whether `rustc` (rustup's proxy or any other) has a prebuilt std for the win64 target.
fn has_target_std(rustc: &str) -> bool {
    let Ok(output) = Command::new(rustc)
        .args(["--print", "target-libdir", "--target", WIN64.target])
        .output()
    else {
        return false;
    };
    let libdir = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    output.status.success()
        && std::fs::read_dir(libdir).is_ok_and(|entries| {
            entries.flatten().any(|entry| {
                let name = entry.file_name();
                let name = name.to_string_lossy();
                name.starts_with("libstd-") && name.ends_with(".rlib")
            })
        })
}

/// The standard library's source beside a rustc (`<sysroot>/lib/rustlib/src/rust/library`).
fn has_std_source(rustc: &Path) -> bool {
    let Ok(output) = Command::new(rustc).args(["--print", "sysroot"]).output() else {
        return false;
    };
    let sysroot = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    output.status.success()
        && sysroot
            .join("lib/rustlib/src/rust/library/std/Cargo.toml")
            .is_file()
}

/// The toolchain to use, or why there is none.
pub fn find_toolchain() -> Result<Toolchain, String> {
    if !runs(MINGW_GCC, &["--version"]) {
        return Err(missing_toolchain(&format!(
            "the MinGW-w64 linker {MINGW_GCC} is not installed"
        )));
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".to_owned());
    if has_target_std(&rustc) {
        return Ok(Toolchain::Rustup { cargo });
    }
    let (debian_cargo, debian_rustc) = (PathBuf::from(DEBIAN_CARGO), PathBuf::from(DEBIAN_RUSTC));
    if debian_cargo.is_file() && has_std_source(&debian_rustc) {
        return Ok(Toolchain::DebianBuildStd {
            cargo: debian_cargo,
            rustc: debian_rustc,
        });
    }
    Err(missing_toolchain(&format!(
        "no Rust standard library for {} (rustup's target is not installed, and there is no \
         {DEBIAN_RUSTC} with the standard library's source)",
        WIN64.target
    )))
}

/// The cargo command that builds the release DLL with `toolchain`, and where it writes it.
pub fn build_command(toolchain: &Toolchain, root: &Path) -> (Command, PathBuf) {
    let (mut command, target_dir) = match toolchain {
        Toolchain::Rustup { cargo } => (Command::new(cargo), root.join("target")),
        Toolchain::DebianBuildStd { cargo, rustc } => {
            let mut command = Command::new(cargo);
            // Debian's rustc, not rustup's proxy that comes first on PATH; the unstable
            // -Zbuild-std accepted for this command only.
            command
                .env("RUSTC", rustc)
                .env("RUSTC_BOOTSTRAP", "1")
                .env_remove("RUSTUP_TOOLCHAIN")
                .env_remove("RUSTDOC");
            (command, root.join(".cache").join("win64").join("target"))
        }
    };
    command
        .current_dir(root)
        .args(["build", "--lib", "-p", "railvti", "--release", "--target"])
        .arg(WIN64.target)
        .arg("--target-dir")
        .arg(&target_dir);
    if matches!(toolchain, Toolchain::DebianBuildStd { .. }) {
        command.arg("-Zbuild-std=std,panic_unwind");
    }
    let library = target_dir
        .join(WIN64.target)
        .join("release")
        .join(WIN64.library);
    (command, library)
}

/// Builds the release DLL and returns its path.
pub fn build_win64(root: &Path) -> Result<PathBuf, String> {
    let toolchain = find_toolchain()?;
    let (mut command, library) = build_command(&toolchain, root);
    eprintln!(
        "building the win64 binary ({}){}",
        WIN64.target,
        match toolchain {
            Toolchain::Rustup { .. } => "",
            Toolchain::DebianBuildStd { .. } =>
                " with Debian's toolchain and -Zbuild-std (std cached in .cache/win64)",
        }
    );
    let status = command
        .status()
        .map_err(|e| format!("win64: cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("win64: cargo build of railvti failed ({status})"));
    }
    if library.is_file() {
        Ok(library)
    } else {
        Err(format!("win64: {} was not built", library.display()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_debian_build_uses_build_std_in_the_ignored_cache() {
        let toolchain = Toolchain::DebianBuildStd {
            cargo: PathBuf::from(DEBIAN_CARGO),
            rustc: PathBuf::from(DEBIAN_RUSTC),
        };
        let (command, library) = build_command(&toolchain, Path::new("/repo"));
        let args: Vec<String> = command
            .get_args()
            .map(|a| a.to_string_lossy().into_owned())
            .collect();
        assert!(args.contains(&"-Zbuild-std=std,panic_unwind".to_owned()));
        assert!(args.contains(&"x86_64-pc-windows-gnu".to_owned()));
        assert_eq!(
            library,
            PathBuf::from("/repo/.cache/win64/target/x86_64-pc-windows-gnu/release/railvti.dll")
        );
        let bootstrap = command
            .get_envs()
            .find(|(key, _)| *key == "RUSTC_BOOTSTRAP")
            .and_then(|(_, value)| value.map(|v| v.to_string_lossy().into_owned()));
        assert_eq!(bootstrap.as_deref(), Some("1"));
    }

    #[test]
    fn the_rustup_build_is_a_plain_cross_build() {
        let toolchain = Toolchain::Rustup {
            cargo: "cargo".to_owned(),
        };
        let (command, library) = build_command(&toolchain, Path::new("/repo"));
        assert!(!command
            .get_args()
            .any(|a| a.to_string_lossy().starts_with("-Z")));
        assert!(!command.get_envs().any(|(key, _)| key == "RUSTC_BOOTSTRAP"));
        assert_eq!(
            library,
            PathBuf::from("/repo/target/x86_64-pc-windows-gnu/release/railvti.dll")
        );
    }

    #[test]
    fn a_missing_toolchain_names_the_debian_packages_and_the_way_around() {
        let message = missing_toolchain("no linker");
        for needed in [
            "rustc-web",
            "cargo-web",
            "rust-web-src",
            "gcc-mingw-w64-x86-64",
            "--platforms linux64",
        ] {
            assert!(message.contains(needed), "{message}");
        }
    }
}
