//! The rail-top profile `η(x)` of MODEL.md "Real track" (m, positive down: a dip), which enters
//! the contact as `P_j = C_H max(0, w_wj − w_r(x_j) − η(x_j) − r_j(s_j))^{3/2}`:
//! a measured profile (`measured`: points from a file, piecewise linear, zero outside) or a
//! profile generated from a spectrum by seed (`generated`, over `spectrum`).
//!
//! Made for an integrator: `prepare(x_min, x_max)` (`&mut`, between steps) readies what the
//! wheels will need over the next step, and `eta` / `eta_and_slope` (`&self`, inside the
//! right-hand side) cost a few tens of instructions. The value at `x` depends on `x` and the
//! parameters alone, never on what was prepared or evaluated before.

pub mod bspline;
pub mod error;
pub mod generated;
pub mod measured;
pub mod spectrum;
pub mod splitmix;

pub use error::{FileProblem, ProfileError, ProfileFileError};
pub use generated::{GeneratedProfile, SpectrumSettings};
pub use measured::MeasuredProfile;
pub use spectrum::Spectrum;
