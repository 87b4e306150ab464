//! Errors of the model: bad parameters, bad inputs, a wheel leaving the track, divergence.

use super::params::ParameterError;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter the model cannot run with.
    Parameter(ParameterError),
    /// An input or argument that cannot be used (NaN speed, time going backwards, …).
    Input(String),
    /// A wheel reached a rail support: the modelled track ends there.
    LeftTrack {
        time: f64,
        wheel: usize,
        position: f64,
        rail_length: f64,
    },
    /// The solution became NaN, infinite or absurd.
    Diverged { time: f64, what: String },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parameter(e) => write!(f, "{e}"),
            ModelError::Input(message) => write!(f, "{message}"),
            ModelError::LeftTrack {
                time,
                wheel,
                position,
                rail_length,
            } => write!(
                f,
                "at t = {time:.6} s wheel {wheel} reached x = {position:.4} m, outside the \
                 modelled rail (0 to {rail_length} m); lengthen the track (track.sleeperCount) \
                 or shorten the run"
            ),
            ModelError::Diverged { time, what } => write!(
                f,
                "the solution diverged at t = {time:.6} s ({what}); reduce solver.maxStep or \
                 check the parameters"
            ),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParameterError> for ModelError {
    fn from(e: ParameterError) -> Self {
        ModelError::Parameter(e)
    }
}
