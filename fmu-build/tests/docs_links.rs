//! Every relative link in the repository's Markdown (README.md, CONTRIBUTING.md,
//! tests/README.md and every page under docs/) leads to a file or folder of the repository, and
//! every `#anchor` to a heading of the page it names (GitHub's anchors). A broken link fails
//! the test, named with the page it is on.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Component, Path, PathBuf};

use fmu_build::package::workspace_root;
use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

/// The pages whose links are checked: these three and `docs/**/*.md`, relative to `root`.
fn pages(root: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = ["README.md", "CONTRIBUTING.md", "tests/README.md"]
        .iter()
        .map(PathBuf::from)
        .filter(|page| root.join(page).is_file())
        .collect();
    let mut folders = vec![PathBuf::from("docs")];
    while let Some(folder) = folders.pop() {
        let Ok(entries) = fs::read_dir(root.join(&folder)) else {
            continue;
        };
        for entry in entries.filter_map(Result::ok) {
            let path = folder.join(entry.file_name());
            if entry.file_type().is_ok_and(|t| t.is_dir()) {
                folders.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                found.push(path);
            }
        }
    }
    found.sort();
    found
}

fn parser(text: &str) -> Parser<'_> {
    Parser::new_ext(text, Options::ENABLE_TABLES)
}

/// The link and image destinations of a page.
fn destinations(text: &str) -> Vec<String> {
    parser(text)
        .filter_map(|event| match event {
            Event::Start(Tag::Link { dest_url, .. })
            | Event::Start(Tag::Image { dest_url, .. }) => Some(dest_url.into_string()),
            _ => None,
        })
        .collect()
}

/// GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens; a repeated
/// anchor gets `-1`, `-2`, ….
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen = BTreeMap::<String, usize>::new();
    let mut found = BTreeSet::new();
    let mut heading: Option<String> = None;
    for event in parser(text) {
        match event {
            Event::Start(Tag::Heading { .. }) => heading = Some(String::new()),
            Event::Text(part) | Event::Code(part) => {
                if let Some(title) = heading.as_mut() {
                    title.push_str(&part);
                }
            }
            Event::End(TagEnd::Heading(_)) => {
                let title = heading.take().unwrap_or_default();
                let slug: String = title
                    .to_lowercase()
                    .chars()
                    .filter(|c| c.is_alphanumeric() || matches!(c, '-' | '_' | ' '))
                    .map(|c| if c == ' ' { '-' } else { c })
                    .collect();
                let count = seen.entry(slug.clone()).or_insert(0);
                found.insert(if *count == 0 {
                    slug
                } else {
                    format!("{slug}-{count}")
                });
                *count += 1;
            }
            _ => {}
        }
    }
    found
}

/// `path` with `.` and `..` resolved without touching the file system; `None` when it climbs
/// above its start.
fn normalized(path: &Path) -> Option<PathBuf> {
    let mut parts = Vec::new();
    for component in path.components() {
        match component {
            Component::CurDir => {}
            Component::ParentDir => {
                parts.pop()?;
            }
            Component::Normal(part) => parts.push(part),
            Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(parts.iter().collect())
}

/// Every broken relative link of `pages` (relative to `root`), as `page: link (why)`.
fn broken_links(root: &Path, pages: &[PathBuf]) -> Vec<String> {
    let mut broken = Vec::new();
    for page in pages {
        let Ok(text) = fs::read_to_string(root.join(page)) else {
            broken.push(format!("{}: cannot be read", page.display()));
            continue;
        };
        for link in destinations(&text) {
            if link.contains("://") || link.starts_with("mailto:") {
                continue;
            }
            let mut why = None;
            let (file, anchor) = link.split_once('#').unwrap_or((link.as_str(), ""));
            let target = if file.is_empty() {
                Some(page.clone())
            } else {
                normalized(&page.parent().unwrap_or(Path::new("")).join(file))
            };
            match &target {
                None => why = Some("leads outside the repository".to_owned()),
                Some(target) if !root.join(target).exists() => {
                    why = Some(format!("no such file: {}", target.display()));
                }
                Some(target) if !anchor.is_empty() => {
                    let is_markdown = target.extension().is_some_and(|e| e == "md");
                    let headings = fs::read_to_string(root.join(target))
                        .map(|t| anchors(&t))
                        .unwrap_or_default();
                    if is_markdown && !headings.contains(anchor) {
                        why = Some(format!("no heading #{anchor} in {}", target.display()));
                    }
                }
                Some(_) => {}
            }
            if let Some(why) = why {
                broken.push(format!("{}: {link} ({why})", page.display()));
            }
        }
    }
    broken
}

#[test]
fn every_relative_link_of_the_documentation_leads_somewhere() {
    let root = workspace_root();
    let pages = pages(&root);
    for expected in [
        "README.md",
        "CONTRIBUTING.md",
        "tests/README.md",
        "docs/model.md",
    ] {
        assert!(
            pages.iter().any(|p| p == Path::new(expected)),
            "{expected} is not among the checked pages {pages:?}"
        );
    }
    let broken = broken_links(&root, &pages);
    assert!(
        broken.is_empty(),
        "{} broken link(s):\n  {}",
        broken.len(),
        broken.join("\n  ")
    );
}

#[test]
fn a_planted_broken_link_is_named_with_its_page() {
    let root = std::env::temp_dir().join(format!("railvti-docs-links-{}", std::process::id()));
    let _ = fs::remove_dir_all(&root);
    fs::create_dir_all(root.join("docs/guide")).unwrap();
    fs::write(
        root.join("README.md"),
        "# Top\n\n## Quick start\n\n[guide](docs/guide/a.md) [here](#quick-start) \
         [up](../elsewhere.md) [web](https://example.org/x.md)\n",
    )
    .unwrap();
    fs::write(
        root.join("docs/guide/a.md"),
        "# A `code` title\n\n## Twice\n\n## Twice\n\n[ok](#a-code-title) [ok](#twice-1) \
         [back](../../README.md#quick-start) ![fig](fig.png) [gone](missing.md) \
         [no anchor](../../README.md#slow-start) [folder](../guide/)\n",
    )
    .unwrap();
    let broken = broken_links(&root, &pages(&root));
    let _ = fs::remove_dir_all(&root);
    assert_eq!(
        broken,
        [
            "README.md: ../elsewhere.md (leads outside the repository)",
            "docs/guide/a.md: fig.png (no such file: docs/guide/fig.png)",
            "docs/guide/a.md: missing.md (no such file: docs/guide/missing.md)",
            "docs/guide/a.md: ../../README.md#slow-start (no heading #slow-start in README.md)",
        ]
    );
}

#[test]
fn anchors_follow_github() {
    let found = anchors(
        "# Running far: the travelling window\n## `solver.method` — RK4 or exponential\n\
         ## Check values\n## Check values\n",
    );
    let expected: BTreeSet<String> = [
        "running-far-the-travelling-window",
        "solvermethod--rk4-or-exponential",
        "check-values",
        "check-values-1",
    ]
    .map(String::from)
    .into();
    assert_eq!(found, expected);
}
