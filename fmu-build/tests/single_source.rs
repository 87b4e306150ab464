//! Each FMU variable is declared once; everything that names it is generated from the model
//! descriptions built from that declaration. Changing one output's declaration (here: its
//! name and unit) changes the modelDescription.xml, the reference page, the SSP wiring, the
//! masters' recorded columns and the main job's table together, and the shipped generators
//! are exactly these functions of the shipped descriptions: the committed reference pages
//! (`docs/reference/*.md`) are what the code writes.

use fmu_build::main_job::table_rows;
use fmu_build::master::{recorded_outputs, vehicle_track_description};
use fmu_build::package::workspace_root;
use fmu_build::reference::{reference_markdown, reference_path};
use fmu_build::ssp::{system_structure, system_structure_of};
use railvti::fmi::{FmuAdapter, FmuDescription, VariableKind};
use railvti::fmus::track::Track;
use railvti::fmus::vehicle::Vehicle;

const OLD: &str = "wheel[1].contactForce";
const NEW: &str = "wheel[1].wheelRailForce";

/// `description` with the variable `old` renamed to `new` and given the unit kN.
fn redeclared(description: &FmuDescription, old: &str, new: &str) -> FmuDescription {
    let mut changed = renamed(description, old, new);
    let variable = changed
        .variables
        .iter_mut()
        .find(|v| v.name == new)
        .expect("the variable exists");
    if let VariableKind::Real {
        unit, display_unit, ..
    } = &mut variable.kind
    {
        *unit = Some("kN");
        *display_unit = None;
    }
    changed
        .units
        .push(railvti::fmi::UnitDefinition::new("kN", None, &[]));
    changed
}

/// `description` with the variable `old` renamed to `new`.
fn renamed(description: &FmuDescription, old: &str, new: &str) -> FmuDescription {
    let mut changed = description.clone();
    let variable = changed
        .variables
        .iter_mut()
        .find(|v| v.name == old)
        .expect("the variable exists");
    variable.name = new.to_owned();
    changed
}

#[test]
fn one_output_declaration_changes_xml_reference_ssp_and_masters_together() {
    let vehicle_track = vehicle_track_description();
    let changed = redeclared(vehicle_track, OLD, NEW);

    // modelDescription.xml
    let (xml, new_xml) = (
        vehicle_track.model_description_xml(),
        changed.model_description_xml(),
    );
    assert!(xml.contains(&format!("name=\"{OLD}\"")) && !xml.contains(NEW));
    assert!(
        new_xml.contains(&format!("name=\"{NEW}\"")) && !new_xml.contains(&format!("\"{OLD}\""))
    );
    assert!(new_xml.contains("unit=\"kN\""));
    assert_ne!(
        vehicle_track.guid(),
        changed.guid(),
        "the GUID follows the interface"
    );

    // Reference page: the output's row, with the declared unit
    let page = reference_markdown(&changed);
    assert!(page.contains(&format!("| `{NEW}` | Real | kN |")), "{page}");
    assert!(!page.contains(&format!("`{OLD}`")));
    assert!(reference_markdown(vehicle_track).contains(&format!("| `{OLD}` | Real | N (kN) |")));

    // Recorded columns of both masters and the main job's table
    let recorded = recorded_outputs(&changed);
    assert_eq!(recorded.len(), recorded_outputs(vehicle_track).len());
    assert!(recorded.iter().any(|n| n == NEW) && !recorded.iter().any(|n| n == OLD));
    let rows = table_rows(&renamed(vehicle_track, OLD, NEW));
    assert!(rows
        .iter()
        .any(|(name, label, _)| name == NEW && label == &format!("{NEW} (kN)")));
    assert!(!rows.iter().any(|(name, ..)| name == OLD));
    // In kN it is no longer a force in N: the table follows the declared unit.
    assert!(!table_rows(&changed).iter().any(|(name, ..)| name == NEW));

    // SSP: the same coupling output redeclared on Track, and the input it feeds on Vehicle.
    let (vehicle, track) = (Vehicle.description(), Track.description());
    let ssd = system_structure_of(&[
        ("Vehicle", &redeclared(vehicle, OLD, NEW)),
        ("Track", &redeclared(track, OLD, NEW)),
    ]);
    assert!(ssd.contains(&format!(
        "startElement=\"Track\" startConnector=\"{NEW}\" endElement=\"Vehicle\" endConnector=\"{NEW}\""
    )));
    assert!(!ssd.contains(OLD));
    assert!(ssd.contains("<ssc:Unit name=\"kN\">"));
    // Only Track's side renamed: the output feeds nothing, so it is no connector any more.
    let half = system_structure_of(&[
        ("Vehicle", vehicle),
        ("Track", &redeclared(track, OLD, NEW)),
    ]);
    assert!(!half.contains(&format!("startConnector=\"{NEW}\"")));
}

#[test]
fn the_shipped_generators_are_those_functions_of_the_shipped_descriptions() {
    let (vehicle, track) = (Vehicle.description(), Track.description());
    assert_eq!(
        system_structure(),
        system_structure_of(&[("Vehicle", vehicle), ("Track", track)])
    );
    let ssd = system_structure();
    for j in 1..=2 {
        for (from, to, name) in [
            ("Track", "Vehicle", "contactForce"),
            ("Vehicle", "Track", "treadDisplacement"),
            ("Vehicle", "Track", "position"),
        ] {
            assert!(ssd.contains(&format!(
                "startElement=\"{from}\" startConnector=\"wheel[{j}].{name}\" endElement=\"{to}\" endConnector=\"wheel[{j}].{name}\""
            )));
        }
    }
    for element in ["Vehicle", "Track"] {
        assert!(ssd.contains(&format!(
            "<ssd:Connection startConnector=\"speed\" endElement=\"{element}\" endConnector=\"speed\"/>"
        )));
    }
    // Every Real output of VehicleTrack.fmu is recorded, in table order (7 per wheel, 3 of the
    // bodies, 5 of the monitor, each wheel's rail-top profile, 16 of the detector's cribs).
    let recorded = recorded_outputs(vehicle_track_description());
    assert_eq!(recorded.len(), 40);
    assert_eq!(
        recorded.first().map(String::as_str),
        Some("wheel[1].contactForce")
    );
    assert_eq!(
        recorded.get(21).map(String::as_str),
        Some("monitor.ballastDisplacement")
    );
    assert_eq!(
        recorded.last().map(String::as_str),
        Some("detector[16].load")
    );
    // The main job shows every force (kN) and both wheel displacements (mm).
    let rows = table_rows(vehicle_track_description());
    let labels: Vec<&str> = rows.iter().map(|(_, label, _)| label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "wheel[1].contactForce (kN)",
            "wheel[1].bearingForce (kN)",
            "wheel[2].contactForce (kN)",
            "wheel[2].bearingForce (kN)",
            "monitor.padForce (kN)",
            "monitor.ballastForce (kN)",
            "wheel[1].displacement (mm)",
            "wheel[2].displacement (mm)",
        ]
    );
    assert!(rows.iter().all(|(name, _, scale)| {
        *scale
            == if name.ends_with("displacement") {
                1e3
            } else {
                1e-3
            }
    }));
}

#[test]
fn committed_reference_pages_match_the_code() {
    let root = workspace_root();
    let mut expected = std::collections::BTreeSet::new();
    for adapter in railvti::fmus::adapters() {
        let description = adapter.description();
        let path = reference_path(&description.model_identifier);
        let committed = std::fs::read_to_string(root.join(&path)).unwrap_or_default();
        assert!(
            committed == reference_markdown(description),
            "{path} is missing or stale: run `cargo run -p fmu-build -- xml`"
        );
        expected.insert(path);
    }
    let committed: std::collections::BTreeSet<String> =
        std::fs::read_dir(root.join("docs/reference"))
            .map(|entries| {
                entries
                    .filter_map(Result::ok)
                    .map(|entry| entry.file_name().to_string_lossy().into_owned())
                    .filter(|name| name.ends_with(".md"))
                    .map(|name| format!("docs/reference/{name}"))
                    .collect()
            })
            .unwrap_or_default();
    assert_eq!(
        committed, expected,
        "docs/reference/ holds a page of no registered FMU"
    );
}
