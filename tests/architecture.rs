//! The layering the code promises, checked on the sources: the FMI layer (`src/fmi/`) is
//! generic (it never names the FMUs it serves nor the physics), the physics (`src/model/`)
//! knows nothing of FMI, the modules of each form no circle, and the model's modules use only
//! the layers its module docs put at or below their own.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Every `.rs` file under `directory` (recursively), as its path relative to `directory`
/// (`/`-separated) and its text.
fn sources(directory: &str) -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(directory);
    let mut files: Vec<(String, String)> = all_sources(&root)
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap();
            let relative = path.strip_prefix(&root).unwrap();
            let parts: Vec<String> = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            (parts.join("/"), text)
        })
        .collect();
    files.sort();
    assert!(files.len() > 3, "no sources found in {}", root.display());
    files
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
    files.sort();
    files
}

/// Code lines only: `//` comments are dropped, so documentation may speak of anything.
fn code(text: &str) -> String {
    text.lines()
        .map(|line| line.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

// ---------------------------------------------------------------------------------------------
// The module graph

/// A token of the code, as far as paths need: identifiers, `::`, braces, commas, `*`, `<`,
/// `;` and anything else.
#[derive(Debug, Clone, PartialEq)]
enum Token {
    Ident(String),
    PathSep,
    Open,
    Close,
    Comma,
    Glob,
    Other(char),
}

/// The tokens of `code` (comments already dropped); string and character literals are
/// skipped, so a message may speak of anything too.
fn tokens(code: &str) -> Vec<Token> {
    let chars: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() {
            i += 1;
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            let word: String = chars[start..i].iter().collect();
            // A raw string `r"…"` or `r#"…"#`.
            if word == "r" && i < chars.len() && (chars[i] == '"' || chars[i] == '#') {
                let hashes = chars[i..].iter().take_while(|&&c| c == '#').count();
                i += hashes + 1;
                let closing: Vec<char> = std::iter::once('"')
                    .chain(std::iter::repeat_n('#', hashes))
                    .collect();
                while i < chars.len() && !chars[i..].starts_with(&closing) {
                    i += 1;
                }
                i += closing.len();
                continue;
            }
            out.push(Token::Ident(word));
        } else if c == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
        } else if c == '\'' {
            // A character literal ('x', '\n', '\u{..}'), or a lifetime ('a).
            if chars.get(i + 1) == Some(&'\\') {
                i += 2;
                while i < chars.len() && chars[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if chars.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                out.push(Token::Other('\''));
                i += 1;
            }
        } else if c == ':' && chars.get(i + 1) == Some(&':') {
            out.push(Token::PathSep);
            i += 2;
        } else {
            out.push(match c {
                '{' => Token::Open,
                '}' => Token::Close,
                ',' => Token::Comma,
                '*' => Token::Glob,
                other => Token::Other(other),
            });
            i += 1;
        }
    }
    out
}

/// A path the code names, with the inline modules (`mod tests { … }`) it is written in.
#[derive(Debug, Clone, PartialEq)]
struct Named {
    inline: Vec<String>,
    segments: Vec<String>,
}

/// Every path of `code` that starts with an identifier and goes on with `::` (or is the start
/// of a `use`), with `{…}` groups expanded: `use super::{a, b::{c, D}}` names `super::a`,
/// `super::b::c` and `super::b::D`.
fn named_paths(code: &str) -> Vec<Named> {
    let tokens = tokens(code);
    let mut named = Vec::new();
    // The braces open at each point: `Some(name)` for the body of an inline `mod name`.
    let mut braces: Vec<Option<String>> = Vec::new();
    let mut i = 0;
    while i < tokens.len() {
        match &tokens[i] {
            Token::Open => {
                let before = |back: usize| i.checked_sub(back).and_then(|j| tokens.get(j));
                let inline = match (before(2), before(1)) {
                    (Some(Token::Ident(keyword)), Some(Token::Ident(name))) if keyword == "mod" => {
                        Some(name.clone())
                    }
                    _ => None,
                };
                braces.push(inline);
                i += 1;
            }
            Token::Close => {
                braces.pop();
                i += 1;
            }
            Token::Ident(_) if i == 0 || tokens[i - 1] != Token::PathSep => {
                let after_use = i > 0 && tokens[i - 1] == Token::Ident("use".into());
                let (paths, next) = path_tree(&tokens, i);
                let inline: Vec<String> = braces.iter().flatten().cloned().collect();
                for segments in paths {
                    if segments.len() > 1 || after_use {
                        named.push(Named {
                            inline: inline.clone(),
                            segments,
                        });
                    }
                }
                i = next.max(i + 1);
            }
            _ => i += 1,
        }
    }
    named
}

/// The paths of the path (or `use` tree) starting at `tokens[start]`, and the index after it.
fn path_tree(tokens: &[Token], start: usize) -> (Vec<Vec<String>>, usize) {
    let mut segments = Vec::new();
    let mut i = start;
    loop {
        match tokens.get(i) {
            Some(Token::Ident(word)) => {
                segments.push(word.clone());
                i += 1;
            }
            _ => return (vec![segments], i),
        }
        if tokens.get(i) != Some(&Token::PathSep) {
            // `a::b as c`: the alias names nothing new.
            if tokens.get(i) == Some(&Token::Ident("as".into())) {
                i += 2;
            }
            return (vec![segments], i);
        }
        i += 1;
        match tokens.get(i) {
            Some(Token::Open) => {
                let mut paths = Vec::new();
                i += 1;
                while let Some(token) = tokens.get(i) {
                    match token {
                        Token::Close => {
                            i += 1;
                            break;
                        }
                        Token::Comma => i += 1,
                        Token::Ident(word) if word == "self" => {
                            paths.push(segments.clone());
                            i += 1;
                        }
                        Token::Ident(_) => {
                            let (inner, next) = path_tree(tokens, i);
                            for tail in inner {
                                paths.push([segments.clone(), tail].concat());
                            }
                            i = next;
                        }
                        // `*` names the prefix itself; anything else ends the group.
                        Token::Glob => {
                            paths.push(segments.clone());
                            i += 1;
                        }
                        _ => i += 1,
                    }
                }
                return (paths, i);
            }
            // `a::*`, `a::<T>`: the path so far.
            Some(Token::Ident(_)) => {}
            _ => return (vec![segments], i + 1),
        }
    }
}

/// The module a file of the tree under `root` defines: `mod.rs` is its directory's module,
/// `a/b.rs` is `a::b`.
fn module_of(file: &str) -> Vec<String> {
    let mut parts: Vec<String> = file.split('/').map(str::to_owned).collect();
    let last = parts.pop().unwrap_or_default();
    let stem = last.trim_end_matches(".rs");
    if stem != "mod" {
        parts.push(stem.to_owned());
    }
    parts
}

/// Which module files of a tree use which: `file → (used file → the first path naming it)`.
/// A path names the deepest module it passes through, resolved from `crate::{root}::`,
/// `super::` (as often as written, inline modules counted), `self::` or a child module; a
/// module naming itself, or something outside the tree, is no use.
type Graph = BTreeMap<String, BTreeMap<String, String>>;

fn module_graph(root: &str, files: &[(String, String)]) -> Graph {
    let modules: BTreeMap<Vec<String>, String> = files
        .iter()
        .map(|(file, _)| (module_of(file), file.clone()))
        .collect();
    let mut graph = Graph::new();
    for (file, text) in files {
        let own = module_of(file);
        let uses = graph.entry(file.clone()).or_default();
        for named in named_paths(&code(text)) {
            let Some(target) = resolve(root, &own, &named, &modules) else {
                continue;
            };
            if target != own {
                uses.entry(modules[&target].clone())
                    .or_insert_with(|| named.segments.join("::"));
            }
        }
    }
    graph
}

/// The module of `modules` that `named`, written in module `own`, passes through last.
fn resolve(
    root: &str,
    own: &[String],
    named: &Named,
    modules: &BTreeMap<Vec<String>, String>,
) -> Option<Vec<String>> {
    let segments = &named.segments;
    let here: Vec<String> = own.iter().chain(&named.inline).cloned().collect();
    let absolute: Vec<String> = match segments[0].as_str() {
        "crate" => {
            if segments.get(1).map(String::as_str) != Some(root) {
                return None;
            }
            segments[2..].to_vec()
        }
        "super" => {
            let ups = segments.iter().take_while(|s| *s == "super").count();
            let base = here.len().checked_sub(ups)?;
            [&here[..base], &segments[ups..]].concat()
        }
        "self" => [&here[..], &segments[1..]].concat(),
        first if named.inline.is_empty() => {
            let child: Vec<String> = own.iter().cloned().chain([first.to_owned()]).collect();
            if !modules.contains_key(&child) {
                return None;
            }
            [own, &segments[..]].concat()
        }
        _ => return None,
    };
    (0..=absolute.len())
        .rev()
        .map(|len| absolute[..len].to_vec())
        .find(|prefix| modules.contains_key(prefix))
}

/// A circle of `graph` if it has one: the files around it, the first again at the end.
fn find_circle(graph: &Graph) -> Option<Vec<String>> {
    fn visit(
        file: &str,
        graph: &Graph,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(at) = path.iter().position(|f| f == file) {
            let mut circle = path[at..].to_vec();
            circle.push(file.to_owned());
            return Some(circle);
        }
        if done.contains(file) {
            return None;
        }
        path.push(file.to_owned());
        for used in graph.get(file).into_iter().flat_map(BTreeMap::keys) {
            if let Some(circle) = visit(used, graph, path, done) {
                return Some(circle);
            }
        }
        path.pop();
        done.insert(file.to_owned());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|file| visit(file, graph, &mut Vec::new(), &mut done))
}

/// `a -> b (names super::b::X) -> …`, for a failure message.
fn describe(circle: &[String], graph: &Graph) -> String {
    let mut text = circle[0].clone();
    for pair in circle.windows(2) {
        let how = &graph[&pair[0]][&pair[1]];
        text.push_str(&format!(" -> {} (names {how})", pair[1]));
    }
    text
}

fn assert_no_circle(directory: &str, root: &str) -> Graph {
    let graph = module_graph(root, &sources(directory));
    if let Some(circle) = find_circle(&graph) {
        panic!(
            "the modules of {directory} use each other in a circle: {}",
            describe(&circle, &graph)
        );
    }
    graph
}

#[test]
fn the_modules_of_the_fmi_layer_form_no_circle() {
    let graph = assert_no_circle("src/fmi", "fmi");
    // The two circles this layer once had stay broken.
    let uses = |a: &str, b: &str| graph.get(a).is_some_and(|used| used.contains_key(b));
    assert!(
        uses("exports.rs", "instance.rs"),
        "the graph sees the layer's uses"
    );
    assert!(!uses("variables.rs", "description.rs"));
    assert!(!uses("state.rs", "instance.rs"));
}

#[test]
fn the_modules_of_the_model_form_no_circle() {
    let graph = assert_no_circle("src/model", "model");
    // Folders are read: the exponential scheme's step uses its kernels.
    let uses = |a: &str, b: &str| graph.get(a).is_some_and(|used| used.contains_key(b));
    assert!(uses(
        "numerics/exponential/stages.rs",
        "numerics/exponential/kernels.rs"
    ));
}

/// The layers of `src/model/mod.rs`'s docs: the lines `//! N. `a`, `b`: …` give layer N to
/// the modules named before the colon.
fn documented_layers(text: &str) -> BTreeMap<String, usize> {
    let mut layers = BTreeMap::new();
    for line in text.lines() {
        let Some(rest) = line.strip_prefix("//! ") else {
            continue;
        };
        let Some((number, names)) = rest.split_once(". ") else {
            continue;
        };
        let Ok(layer) = number.parse::<usize>() else {
            continue;
        };
        let names = names.split(':').next().unwrap_or("");
        for name in names.split('`').skip(1).step_by(2) {
            let previous = layers.insert(name.to_owned(), layer);
            assert!(previous.is_none(), "{name} is in two layers");
        }
    }
    layers
}

/// The layers `src/model/mod.rs` describes are those of the code: every module of the model
/// is in one layer, and uses only modules of its own layer or below (a module of the same
/// layer without a circle, which `the_modules_of_the_model_form_no_circle` checks). No module
/// names the model's own re-exports (`crate::model::Monolithic`): they are for the code
/// outside it.
#[test]
fn the_model_is_layered_as_its_module_docs_say() {
    let files = sources("src/model");
    let docs = &files.iter().find(|(file, _)| file == "mod.rs").unwrap().1;
    let layers = documented_layers(docs);
    let top = |file: &str| module_of(file).first().cloned();
    let modules: BTreeSet<String> = files.iter().filter_map(|(f, _)| top(f)).collect();
    let listed: BTreeSet<String> = layers.keys().cloned().collect();
    assert_eq!(
        listed, modules,
        "src/model/mod.rs lists the model's modules"
    );
    let graph = module_graph("model", &files);
    for (file, uses) in &graph {
        let Some(module) = top(file) else { continue };
        for (used, how) in uses {
            let Some(other) = top(used) else {
                panic!("{file} names {how}: name the module that defines it");
            };
            assert!(
                layers[&other] <= layers[&module],
                "{file} (layer {}) names {how}, of layer {}",
                layers[&module],
                layers[&other]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The graph machinery on sources made up for it

fn made_up(files: &[(&str, &str)]) -> Vec<(String, String)> {
    files
        .iter()
        .map(|(file, text)| (file.to_string(), text.to_string()))
        .collect()
}

#[test]
fn the_path_reader_expands_groups_and_knows_inline_modules() {
    let paths = |text: &str| -> Vec<String> {
        named_paths(&code(text))
            .into_iter()
            .map(|n| [n.inline, n.segments].concat().join("::"))
            .collect()
    };
    assert_eq!(
        paths("use super::{a, b::{c, D as E}, self};"),
        ["super::a", "super::b::c", "super::b::D", "super"]
    );
    assert_eq!(
        paths("let x = crate::model::track::dot(&a, &b); Vec::<f64>::new();"),
        ["crate::model::track::dot"]
    );
    assert_eq!(
        paths("mod tests { use super::*; fn f() { super::super::x::y(); } }"),
        ["tests::super", "tests::super::super::x::y"]
    );
    // Literals and comments name nothing.
    assert!(paths("let s = \"super::a::b\"; let c = ':'; // super::c::d").is_empty());
}

#[test]
fn the_cycle_finder_sees_a_circle_through_folders_and_relative_paths() {
    let files = made_up(&[
        ("mod.rs", "pub mod a;\npub mod b;\npub use a::X;"),
        ("a/mod.rs", "mod inner;\npub use inner::X;"),
        (
            "a/inner.rs",
            "pub struct X;\nfn f() -> crate::model::b::Y { todo!() }",
        ),
        ("b.rs", "use super::a::{inner::X, Z};\npub struct Y;"),
    ]);
    let graph = module_graph("model", &files);
    let circle = find_circle(&graph).expect("a circle");
    assert_eq!(circle, ["a/inner.rs", "b.rs", "a/inner.rs"]);
    assert_eq!(
        describe(&circle, &graph),
        "a/inner.rs -> b.rs (names crate::model::b::Y) -> a/inner.rs (names super::a::inner::X)"
    );
    // The facade re-exports its children and `b` names the folder's facade too.
    assert!(graph["mod.rs"].contains_key("a/mod.rs"));
    assert!(graph["b.rs"].contains_key("a/mod.rs"));

    // Broken where `inner` no longer names `b`; a child naming its parent's item through
    // `super::super::` is seen as well.
    let files = made_up(&[
        ("mod.rs", "pub mod a;\npub mod b;"),
        ("a/mod.rs", "mod inner;\npub use inner::X;"),
        ("a/inner.rs", "pub struct X;"),
        ("b.rs", "use super::a::inner::X;"),
    ]);
    assert_eq!(find_circle(&module_graph("model", &files)), None);
    let files = made_up(&[
        ("mod.rs", "pub mod a;\npub struct Root;"),
        ("a/mod.rs", "mod inner;\npub use inner::X;"),
        (
            "a/inner.rs",
            "pub struct X;\nmod tests { use super::super::super::Root; }",
        ),
    ]);
    let graph = module_graph("model", &files);
    assert!(graph["a/inner.rs"].contains_key("mod.rs"));
    assert_eq!(find_circle(&graph), None);
    let files = made_up(&[
        ("mod.rs", "pub mod a;\npub struct Root;"),
        ("a/mod.rs", "use super::Root;"),
    ]);
    let graph = module_graph("model", &files);
    assert_eq!(
        find_circle(&graph),
        None,
        "a parent declaring a child is no use"
    );
    assert!(graph["a/mod.rs"].contains_key("mod.rs"));
}

#[test]
fn the_layers_are_read_from_the_module_docs() {
    let layers = documented_layers(
        "//! Layers:\n//!\n//! 0. `a`, `b`: the base, as `c` says.\n//! 1. `c`: on top.\n",
    );
    assert_eq!(
        layers.into_iter().collect::<Vec<_>>(),
        [("a".into(), 0), ("b".into(), 0), ("c".into(), 1)]
    );
}

// ---------------------------------------------------------------------------------------------
// What each layer may name, and where unsafe code lives

#[test]
fn no_module_of_the_fmi_layer_names_the_fmus_or_the_model() {
    for (path, text) in sources("src/fmi") {
        let code = code(&text);
        for forbidden in ["crate::fmus", "fmus::", "crate::model", "railvti::"] {
            assert!(
                !code.contains(forbidden),
                "src/fmi/{path} names {forbidden}: the FMUs come in through `export_fmus!`"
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
                "src/model/{path} names {forbidden}"
            );
        }
    }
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
        "src/model/numerics/exponential/kernels.rs", // AVX2 sums, unchecked products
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
                let relative = path.strip_prefix(root).unwrap();
                let parts: Vec<String> = relative
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                found.push(parts.join("/"));
            }
        }
    }
    found.sort();
    let mut expected: Vec<String> = allowed.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(found, expected, "unsafe code is allowed somewhere else");
}
