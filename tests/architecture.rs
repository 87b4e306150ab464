//! The layering the code promises, checked on the sources: the FMI layer (`src/fmi/`) is
//! generic (it never names the FMUs it serves nor the physics) and its modules form no
//! circles; the physics (`src/model/`) knows nothing of FMI.

use std::path::{Path, PathBuf};

fn sources(directory: &str) -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(directory);
    let mut files: Vec<(PathBuf, String)> = std::fs::read_dir(&root)
        .unwrap()
        .filter_map(Result::ok)
        .map(|entry| entry.path())
        .filter(|path| path.extension().is_some_and(|e| e == "rs"))
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            (path, text)
        })
        .collect();
    files.sort();
    assert!(files.len() > 3, "no sources found in {}", root.display());
    files
}

/// Code lines only: `//` comments are dropped, so documentation may speak of anything.
fn code(text: &str) -> String {
    text.lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn no_module_of_the_fmi_layer_names_the_fmus_or_the_model() {
    for (path, text) in sources("src/fmi") {
        let code = code(&text);
        for forbidden in ["crate::fmus", "fmus::", "crate::model", "railvti::"] {
            assert!(
                !code.contains(forbidden),
                "{} names {forbidden}: the FMUs come in through `export_fmus!`",
                path.display()
            );
        }
    }
}

#[test]
fn the_model_knows_nothing_of_fmi() {
    for (path, text) in sources("src/model") {
        let code = code(&text);
        for forbidden in ["crate::fmi", "crate::fmus", "fmi2"] {
            assert!(
                !code.contains(forbidden),
                "{} names {forbidden}",
                path.display()
            );
        }
    }
}

/// `a` uses `b` when its code names `super::b` (or `crate::fmi::b`).
fn uses(text: &str, module: &str) -> bool {
    let code = code(text);
    code.contains(&format!("super::{module}::"))
        || code.contains(&format!("super::{module}}}"))
        || code.contains(&format!("super::{{{module}"))
        || code.contains(&format!("crate::fmi::{module}::"))
}

#[test]
fn the_modules_of_the_fmi_layer_form_no_circle() {
    let files = sources("src/fmi");
    let names: Vec<String> = files
        .iter()
        .map(|(path, _)| path.file_stem().unwrap().to_string_lossy().into_owned())
        .filter(|name| name != "mod")
        .collect();
    let text_of = |name: &str| {
        files
            .iter()
            .find(|(path, _)| path.file_stem().is_some_and(|s| s == name))
            .map(|(_, text)| text.as_str())
            .unwrap_or("")
    };
    // Depth-first search for a cycle in the `uses` graph.
    fn visit<'a>(
        name: &'a str,
        names: &'a [String],
        text_of: &dyn Fn(&str) -> &'a str,
        path: &mut Vec<&'a str>,
        done: &mut Vec<&'a str>,
    ) {
        if done.contains(&name) {
            return;
        }
        assert!(
            !path.contains(&name),
            "the modules of src/fmi use each other in a circle: {} -> {name}",
            path.join(" -> ")
        );
        path.push(name);
        for other in names {
            if other != name && uses(text_of(name), other) {
                visit(other, names, text_of, path, done);
            }
        }
        path.pop();
        done.push(name);
    }
    let mut done = Vec::new();
    for name in &names {
        visit(name, &names, &text_of, &mut Vec::new(), &mut done);
    }
    // The two circles this layer once had stay broken.
    assert!(!uses(text_of("variables"), "description"));
    assert!(!uses(text_of("state"), "instance"));
}

#[test]
fn the_cycle_finder_sees_a_use() {
    assert!(uses("use super::state::Snapshot;", "state"));
    assert!(uses("use super::{state, x};", "state"));
    assert!(!uses("// super::state::Snapshot", "state"));
}

/// Every file of `directory` (recursively).
fn all_sources(directory: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for entry in std::fs::read_dir(directory).unwrap().filter_map(Result::ok) {
        let path = entry.path();
        if path.is_dir() {
            files.extend(all_sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            files.push(path);
        }
    }
    files
}

/// `#![deny(unsafe_code)]` at both crate roots (the compiler enforces it), and the places
/// that allow it again are exactly the C boundary, the one CPU dispatch of the model (`simd`)
/// and the exponential step's kernels (AVX2 intrinsics, and products unchecked within lengths
/// checked once per product).
#[test]
fn unsafe_code_is_denied_but_at_the_c_boundary_and_simd() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for crate_root in ["src/lib.rs", "fmu-build/src/lib.rs"] {
        let text = std::fs::read_to_string(root.join(crate_root)).unwrap();
        assert!(
            code(&text).contains("#![deny(unsafe_code)]"),
            "{crate_root} does not deny unsafe code"
        );
    }
    let allowed = [
        "src/lib.rs",                                // the FMI tests, which call the C functions
        "src/fmi/exports.rs",                        // the exported C functions and export_fmus!
        "src/fmi/logging.rs",                        // the call of the host's C logger
        "src/model/simd.rs",                         // the AVX2 builds of the model's kernels
        "src/model/numerics/exponential/kernels.rs", // the exponential step's kernels
        "fmu-build/src/lib.rs",                      // the importer module
    ];
    let mut found = Vec::new();
    for directory in ["src", "fmu-build/src"] {
        for path in all_sources(&root.join(directory)) {
            let text = std::fs::read_to_string(&path).unwrap();
            if code(&text)
                .replace("#![deny(unsafe_code)]", "")
                .contains("unsafe_code")
            {
                let relative = path
                    .strip_prefix(root)
                    .unwrap()
                    .to_string_lossy()
                    .into_owned();
                found.push(relative);
            }
        }
    }
    found.sort();
    let mut expected: Vec<String> = allowed.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(found, expected, "unsafe code is allowed somewhere else");
}
