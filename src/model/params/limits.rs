//! Upper plausibility limits: orders of magnitude beyond any railway vehicle or track, so
//! that an absurd value is refused early, by name, instead of surfacing later as a divergence.

/// kg (any single mass of the model).
pub const MASS: f64 = 1e6;
/// kg·m².
pub const INERTIA: f64 = 1e6;
/// N/m (suspension, pad, ballast, shear, subgrade).
pub const STIFFNESS: f64 = 1e11;
/// N·s/m.
pub const DAMPING: f64 = 1e8;
/// m (wheel distances from the bogie centre, sleeper spacing).
pub const LENGTH: f64 = 20.0;
/// m.
pub const WHEEL_RADIUS: f64 = 2.0;
/// m (pivot and bogie centre heights above the axles).
pub const HEIGHT: f64 = 5.0;
/// m/s² (a forward acceleration: ten times anything adhesion allows).
pub const ACCELERATION: f64 = 30.0;
/// kg/m.
pub const RAIL_MASS_PER_LENGTH: f64 = 1e4;
/// N·m².
pub const BENDING_STIFFNESS: f64 = 1e10;
/// N/m^1.5.
pub const HERTZ_COEFFICIENT: f64 = 1e13;
/// N (a static wheel load).
pub const WHEEL_LOAD: f64 = 1e7;
/// m/s (a slip velocity `v − ω_j R`: a wheel cannot slide faster than any train runs).
pub const SLIP_VELOCITY: f64 = 200.0;
