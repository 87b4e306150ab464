//! No source file over 700 lines, tests included: a file that grows past it is split by
//! theme (CONTRIBUTING.md). Generated data (Cargo.lock, measured profiles, the XML the
//! packager writes) is not source and is not counted.

use std::path::{Path, PathBuf};

/// The longest a file of code, tests or prose may be.
const MAX_LINES: usize = 700;

/// The kinds of file people write and read here.
const SOURCE_EXTENSIONS: [&str; 9] = ["rs", "py", "c", "h", "sh", "md", "toml", "html", "j2"];

/// Folders that hold no hand-written source: build output, caches, virtual environments.
const SKIPPED: [&str; 6] = [
    "target",
    ".git",
    ".cache",
    ".venv",
    "node_modules",
    "__pycache__",
];

fn sources(directory: &Path, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(directory) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        if path.is_dir() {
            if !SKIPPED.contains(&name.as_str()) && !name.starts_with('.') || name == ".ci" {
                sources(&path, found);
            }
        } else if path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| SOURCE_EXTENSIONS.contains(&e))
        {
            found.push(path);
        }
    }
}

fn long_files(root: &Path) -> Vec<(usize, PathBuf)> {
    let mut files = Vec::new();
    sources(root, &mut files);
    let mut long: Vec<(usize, PathBuf)> = files
        .into_iter()
        .filter_map(|path| {
            let lines = std::fs::read_to_string(&path).ok()?.lines().count();
            (lines > MAX_LINES).then(|| (lines, path.strip_prefix(root).unwrap_or(&path).into()))
        })
        .collect();
    long.sort();
    long
}

#[test]
fn no_source_file_is_over_700_lines() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let long = long_files(root);
    assert!(
        long.is_empty(),
        "files over {MAX_LINES} lines (split them by theme): {long:?}"
    );
}

#[test]
fn a_long_file_is_found() {
    let root = std::env::temp_dir().join(format!("railvti-file-length-{}", std::process::id()));
    let nested = root.join("src").join("deep");
    std::fs::create_dir_all(&nested).expect("temporary folder");
    std::fs::write(nested.join("long.rs"), "x\n".repeat(MAX_LINES + 1)).expect("write");
    std::fs::write(nested.join("short.rs"), "x\n".repeat(MAX_LINES)).expect("write");
    std::fs::write(nested.join("data.csv"), "x\n".repeat(2 * MAX_LINES)).expect("write");
    let found = long_files(&root);
    std::fs::remove_dir_all(&root).ok();
    assert_eq!(
        found,
        vec![(MAX_LINES + 1, PathBuf::from("src/deep/long.rs"))]
    );
}
