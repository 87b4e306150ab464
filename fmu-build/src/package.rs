//! Generating `modelDescription.xml`, building the binary and writing the `.fmu` archives
//! (FMI 2.0 §2.3: `modelDescription.xml` at the root, the binary of the host's platform, e.g.
//! `binaries/linux64/<id>.so`, `win64/<id>.dll`, `darwin64/<id>.dylib`,
//! `documentation/index.html`, `resources/`; deflate, forward slashes).

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use railvti::fmi::{FmuAdapter, FmuDescription};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipArchive, ZipWriter};

use crate::documentation::index_html;
use crate::reference::{reference_markdown, reference_path};

/// The FMI 2.0 platform of the host this runs on (§2.3: `binaries/<platform>/<id>.<ext>`)
/// and the name cargo gives the cdylib there. Only linux64 is built and tested here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    /// `linux64`, `win64`, `darwin64` (or the 32-bit names).
    pub folder: &'static str,
    /// The binary's extension: `so`, `dll`, `dylib`.
    pub extension: &'static str,
    /// The cdylib as cargo writes it: `librailvti.so`, `railvti.dll`, `librailvti.dylib`.
    pub library: &'static str,
}

impl Platform {
    /// The archive path of the binary of `model_identifier`.
    pub fn binary(&self, model_identifier: &str) -> String {
        format!(
            "binaries/{}/{model_identifier}.{}",
            self.folder, self.extension
        )
    }
}

/// The platform this program runs on.
pub fn host_platform() -> Platform {
    let bits64 = cfg!(target_pointer_width = "64");
    if cfg!(target_os = "windows") {
        Platform {
            folder: if bits64 { "win64" } else { "win32" },
            extension: "dll",
            library: "railvti.dll",
        }
    } else if cfg!(target_os = "macos") {
        Platform {
            folder: if bits64 { "darwin64" } else { "darwin32" },
            extension: "dylib",
            library: "librailvti.dylib",
        }
    } else {
        Platform {
            folder: if bits64 { "linux64" } else { "linux32" },
            extension: "so",
            library: "librailvti.so",
        }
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
        let page = workspace_root().join(reference_path(description.model_identifier));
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

/// Writes `<out_dir>/<ModelIdentifier>.fmu` with `library` as its binary.
pub fn write_fmu(
    description: &FmuDescription,
    library: &Path,
    out_dir: &Path,
) -> Result<PathBuf, String> {
    check_description(description)?;
    let platform = host_platform();
    let binary = fs::read(library).map_err(|e| format!("{}: {e}", library.display()))?;
    fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", description.model_identifier));
    let file = fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut archive = ZipWriter::new(file);
    // Fixed timestamps: the same sources give the same archive.
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![
        (
            "modelDescription.xml".to_owned(),
            description.model_description_xml().into_bytes(),
            0o644,
        ),
        (platform.binary(description.model_identifier), binary, 0o755),
        (
            "documentation/index.html".to_owned(),
            index_html(description).into_bytes(),
            0o644,
        ),
        (
            "resources/README.txt".to_owned(),
            RESOURCES_README.as_bytes().to_vec(),
            0o644,
        ),
    ];
    entries.extend(
        LICENSES
            .iter()
            .map(|(name, text)| ((*name).to_owned(), text.as_bytes().to_vec(), 0o644)),
    );
    let zip_error = |e: zip::result::ZipError| format!("{}: {e}", path.display());
    let platform_directory = format!("binaries/{}/", platform.folder);
    for directory in [
        "binaries/",
        platform_directory.as_str(),
        "documentation/",
        "documentation/licenses/",
        "resources/",
    ] {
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

/// Reads an archive's `modelDescription.xml` and returns fmi-rs's validation problems.
pub fn validate_fmu(path: &Path) -> Result<Vec<String>, String> {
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
            let binary = host_platform().binary(&cs.modelIdentifier);
            if archive.by_name(&binary).is_err() {
                problems.push(format!("{binary} is missing"));
            }
        }
    }
    Ok(problems)
}

/// `fmu-build package`: release build, then one validated archive per adapter in `out_dir`.
pub fn package(adapters: &[&dyn FmuAdapter], out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let library = build_library(true, &[], None)?;
    let mut archives = Vec::new();
    let mut failures = Vec::new();
    for adapter in adapters {
        let path = write_fmu(adapter.description(), &library, out_dir)?;
        let problems = validate_fmu(&path)?;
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

#[cfg(test)]
mod tests {
    use super::host_platform;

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
}
