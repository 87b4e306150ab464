//! Time integration: one stepping interface (`Stepper`) over first-order systems
//! (`OdeSystem`), the one loop that covers a span with a scheme's steps (`integrate`), and the
//! two schemes: classical RK4 (`Rk4`, any system) and the exponential Runge–Kutta scheme
//! (`exponential`, a track with its contact forcing), chosen per run by `TrackScheme`.
//!
//! `Rk4` over any `OdeSystem` is public so that a small system outside the model (a brake, a
//! test oscillator) is stepped by the library's scheme: implement `OdeSystem`, then call
//! `Stepper::step` (or `integrate` over a span).
//!
//! ```
//! use railvti::model::numerics::{OdeSystem, Rk4, Stepper};
//!
//! /// A unit mass on a unit spring: `ẍ = −x`.
//! struct Oscillator;
//!
//! impl OdeSystem for Oscillator {
//!     fn derivative(&mut self, _time: f64, state: &[f64], rate: &mut [f64]) {
//!         rate[0] = state[1];
//!         rate[1] = -state[0];
//!     }
//! }
//!
//! let (mut state, mut rk4, step) = ([1.0, 0.0], Rk4::new(2), 1e-3);
//! for i in 0..1000 {
//!     rk4.step(&mut Oscillator, i as f64 * step, &mut state, step);
//! }
//! // x(1 s) = cos 1, to the scheme's fourth order.
//! assert!((state[0] - 1f64.cos()).abs() < 1e-12);
//! ```

pub mod exponential;
mod rk4;
mod scheme;
mod stepping;

pub use rk4::Rk4;
pub use scheme::TrackScheme;
pub use stepping::{integrate, OdeSystem, Stepper, Steps};
