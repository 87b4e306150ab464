//! Generating `modelDescription.xml`, building the binaries and writing the `.fmu` archives
//! (FMI 2.0 §2.3: `modelDescription.xml` at the root, one binary per platform, e.g.
//! `binaries/linux64/<id>.so`, `win64/<id>.dll`, `darwin64/<id>.dylib`,
//! `documentation/index.html`, `resources/`; deflate, forward slashes). On Linux every FMU
//! carries linux64 and win64 (cross-built, see `cross`); `--platforms` chooses.

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use railvti::fmi::{FmuAdapter, FmuDescription};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipArchive, ZipWriter};

use crate::documentation::index_html;
use crate::reference::{reference_markdown, reference_path};

/// An FMI 2.0 platform (§2.3: `binaries/<platform>/<id>.<ext>`) and how cargo builds the
/// cdylib for it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// `linux64`, `win64`, `darwin64` (or the 32-bit names).
    pub folder: &'static str,
    /// The binary's extension: `so`, `dll`, `dylib`.
    pub extension: &'static str,
    /// The cdylib as cargo writes it: `librailvti.so`, `railvti.dll`, `librailvti.dylib`.
    pub library: &'static str,
    /// The Rust target that builds it when it is not the host.
    pub target: &'static str,
}

/// Linux on x86-64 (built and tested natively here).
pub const LINUX64: Platform = Platform {
    folder: "linux64",
    extension: "so",
    library: "librailvti.so",
    target: "x86_64-unknown-linux-gnu",
};

/// Windows on x86-64, the MinGW-w64 ABI (cross-built from Linux, tested under Wine).
pub const WIN64: Platform = Platform {
    folder: "win64",
    extension: "dll",
    library: "railvti.dll",
    target: "x86_64-pc-windows-gnu",
};

/// macOS on x86-64 (built natively on a Mac only).
pub const DARWIN64: Platform = Platform {
    folder: "darwin64",
    extension: "dylib",
    library: "librailvti.dylib",
    target: "x86_64-apple-darwin",
};

/// Every platform `--platforms` names.
pub const PLATFORMS: [Platform; 3] = [LINUX64, WIN64, DARWIN64];

impl Platform {
    /// The archive path of the binary of `model_identifier`.
    pub fn binary(&self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder, self.extension
        )
    }

    /// `linux64`, `win64` or `darwin64`.
    pub fn from_name(name: &str) -> Option<Platform> {
        PLATFORMS.into_iter().find(|p| p.folder == name)
    }

    /// `linux64,win64` → the platforms, in that order, each once.
    pub fn parse_list(list: &str) -> Result<Vec<Platform>, String> {
        let mut platforms: Vec<Platform> = Vec::new();
        for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            let platform = Platform::from_name(name).ok_or_else(|| {
                format!("unknown platform {name} (known: linux64, win64, darwin64)")
            })?;
            if !platforms.contains(&platform) {
                platforms.push(platform);
            }
        }
        if platforms.is_empty() {
            return Err("--platforms names no platform".to_owned());
        }
        Ok(platforms)
    }
}

/// The platform this program runs on.
pub fn host_platform() -> Platform {
    let bits64 = cfg!(target_pointer_width = "64");
    if cfg!(target_os = "windows") {
        Platform {
            folder: if bits64 { "win64" } else { "win32" },
            ..WIN64
        }
    } else if cfg!(target_os = "macos") {
        Platform {
            folder: if bits64 { "darwin64" } else { "darwin32" },
            ..DARWIN64
        }
    } else {
        Platform {
            folder: if bits64 { "linux64" } else { "linux32" },
            ..LINUX64
        }
    }
}

/// What `fmu-build package` builds by default: the host's binary and, on Linux, the win64
/// cross-build beside it (macOS and Windows hosts build their own platform only).
pub fn default_platforms() -> Vec<Platform> {
    let host = host_platform();
    if host == LINUX64 {
        vec![LINUX64, WIN64]
    } else {
        vec![host]
    }
}

/// The workspace root (the directory of railvti's Cargo.toml).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// `fmu-build xml`: writes `modelDescription/<ModelIdentifier>.xml` into `directory` and
/// `docs/reference/<ModelIdentifier>.md` under the workspace root for every adapter.
pub fn write_model_descriptions(
    adapters: &[&dyn FmuAdapter],
    directory: &Path,
) -> Result<Vec<PathBuf>, String> {
    fs::create_dir_all(directory).map_err(|e| format!("{}: {e}", directory.display()))?;
    let mut written = Vec::new();
    for adapter in adapters {
        let description = adapter.description();
        check_description(description)?;
        let path = directory.join(format!("{}.xml", description.model_identifier));
        fs::write(&path, description.model_description_xml())
            .map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
        let page = workspace_root().join(reference_path(&description.model_identifier));
        if let Some(folder) = page.parent() {
            fs::create_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
        }
        fs::write(&page, reference_markdown(description))
            .map_err(|e| format!("{}: {e}", page.display()))?;
        written.push(page);
    }
    Ok(written)
}

/// The table's own consistency checks, then fmi-rs's validation of the written XML.
pub fn check_description(description: &FmuDescription) -> Result<(), String> {
    let mut problems = description.problems();
    problems.extend(validate_xml(&description.model_description_xml()));
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{}: {} problem(s):\n  {}",
            description.model_identifier,
            problems.len(),
            problems.join("\n  ")
        ))
    }
}

/// fmi-rs `validate()` of a modelDescription text; a parse failure is one problem.
pub fn validate_xml(xml: &str) -> Vec<String> {
    match fmi_rs::model_description::fmi2::ModelDescription::from_string(xml) {
        Ok(parsed) => parsed.validate().into_iter().map(|p| p.message).collect(),
        Err(error) => vec![format!("modelDescription.xml does not parse: {error}")],
    }
}

/// Runs `cargo build --lib -p railvti` and returns the path of the cdylib.
pub fn build_library(
    release: bool,
    features: &[&str],
    target_dir: Option<&Path>,
) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let root = workspace_root();
    let mut command = Command::new(&cargo);
    command
        .current_dir(&root)
        .args(["build", "--lib", "-p", "railvti"]);
    if release {
        command.arg("--release");
    }
    if !features.is_empty() {
        command.args(["--features", &features.join(",")]);
    }
    let target_dir = target_dir.map_or_else(|| root.join("target"), Path::to_path_buf);
    command.arg("--target-dir").arg(&target_dir);
    let status = command
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of railvti failed ({status})"));
    }
    let library = target_dir
        .join(if release { "release" } else { "debug" })
        .join(host_platform().library);
    if library.is_file() {
        Ok(library)
    } else {
        Err(format!("{} was not built", library.display()))
    }
}

/// The licenses the crate is offered under (`MIT OR Apache-2.0`, the FMU's `license`
/// attribute), shipped in `documentation/licenses/` (FMI 2.0 §2.3: the folder for the
/// licenses of the FMU and its parts).
const LICENSES: [(&str, &str); 2] = [
    (
        "documentation/licenses/LICENSE-MIT.txt",
        include_str!("../../LICENSE-MIT"),
    ),
    (
        "documentation/licenses/LICENSE-APACHE.txt",
        include_str!("../../LICENSE-APACHE"),
    ),
];

const RESOURCES_README: &str =
    "This directory is the FMU's resources folder (FMI 2.0 section 2.3); the model needs no files.\n";

/// The README of a resources folder that holds the files the model is built from.
fn resources_readme(files: &[(String, Vec<u8>)]) -> String {
    let names: Vec<&str> = files.iter().map(|(name, _)| name.as_str()).collect();
    format!(
        "This directory is the FMU's resources folder (FMI 2.0 section 2.3). The binary builds \
         the model from {} when it is instantiated: the GUID in modelDescription.xml is computed \
         from it, and an instance is refused if the two do not agree. Do not edit it; package \
         the FMU again instead.\n",
        names.join(", ")
    )
}

/// Writes `<out_dir>/<ModelIdentifier>.fmu` with `library` as the host platform's binary.
pub fn write_fmu(
    description: &FmuDescription,
    library: &Path,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    write_fmu_for(
        description,
        &[(host_platform(), library.to_path_buf())],
        out_dir,
    )
}

/// Writes `<out_dir>/<ModelIdentifier>.fmu` with one binary per platform
/// (`binaries/<platform>/<ModelIdentifier>.<ext>`, FMI 2.0 §2.3).
pub fn write_fmu_for(
    description: &FmuDescription,
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<PathBuf, String> {
    write_fmu_with_resources(description, binaries, &[], out_dir)
}

/// `write_fmu_for` with `resources` (name, bytes) in `resources/`: the files the adapter's
/// model is built from (`FmuAdapter::resources`).
pub fn write_fmu_with_resources(
    description: &FmuDescription,
    binaries: &[(Platform, PathBuf)],
    resources: &[(String, Vec<u8>)],
    out_dir: &Path,
) -> Result<PathBuf, String> {
    check_description(description)?;
    if binaries.is_empty() {
        return Err(format!(
            "{}: an FMU needs the binary of at least one platform",
            description.model_identifier
        ));
    }
    fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", description.model_identifier));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut archive = ZipWriter::new(file);
    // Fixed timestamps: the same sources give the same archive.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![(
        "modelDescription.xml".to_owned(),
        description.model_description_xml().into_bytes(),
        0o644,
    )];
    for (platform, library) in binaries {
        let binary = fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
        entries.push((
            platform.binary(&description.model_identifier),
            binary,
            0o755,
        ));
    }
    entries.extend([
        (
            "documentation/index.html".to_owned(),
            index_html(description).into_bytes(),
            0o644,
        ),
        (
            "resources/README.txt".to_owned(),
            if resources.is_empty() {
                RESOURCES_README.to_owned()
            } else {
                resources_readme(resources)
            }
            .into_bytes(),
            0o644,
        ),
    ]);
    for (name, bytes) in resources {
        if name.is_empty() || name.contains(['/', '\\']) || name == "README.txt" {
            return Err(format!(
                "{}: \"{name}\" is not a plain file name for resources/",
                description.model_identifier
            ));
        }
        entries.push((format!("resources/{name}"), bytes.clone(), 0o644));
    }
    entries.extend(
        LICENSES
            .iter()
            .map(|(name, text)| ((*name).to_owned(), text.as_bytes().to_vec(), 0o644)),
    );
    let zip_error = |e: zip::result::ZipError| format!("{}: {e}", path.display());
    let mut directories = vec!["binaries/".to_owned()];
    directories.extend(
        binaries
            .iter()
            .map(|(platform, _)| format!("binaries/{}/", platform.folder)),
    );
    directories
        .extend(["documentation/", "documentation/licenses/", "resources/"].map(str::to_owned));
    for directory in directories {
        archive
            .add_directory(directory, options.unix_permissions(0o755))
            .map_err(zip_error)?;
    }
    for (name, bytes, mode) in entries {
        archive
            .start_file(name, options.unix_permissions(mode))
            .map_err(zip_error)?;
        archive
            .write_all(&bytes)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    archive.finish().map_err(zip_error)?;
    Ok(path)
}

/// Reads an archive's `modelDescription.xml` and returns fmi-rs's validation problems, and
/// checks its binaries: at least one, and in every `binaries/<platform>/` folder the archive
/// has, the `<ModelIdentifier>.<ext>` of that platform.
pub fn validate_fmu(path: &Path) -> Result<Vec<String>, String> {
    validate_fmu_for(path, &[])
}

/// `validate_fmu`, and the binary of each of `platforms` is present.
pub fn validate_fmu_for(path: &Path, platforms: &[Platform]) -> Result<Vec<String>, String> {
    let file = fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut archive = ZipArchive::new(file).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut xml = String::new();
    archive
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))?
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let mut problems = validate_xml(&xml);
    if let Ok(parsed) = fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml) {
        if let Some(cs) = &parsed.coSimulation {
            let names: Vec<String> = archive
                .file_names()
                .map(|name| name.map(|name| name.into_owned()))
                .collect::<Result<_, _>>()
                .map_err(|e| format!("{}: {e}", path.display()))?;
            // The platform folders the archive declares by having them.
            let mut declared: Vec<Platform> = PLATFORMS
                .into_iter()
                .filter(|p| {
                    let folder = format!("binaries/{}/", p.folder);
                    names.iter().any(|name| name.starts_with(&folder))
                })
                .collect();
            for platform in platforms {
                if !declared.contains(platform) {
                    declared.push(*platform);
                }
            }
            if declared.is_empty() {
                problems.push("no binary for any platform (binaries/<platform>/)".to_owned());
            }
            for platform in declared {
                let binary = platform.binary(&cs.modelIdentifier);
                if !names.contains(&binary) {
                    problems.push(format!("{binary} is missing"));
                }
            }
        }
    }
    Ok(problems)
}

/// The release cdylib of `platform`: the host's own build, or a cross-build (see `cross`).
pub fn build_release_for(platform: Platform) -> Result<PathBuf, String> {
    if platform == host_platform() {
        build_library(true, &[], None)
    } else if platform == WIN64 {
        crate::cross::build_win64(&workspace_root())
    } else {
        Err(format!(
            "{} binaries are built natively on their own platform only (`fmu-build package` \
             there); here: --platforms {}",
            platform.folder,
            default_platforms()
                .iter()
                .map(|p| p.folder)
                .collect::<Vec<_>>()
                .join(",")
        ))
    }
}

/// `fmu-build package`: release builds for the default platforms (`default_platforms`),
/// then one validated archive per adapter in `out_dir`. Where the win64 cross toolchain is
/// missing, it says so (naming the Debian packages) and packages the host's binary alone, so
/// that `run` works on a machine with only a Rust toolchain; `--platforms win64` insists.
pub fn package(adapters: &[&dyn FmuAdapter], out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut platforms = default_platforms();
    if platforms.contains(&WIN64) && host_platform() != WIN64 {
        if let Err(message) = crate::cross::find_toolchain() {
            eprintln!("{message}\nwin64: packaging without the win64 binary");
            platforms.retain(|platform| *platform != WIN64);
        }
    }
    package_for(adapters, out_dir, &platforms)
}

/// `fmu-build package --platforms …`: one release build per platform, then one validated
/// archive per adapter holding every platform's binary.
pub fn package_for(
    adapters: &[&dyn FmuAdapter],
    out_dir: &Path,
    platforms: &[Platform],
) -> Result<Vec<PathBuf>, String> {
    let mut binaries = Vec::new();
    for platform in platforms {
        binaries.push((*platform, build_release_for(*platform)?));
    }
    write_archives(adapters, &binaries, out_dir)
}

/// One validated archive per adapter in `out_dir`, each holding every one of `binaries` and
/// the adapter's resources.
pub fn write_archives(
    adapters: &[&dyn FmuAdapter],
    binaries: &[(Platform, PathBuf)],
    out_dir: &Path,
) -> Result<Vec<PathBuf>, String> {
    let platforms: Vec<Platform> = binaries.iter().map(|(platform, _)| *platform).collect();
    let mut archives = Vec::new();
    let mut failures = Vec::new();
    for adapter in adapters {
        let path = write_fmu_with_resources(
            adapter.description(),
            binaries,
            &adapter.resources(),
            out_dir,
        )?;
        let problems = validate_fmu_for(&path, &platforms)?;
        if problems.is_empty() {
            archives.push(path);
        } else {
            failures.push(format!("{}:\n  {}", path.display(), problems.join("\n  ")));
        }
    }
    if failures.is_empty() {
        Ok(archives)
    } else {
        Err(failures.join("\n"))
    }
}

/// `fmu-build package --consist FILE.toml`: the consist file's monolithic FMU and its split pair
/// (`railvti::fmus::consist_fmus`), each carrying the file in `resources/`, for `platforms`
/// (None: the default ones, as `package`). Returns the three archives.
pub fn package_consist(
    file: &Path,
    out_dir: &Path,
    platforms: Option<&[Platform]>,
) -> Result<Vec<PathBuf>, String> {
    let consist = railvti::fmus::consist_file::ConsistFile::read(file)?;
    let adapters = railvti::fmus::consist_fmus::consist_adapters(&consist);
    let adapters: Vec<&dyn FmuAdapter> = adapters.iter().map(|a| a.as_ref()).collect();
    match platforms {
        Some(platforms) => package_for(&adapters, out_dir, platforms),
        None => package(&adapters, out_dir),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_host_platform_names_the_binary_as_fmi_2_0_section_2_3_does() {
        let platform = host_platform();
        let binary = platform.binary("Track");
        #[cfg(all(target_os = "linux", target_pointer_width = "64"))]
        assert_eq!(
            (binary.as_str(), platform.library),
            ("binaries/linux64/Track.so", "librailvti.so")
        );
        #[cfg(all(target_os = "windows", target_pointer_width = "64"))]
        assert_eq!(binary, "binaries/win64/Track.dll");
        #[cfg(all(target_os = "macos", target_pointer_width = "64"))]
        assert_eq!(binary, "binaries/darwin64/Track.dylib");
        assert!(binary.starts_with("binaries/") && binary.ends_with(platform.extension));
    }

    #[test]
    fn platform_lists_parse_in_order_without_repeats() {
        assert_eq!(Platform::parse_list("linux64"), Ok(vec![LINUX64]));
        assert_eq!(
            Platform::parse_list("win64, linux64,win64"),
            Ok(vec![WIN64, LINUX64])
        );
        assert!(Platform::parse_list("win32").is_err());
        assert!(Platform::parse_list(",").is_err());
        assert_eq!(WIN64.binary("Vehicle"), "binaries/win64/Vehicle.dll");
        #[cfg(all(target_os = "linux", target_pointer_width = "64"))]
        assert_eq!(default_platforms(), vec![LINUX64, WIN64]);
    }

    /// Every platform's binary goes into the archive, and validation asks for each platform
    /// the archive declares or the caller names.
    #[test]
    fn archives_carry_and_validation_checks_every_platform_binary() {
        let adapter = railvti::fmus::adapters()[0];
        let identifier = &adapter.description().model_identifier;
        let dir = workspace_root()
            .join("target")
            .join("platform-test")
            .join(format!("{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let (so, dll) = (dir.join("a.so"), dir.join("a.dll"));
        fs::write(&so, b"linux").unwrap();
        fs::write(&dll, b"windows").unwrap();
        let both = write_fmu_for(
            adapter.description(),
            &[(LINUX64, so.clone()), (WIN64, dll)],
            &dir,
        )
        .unwrap();
        let mut archive = ZipArchive::new(fs::File::open(&both).unwrap()).unwrap();
        let mut bytes = Vec::new();
        archive
            .by_name(&WIN64.binary(identifier))
            .unwrap()
            .read_to_end(&mut bytes)
            .unwrap();
        assert_eq!(bytes, b"windows");
        assert_eq!(validate_fmu_for(&both, &[LINUX64, WIN64]), Ok(vec![]));
        assert_eq!(
            validate_fmu_for(&both, &[DARWIN64]),
            Ok(vec![format!("{} is missing", DARWIN64.binary(identifier))])
        );
        // A linux64-only archive fails when win64 is asked for.
        let linux_only = write_fmu_for(adapter.description(), &[(LINUX64, so)], &dir).unwrap();
        assert_eq!(validate_fmu(&linux_only), Ok(vec![]));
        assert_eq!(
            validate_fmu_for(&linux_only, &[WIN64]),
            Ok(vec![format!("{} is missing", WIN64.binary(identifier))])
        );
        assert!(write_fmu_for(adapter.description(), &[], &dir).is_err());
        fs::remove_dir_all(&dir).unwrap();
    }
}
