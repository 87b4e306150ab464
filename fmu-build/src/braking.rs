//! A brake model and the master that couples it to our FMUs (scenario S5, braking over a
//! flat). The model is the Rust twin of `examples/brake/BrakeModel.py` (the pythonfmu FMU that
//! stands for a supplier's model, which a Rust host cannot load): the same equations, the
//! same parameters and defaults, so `fmu-build run S5` and `examples/python/braking.py` give
//! the same stopping distance.
//!
//! - longitudinal dynamics of the car's share of mass `mass`, each wheel's rotating inertia
//!   as an equivalent mass `wheel_rotating_mass` = J_w/R²: `mass·dv/dt = −Σ F_j`,
//!   `wheel_rotating_mass·d(ω_j R)/dt = F_j − B_j` (F_j the rail's force, B_j the brake's);
//! - brake demand `(mass + 2·wheel_rotating_mass)·demand_deceleration` from `brake_start`,
//!   through a first-order brake-cylinder lag, shared equally by the two wheels;
//! - adhesion: a rolling wheel transmits `B_j + wheel_rotating_mass·dv/dt` up to `μ P_j`,
//!   beyond it the wheel slides and transmits `μ P_j`;
//! - wheel-slide protection: brake released while the slip exceeds `release_slip`, reapplied
//!   below `reapply_slip`;
//! - standstill: the brake holds the car.

use std::path::Path;

use railvti::fmus::parameters::start_values;
use railvti::model::integrator::InputSignal;
use railvti::model::{Monolithic, Parameters, Scenario};

use crate::master::{CsFmu, RunSettings, Scheme, SplitPair};

/// Parameters of the brake model (defaults: scenario S5).
#[derive(Debug, Clone, PartialEq)]
pub struct BrakeParams {
    /// Car's share of mass carried by the quarter car (kg): M_c + M_t + 2 M_w.
    pub mass: f64,
    /// J_w/R² of one wheel (kg).
    pub wheel_rotating_mass: f64,
    pub initial_speed: f64,
    pub brake_start: f64,
    /// Demanded deceleration (m/s², positive).
    pub demand_deceleration: f64,
    pub cylinder_time_constant: f64,
    pub adhesion_coefficient: f64,
    pub release_slip: f64,
    pub reapply_slip: f64,
    /// Largest internal RK4 sub-step (s).
    pub max_step: f64,
}

impl BrakeParams {
    /// S5's brake for the car of `params` (its quarter-car mass and initial speed).
    pub fn s5(params: &Parameters) -> BrakeParams {
        let v = &params.vehicle;
        BrakeParams {
            mass: v.car_body_mass + v.bogie_mass + 2.0 * v.wheel_mass,
            wheel_rotating_mass: 500.0,
            initial_speed: params.speed,
            brake_start: 0.5,
            demand_deceleration: 1.0,
            cylinder_time_constant: 0.5,
            adhesion_coefficient: 0.25,
            release_slip: 1.0,
            reapply_slip: 0.2,
            max_step: 1e-4,
        }
    }

    /// [`analytic_stop`] of this brake: stopping time and distance from t = 0 on rolling wheels.
    pub fn analytic_stop(&self) -> (f64, f64) {
        let (v0, t_b) = (self.initial_speed, self.brake_start);
        analytic_stop(
            v0,
            t_b,
            self.demand_deceleration,
            self.cylinder_time_constant,
        )
    }
}

/// Stopping time and distance (both from t = 0) of a constant demand `demand` behind a
/// first-order lag `tau` applied at `brake_start` on rolling wheels:
/// `v(u) = v0 − a (u − τ (1 − e^{−u/τ}))`, u = t − t_b.
pub fn analytic_stop(initial_speed: f64, brake_start: f64, demand: f64, tau: f64) -> (f64, f64) {
    let (v0, a) = (initial_speed, demand);
    let speed = |u: f64| v0 - a * (u - tau * (1.0 - (-u / tau).exp()));
    let mut u = v0 / a + tau;
    for _ in 0..100 {
        let step = speed(u) / (-a * (1.0 - (-u / tau).exp()));
        u -= step;
        if step.abs() < 1e-15 * u.max(1.0) {
            break;
        }
    }
    let distance = v0 * brake_start + v0 * u
        - a * (0.5 * u * u - tau * u + tau * tau * (1.0 - (-u / tau).exp()));
    (brake_start + u, distance)
}

/// The brake model's state and its communication-step routine.
#[derive(Debug, Clone)]
pub struct BrakeModel {
    pub params: BrakeParams,
    /// Contact forces held over the step (N).
    pub contact_force: [f64; 2],
    /// [distance, speed, cylinder force, ω_1 R, ω_2 R].
    state: [f64; 5],
    sliding: [bool; 2],
    released: [bool; 2],
    stopped: bool,
    /// Forward acceleration at the end of the last step (m/s²).
    pub acceleration: f64,
    /// Σ F_j at the end of the last step (N).
    pub brake_force: f64,
}

impl BrakeModel {
    pub fn new(params: BrakeParams, contact_force: [f64; 2]) -> BrakeModel {
        let v0 = params.initial_speed;
        BrakeModel {
            stopped: v0 <= 0.0,
            params,
            contact_force,
            state: [0.0, v0, 0.0, v0, v0],
            sliding: [false; 2],
            released: [false; 2],
            acceleration: 0.0,
            brake_force: 0.0,
        }
    }

    pub fn speed(&self) -> f64 {
        self.state[1]
    }

    pub fn distance(&self) -> f64 {
        self.state[0]
    }

    /// Slip velocity `v − ω_j R` of each wheel.
    pub fn slip(&self) -> [f64; 2] {
        [self.state[1] - self.state[3], self.state[1] - self.state[4]]
    }

    pub fn stopped(&self) -> bool {
        self.stopped
    }

    fn demand(&self, time: f64) -> f64 {
        let p = &self.params;
        if time < p.brake_start {
            0.0
        } else {
            (p.mass + 2.0 * p.wheel_rotating_mass) * p.demand_deceleration
        }
    }

    /// (dv/dt, rail forces F_j, d(ω_j R)/dt) in the current modes.
    fn accelerations(&self, state: &[f64; 5]) -> (f64, [f64; 2], [f64; 2]) {
        let p = &self.params;
        let mu = p.adhesion_coefficient;
        let brake = [0, 1].map(|i| {
            if self.released[i] {
                0.0
            } else {
                0.5 * state[2]
            }
        });
        let adhesion = [0, 1].map(|i| mu * self.contact_force[i].max(0.0));
        let (mut mass, mut pushing) = (p.mass, 0.0);
        for i in 0..2 {
            if self.sliding[i] {
                pushing += adhesion[i];
            } else {
                pushing += brake[i];
                mass += p.wheel_rotating_mass;
            }
        }
        let accel = -pushing / mass;
        let (mut forces, mut wheel) = ([0.0; 2], [0.0; 2]);
        for i in 0..2 {
            if self.sliding[i] {
                forces[i] = adhesion[i];
                wheel[i] = (forces[i] - brake[i]) / p.wheel_rotating_mass;
                if state[3 + i] <= 0.0 && wheel[i] < 0.0 {
                    wheel[i] = 0.0; // locked: the brake holds the wheel
                }
            } else {
                forces[i] = brake[i] + p.wheel_rotating_mass * accel;
                wheel[i] = accel;
            }
        }
        (accel, forces, wheel)
    }

    fn rate(&self, state: &[f64; 5], demand: f64) -> [f64; 5] {
        let (accel, _, wheel) = self.accelerations(state);
        [
            state[1],
            accel,
            (demand - state[2]) / self.params.cylinder_time_constant,
            wheel[0],
            wheel[1],
        ]
    }

    fn update_modes(&mut self) {
        let p = self.params.clone();
        for i in 0..2 {
            self.state[3 + i] = self.state[3 + i].max(0.0).min(self.state[1]);
        }
        for _ in 0..3 {
            let mut changed = false;
            let (accel, forces, _) = self.accelerations(&self.state);
            for (i, force) in forces.iter().enumerate() {
                let limit = p.adhesion_coefficient * self.contact_force[i].max(0.0);
                if !self.sliding[i] && *force > limit * (1.0 + 1e-12) {
                    self.sliding[i] = true;
                    changed = true;
                } else if self.sliding[i] && self.state[3 + i] >= self.state[1] {
                    let brake = if self.released[i] {
                        0.0
                    } else {
                        0.5 * self.state[2]
                    };
                    if brake + p.wheel_rotating_mass * accel <= limit {
                        self.sliding[i] = false;
                        changed = true;
                    }
                }
            }
            if !changed {
                break;
            }
        }
        for i in 0..2 {
            let slip = self.state[1] - self.state[3 + i];
            if !self.released[i] && slip > p.release_slip {
                self.released[i] = true;
            } else if self.released[i] && slip < p.reapply_slip {
                self.released[i] = false;
            }
        }
    }

    /// Advances from `time` by `step` with the contact forces held.
    pub fn step(&mut self, time: f64, step: f64) {
        let end = time + step;
        let mut t = time;
        while t < end - 1e-12 * step && !self.stopped {
            let mut h = self.params.max_step.min(end - t);
            let start = self.params.brake_start;
            if t < start && start < t + h && start - t > 1e-12 {
                h = start - t; // the demand steps exactly at brake_start
            }
            let demand = self.demand(t + 0.5 * h);
            let y = self.state;
            let k1 = self.rate(&y, demand);
            let k2 = self.rate(&add(&y, 0.5 * h, &k1), demand);
            let k3 = self.rate(&add(&y, 0.5 * h, &k2), demand);
            let k4 = self.rate(&add(&y, h, &k3), demand);
            let combine = |h: f64| {
                let mut new = y;
                for i in 0..5 {
                    new[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
                new
            };
            let mut new = combine(h);
            if new[1] <= 0.0 {
                // Standstill inside this sub-step: on the cubic Hermite of v.
                h *= zero_fraction(y[1], k1[1], new[1], k4[1], h);
                new = combine(h);
                new[1] = 0.0;
                new[3] = 0.0;
                new[4] = 0.0;
                self.stopped = true;
            }
            self.state = new;
            t += h;
            if !self.stopped {
                self.update_modes();
            }
        }
        if self.stopped {
            self.state[1] = 0.0;
            self.state[3] = 0.0;
            self.state[4] = 0.0;
            self.sliding = [false; 2];
            self.released = [false; 2];
            let demand = self.demand(end);
            let decay = (-(end - t).max(0.0) / self.params.cylinder_time_constant).exp();
            self.state[2] = demand + (self.state[2] - demand) * decay;
            self.acceleration = 0.0;
            self.brake_force = 0.0;
            return;
        }
        let (accel, forces, _) = self.accelerations(&self.state);
        self.acceleration = accel;
        self.brake_force = forces[0] + forces[1];
    }
}

fn add(y: &[f64; 5], h: f64, k: &[f64; 5]) -> [f64; 5] {
    let mut out = *y;
    for i in 0..5 {
        out[i] += h * k[i];
    }
    out
}

/// Fraction of a sub-step at which the cubic Hermite of v through (v0, a0) and (v1, a1)
/// crosses zero (bisection).
fn zero_fraction(v0: f64, a0: f64, v1: f64, a1: f64, h: f64) -> f64 {
    let v = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * v0
            + (s3 - 2.0 * s2 + s) * h * a0
            + (-2.0 * s3 + 3.0 * s2) * v1
            + (s3 - s2) * h * a1
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if v(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

// ---------------------------------------------------------------------------------------------
// The master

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

// ---------------------------------------------------------------------------------------------
// Scenario S5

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
