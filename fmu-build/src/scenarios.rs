//! `fmu-build scenarios`: MODEL.md's scenarios, as the library defines them
//! (`railvti::model::Scenario`), written as VehicleTrack.fmu start values and run lengths to
//! `python/railvti/scenarios.json`, the file the Python package and the Python tests read.
//!
//! The FMU names come from the library's own table (`fmus::parameters::start_values`), so the
//! JSON holds exactly the FMU variables in which some scenario differs from the FMU's defaults
//! (`Parameters::default()`), for every scenario. Setting a variable to its default changes
//! nothing, so each scenario's start values give that scenario's `Parameters` bit for bit.
//! `fmu-build/tests/scenarios_json.rs` fails when the committed file is not this output.

use std::path::{Path, PathBuf};

use railvti::fmus::parameters::{start_values, StartValue};
use railvti::model::{Parameters, Scenario};
use serde_json::{json, Map, Value};

/// Where the JSON lives, relative to the workspace root (package data of python/).
pub const JSON_PATH: &str = "python/railvti/scenarios.json";

/// One scenario as the JSON carries it.
#[derive(Debug, Clone)]
pub struct ScenarioEntry {
    pub name: String,
    pub parameters: Parameters,
    /// Simulated time (s).
    pub stop_time: f64,
}

impl ScenarioEntry {
    pub fn of(scenario: Scenario) -> ScenarioEntry {
        ScenarioEntry {
            name: scenario.name().to_owned(),
            parameters: scenario.parameters(),
            stop_time: scenario.duration(),
        }
    }
}

/// The library's scenarios, S1–S4.
pub fn library_scenarios() -> Vec<ScenarioEntry> {
    Scenario::ALL.into_iter().map(ScenarioEntry::of).collect()
}

fn json_value(value: StartValue) -> Value {
    match value {
        StartValue::Real(v) => json!(v),
        StartValue::Integer(v) => json!(v),
        StartValue::Boolean(v) => json!(v),
    }
}

/// The JSON document of `entries`: for each, its name, stop time and the start values of
/// every FMU variable in which any entry differs from the FMU's defaults.
pub fn document(entries: &[ScenarioEntry]) -> Result<String, String> {
    let defaults = start_values(&Parameters::default());
    let values: Vec<Vec<(String, StartValue)>> = entries
        .iter()
        .map(|entry| start_values(&entry.parameters))
        .collect();
    for (entry, values) in entries.iter().zip(&values) {
        let same_names =
            values.len() == defaults.len() && values.iter().zip(&defaults).all(|(a, b)| a.0 == b.0);
        if !same_names {
            return Err(format!(
                "{}: its start values do not name the defaults' variables",
                entry.name
            ));
        }
    }
    // The variables in which some scenario differs from the defaults, in the library's order.
    let changed: Vec<usize> = (0..defaults.len())
        .filter(|&i| values.iter().any(|v| v[i].1 != defaults[i].1))
        .collect();
    let scenarios: Vec<Value> = entries
        .iter()
        .zip(&values)
        .map(|(entry, values)| {
            let start: Map<String, Value> = changed
                .iter()
                .map(|&i| (values[i].0.clone(), json_value(values[i].1)))
                .collect();
            json!({
                "name": entry.name,
                "stop_time": entry.stop_time,
                "start": Value::Object(start),
            })
        })
        .collect();
    let document = json!({
        "about": "MODEL.md's scenarios as VehicleTrack.fmu start values (each variable in \
                  which a scenario differs from the FMU's defaults) and simulated time in s. \
                  Generated from railvti::model::Scenario; do not edit by hand.",
        "generated_by": "cargo run --release -p fmu-build -- scenarios",
        "scenarios": scenarios,
    });
    serde_json::to_string_pretty(&document)
        .map(|text| text + "\n")
        .map_err(|e| format!("scenarios JSON: {e}"))
}

/// The JSON of the library's scenarios, as committed at `JSON_PATH`.
pub fn json() -> Result<String, String> {
    document(&library_scenarios())
}

/// `fmu-build scenarios`: writes `root/JSON_PATH` and returns its path.
pub fn write(root: &Path) -> Result<Vec<PathBuf>, String> {
    let path = root.join(JSON_PATH);
    std::fs::write(&path, json()?).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(vec![path])
}
