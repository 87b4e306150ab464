//! The co-simulation masters over the packaged FMUs: VehicleTrack.fmu driven with the speed
//! input, the split pair Vehicle.fmu + Track.fmu with a choice of coupling schemes, and the
//! comparison of the two. The importer is `importer`, the pair `pair`, the schemes `coupling`
//! and `strong`.

use std::path::Path;

use railvti::model::params::Parameters;

pub use crate::coupling::{Coupling, Scheme};
pub use crate::importer::{CsFmu, FmuState};
pub use crate::pair::{recorded_outputs, vehicle_track_description, SplitPair};
pub use crate::settings::{RunSettings, SpeedProfile};
use crate::simulate::Recording;
use crate::strong::IterationStats;

/// Runs VehicleTrack.fmu at `fmu` with the speed input (and its rate) set at every step.
pub fn run_monolithic(fmu: &Path, settings: &RunSettings) -> Result<Recording, String> {
    let instance = CsFmu::load(fmu, "vehicleTrack")?;
    instance.initialize(settings.stop, &settings.start_values())?;
    let names = recorded_outputs(vehicle_track_description());
    let vrs = instance.vrs(&names)?;
    let speed = [instance.vr("speed")?];
    let mut recording = Recording {
        names,
        times: vec![0.0],
        rows: vec![instance.get_reals(&vrs)?],
    };
    for (time, h) in settings.steps() {
        instance.set_reals(&speed, &[settings.speed.at(time)])?;
        instance.set_input_derivatives(&speed, 1, &[settings.speed.acceleration])?;
        instance.do_step(time, h)?;
        recording.times.push(time + h);
        recording.rows.push(instance.get_reals(&vrs)?);
    }
    instance.terminate()?;
    Ok(recording)
}

/// Runs the split pair from the FMUs in `fmu_dir` (Vehicle.fmu, Track.fmu) with `scheme`.
pub fn run_split(
    fmu_dir: &Path,
    settings: &RunSettings,
    scheme: Scheme,
) -> Result<Recording, String> {
    run_split_counted(fmu_dir, settings, scheme).map(|(recording, _)| recording)
}

/// [`run_split`] plus the fixed-point iterations per step (iterative scheme only).
pub fn run_split_counted(
    fmu_dir: &Path,
    settings: &RunSettings,
    scheme: Scheme,
) -> Result<(Recording, Option<IterationStats>), String> {
    let pair = SplitPair::new(
        &fmu_dir.join("Vehicle.fmu"),
        &fmu_dir.join("Track.fmu"),
        settings,
    )?;
    // Declared after the pair, so dropped first: its saved FMU states go before the instances.
    let mut coupling = Coupling::new(scheme);
    let mut recording = Recording {
        names: pair.recorded_names().to_vec(),
        times: vec![0.0],
        rows: vec![pair.outputs()?],
    };
    for (time, h) in settings.steps() {
        coupling.step(
            &pair,
            time,
            h,
            (settings.speed.at(time), settings.speed.acceleration),
        )?;
        recording.times.push(time + h);
        recording.rows.push(pair.outputs()?);
    }
    pair.terminate()?;
    Ok((recording, coupling.iteration_stats()))
}

/// Relative peak error and RMS error (relative to the reference peak) of `name`.
pub fn compare(run: &Recording, reference: &Recording, name: &str) -> Result<(f64, f64), String> {
    let a = run.column(name).ok_or(format!("{name} not recorded"))?;
    let b = reference
        .column(name)
        .ok_or(format!("{name} not recorded"))?;
    if a.len() != b.len() || a.is_empty() {
        return Err(format!("{name}: runs of different length"));
    }
    let peak = |v: &[f64]| v.iter().copied().fold(f64::MIN, f64::max);
    let reference_peak = peak(&b);
    let rms = (a.iter().zip(&b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
    Ok((
        (peak(&a) - reference_peak).abs() / reference_peak,
        rms / reference_peak,
    ))
}

/// The convergence table: each of `schemes` at 312, 156, 78, 39 µs against VehicleTrack.fmu at
/// the same communication step, front contact force, with the fixed-point iterations per step
/// of the iterative scheme.
pub fn convergence(
    fmu_dir: &Path,
    params: &Parameters,
    stop: f64,
    schemes: &[Scheme],
) -> Result<String, String> {
    let mut text = String::from(
        "| scheme | step (us) | peak front contact force, split (kN) | the same, VehicleTrack (kN) | peak error | RMS error / peak | iterations mean / max |\n\
         |---|---:|---:|---:|---:|---:|---:|\n",
    );
    let steps = [312e-6, 156e-6, 78e-6, 39e-6];
    let mut references = Vec::new();
    for &step in &steps {
        let settings = RunSettings::new(params, stop, step);
        references.push(run_monolithic(
            &fmu_dir.join("VehicleTrack.fmu"),
            &settings,
        )?);
    }
    let peak = |r: &Recording| {
        r.column("wheel[1].contactForce")
            .unwrap_or_default()
            .into_iter()
            .fold(f64::MIN, f64::max)
    };
    for &scheme in schemes {
        for (&step, reference) in steps.iter().zip(&references) {
            let settings = RunSettings::new(params, stop, step);
            let (run, stats) = run_split_counted(fmu_dir, &settings, scheme)?;
            let (peak_error, rms) = compare(&run, reference, "wheel[1].contactForce")?;
            let iterations = stats
                .map(|s| format!("{:.2} / {}", s.mean, s.max))
                .unwrap_or_else(|| "–".to_owned());
            text.push_str(&format!(
                "| {} | {:.0} | {:.3} | {:.3} | {:.3e} | {:.3e} | {iterations} |\n",
                scheme.name(),
                step * 1e6,
                peak(&run) * 1e-3,
                peak(reference) * 1e-3,
                peak_error,
                rms
            ));
        }
    }
    Ok(text)
}
