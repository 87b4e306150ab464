//! Model parameters (MODEL.md "Table 1" and "Scenarios") and their validation.
//!
//! JSON field names are the structured names of the FMU variables (`vehicle.carBodyMass`, …), so
//! a validation message that names `vehicle.carBodyMass` points both to the JSON key and to the
//! FMU parameter.

mod checks;
mod consist;
mod contact;
mod defect_file;
mod detector;
mod flats;
pub mod limits;
mod polygons;
mod profile;
mod solver;
mod supports;
mod track;
mod vehicle;

pub(crate) use checks::{finite as validate_finite, positive_at_most};
pub use checks::{validate_acceleration, validate_on_track, ParameterError};
pub use consist::{Car, Consist, ConsistParameters, WagonBody, MAX_CARS, WINDOW_MARGIN};
pub use contact::{validate_hertz_coefficient, ContactParams};
pub use defect_file::{DefectFile, DefectFileError, DefectFileProblem, DEFECT_COLUMNS};
pub use detector::{Detector, DEFAULT_GAUGE_OFFSET, MAX_CRIBS};
pub use flats::{validate_flats, Flat, MAX_FLATS_PER_WHEEL};
pub use polygons::{validate_polygons, Polygon, MAX_POLYGONS_PER_WHEEL, MAX_POLYGON_ORDER};
pub use profile::{ProfileSpectrum, TrackProfile, MAX_PROFILE_SCALE, PROFILE_WAVELENGTH_LIMITS};
pub use solver::{validate_max_step, SolverMethod, SolverParams, MIN_MAX_STEP};
pub use supports::{SupportDefect, MAX_GAP, MAX_LINE_SLEEPER};
pub use track::{
    check_defect, validate_defect_step, validate_defects, DefectProblem, TrackParams, MAX_MODES,
    MAX_RK4_OMEGA_STEP, MAX_SLEEPERS,
};
pub use vehicle::VehicleParams;

use checks::{at_most, finite};
use serde::{Deserialize, Serialize};

/// Standard gravity (MODEL.md "Conventions").
pub const GRAVITY: f64 = 9.81;

/// Everything the coupled model needs. Its `Default` is scenario S1 on Table 1
/// (`Scenario::S1.parameters()`, implemented beside the scenarios).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Parameters {
    pub vehicle: VehicleParams,
    pub track: TrackParams,
    pub contact: ContactParams,
    /// Flats of the front (index 0) and rear (index 1) wheel.
    pub wheel_flats: [Vec<Flat>; 2],
    /// Polygon orders of the front (index 0) and rear (index 1) wheel (MODEL.md "Real track").
    #[serde(default, skip_serializing_if = "no_polygons")]
    pub wheel_polygons: [Vec<Polygon>; 2],
    /// Speed at t = 0 (m/s), used for the quasi-static moving start.
    pub speed: f64,
    /// Forward acceleration at t = 0 (m/s², negative when braking): the static equilibrium
    /// and the moving start hold the load transfer of a constant acceleration.
    #[serde(default)]
    pub acceleration: f64,
    /// Slip velocity `v − ω_j R` of each wheel at t = 0 (m/s): its flat's phase in the moving
    /// start (MODEL.md "Wheel rotation").
    #[serde(default)]
    pub slip: [f64; 2],
    pub solver: SolverParams,
}

impl Parameters {
    /// Rejects any parameter set the model cannot run, naming the parameter.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.vehicle.validate()?;
        self.track.validate()?;
        validate_hertz_coefficient(self.contact.hertz_coefficient)?;
        finite("speed", self.speed)?;
        validate_acceleration(self.acceleration)?;
        for (j, slip) in self.slip.iter().enumerate() {
            finite(&format!("wheel[{}].slipVelocity", j + 1), *slip)?;
            at_most(
                &format!("wheel[{}].slipVelocity", j + 1),
                slip.abs(),
                limits::SLIP_VELOCITY,
                "m/s",
            )?;
        }
        self.solver.validate(&self.track)?;
        let circumference = self.vehicle.wheel_circumference();
        for (index, flats) in self.wheel_flats.iter().enumerate() {
            validate_flats(index + 1, flats, circumference)?;
        }
        for (index, polygons) in self.wheel_polygons.iter().enumerate() {
            validate_polygons(index + 1, polygons, self.vehicle.wheel_radius)?;
        }
        validate_on_track(
            "vehicle.initialPosition",
            self.vehicle.initial_position,
            self.vehicle.wheelbase(),
            self.track.rail_length(),
        )
    }
}

fn no_polygons(polygons: &[Vec<Polygon>; 2]) -> bool {
    polygons.iter().all(Vec::is_empty)
}

impl From<&Parameters> for ConsistParameters {
    /// The quarter car of `params` as a consist of one car.
    fn from(params: &Parameters) -> Self {
        ConsistParameters {
            consist: Consist::quarter_car(&params.vehicle, &params.wheel_flats)
                .with_polygons(&params.wheel_polygons),
            initial_position: params.vehicle.initial_position,
            track: params.track.clone(),
            contact: params.contact.clone(),
            speed: params.speed,
            acceleration: params.acceleration,
            slip: params.slip.to_vec(),
            solver: params.solver.clone(),
        }
    }
}
