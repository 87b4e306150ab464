//! The scheme a system holding a track is stepped by, as `solver.method` chooses.

use super::exponential::{ContactForcing, ExponentialStepper};
use super::rk4::Rk4;
use super::stepping::{OdeSystem, Stepper, Steps};
use crate::model::error::ModelError;
use crate::model::params::{ParameterError, SolverMethod};
use crate::model::track::Track;

/// RK4 or the exponential scheme, for a state of explicit states followed by a track.
#[derive(Debug, Clone)]
pub enum TrackScheme {
    Rk4(Rk4),
    Exponential(Box<ExponentialStepper>),
}

impl TrackScheme {
    /// The scheme of `method` for `track` with `explicit_len` states (the vehicle's) before the
    /// track in the state vector and `wheels` contact forces on it, stepping at most
    /// `max_step`. Refused (naming `solver.method`) when the exponential scheme's propagators
    /// are not finite.
    pub fn new(
        method: SolverMethod,
        track: &Track,
        explicit_len: usize,
        wheels: usize,
        max_step: f64,
    ) -> Result<Self, ModelError> {
        match method {
            SolverMethod::Rk4 => Ok(TrackScheme::Rk4(Rk4::new(explicit_len + track.state_len()))),
            SolverMethod::Exponential => {
                ExponentialStepper::with_wheels(track, explicit_len, wheels, max_step)
                    .map(|stepper| TrackScheme::Exponential(Box::new(stepper)))
                    .map_err(|message| {
                        ModelError::Parameter(ParameterError {
                            parameter: "solver.method".into(),
                            message,
                        })
                    })
            }
        }
    }
}

impl<S: ContactForcing + OdeSystem> Stepper<S> for TrackScheme {
    fn step(&mut self, system: &mut S, time: f64, state: &mut [f64], step: f64) {
        match self {
            TrackScheme::Rk4(rk4) => rk4.step(system, time, state, step),
            TrackScheme::Exponential(exponential) => exponential.step(system, time, state, step),
        }
    }

    fn step_between(&mut self, system: &mut S, time: f64, end: f64, state: &mut [f64], step: f64) {
        match self {
            TrackScheme::Rk4(rk4) => rk4.step_between(system, time, end, state, step),
            TrackScheme::Exponential(exponential) => {
                exponential.step_between(system, time, end, state, step)
            }
        }
    }

    fn steps(&mut self, span: f64, max_step: f64) -> Result<Steps, String> {
        match self {
            TrackScheme::Rk4(rk4) => Stepper::<S>::steps(rk4, span, max_step),
            TrackScheme::Exponential(exponential) => {
                Stepper::<S>::steps(&mut **exponential, span, max_step)
            }
        }
    }

    fn after_span(&mut self, system: &mut S, time: f64) {
        match self {
            TrackScheme::Rk4(rk4) => rk4.after_span(system, time),
            TrackScheme::Exponential(exponential) => exponential.after_span(system, time),
        }
    }
}
