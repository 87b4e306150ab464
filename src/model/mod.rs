//! The physics of `MODEL.md`: parameters, vehicle, track, contact, wheel defects, the coupled
//! system, its split into two subsystems, the static initial state and the integrator.
//!
//! Data flows one way: `params` → the subsystem equations (`vehicle`, `track`, `contact`,
//! `defects`) → a runner (`system::Monolithic`, or `split::{VehicleSubsystem, TrackSubsystem}`)
//! that owns the state and steps it with `integrator` → `outputs`.

pub mod contact;
pub mod defects;
pub mod error;
pub mod guards;
pub(crate) mod initial;
pub mod motion;
pub mod numerics;
pub mod outputs;
pub mod params;
pub mod scenarios;
mod shift;
pub mod signal;
pub(crate) mod simd;
pub mod split;
pub mod system;
#[cfg(test)]
mod test_values;
pub mod track;
pub mod trajectory;
pub mod vehicle;
pub mod window;

pub use error::ModelError;
pub use motion::Motion;
pub use outputs::{BodyOutputs, ContactOutputs, Outputs, VehicleWheelOutputs, WheelOutputs};
pub use params::{Flat, ParameterError, Parameters};
pub use scenarios::Scenario;
pub use signal::InputSignal;
pub use system::Monolithic;
pub use track::{SleeperProbe, SleeperResponse};

/// The paths of the time integration under its earlier name, for code written against them
/// (`numerics` is where the integration lives).
pub mod integrator {
    pub use super::numerics::{integrate, OdeSystem, Rk4, Stepper, Steps};
    pub use super::signal::InputSignal;
}
