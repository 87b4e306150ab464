//! Scenario S5, braking over a flat to standstill: its parameters, its run through our FMUs
//! and its report against constant-speed runs of the library.

use std::path::Path;

use railvti::model::{InputSignal, Monolithic, Parameters, Scenario};

use super::brake_model::{BrakeModel, BrakeParams};
use super::run::{run_braking, BrakingRun, VehicleSide};

/// Seconds run after standstill in S5.
pub const S5_AFTER_STANDSTILL: f64 = 2.0;

/// S5's vehicle-track parameters: S1's vehicle and rear flat at 70 km/h with the load-transfer
/// heights of MODEL.md's check case (pivot 0.28 m, bogie centre 0.03 m above the axles), on
/// Table 1's track (N = K = 100) travelling with the vehicle over the whole stop of some 200 m.
pub fn s5_parameters() -> Parameters {
    let mut params = Scenario::S1.parameters();
    params.vehicle.pivot_height = 0.28;
    params.vehicle.bogie_centre_height = 0.03;
    params
}

/// The S5 run through VehicleTrack.fmu (`split`: Vehicle.fmu + Track.fmu) in `fmu_dir`.
pub fn run_s5(fmu_dir: &Path, step: f64, split: bool) -> Result<(BrakingRun, Parameters), String> {
    let params = s5_parameters();
    let brake_params = BrakeParams::s5(&params);
    let (t_stop, _) = brake_params.analytic_stop();
    // Room for a slower stop than the analytic one (slides, adhesion dips).
    let stop = 1.5 * t_stop + S5_AFTER_STANDSTILL;
    let side = if split {
        VehicleSide::split(fmu_dir, &params, stop)?
    } else {
        VehicleSide::monolithic(&fmu_dir.join("VehicleTrack.fmu"), &params, stop)?
    };
    let mut brake = BrakeModel::new(brake_params, [0.0; 2]);
    let run = run_braking(&side, &mut brake, step, stop, S5_AFTER_STANDSTILL)?;
    Ok((run, params))
}

/// Peak contact force of the rear wheel in a constant-speed run at `speed` of the same
/// vehicle whose flat reaches the rail at the same place relative to the sleepers as the
/// passage entering at `entry` (rear wheel position), on the library directly.
pub fn constant_speed_peak(params: &Parameters, speed: f64, entry: f64) -> Result<f64, String> {
    let spacing = params.track.sleeper_spacing;
    let rear_start = params.vehicle.initial_position - params.vehicle.wheelbase();
    // The same offset from a sleeper, entering between 10.0 and 10.6 m (S1's entry is 10.54 m).
    let entry_here = entry - spacing * ((entry - 10.0) / spacing).floor();
    let mut p = params.clone();
    p.speed = speed;
    p.acceleration = 0.0;
    if let Some(flat) = p.wheel_flats[1].first_mut() {
        flat.position = entry_here - rear_start;
    }
    let mut model = Monolithic::new(&p).map_err(|e| e.to_string())?;
    let end = (entry_here + 0.3 - rear_start) / speed;
    let h = p.solver.max_step;
    let steps = (end / h).ceil() as usize;
    let mut peak = 0.0f64;
    for n in 1..=steps {
        model
            .advance(n as f64 * h, InputSignal::held(speed))
            .map_err(|e| e.to_string())?;
        let o = model.outputs();
        if o.wheels[1].position >= entry_here - 0.01 {
            peak = peak.max(o.wheels[1].contact_force);
        }
    }
    Ok(peak)
}

/// The S5 report: stopping distance and time, and each passage's peak against a constant-speed
/// run at that passage's speed.
pub fn s5_report(run: &BrakingRun, params: &Parameters, label: &str) -> Result<String, String> {
    let brake = BrakeParams::s5(params);
    let (t_stop, x_stop) = brake.analytic_stop();
    let mut text = format!(
        "S5 through {label}: brake demand {} m/s2 from t = {} s, cylinder lag {} s, mu = {}, \
         pivot {} m and bogie centre {} m above the axles\n",
        brake.demand_deceleration,
        brake.brake_start,
        brake.cylinder_time_constant,
        brake.adhesion_coefficient,
        params.vehicle.pivot_height,
        params.vehicle.bogie_centre_height,
    );
    match (run.stop_time, run.stopping_distance()) {
        (Some(t), Some(d)) => text.push_str(&format!(
            "standstill at t = {t:.4} s: stopping time {:.4} s, stopping distance {d:.3} m \
             (front wheel travel from the brake application; the brake model's analytic value \
             for rolling wheels: {:.4} s, {:.3} m)\n",
            t - brake.brake_start,
            t_stop - brake.brake_start,
            x_stop - brake.initial_speed * brake.brake_start,
        )),
        _ => text.push_str("no standstill within the run\n"),
    }
    text.push_str(
        "\n| passage | t of peak (s) | speed (km/h) | peak rear contact force (kN) | constant speed (kN) | difference |\n|---:|---:|---:|---:|---:|---:|\n",
    );
    for (k, p) in run.passages(1).iter().enumerate() {
        let constant = if p.speed > 0.05 {
            Some(constant_speed_peak(params, p.speed, p.entry_position)?)
        } else {
            None
        };
        let (c, diff) = match constant {
            Some(c) => (
                format!("{:.2}", c * 1e-3),
                format!("{:+.2} %", 100.0 * (p.peak - c) / c),
            ),
            None => ("—".into(), "—".into()),
        };
        text.push_str(&format!(
            "| {} | {:.4} | {:.2} | {:.2} | {c} | {diff} |\n",
            k + 1,
            p.time,
            p.speed * 3.6,
            p.peak * 1e-3,
        ));
    }
    Ok(text)
}
