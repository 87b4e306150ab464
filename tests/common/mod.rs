//! Shared helpers of the Rust tests: a plain dense evaluation of MODEL.md's track sums (the
//! oracle for the fast block-diagonal path) and a split co-simulation loop on the library.
#![allow(dead_code)]

use railvti::model::params::{Parameters, TrackParams};
use railvti::model::split::{TrackSubsystem, VehicleSubsystem};
use railvti::model::track::PhysicalTrackState;
use railvti::model::vehicle::Vehicle;
use railvti::model::InputSignal;
use railvti::model::{ModelError, Monolithic};
use std::f64::consts::PI;

/// MODEL.md "Track" evaluated literally, in physical coordinates, with O(N·K) sums.
pub fn dense_track_rate(
    p: &TrackParams,
    s: &PhysicalTrackState,
    loads: &[(f64, f64)],
) -> PhysicalTrackState {
    let (n, k_modes) = (p.sleeper_count, p.mode_count);
    let l = p.rail_length();
    let phi = |k: usize, x: f64| (k as f64 * PI * x / l).sin();
    let x_sleeper = |i: usize| i as f64 * p.sleeper_spacing;
    let rail_at = |q: &[f64], i: usize| -> f64 {
        (1..=k_modes).map(|k| phi(k, x_sleeper(i)) * q[k - 1]).sum()
    };
    let mut pad = vec![0.0; n];
    let mut sleeper_acc = vec![0.0; n];
    let mut ballast_acc = vec![0.0; n];
    for i in 1..=n {
        let (ws, wb) = (s.sleepers[i - 1], s.ballast[i - 1]);
        let (vs, vb) = (s.sleeper_rates[i - 1], s.ballast_rates[i - 1]);
        let pad_i = p.pad_stiffness * (rail_at(&s.rail_modes, i) - ws)
            + p.pad_damping * (rail_at(&s.rail_mode_rates, i) - vs);
        let ballast_i = p.ballast_stiffness * (ws - wb) + p.ballast_damping * (vs - vb);
        let neighbour = |values: &[f64], j: isize| -> f64 {
            if j < 1 || j as usize > n {
                0.0
            } else {
                values[j as usize - 1]
            }
        };
        let ii = i as isize;
        let shear = p.ballast_shear_stiffness
            * (2.0 * wb - neighbour(&s.ballast, ii - 1) - neighbour(&s.ballast, ii + 1))
            + p.ballast_shear_damping
                * (2.0 * vb
                    - neighbour(&s.ballast_rates, ii - 1)
                    - neighbour(&s.ballast_rates, ii + 1));
        pad[i - 1] = pad_i;
        sleeper_acc[i - 1] = (pad_i - ballast_i) / p.sleeper_mass;
        ballast_acc[i - 1] =
            (ballast_i - p.subgrade_stiffness * wb - p.subgrade_damping * vb - shear)
                / p.ballast_mass;
    }
    let rail_acc = (1..=k_modes)
        .map(|k| {
            let omega_sq = p.rail_mode_frequency(k).powi(2);
            let wheels: f64 = loads.iter().map(|&(x, f)| f * phi(k, x)).sum();
            let pads: f64 = (1..=n).map(|i| pad[i - 1] * phi(k, x_sleeper(i))).sum();
            -omega_sq * s.rail_modes[k - 1] + 2.0 / (p.rail_mass_per_length * l) * (wheels - pads)
        })
        .collect();
    PhysicalTrackState {
        rail_modes: s.rail_mode_rates.clone(),
        sleepers: s.sleeper_rates.clone(),
        ballast: s.ballast_rates.clone(),
        rail_mode_rates: rail_acc,
        sleeper_rates: sleeper_acc,
        ballast_rates: ballast_acc,
    }
}

/// A deterministic pseudo-random sequence in [-1, 1) (no external crate needed for this).
pub struct Lcg(pub u64);

impl Lcg {
    pub fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// How the split pair is coupled at each communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Coupling {
    /// Vehicle first with the contact force extrapolated by the track's force rate, then the
    /// track with the tread displacement interpolated between the vehicle's old and new values.
    GaussSeidelInterpolated,
    /// Vehicle first with the force held, then the track with the new tread held.
    GaussSeidelHeld,
}

/// Contact forces of the split run at every communication point.
pub struct SplitRun {
    pub times: Vec<f64>,
    pub contact: Vec<[f64; 2]>,
}

/// Runs the split subsystems of `params` for `duration` at communication step `step`.
pub fn run_split(
    params: &Parameters,
    duration: f64,
    step: f64,
    coupling: Coupling,
) -> Result<SplitRun, ModelError> {
    params.validate()?;
    let speed = params.speed;
    let loads = Vehicle::new(&params.vehicle).static_wheel_loads(0.0);
    let x0 = params.vehicle.initial_position;
    let positions = [x0, x0 - params.vehicle.wheelbase()];
    let mut track = TrackSubsystem::new(
        &params.track,
        &params.contact,
        &params.solver,
        loads,
        positions,
        speed,
        None,
    )?;
    let tread = track.static_tread();
    let profiles = [0, 1].map(|j| {
        railvti::model::defects::WheelProfile::new(
            &params.wheel_flats[j],
            params.vehicle.wheel_radius,
        )
    });
    let centres = [
        tread[0] + profiles[0].depth(0.0),
        tread[1] + profiles[1].depth(0.0),
    ];
    let mut vehicle = VehicleSubsystem::new(
        &params.vehicle,
        &params.wheel_flats,
        speed,
        params.solver.max_step,
        centres,
        track.static_tread_rates(speed),
    )?;
    let mut run = SplitRun {
        times: vec![0.0],
        contact: vec![track.contact_forces()],
    };
    let steps = (duration / step).round() as usize;
    for n in 1..=steps {
        let end = n as f64 * step;
        let h = end - vehicle.time();
        let force = track.contact_forces();
        let force_rate = match coupling {
            Coupling::GaussSeidelInterpolated => {
                track.contact_force_rates(vehicle.tread_velocities(), speed)
            }
            Coupling::GaussSeidelHeld => [0.0; 2],
        };
        let old_tread = vehicle.tread_displacements();
        let old_positions = vehicle.wheel_positions();
        vehicle.advance(
            end,
            [0, 1].map(|j| InputSignal::linear(force[j], force_rate[j])),
            InputSignal::held(speed),
        )?;
        let new_tread = vehicle.tread_displacements();
        let tread_signal = [0, 1].map(|j| match coupling {
            Coupling::GaussSeidelInterpolated => {
                InputSignal::linear(old_tread[j], (new_tread[j] - old_tread[j]) / h)
            }
            Coupling::GaussSeidelHeld => InputSignal::held(new_tread[j]),
        });
        track.advance(
            end,
            tread_signal,
            [0, 1].map(|j| InputSignal::linear(old_positions[j], speed)),
        )?;
        track.set_inputs(new_tread, vehicle.wheel_positions());
        run.times.push(end);
        run.contact.push(track.contact_forces());
    }
    Ok(run)
}

/// Contact forces of the monolithic run at every communication point.
pub fn run_monolithic(
    params: &Parameters,
    duration: f64,
    step: f64,
) -> Result<SplitRun, ModelError> {
    let mut model = Monolithic::new(params)?;
    let contact = |m: &Monolithic| {
        let o = m.outputs();
        [o.wheels[0].contact_force, o.wheels[1].contact_force]
    };
    let mut run = SplitRun {
        times: vec![0.0],
        contact: vec![contact(&model)],
    };
    let steps = (duration / step).round() as usize;
    for n in 1..=steps {
        let end = n as f64 * step;
        model.advance(end, InputSignal::held(params.speed))?;
        run.times.push(end);
        run.contact.push(contact(&model));
    }
    Ok(run)
}

pub fn peak(run: &SplitRun, wheel: usize) -> f64 {
    run.contact
        .iter()
        .map(|c| c[wheel])
        .fold(f64::MIN, f64::max)
}
