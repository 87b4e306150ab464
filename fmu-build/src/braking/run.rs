//! The master that couples a brake model to our FMUs (brake model first, Gauss–Seidel) and the
//! histories of a braking run.

use std::path::Path;

use railvti::fmus::parameters::start_values;
use railvti::model::Parameters;

use super::brake_model::BrakeModel;
use crate::master::{CsFmu, RunSettings, Scheme, SplitPair};

/// `speed`, `acceleration`, `wheel[j].slipVelocity`: the inputs a brake model drives.
const MOTION_INPUTS: [&str; 4] = [
    "speed",
    "acceleration",
    "wheel[1].slipVelocity",
    "wheel[2].slipVelocity",
];

/// The motion inputs one FMU declares (`skip_speed`: leave `speed` to someone else).
struct MotionInputs {
    index: Vec<usize>,
    vrs: Vec<u32>,
}

impl MotionInputs {
    fn of(fmu: &CsFmu, skip_speed: bool) -> Result<MotionInputs, String> {
        let mut index = Vec::new();
        let mut vrs = Vec::new();
        for (i, name) in MOTION_INPUTS.iter().enumerate() {
            if (i == 0 && skip_speed) || !fmu.has(name) {
                continue;
            }
            index.push(i);
            vrs.push(fmu.vr(name)?);
        }
        Ok(MotionInputs { index, vrs })
    }

    /// The values at t and, as first derivative, the slope to those at t + h.
    fn set(&self, fmu: &CsFmu, now: &[f64; 4], end: &[f64; 4], h: f64) -> Result<(), String> {
        let values: Vec<f64> = self.index.iter().map(|&i| now[i]).collect();
        let slopes: Vec<f64> = self.index.iter().map(|&i| slope(now, end, i, h)).collect();
        fmu.set_reals(&self.vrs, &values)?;
        fmu.set_input_derivatives(&self.vrs, 1, &slopes)
    }
}

/// Slope of input `i` over a step; at standstill the speed aims a hair above 0, so that no
/// round-off of the FMU's own `(t + h) − t` makes it negative (the next step starts from 0).
fn slope(now: &[f64; 4], end: &[f64; 4], i: usize, h: f64) -> f64 {
    if i == 0 && end[0] <= 0.0 && now[0] > 0.0 {
        -now[0] * (1.0 - 1e-9) / h
    } else {
        (end[i] - now[i]) / h
    }
}

/// The vehicle-track model the brake model is coupled to.
pub enum VehicleSide {
    /// VehicleTrack.fmu.
    Monolithic {
        fmu: Box<CsFmu>,
        contact: Vec<u32>,
        position: Vec<u32>,
        depth: Vec<u32>,
    },
    /// Vehicle.fmu + Track.fmu, recommended scheme.
    Split { pair: Box<SplitPair> },
}

fn wheels(field: &str) -> Vec<String> {
    (1..=2).map(|j| format!("wheel[{j}].{field}")).collect()
}

impl VehicleSide {
    pub fn monolithic(fmu_path: &Path, params: &Parameters, stop: f64) -> Result<Self, String> {
        let fmu = CsFmu::load(fmu_path, "vehicleTrack")?;
        fmu.setup_experiment(stop)?;
        fmu.set_start_values(&start_values(params))?;
        fmu.enter_initialization()?;
        fmu.exit_initialization()?;
        Ok(VehicleSide::Monolithic {
            contact: fmu.vrs(&wheels("contactForce"))?,
            position: fmu.vrs(&wheels("position"))?,
            depth: fmu.vrs(&wheels("flatDepth"))?,
            fmu: Box::new(fmu),
        })
    }

    pub fn split(fmu_dir: &Path, params: &Parameters, stop: f64) -> Result<Self, String> {
        let settings = RunSettings::new(params, stop, 78e-6);
        let pair = SplitPair::new(
            &fmu_dir.join("Vehicle.fmu"),
            &fmu_dir.join("Track.fmu"),
            &settings,
        )?;
        Ok(VehicleSide::Split {
            pair: Box::new(pair),
        })
    }

    fn contact_forces(&self) -> Result<[f64; 2], String> {
        let f = match self {
            VehicleSide::Monolithic { fmu, contact, .. } => fmu.get_reals(contact)?,
            VehicleSide::Split { pair } => pair.track.get_reals(&pair.track_contact)?,
        };
        Ok([f[0], f[1]])
    }

    /// (positions, flat depths) at the current point.
    fn kinematics(&self) -> Result<([f64; 2], [f64; 2]), String> {
        let (x, d) = match self {
            VehicleSide::Monolithic {
                fmu,
                position,
                depth,
                ..
            } => (fmu.get_reals(position)?, fmu.get_reals(depth)?),
            VehicleSide::Split { pair } => (
                pair.vehicle.get_reals(&pair.vehicle_position)?,
                pair.vehicle
                    .get_reals(&pair.vehicle.vrs(&wheels("flatDepth"))?)?,
            ),
        };
        Ok(([x[0], x[1]], [d[0], d[1]]))
    }

    fn step(
        &self,
        inputs: &MotionInputs,
        time: f64,
        h: f64,
        now: &[f64; 4],
        end: &[f64; 4],
    ) -> Result<(), String> {
        match self {
            VehicleSide::Monolithic { fmu, .. } => {
                inputs.set(fmu, now, end, h)?;
                fmu.do_step(time, h)
            }
            VehicleSide::Split { pair } => {
                // Acceleration and slip to Vehicle.fmu; the pair sets the speed on both.
                inputs.set(&pair.vehicle, now, end, h)?;
                pair.step(
                    Scheme::Recommended,
                    time,
                    h,
                    (now[0], slope(now, end, 0, h)),
                )
            }
        }
    }

    fn motion_inputs(&self) -> Result<MotionInputs, String> {
        match self {
            VehicleSide::Monolithic { fmu, .. } => MotionInputs::of(fmu, false),
            VehicleSide::Split { pair } => MotionInputs::of(&pair.vehicle, true),
        }
    }
}

/// Communication-point histories of a braking run.
#[derive(Debug, Clone, Default)]
pub struct BrakingRun {
    pub time: Vec<f64>,
    /// The brake model's speed (m/s).
    pub speed: Vec<f64>,
    pub contact_force: Vec<[f64; 2]>,
    pub position: Vec<[f64; 2]>,
    pub flat_depth: Vec<[f64; 2]>,
    /// First communication point with speed 0 (s).
    pub stop_time: Option<f64>,
    /// The brake model's distance at standstill (m, from t = 0).
    pub brake_distance: f64,
    pub brake_start: f64,
}

impl BrakingRun {
    /// Front wheel travel from the brake application to standstill (m).
    pub fn stopping_distance(&self) -> Option<f64> {
        let stop = self.stop_time?;
        let at = |t: f64| {
            let i = self
                .time
                .partition_point(|&x| x < t)
                .min(self.time.len() - 1);
            self.position[i][0]
        };
        Some(at(stop) - at(self.brake_start))
    }

    /// The peak contact force of `wheel` (0 front) in each passage of its flat: from the
    /// instant the flat reaches the contact to the next such instant.
    pub fn passages(&self, wheel: usize) -> Vec<Passage> {
        let on: Vec<bool> = self.flat_depth.iter().map(|d| d[wheel] > 0.0).collect();
        let mut starts: Vec<usize> = (1..on.len()).filter(|&i| on[i] && !on[i - 1]).collect();
        if on.first() == Some(&true) {
            starts.insert(0, 0);
        }
        let mut out = Vec::new();
        for (k, &begin) in starts.iter().enumerate() {
            let end = starts.get(k + 1).copied().unwrap_or(self.time.len());
            let peak = (begin..end).max_by(|&a, &b| {
                self.contact_force[a][wheel].total_cmp(&self.contact_force[b][wheel])
            });
            if let Some(i) = peak {
                out.push(Passage {
                    time: self.time[i],
                    speed: self.speed[i],
                    peak: self.contact_force[i][wheel],
                    entry_position: self.position[begin][wheel],
                });
            }
        }
        out
    }
}

/// One passage of a flat: its peak contact force, the time and speed at the peak, and where
/// the wheel was when the flat reached the contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Passage {
    pub time: f64,
    pub speed: f64,
    pub peak: f64,
    pub entry_position: f64,
}

/// Couples `brake` to `side` at communication step `step` (brake model first, Gauss–Seidel;
/// the vehicle side gets the brake model's values at t with the slope to those at t + h), until
/// `stop` or `after_standstill` seconds after the speed reached 0.
pub fn run_braking(
    side: &VehicleSide,
    brake: &mut BrakeModel,
    step: f64,
    stop: f64,
    after_standstill: f64,
) -> Result<BrakingRun, String> {
    let inputs = side.motion_inputs()?;
    let motion = |b: &BrakeModel| {
        let slip = b.slip();
        [b.speed(), b.acceleration, slip[0], slip[1]]
    };
    brake.contact_force = side.contact_forces()?;
    let mut now = motion(brake);
    let mut run = BrakingRun {
        brake_start: brake.params.brake_start,
        ..BrakingRun::default()
    };
    let record = |run: &mut BrakingRun, t: f64, speed: f64| -> Result<(), String> {
        let (x, d) = side.kinematics()?;
        run.time.push(t);
        run.speed.push(speed);
        run.contact_force.push(side.contact_forces()?);
        run.position.push(x);
        run.flat_depth.push(d);
        Ok(())
    };
    record(&mut run, 0.0, now[0])?;
    let mut n = 0usize;
    loop {
        let time = n as f64 * step;
        if time >= stop - 1e-9 * step {
            break;
        }
        if let Some(t) = run.stop_time {
            if time >= t + after_standstill - 1e-9 * step {
                break;
            }
        }
        let h = step.min(stop - time);
        brake.contact_force = side.contact_forces()?;
        brake.step(time, h);
        let end = motion(brake);
        side.step(&inputs, time, h, &now, &end)?;
        now = end;
        n += 1;
        record(&mut run, time + h, now[0])?;
        if run.stop_time.is_none() && brake.stopped() {
            run.stop_time = Some(time + h);
            run.brake_distance = brake.distance();
        }
    }
    Ok(run)
}

impl BrakingRun {
    /// Writes the histories as CSV (time, speed, contact forces, positions, flat depths).
    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        let mut text = String::from(
            "time,speed,wheel[1].contactForce,wheel[2].contactForce,wheel[1].position,\
             wheel[2].position,wheel[1].flatDepth,wheel[2].flatDepth\n",
        );
        for i in 0..self.time.len() {
            let (f, x, d) = (self.contact_force[i], self.position[i], self.flat_depth[i]);
            text.push_str(&format!(
                "{:.9},{:e},{:e},{:e},{:e},{:e},{:e},{:e}\n",
                self.time[i], self.speed[i], f[0], f[1], x[0], x[1], d[0], d[1]
            ));
        }
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
    }
}
