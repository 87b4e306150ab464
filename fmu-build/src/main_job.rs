//! The main job: a MODEL.md scenario through the packaged VehicleTrack.fmu, a table of static
//! and peak forces, and the time histories as CSV.

use std::path::{Path, PathBuf};

use railvti::fmus::parameters::start_values;
use railvti::model::Scenario;

use crate::simulate::{run_fmu, Recording};

/// The quantities of the summary table: (output, label).
const TABLE: [(&str, &str); 8] = [
    ("wheel[1].contactForce", "contact force, front wheel"),
    ("wheel[2].contactForce", "contact force, rear wheel"),
    ("wheel[1].bearingForce", "bearing force, front wheel"),
    ("wheel[2].bearingForce", "bearing force, rear wheel"),
    ("monitor.padForce", "pad force, monitored sleeper"),
    ("monitor.ballastForce", "ballast force, monitored sleeper"),
    ("wheel[1].displacement", "wheel displacement, front (mm)"),
    ("wheel[2].displacement", "wheel displacement, rear (mm)"),
];

/// Summary table in kN (forces) or mm (displacements): static value, peak, time of the peak.
pub fn summary(recording: &Recording) -> String {
    let mut text =
        "| quantity | static | peak | t of peak (s) | min |\n|---|---:|---:|---:|---:|\n"
            .to_owned();
    for (name, label) in TABLE {
        let Some(column) = recording.column(name) else {
            continue;
        };
        let scale = if name.ends_with("displacement") {
            1e3
        } else {
            1e-3
        };
        let (peak_index, peak) =
            column.iter().enumerate().fold(
                (0, f64::MIN),
                |best, (i, &v)| if v > best.1 { (i, v) } else { best },
            );
        let min = column.iter().copied().fold(f64::MAX, f64::min);
        let unit = if scale == 1e3 { "" } else { " (kN)" };
        text.push_str(&format!(
            "| {label}{unit} | {:.3} | {:.3} | {:.5} | {:.3} |\n",
            column[0] * scale,
            peak * scale,
            recording.times[peak_index],
            min * scale,
        ));
    }
    text
}

/// Runs `scenario` through `fmu` at communication step `step`, writes `<out>/<scenario>.csv`,
/// and returns the summary table.
pub fn run(
    scenario: Scenario,
    fmu: &Path,
    step: f64,
    out: &Path,
) -> Result<(String, PathBuf), String> {
    let params = scenario.parameters();
    let recording = run_fmu(fmu, &start_values(&params), scenario.duration(), step)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let csv = out.join(format!("{}.csv", scenario.name()));
    recording.write_csv(&csv)?;
    Ok((summary(&recording), csv))
}
