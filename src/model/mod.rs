//! The physics of `MODEL.md`: parameters, vehicle, track, contact, wheel defects, the coupled
//! system, its split into two subsystems, the static initial state and the integrator.
//!
//! Data flows one way: `params` → the subsystem equations (`vehicle`, `track`, `contact`,
//! `defects`) → a runner (`system::Monolithic`, or `split::{VehicleSubsystem, TrackSubsystem}`)
//! that owns the state and steps it with `integrator` → `outputs`.

pub mod contact;
pub mod defects;
pub mod error;
pub mod exponential;
pub mod guards;
pub(crate) mod initial;
pub mod integrator;
pub mod motion;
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
