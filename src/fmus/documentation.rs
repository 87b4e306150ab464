//! The prose of each FMU's `documentation/index.html`, as Markdown: a sentence on what the FMU
//! is, then the sections of `docs/model.md` that describe what it computes. The packager
//! (fmu-build) renders it to HTML; the variable table is generated from the variables.

/// `docs/model.md`: the model's equations as this project documents them.
pub const MODEL: &str = include_str!("../../docs/model.md");

/// The sections of `docs/model.md` every FMU carries, in this order.
const COMMON: [&str; 12] = [
    "Conventions",
    "Vehicle",
    "Track",
    "Contact and wheel flats",
    "Wheel rotation and longitudinal load transfer",
    "Initial state",
    "The line and the travelling window",
    "Time integration",
    "Nominal parameters",
    "Scenarios",
    "Check values",
    "Choices where the source is silent",
];

/// The section of `docs/model.md` that only the split pairs carry.
const SPLIT: &str = "The split into Vehicle.fmu and Track.fmu";

/// The section of `docs/model.md` that the FMUs of wagons and consists carry.
const WAGONS: &str = "Wagons and consists";

/// The FMUs of the quarter car: the others carry `WAGONS`.
const QUARTER_CAR_FMUS: [&str; 3] = ["VehicleTrack", "Vehicle", "Track"];

/// The monolithic FMUs: the others, halves of a split pair, carry `SPLIT`.
const MONOLITHIC_FMUS: [&str; 2] = ["VehicleTrack", "WagonTrack"];

/// The headings of the sections of `docs/model.md` in the documentation of `model_identifier`.
pub fn sections_of(model_identifier: &str) -> Vec<&'static str> {
    let mut headings = COMMON.to_vec();
    // After the travelling window, before the integration.
    let mut at = 7;
    if !QUARTER_CAR_FMUS.contains(&model_identifier) {
        headings.insert(at, WAGONS);
        at += 1;
    }
    if !MONOLITHIC_FMUS.contains(&model_identifier) {
        headings.insert(at, SPLIT);
    }
    headings
}

/// The `## ` section of `markdown` headed `heading`, its heading line included; empty when
/// there is none (the identity test names every heading an FMU lists).
pub fn section<'a>(markdown: &'a str, heading: &str) -> &'a str {
    let title = format!("## {heading}\n");
    let Some(start) = markdown
        .match_indices(&title)
        .map(|(at, _)| at)
        .find(|&at| at == 0 || markdown[..at].ends_with('\n'))
    else {
        return "";
    };
    let body = start + title.len();
    let end = markdown[body..]
        .find("\n## ")
        .map_or(markdown.len(), |at| body + at + 1);
    &markdown[start..end]
}

/// `intro`, then the sections of `docs/model.md` that `model_identifier` carries (the FMUs of a
/// consist file carry those of WagonTrack, Wagon and Track4).
pub(super) fn documentation(model_identifier: &str, intro: &str) -> String {
    let mut text = format!("{intro}\n\n");
    for heading in sections_of(model_identifier) {
        text.push_str(section(MODEL, heading).trim_end());
        text.push_str("\n\n");
    }
    text
}

pub fn vehicle_track() -> String {
    documentation(
        "VehicleTrack",
        "The whole coupled system in one FMU: the reference and the fast path. Drive it with the \
         `speed` input (m/s) and, for braking or traction, `acceleration` and \
         `wheel[j].slipVelocity`; read contact, bearing, pad and ballast forces.",
    )
}

pub fn wagon_track() -> String {
    documentation(
        "WagonTrack",
        "A whole wagon on the track in one FMU: a car body with bounce and pitch on two of the \
         quarter car's bogies, four wheels (numbered front to rear, `wheel[1..4]`), each with the \
         variables VehicleTrack.fmu has for its two. Drive it with the `speed` input (m/s) and, \
         for braking or traction, `acceleration` and `wheel[j].slipVelocity`; read every \
         wheel's contact and bearing force, the body's bounce and pitch, each bogie's motion \
         and the monitored sleeper's forces.",
    )
}

pub fn wagon() -> String {
    documentation(
        "Wagon",
        "WagonTrack.fmu's vehicle side: the wagon on its own, four wheels, to be coupled to \
         Track4.fmu or to another track model. It takes the four contact forces and gives the \
         wheels' tread displacements and positions, as Vehicle.fmu does for two.",
    )
}

pub fn track4() -> String {
    documentation(
        "Track4",
        "WagonTrack.fmu's track side: the track and the wheel-rail contact with four wheel \
         ports, to be coupled to Wagon.fmu or to another vehicle with four wheels (a multibody \
         wagon from another tool). It takes the wheels' tread displacements and positions and \
         gives the contact forces, as Track.fmu does for two.",
    )
}

pub fn vehicle() -> String {
    documentation(
        "Vehicle",
        "The vehicle on its own, to be coupled to Track.fmu or to another track model: it takes \
         the contact forces and gives the wheels' tread displacements and positions.",
    )
}

pub fn track() -> String {
    documentation(
        "Track",
        "The track with the wheel–rail contact on its own, to be coupled to Vehicle.fmu or to \
         another vehicle model: it takes the wheels' tread displacements and positions and gives \
         the contact forces.",
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_section_is_in_the_model_page() {
        for id in [
            "VehicleTrack",
            "Vehicle",
            "Track",
            "WagonTrack",
            "Wagon",
            "Track4",
        ] {
            for heading in sections_of(id) {
                let text = section(MODEL, heading);
                assert!(
                    text.starts_with(&format!("## {heading}\n")),
                    "{id}: {heading}"
                );
                // The section ends where the next begins: one heading per section.
                assert_eq!(text.matches("\n## ").count(), 0, "{heading}");
            }
        }
        assert!(sections_of("Track").contains(&SPLIT));
        assert!(!sections_of("VehicleTrack").contains(&SPLIT));
        assert!(!sections_of("VehicleTrack").contains(&WAGONS));
        assert!(sections_of("WagonTrack").contains(&WAGONS));
        assert!(!sections_of("WagonTrack").contains(&SPLIT));
        assert!(sections_of("Track4").contains(&SPLIT));
        assert!(sections_of("Wagon").contains(&WAGONS));
    }

    #[test]
    fn a_section_is_found_by_its_whole_heading_only() {
        let page = "# T\n\n## Track\nrail\n\n## Track blocks\nblocks\n## End\n";
        assert_eq!(section(page, "Track"), "## Track\nrail\n\n");
        assert_eq!(section(page, "Track blocks"), "## Track blocks\nblocks\n");
        assert_eq!(section(page, "End"), "## End\n");
        assert_eq!(section(page, "Missing"), "");
        assert_eq!(section(page, "T"), "");
    }
}
