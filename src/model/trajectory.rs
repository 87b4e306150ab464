//! The transactional trajectory every runner steps with: a state vector, its clock and the
//! scheme that steps it.

use super::error::ModelError;
use super::guards::{check_finite, check_span, Watched};
use super::numerics::{integrate, OdeSystem, Stepper};
use super::simd::CodePath;

/// A state vector with its clock, stepped as a transaction: a call of `advance` either reaches
/// its end with every step checked, or fails and leaves state and clock as they were (so a host
/// may retry or roll back, FMI 2.0 §4.2.2 `fmi2DoStep` returning `fmi2Error`). The runners of the
/// monolithic model and of both subsystems step through it.
#[derive(Debug, Clone)]
pub struct Trajectory<T> {
    state: Vec<f64>,
    time: f64,
    /// The scheme the state is stepped by.
    stepper: T,
    max_step: f64,
    /// The state at the start of the running call, restored if it fails (kept to reuse its
    /// storage: no allocation per call).
    backup: Vec<f64>,
    /// The code path of the checks after every step.
    path: CodePath,
}

impl<T> Trajectory<T> {
    /// `state` at t = 0, stepped by `stepper` in steps of at most `max_step`.
    pub fn new(state: Vec<f64>, max_step: f64, stepper: T) -> Self {
        Trajectory {
            stepper,
            backup: Vec::with_capacity(state.len()),
            state,
            time: 0.0,
            max_step,
            path: CodePath::detected(),
        }
    }

    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// The state, for a caller that replaces it whole (same length, checked by the caller).
    pub fn state_mut(&mut self) -> &mut [f64] {
        &mut self.state
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    pub fn max_step(&self) -> f64 {
        self.max_step
    }

    /// The code path of the checks (for a runner's own checks of a state).
    pub fn path(&self) -> CodePath {
        self.path
    }

    /// The span from now to `end`, if the integrator can cover it in one call.
    pub fn span_to(&self, end: f64) -> Result<f64, ModelError> {
        check_span(self.time, end, self.max_step)
    }

    /// Steps `system` from now to exactly `end`, checking after every step that the state is
    /// finite and the `watched` values physical. Returns the span covered; on error the state
    /// and the clock are those of the start of the call.
    pub fn advance<S: OdeSystem, Name: std::fmt::Display>(
        &mut self,
        system: &mut S,
        end: f64,
        watched: &[Watched<Name>],
    ) -> Result<f64, ModelError>
    where
        T: Stepper<S>,
    {
        self.span_to(end)?;
        self.backup.clear();
        self.backup.extend_from_slice(&self.state);
        let (start, mut time) = (self.time, self.time);
        let path = self.path;
        let result = integrate(
            &mut self.stepper,
            system,
            &mut time,
            &mut self.state,
            end,
            self.max_step,
            |t, state| check_finite(path, t, state, watched),
        );
        match result {
            Ok(()) => {
                self.time = time;
                Ok(time - start)
            }
            Err(error) => {
                self.state.copy_from_slice(&self.backup);
                Err(error)
            }
        }
    }
}
