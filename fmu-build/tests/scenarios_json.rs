//! The scenarios are defined once, by the library: python/railvti/scenarios.json (read by the
//! Python package and every Python test) is exactly what `fmu-build scenarios` writes from
//! `railvti::model::Scenario`, and a change to a scenario changes that JSON.

use fmu_build::scenarios::{document, json, library_scenarios, JSON_PATH};
use railvti::model::Scenario;
use serde_json::Value;

fn committed() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(JSON_PATH);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn scenario<'a>(document: &'a Value, name: &str) -> &'a Value {
    document["scenarios"]
        .as_array()
        .and_then(|all| all.iter().find(|s| s["name"] == name))
        .unwrap_or_else(|| panic!("no scenario {name}"))
}

#[test]
fn committed_json_is_the_libraries_scenarios() {
    let generated = json().expect("the scenarios export");
    assert!(
        committed() == generated,
        "{JSON_PATH} differs from the library's scenarios: regenerate it with \
         `cargo run --release -p fmu-build -- scenarios`"
    );
}

#[test]
fn json_holds_the_scenarios_start_values_and_durations() {
    let document: Value = serde_json::from_str(&committed()).expect("valid JSON");
    let names: Vec<&str> = document["scenarios"]
        .as_array()
        .expect("a list of scenarios")
        .iter()
        .map(|s| s["name"].as_str().expect("a name"))
        .collect();
    assert_eq!(names, ["S1", "S2", "S3", "S4"]);
    for s in Scenario::ALL {
        let entry = scenario(&document, s.name());
        let p = s.parameters();
        assert_eq!(entry["stop_time"].as_f64(), Some(s.duration()));
        let start = &entry["start"];
        assert_eq!(start["speed"].as_f64(), Some(p.speed));
        assert_eq!(
            start["vehicle.carBodyMass"].as_f64(),
            Some(p.vehicle.car_body_mass)
        );
        for (wheel, flats) in p.wheel_flats.iter().enumerate() {
            let depth = start[format!("wheel[{}].flat[1].depth", wheel + 1)].as_f64();
            assert_eq!(depth, Some(flats.first().map_or(0.0, |f| f.depth)));
        }
    }
    // MODEL.md: S4 runs 0.25 s at 27 km/h with a 1 mm flat on the front wheel at s_0 = 0.5 m.
    let s4 = &scenario(&document, "S4")["start"];
    assert_eq!(s4["speed"].as_f64(), Some(27.0 / 3.6));
    assert_eq!(s4["wheel[1].flat[1].depth"].as_f64(), Some(1e-3));
    assert_eq!(s4["wheel[1].flat[1].position"].as_f64(), Some(0.5));
    assert_eq!(s4["wheel[2].flat[1].depth"].as_f64(), Some(0.0));
    // Only what some scenario changes is listed: Table 1's stiffnesses are the FMU's defaults.
    assert!(s4.get("vehicle.primaryStiffness").is_none());
}

#[test]
fn a_changed_scenario_changes_the_json() {
    let mut entries = library_scenarios();
    let original = document(&entries).expect("the scenarios export");
    let s4 = entries
        .iter_mut()
        .find(|e| e.name == "S4")
        .expect("S4 is a scenario");
    s4.parameters.speed = 30.0 / 3.6;
    s4.parameters.vehicle.primary_stiffness *= 2.0;
    let changed = document(&entries).expect("the scenarios export");
    assert_ne!(original, changed);
    let changed: Value = serde_json::from_str(&changed).expect("valid JSON");
    let start = &scenario(&changed, "S4")["start"];
    assert_eq!(start["speed"].as_f64(), Some(30.0 / 3.6));
    // A variable one scenario changes is listed for every scenario, at its own value.
    assert_eq!(
        start["vehicle.primaryStiffness"].as_f64(),
        Some(2.0 * Scenario::S1.parameters().vehicle.primary_stiffness)
    );
    let s1 = &scenario(&changed, "S1")["start"];
    assert_eq!(
        s1["vehicle.primaryStiffness"].as_f64(),
        Some(Scenario::S1.parameters().vehicle.primary_stiffness)
    );
}
