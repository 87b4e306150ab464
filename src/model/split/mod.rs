//! The model split into two subsystems that each own their state and step on their own
//! (the basis of Vehicle.fmu and Track.fmu).
//!
//! - `VehicleSubsystem` takes the two contact forces and the motion (speed, acceleration, slip
//!   velocities), and gives the wheel tread displacements `w_wj − r_j(s_j)` (wheel centre minus
//!   defect depth at the contact point) and the wheel positions.
//! - `TrackSubsystem` takes the tread displacements and the wheel positions, and gives the
//!   contact forces `P_j = C_H·max(0, u_j − w_r(x_j))^{3/2}`.
//!
//! Over a step every input is the polynomial of an `InputSignal`: held, linear, or quadratic.

mod track_subsystem;
mod vehicle_subsystem;

pub use track_subsystem::TrackSubsystem;
pub use vehicle_subsystem::VehicleSubsystem;
