//! The main job: a MODEL.md scenario through the packaged VehicleTrack.fmu, a table of static
//! and peak forces, the time histories as CSV and both contact forces as an SVG figure.

use std::path::{Path, PathBuf};

use railvti::fmi::{Causality, FmuDescription, VariableKind};
use railvti::fmus::parameters::start_values;
use railvti::model::Scenario;

use crate::pair::vehicle_track_description;
use crate::plot;
use crate::simulate::{run_fmu, Recording};

/// The quantities of the summary table, from VehicleTrack.fmu's description: every force
/// output (unit N, shown in kN) and every wheel's centre displacement (shown in mm), each
/// labelled with its name and display unit. The detector's readings are left out: the
/// scenarios run without a detector (`detector.cribCount` = 0), so they are all 0.
pub fn table_rows(description: &FmuDescription) -> Vec<(String, String, f64)> {
    let mut forces = Vec::new();
    let mut displacements = Vec::new();
    for variable in &description.variables {
        if variable.causality != Causality::Output || variable.name.starts_with("detector[") {
            continue;
        }
        let VariableKind::Real {
            unit, display_unit, ..
        } = variable.kind
        else {
            continue;
        };
        let label = format!(
            "{} ({})",
            variable.name,
            display_unit.or(unit).unwrap_or("")
        );
        let scale = description
            .units
            .iter()
            .find(|u| Some(u.name) == unit)
            .and_then(|u| {
                u.display_units
                    .iter()
                    .find(|d| Some(d.name) == display_unit)
            })
            .map_or(1.0, |d| d.factor);
        if unit == Some("N") {
            forces.push((variable.name.clone(), label, scale));
        } else if variable.name.starts_with("wheel[") && variable.name.ends_with("].displacement") {
            displacements.push((variable.name.clone(), label, scale));
        }
    }
    forces.extend(displacements);
    forces
}

/// Summary table in display units (kN, mm): static value, peak, time of the peak, minimum.
pub fn summary(recording: &Recording) -> String {
    let mut text =
        "| quantity | static | peak | t of peak (s) | min |\n|---|---:|---:|---:|---:|\n"
            .to_owned();
    for (name, label, scale) in table_rows(vehicle_track_description()) {
        let Some(column) = recording.column(&name) else {
            continue;
        };
        let (peak_index, peak) =
            column.iter().enumerate().fold(
                (0, f64::MIN),
                |best, (i, &v)| if v > best.1 { (i, v) } else { best },
            );
        let min = column.iter().copied().fold(f64::MAX, f64::min);
        text.push_str(&format!(
            "| {label} | {:.3} | {:.3} | {:.5} | {:.3} |\n",
            column[0] * scale,
            peak * scale,
            recording.times[peak_index],
            min * scale,
        ));
    }
    text
}

/// Runs `scenario` through `fmu` at communication step `step`, writes `<out>/<scenario>.csv`
/// and `<out>/<scenario>.svg` (both contact forces against time), and returns the summary
/// table with the two paths.
pub fn run(
    scenario: Scenario,
    fmu: &Path,
    step: f64,
    out: &Path,
) -> Result<(String, PathBuf, PathBuf), String> {
    let params = scenario.parameters();
    let recording = run_fmu(fmu, &start_values(&params), scenario.duration(), step)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let csv = out.join(format!("{}.csv", scenario.name()));
    recording.write_csv(&csv)?;
    let svg = out.join(format!("{}.svg", scenario.name()));
    let title = format!(
        "{}: contact forces through VehicleTrack.fmu, communication step {} µs",
        scenario.name(),
        step * 1e6
    );
    plot::contact_forces_svg(&recording, &title, &svg)?;
    Ok((summary(&recording), csv, svg))
}
