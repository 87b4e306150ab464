//! Every shipped FMU says who made it, which version, when, under what terms, and cites the
//! model's source (FMI 2.0 §2.2.1), and its documentation carries the model's equations.

#[test]
fn every_fmu_has_its_identity_and_cites_the_source() {
    for adapter in railvti::fmus::adapters() {
        let description = adapter.description();
        let name = description.model_identifier.as_str();
        let xml = description.model_description_xml();
        for (attribute, value) in [
            ("author", "The railvti authors"),
            ("version", env!("CARGO_PKG_VERSION")),
            ("license", "MIT OR Apache-2.0"),
            ("generationDateAndTime", railvti::fmus::RELEASE_DATE),
        ] {
            assert!(
                xml.contains(&format!(" {attribute}=\"{value}\"")),
                "{name}: {attribute}"
            );
        }
        assert!(
            xml.contains(" copyright=\"Copyright (c) "),
            "{name}: copyright"
        );
        assert!(
            description.description.contains("Uzzal, Ahmed & Rakheja"),
            "{name}"
        );
        let documentation = description.documentation.as_deref().unwrap_or("");
        for equation in [
            "M_w ẅ_wj = M_w g + F_j − P_j",
            "pad force (eq. 7)",
            "(eq. 10)",
            "P_j = C_H max(0",
        ] {
            assert!(documentation.contains(equation), "{name}: {equation}");
        }
        // What a variable cites is in the FMU itself, not in a file the user does not have.
        for variable in &description.variables {
            assert!(
                !variable.description.contains("MODEL.md"),
                "{}",
                variable.name
            );
        }
    }
}
