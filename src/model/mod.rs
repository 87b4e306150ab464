//! The physics of `MODEL.md`: parameters, vehicle, track, contact, wheel defects, the
//! travelling window, the time integration, and the runners that own a state and step it: the
//! coupled system and its split into two subsystems. It knows nothing of FMI.
//!
//! # Layers
//! Data flows one way: parameters and inputs → the equations of the physics → a scheme that
//! steps them → a runner that owns the state and reports its outputs. The modules stand in
//! layers along that flow; each uses only modules of its own layer or of the layers below it,
//! no modules use each other in a circle, and none names this module's re-exports, which are
//! for the code outside (`tests/architecture.rs` checks all three against this list):
//!
//! 0. `params`, `error`, `signal`, `simd`, `outputs`, `test_values`: the parameters with
//!    their defaults, limits and errors, the model's errors, the input signals of a step, the
//!    one CPU dispatch (the code path detected once and handed down to every vectorised
//!    routine), the records the model reports, reproducible test inputs.
//! 1. `guards`, `motion`, `scenarios`: the checks of spans, inputs and states, the motion
//!    inputs of a step (speed, acceleration, slip), the scenarios of MODEL.md.
//! 2. `vehicle`, `wagon`, `consist`, `contact`, `defects`, `polygon`, `rail_profile`, `rail_top`, `track`, `shift`, `window`, `initial`:
//!    the physics — the quarter car, the wagon, a vehicle made of cars, the Hertz contact, the
//!    wheel flats, out-of-round wheels, the rail-top profile and how a runner reads it on the line, the track in its block basis
//!    (with what a detector's crib circuits read on the modal rail, `track::DetectorProbe`), the
//!    change of basis of a window shift, the travelling window, the quasi-static moving start.
//! 3. `numerics`: the stepping interface every scheme implements (`Stepper` over an
//!    `OdeSystem`), the one loop over a span, RK4 and the exponential scheme.
//! 4. `trajectory`: a state, its clock and its scheme, stepped as a transaction.
//! 5. `system`, `split`: the runners — the coupled model (`system::Monolithic`) and the two
//!    subsystems (`split::{VehicleSubsystem, TrackSubsystem}`); a detector's readings need the
//!    state and the right-hand side, so the runner hands them to the track's probe.

pub mod consist;
pub mod contact;
pub mod defects;
pub mod error;
pub mod guards;
pub(crate) mod initial;
pub mod motion;
pub mod numerics;
pub mod outputs;
pub mod params;
pub mod polygon;
pub mod rail_profile;
pub(crate) mod rail_top;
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
pub mod wagon;
pub mod window;

pub use error::ModelError;
pub use motion::{ConsistMotion, Motion};
pub use outputs::{
    BodyOutputs, BogieOutputs, CarOutputs, ConsistOutputs, ContactOutputs, Outputs,
    VehicleConsistOutputs, VehicleWheelOutputs, WheelOutputs,
};
pub use params::{
    Car, Consist, ConsistParameters, Detector, Flat, ParameterError, Parameters, WagonBody,
};
pub use scenarios::{Scenario, WagonScenario};
pub use signal::InputSignal;
pub use system::Monolithic;
pub use track::{DetectorProbe, ShearMethod, SleeperProbe, SleeperResponse};

/// The paths of the time integration under its earlier name, for code written against them
/// (`numerics` is where the integration lives).
pub mod integrator {
    pub use super::numerics::{integrate, OdeSystem, Rk4, Stepper, Steps};
    pub use super::signal::InputSignal;
}
