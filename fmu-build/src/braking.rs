//! A brake model and the master that couples it to our FMUs (scenario S5, braking over a
//! flat). The model is the Rust twin of `examples/brake/BrakeModel.py` (the pythonfmu FMU that
//! stands for a supplier's model, which a Rust host cannot load): the same equations, the
//! same parameters and defaults, so `fmu-build run S5` and `examples/python/braking.py` give
//! the same stopping distance. The twin steps with the library's RK4; the Python model, which
//! runs in a Python host, has its own.
//!
//! - longitudinal dynamics of the car's share of mass `mass`, each wheel's rotating inertia
//!   as an equivalent mass `wheel_rotating_mass` = J_w/R²: `mass·dv/dt = −Σ F_j`,
//!   `wheel_rotating_mass·d(ω_j R)/dt = F_j − B_j` (F_j the rail's force, B_j the brake's);
//! - brake demand `(mass + 2·wheel_rotating_mass)·demand_deceleration` from `brake_start`,
//!   through a first-order brake-cylinder lag, shared equally by the two wheels;
//! - adhesion: a rolling wheel transmits `B_j + wheel_rotating_mass·dv/dt` up to `μ P_j`,
//!   beyond it the wheel slides and transmits `μ P_j`;
//! - wheel-slide protection: brake released while the slip exceeds `release_slip`, reapplied
//!   below `reapply_slip`;
//! - standstill: the brake holds the car.
//!
//! `brake_model` holds the model, `run` the master and the histories of a run, `s5` the
//! scenario and its report.

mod brake_model;
mod run;
mod s5;

pub use brake_model::{analytic_stop, BrakeModel, BrakeParams};
pub use run::{run_braking, BrakingRun, Passage, VehicleSide};
pub use s5::{constant_speed_peak, run_s5, s5_parameters, s5_report, S5_AFTER_STANDSTILL};
