//! Time integration: one stepping interface (`Stepper`) over first-order systems
//! (`OdeSystem`), the one loop that covers a span with a scheme's steps (`integrate`), and the
//! two schemes: classical RK4 (`Rk4`, any system) and the exponential Runge–Kutta scheme
//! (`exponential`, a track with its contact forcing), chosen per run by `TrackScheme`.
//!
//! `Rk4` over any `OdeSystem` is public so that a small system outside the model (a brake, a
//! test oscillator) can be stepped by the library's scheme: implement `OdeSystem`, then call
//! `Stepper::step` or `integrate`.

pub mod exponential;
mod rk4;
mod scheme;
mod stepping;

pub use rk4::Rk4;
pub use scheme::TrackScheme;
pub use stepping::{integrate, OdeSystem, Stepper, Steps};
