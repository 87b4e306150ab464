//! Runs a packaged FMU through fmi-rs's importer (dlopen and the C interface, as any host
//! would) and records its outputs.

use std::path::Path;
use std::sync::Arc;

use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::{fmi2Status, fmi2True};
use fmi_rs::fmi2::{CS, FMU2};
use fmi_rs::model_description::fmi2::{Causality, VariableType};
use railvti::fmus::parameters::StartValue;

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

fn check(status: fmi2Status, call: &str) -> Result<(), String> {
    match status {
        fmi2Status::Ok | fmi2Status::Warning => Ok(()),
        other => Err(format!("{call} returned {other:?}")),
    }
}

/// A loaded FMU instance with its model description.
pub struct Instance {
    pub builder: FMU2Builder,
    pub fmu: Arc<FMU2<CS>>,
}

impl Instance {
    pub fn load(path: &Path, name: &str) -> Result<Instance, String> {
        let builder = FMU2Builder::new(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let fmu = builder
            .instantiate_cs(name)
            .map_err(|e| format!("instantiating {}: {e}", path.display()))?;
        Ok(Instance { builder, fmu })
    }

    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.builder
            .model_description
            .variable_by_name(name)
            .map(|v| v.valueReference)
            .map_err(|e| format!("{name}: {e}"))
    }

    /// Sets every start value whose name the FMU has.
    pub fn set_start_values(&self, values: &[(String, StartValue)]) -> Result<(), String> {
        for (name, value) in values {
            let Ok(variable) = self.builder.model_description.variable_by_name(name) else {
                continue;
            };
            let vr = [variable.valueReference];
            let status = match value {
                StartValue::Real(v) => self.fmu.setReal(&vr, &[*v]),
                StartValue::Integer(v) => self.fmu.setInteger(&vr, &[*v]),
            };
            check(status, &format!("setting {name}"))?;
        }
        Ok(())
    }

    /// Names and value references of every Real output.
    pub fn outputs(&self) -> Vec<(String, u32)> {
        self.builder
            .model_description
            .modelVariables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .filter(|v| matches!(v.variableType, VariableType::Real { .. }))
            .map(|v| (v.name.clone(), v.valueReference))
            .collect()
    }

    pub fn initialize(&self, stop: f64, values: &[(String, StartValue)]) -> Result<(), String> {
        check(
            self.fmu.setupExperiment(None, 0.0, Some(stop)),
            "fmi2SetupExperiment",
        )?;
        self.set_start_values(values)?;
        check(
            self.fmu.enterInitializationMode(),
            "fmi2EnterInitializationMode",
        )?;
        check(
            self.fmu.exitInitializationMode(),
            "fmi2ExitInitializationMode",
        )
    }

    pub fn do_step(&self, time: f64, step: f64) -> Result<(), String> {
        check(
            self.fmu.doStep(time, step, fmi2True),
            &format!("fmi2DoStep at t = {time}"),
        )
    }

    pub fn get_reals(&self, vrs: &[u32]) -> Result<Vec<f64>, String> {
        let mut values = vec![0.0; vrs.len()];
        check(self.fmu.getReal(vrs, &mut values), "fmi2GetReal")?;
        Ok(values)
    }
}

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
    let steps = (stop / step).round().max(1.0) as usize;
    for n in 0..steps {
        let time = n as f64 * step;
        let h = if n + 1 == steps { stop - time } else { step };
        instance.do_step(time, h)?;
        recording.times.push(time + h);
        recording.rows.push(instance.get_reals(&vrs)?);
    }
    let _ = instance.fmu.terminate();
    Ok(recording)
}
