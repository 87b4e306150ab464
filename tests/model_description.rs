//! The committed `modelDescription/*.xml` are generated (`cargo run -p fmu-build -- xml`):
//! this fails when one differs from what the code writes, when one has no FMU any more, or
//! when fmi-rs finds a problem in one.

use std::collections::BTreeSet;
use std::path::Path;

use fmi_rs::model_description::fmi2::ModelDescription;

#[test]
fn committed_model_descriptions_match_the_code_and_validate() {
    let directory = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let mut expected = BTreeSet::new();
    for adapter in railvti::fmus::adapters() {
        let description = adapter.description();
        let name = format!("{}.xml", description.model_identifier);
        let generated = description.model_description_xml();
        let committed = std::fs::read_to_string(directory.join(&name)).unwrap_or_default();
        assert!(
            committed == generated,
            "modelDescription/{name} is missing or stale: run `cargo run -p fmu-build -- xml`"
        );
        assert_eq!(description.problems(), Vec::<String>::new(), "{name}");
        let parsed = ModelDescription::from_string(&committed).unwrap();
        let problems: Vec<String> = parsed.validate().into_iter().map(|p| p.message).collect();
        assert_eq!(problems, Vec::<String>::new(), "{name}");
        expected.insert(name);
    }
    let committed: BTreeSet<String> = std::fs::read_dir(&directory)
        .map(|entries| {
            entries
                .filter_map(Result::ok)
                .map(|entry| entry.file_name().to_string_lossy().into_owned())
                .filter(|name| name.ends_with(".xml"))
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(
        committed, expected,
        "modelDescription/ holds XML of no registered FMU"
    );
}
