//! The simplest master: runs one packaged FMU through the importer (unpacked and parsed with
//! fmi-rs, its binary loaded and driven through the C interface, as any host would) and
//! records its outputs.

use std::path::Path;

use railvti::fmus::parameters::StartValue;

use crate::settings::communication_steps;

/// Time histories of every output of one run.
pub struct Recording {
    pub names: Vec<String>,
    pub times: Vec<f64>,
    /// One row per communication point, one column per name.
    pub rows: Vec<Vec<f64>>,
}

impl Recording {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let index = self.names.iter().position(|n| n == name)?;
        Some(self.rows.iter().map(|row| row[index]).collect())
    }

    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        let mut text = String::from("time");
        for name in &self.names {
            text.push(',');
            text.push_str(name);
        }
        text.push('\n');
        for (t, row) in self.times.iter().zip(&self.rows) {
            text.push_str(&format!("{t:.9}"));
            for v in row {
                text.push_str(&format!(",{v:e}"));
            }
            text.push('\n');
        }
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// The instance a run drives: the importer's.
pub use crate::importer::CsFmu as Instance;

/// Runs the FMU at `path` from 0 to `stop` in communication steps `step`, recording every
/// Real output at every communication point.
pub fn run_fmu(
    path: &Path,
    values: &[(String, StartValue)],
    stop: f64,
    step: f64,
) -> Result<Recording, String> {
    let instance = Instance::load(path, "railvti")?;
    instance.initialize(stop, values)?;
    let outputs = instance.outputs();
    let vrs: Vec<u32> = outputs.iter().map(|o| o.1).collect();
    let mut recording = Recording {
        names: outputs.into_iter().map(|o| o.0).collect(),
        times: vec![0.0],
        rows: vec![instance.get_reals(&vrs)?],
    };
    for (time, h) in communication_steps(stop, step) {
        instance.do_step(time, h)?;
        recording.times.push(time + h);
        recording.rows.push(instance.get_reals(&vrs)?);
    }
    let _ = instance.terminate();
    Ok(recording)
}
