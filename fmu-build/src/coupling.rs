//! The coupling schemes of the split pair: how Vehicle.fmu and Track.fmu exchange their
//! coupling variables at a communication step. The explicit schemes are here, the strong
//! (iterative) one in `strong`; a [`Coupling`] is a scheme with what it keeps from step to
//! step, owned by the run loop.

use crate::pair::SplitPair;
use crate::strong::{self, IterationStats, IterativeMemory, TreadInput};

/// How the two FMUs exchange their coupling variables at a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// Gauss–Seidel, vehicle first: the vehicle gets the contact force with the track's force
    /// rate, the track gets the vehicle's tread interpolated between its old and new values.
    Recommended,
    /// Gauss–Seidel with held values: vehicle with the old force, track with the new tread.
    GaussSeidel,
    /// Both step from the old exchanged values, held.
    Jacobi,
    /// Strong coupling: each step is repeated from saved FMU states until the contact forces
    /// and treads at its end agree (quasi-Newton on the end forces; the force input on the
    /// quadratic through the last three exchanges, the tread input on the quadratic through
    /// its start and end values with the vehicle's end tread rate as slope; see [`strong`]).
    Iterative,
    /// [`Scheme::Iterative`] with Track's tread input also on the quadratic through the
    /// previous, current and new treads (instead of the vehicle's end tread rate as slope):
    /// the literal three-point scheme, kept for comparison.
    IterativeThreePoint,
}

impl Scheme {
    pub const ALL: [Scheme; 5] = [
        Scheme::Recommended,
        Scheme::GaussSeidel,
        Scheme::Jacobi,
        Scheme::Iterative,
        Scheme::IterativeThreePoint,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Scheme::Recommended => "recommended",
            Scheme::GaussSeidel => "gauss-seidel",
            Scheme::Jacobi => "jacobi",
            Scheme::Iterative => "iterative",
            Scheme::IterativeThreePoint => "iterative-three-point",
        }
    }

    pub fn from_name(name: &str) -> Option<Scheme> {
        Scheme::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name))
    }
}

/// A scheme with its memory between steps (the iterative scheme's saved FMU states, last
/// exchange and compliance estimate), owned by the loop that runs the pair.
pub struct Coupling {
    pub scheme: Scheme,
    memory: IterativeMemory,
}

impl Coupling {
    pub fn new(scheme: Scheme) -> Coupling {
        Coupling {
            scheme,
            memory: IterativeMemory::default(),
        }
    }

    /// One communication step `[time, time + h]` of `pair` with `speed` (value at `time`,
    /// rate).
    pub fn step(
        &mut self,
        pair: &SplitPair,
        time: f64,
        h: f64,
        speed: (f64, f64),
    ) -> Result<(), String> {
        match self.scheme {
            Scheme::Iterative => {
                strong::step(pair, &mut self.memory, TreadInput::EndSlope, time, h, speed)
            }
            Scheme::IterativeThreePoint => strong::step(
                pair,
                &mut self.memory,
                TreadInput::ThreePoint,
                time,
                h,
                speed,
            ),
            explicit => pair.step(explicit, time, h, speed),
        }
    }

    /// Fixed-point iterations of every iterative step so far.
    pub fn iteration_stats(&self) -> Option<IterationStats> {
        IterationStats::of(&self.memory.iterations)
    }
}

impl SplitPair {
    /// One communication step `[time, time + h]` of an explicit scheme (recommended,
    /// Gauss–Seidel, Jacobi) with `speed` (value at `time`, rate).
    pub fn step(&self, scheme: Scheme, time: f64, h: f64, speed: (f64, f64)) -> Result<(), String> {
        for (fmu, vr) in [
            (&self.vehicle, &self.vehicle_speed),
            (&self.track, &self.track_speed),
        ] {
            fmu.set_reals(vr, &[speed.0])?;
            fmu.set_input_derivatives(vr, 1, &[speed.1])?;
        }
        let old_tread = self.vehicle.get_reals(&self.vehicle_tread)?;
        let old_position = self.vehicle.get_reals(&self.vehicle_position)?;
        // Vehicle's contact inputs already hold Track's forces for this point.
        if scheme == Scheme::Recommended {
            let rates = self.track.output_rates(&self.track_contact)?;
            self.vehicle
                .set_input_derivatives(&self.vehicle_contact, 1, &rates)?;
        }
        match scheme {
            Scheme::Recommended | Scheme::GaussSeidel => {
                self.vehicle.do_step(time, h)?;
                let new_tread = self.vehicle.get_reals(&self.vehicle_tread)?;
                if scheme == Scheme::Recommended {
                    // Starts at the old tread, ends at the new one.
                    self.track
                        .set_reals(&self.track_tread, &self.shifted(&old_tread))?;
                    let slope: Vec<f64> =
                        (0..2).map(|j| (new_tread[j] - old_tread[j]) / h).collect();
                    self.track
                        .set_input_derivatives(&self.track_tread, 1, &slope)?;
                } else {
                    self.track
                        .set_reals(&self.track_tread, &self.shifted(&new_tread))?;
                }
                // Positions are the kinematic start of the step; Track advances them with speed.
                self.track.set_reals(&self.track_position, &old_position)?;
                self.track.do_step(time, h)?;
            }
            Scheme::Jacobi => {
                // Track's inputs hold the old tread and positions since the last exchange.
                self.vehicle.do_step(time, h)?;
                self.track.do_step(time, h)?;
            }
            // They keep memory from step to step: `Coupling::step`.
            Scheme::Iterative | Scheme::IterativeThreePoint => {
                return Err(format!(
                    "the {} scheme keeps memory between steps: step it with a Coupling",
                    scheme.name()
                ))
            }
        }
        // Exchange at the new point: Track's contact force reacts to the new tread at once.
        let new_tread = self.vehicle.get_reals(&self.vehicle_tread)?;
        let new_position = self.vehicle.get_reals(&self.vehicle_position)?;
        self.track
            .set_reals(&self.track_tread, &self.shifted(&new_tread))?;
        self.track.set_reals(&self.track_position, &new_position)?;
        let forces = self.track.get_reals(&self.track_contact)?;
        self.vehicle.set_reals(&self.vehicle_contact, &forces)
    }
}
