//! Model parameters (MODEL.md "Table 1" and "Scenarios") and their validation.
//!
//! JSON field names are the structured names of the FMU variables (`vehicle.carBodyMass`, …), so
//! a validation message that names `vehicle.carBodyMass` points both to the JSON key and to the
//! FMU parameter.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::fmt;

/// Standard gravity (MODEL.md "Conventions").
pub const GRAVITY: f64 = 9.81;

/// Most flats a wheel may carry (the FMUs expose three slots per wheel).
pub const MAX_FLATS_PER_WHEEL: usize = 3;

/// Largest sleeper count accepted: 10 000 sleepers at 0.6 m is a 6 km track, far beyond any
/// wheel-flat study, and keeps the state (2·(K + 2N) values) and the cost per step bounded.
pub const MAX_SLEEPERS: usize = 10_000;

/// Largest rail mode count accepted. The integrator's stability limit (checked separately
/// against `solver.maxStep`) is usually the tighter bound.
pub const MAX_MODES: usize = 40_000;

/// Smallest `solver.maxStep` accepted (s).
pub const MIN_MAX_STEP: f64 = 1e-8;

/// Largest `ω·h` of the stiffest rail mode: classical RK4 is stable for an undamped oscillator
/// up to `ω·h = 2√2 ≈ 2.83`; we keep a margin.
pub const MAX_RK4_OMEGA_STEP: f64 = 2.5;

/// Vehicle parameters (MODEL.md "Vehicle", Table 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct VehicleParams {
    /// `M_c`, quarter car body mass (kg).
    pub car_body_mass: f64,
    /// `M_t`, bogie side frame mass (kg).
    pub bogie_mass: f64,
    /// `M_w`, wheel (half wheelset) mass (kg).
    pub wheel_mass: f64,
    /// `J_t`, bogie pitch inertia (kg·m²).
    pub bogie_pitch_inertia: f64,
    /// `K_s1` (N/m).
    pub primary_stiffness: f64,
    /// `C_s1` (N·s/m).
    pub primary_damping: f64,
    /// `K_s2` (N/m).
    pub secondary_stiffness: f64,
    /// `C_s2` (N·s/m).
    pub secondary_damping: f64,
    /// `l_f`, front wheel ahead of the bogie centre (m).
    pub front_wheel_distance: f64,
    /// `l_r`, rear wheel behind the bogie centre (m).
    pub rear_wheel_distance: f64,
    /// `R` (m).
    pub wheel_radius: f64,
    /// `x_0`, position of the front wheel at t = 0 (m).
    pub initial_position: f64,
    /// `h_p`, height of the car body's pivot on the bogie above the axles (m); 0 = no load
    /// transfer (MODEL.md "Longitudinal load transfer").
    #[serde(default)]
    pub pivot_height: f64,
    /// `h_t`, height of the bogie's centre of mass above the axles (m).
    #[serde(default)]
    pub bogie_centre_height: f64,
}

/// Track parameters (MODEL.md "Track", Table 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct TrackParams {
    /// `m_r` (kg/m).
    pub rail_mass_per_length: f64,
    /// `EI` (N·m²).
    pub rail_bending_stiffness: f64,
    /// `M_s`, half sleeper mass (kg).
    pub sleeper_mass: f64,
    /// `M_b`, ballast block mass (kg).
    pub ballast_mass: f64,
    /// `K_p` (N/m).
    pub pad_stiffness: f64,
    /// `C_p` (N·s/m).
    pub pad_damping: f64,
    /// `K_b` (N/m).
    pub ballast_stiffness: f64,
    /// `C_b` (N·s/m).
    pub ballast_damping: f64,
    /// `K_w` (N/m).
    pub ballast_shear_stiffness: f64,
    /// `C_w` (N·s/m).
    pub ballast_shear_damping: f64,
    /// `K_f` (N/m).
    pub subgrade_stiffness: f64,
    /// `C_f` (N·s/m).
    pub subgrade_damping: f64,
    /// `l_s` (m).
    pub sleeper_spacing: f64,
    /// `N`.
    pub sleeper_count: usize,
    /// `K`.
    pub mode_count: usize,
    /// `true`: the window of `N` sleepers travels with the vehicle along an unbounded line
    /// (MODEL.md "Running any distance"); `false`: the paper's fixed finite rail.
    #[serde(default = "travelling_by_default")]
    pub travelling: bool,
}

fn travelling_by_default() -> bool {
    true
}

impl TrackParams {
    /// Rail length `l = (N + 1)·l_s` between the simple supports (MODEL.md "Track").
    pub fn rail_length(&self) -> f64 {
        (self.sleeper_count as f64 + 1.0) * self.sleeper_spacing
    }

    /// Circular frequency of rail mode `k` (1-based) on its own: `√(EI/m_r)·(kπ/l)²`.
    pub fn rail_mode_frequency(&self, k: usize) -> f64 {
        let wavenumber = k as f64 * PI / self.rail_length();
        (self.rail_bending_stiffness / self.rail_mass_per_length).sqrt() * wavenumber * wavenumber
    }

    /// The largest step at which RK4 is stable with `modes` rail modes: `ω_K·h` =
    /// `MAX_RK4_OMEGA_STEP` (the bound `validate` applies to `solver.maxStep`).
    pub fn largest_rk4_step(&self, modes: usize) -> f64 {
        MAX_RK4_OMEGA_STEP / self.rail_mode_frequency(modes)
    }
}

/// Wheel–rail contact (MODEL.md "Wheel–rail contact").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ContactParams {
    /// `C_H` (N/m^1.5).
    pub hertz_coefficient: f64,
}

/// One haversine wheel flat (MODEL.md "the wheel flat").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Flat {
    /// `D` (m); 0 means no flat.
    pub depth: f64,
    /// `L` (m).
    pub length: f64,
    /// `s_0`: rolled distance at which the leading edge first reaches the rail (m).
    pub position: f64,
}

/// How the equations of motion are integrated over one step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverMethod {
    /// Classical fourth-order Runge–Kutta on the whole state (the paper's scheme); its step
    /// is bounded by the stiffest rail mode (`MAX_RK4_OMEGA_STEP`).
    #[default]
    Rk4,
    /// Fourth-order exponential Runge–Kutta: every linear track block is propagated exactly,
    /// only the contact forces (and the vehicle) are integrated, so the step is set by the
    /// contact and the flat, not by the highest rail mode.
    Exponential,
}

impl SolverMethod {
    /// Every method, in the order of their values.
    pub const ALL: [SolverMethod; 2] = [SolverMethod::Rk4, SolverMethod::Exponential];

    /// The name used in JSON and as the FMI enumeration item.
    pub const fn name(self) -> &'static str {
        match self {
            SolverMethod::Rk4 => "rk4",
            SolverMethod::Exponential => "exponential",
        }
    }

    /// The value of the FMI enumeration item (`solver.method`).
    pub const fn value(self) -> i32 {
        match self {
            SolverMethod::Rk4 => 1,
            SolverMethod::Exponential => 2,
        }
    }

    pub fn from_value(value: i32) -> Option<SolverMethod> {
        SolverMethod::ALL
            .into_iter()
            .find(|method| method.value() == value)
    }
}

/// Integration settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct SolverParams {
    /// Largest integration step (s); MODEL.md's paper uses 78 µs.
    pub max_step: f64,
    /// The integration scheme (`solver.method`).
    #[serde(default)]
    pub method: SolverMethod,
}

/// Everything the coupled model needs. Defaults: Table 1 and scenario S1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Parameters {
    pub vehicle: VehicleParams,
    pub track: TrackParams,
    pub contact: ContactParams,
    /// Flats of the front (index 0) and rear (index 1) wheel.
    pub wheel_flats: [Vec<Flat>; 2],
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

/// A parameter that cannot be used, with the structured name of the offending parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// Structured name, as in the FMUs and in the JSON form (`vehicle.carBodyMass`).
    pub parameter: String,
    pub message: String,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.parameter, self.message)
    }
}

impl std::error::Error for ParameterError {}

fn reject(parameter: impl Into<String>, message: impl Into<String>) -> ParameterError {
    ParameterError {
        parameter: parameter.into(),
        message: message.into(),
    }
}

fn finite(name: &str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(reject(
            name,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// `value > 0` and finite.
pub(crate) fn positive(name: &str, value: f64) -> Result<(), ParameterError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(reject(name, format!("must be positive, got {value}")))
    }
}

/// Upper plausibility limits: orders of magnitude beyond any railway vehicle or track, so
/// that an absurd value is refused early, by name, instead of surfacing later as a divergence.
pub mod limits {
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
}

/// `value ≤ max` (after the sign check), with the limit and its unit in the message.
pub(crate) fn at_most(name: &str, value: f64, max: f64, unit: &str) -> Result<(), ParameterError> {
    if value <= max {
        Ok(())
    } else {
        Err(reject(
            name,
            format!(
                "{value} {unit} is beyond any railway vehicle or track (at most {max:e} {unit})"
            ),
        ))
    }
}

/// `0 < value ≤ max`.
pub(crate) fn positive_at_most(
    name: &str,
    value: f64,
    max: f64,
    unit: &str,
) -> Result<(), ParameterError> {
    positive(name, value)?;
    at_most(name, value, max, unit)
}

/// `0 ≤ value ≤ max`.
pub(crate) fn non_negative_at_most(
    name: &str,
    value: f64,
    max: f64,
    unit: &str,
) -> Result<(), ParameterError> {
    non_negative(name, value)?;
    at_most(name, value, max, unit)
}

/// `value ≥ 0` and finite.
pub(crate) fn non_negative(name: &str, value: f64) -> Result<(), ParameterError> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(reject(name, format!("must not be negative, got {value}")))
    }
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            car_body_mass: 19_400.0,
            bogie_mass: 500.0,
            wheel_mass: 500.0,
            bogie_pitch_inertia: 176.0,
            primary_stiffness: 788e6,
            primary_damping: 3.5e3,
            secondary_stiffness: 6.11e6,
            secondary_damping: 158e3,
            front_wheel_distance: 0.625,
            rear_wheel_distance: 0.625,
            wheel_radius: 0.42,
            initial_position: 10.0,
            pivot_height: 0.0,
            bogie_centre_height: 0.0,
        }
    }
}

impl VehicleParams {
    /// Wheelbase `l_f + l_r`.
    pub fn wheelbase(&self) -> f64 {
        self.front_wheel_distance + self.rear_wheel_distance
    }

    /// Bogie centre at t = 0 (the mean of the two wheel positions, on the line).
    pub fn bogie_centre_at_start(&self) -> f64 {
        self.initial_position - 0.5 * self.wheelbase()
    }

    /// Wheel circumference `2πR`: the period of a flat.
    pub fn wheel_circumference(&self) -> f64 {
        2.0 * PI * self.wheel_radius
    }

    /// Checks every vehicle parameter except the position on the track (see `Parameters`).
    pub fn validate(&self) -> Result<(), ParameterError> {
        use limits::*;
        positive_at_most("vehicle.carBodyMass", self.car_body_mass, MASS, "kg")?;
        positive_at_most("vehicle.bogieMass", self.bogie_mass, MASS, "kg")?;
        positive_at_most("vehicle.wheelMass", self.wheel_mass, MASS, "kg")?;
        positive_at_most(
            "vehicle.bogiePitchInertia",
            self.bogie_pitch_inertia,
            INERTIA,
            "kg.m2",
        )?;
        positive_at_most(
            "vehicle.primaryStiffness",
            self.primary_stiffness,
            STIFFNESS,
            "N/m",
        )?;
        non_negative_at_most(
            "vehicle.primaryDamping",
            self.primary_damping,
            DAMPING,
            "N.s/m",
        )?;
        positive_at_most(
            "vehicle.secondaryStiffness",
            self.secondary_stiffness,
            STIFFNESS,
            "N/m",
        )?;
        non_negative_at_most(
            "vehicle.secondaryDamping",
            self.secondary_damping,
            DAMPING,
            "N.s/m",
        )?;
        positive_at_most(
            "vehicle.frontWheelDistance",
            self.front_wheel_distance,
            LENGTH,
            "m",
        )?;
        positive_at_most(
            "vehicle.rearWheelDistance",
            self.rear_wheel_distance,
            LENGTH,
            "m",
        )?;
        positive_at_most("vehicle.wheelRadius", self.wheel_radius, WHEEL_RADIUS, "m")?;
        // Heights above the axles: a pivot below the axles is no railway bogie.
        non_negative_at_most("vehicle.pivotHeight", self.pivot_height, HEIGHT, "m")?;
        non_negative_at_most(
            "vehicle.bogieCentreHeight",
            self.bogie_centre_height,
            HEIGHT,
            "m",
        )?;
        finite("vehicle.initialPosition", self.initial_position)
    }
}

impl Default for TrackParams {
    fn default() -> Self {
        TrackParams {
            rail_mass_per_length: 60.64,
            rail_bending_stiffness: 6.62e6,
            sleeper_mass: 118.5,
            ballast_mass: 739.0,
            pad_stiffness: 120e6,
            pad_damping: 75e3,
            ballast_stiffness: 182e6,
            ballast_damping: 58.8e3,
            ballast_shear_stiffness: 147e6,
            ballast_shear_damping: 80e3,
            subgrade_stiffness: 78.4e6,
            subgrade_damping: 31.15e3,
            sleeper_spacing: 0.6,
            sleeper_count: 100,
            mode_count: 100,
            travelling: true,
        }
    }
}

impl TrackParams {
    /// Checks every track parameter on its own (the step-size limit is checked by `Parameters`).
    pub fn validate(&self) -> Result<(), ParameterError> {
        use limits::*;
        let (rail_mass, bending) = (RAIL_MASS_PER_LENGTH, BENDING_STIFFNESS);
        positive_at_most(
            "track.railMassPerLength",
            self.rail_mass_per_length,
            rail_mass,
            "kg/m",
        )?;
        positive_at_most(
            "track.railBendingStiffness",
            self.rail_bending_stiffness,
            bending,
            "N.m2",
        )?;
        positive_at_most("track.sleeperMass", self.sleeper_mass, MASS, "kg")?;
        positive_at_most("track.ballastMass", self.ballast_mass, MASS, "kg")?;
        positive_at_most("track.padStiffness", self.pad_stiffness, STIFFNESS, "N/m")?;
        non_negative_at_most("track.padDamping", self.pad_damping, DAMPING, "N.s/m")?;
        positive_at_most(
            "track.ballastStiffness",
            self.ballast_stiffness,
            STIFFNESS,
            "N/m",
        )?;
        non_negative_at_most(
            "track.ballastDamping",
            self.ballast_damping,
            DAMPING,
            "N.s/m",
        )?;
        let (shear_k, shear_c) = (self.ballast_shear_stiffness, self.ballast_shear_damping);
        positive_at_most("track.ballastShearStiffness", shear_k, STIFFNESS, "N/m")?;
        non_negative_at_most("track.ballastShearDamping", shear_c, DAMPING, "N.s/m")?;
        positive_at_most(
            "track.subgradeStiffness",
            self.subgrade_stiffness,
            STIFFNESS,
            "N/m",
        )?;
        non_negative_at_most(
            "track.subgradeDamping",
            self.subgrade_damping,
            DAMPING,
            "N.s/m",
        )?;
        positive_at_most("track.sleeperSpacing", self.sleeper_spacing, LENGTH, "m")?;
        if self.sleeper_count == 0 || self.sleeper_count > MAX_SLEEPERS {
            return Err(reject(
                "track.sleeperCount",
                format!(
                    "must be between 1 and {MAX_SLEEPERS} (a {:.0} m track at this spacing; \
                     state size and cost per step grow with it), got {}",
                    MAX_SLEEPERS as f64 * self.sleeper_spacing,
                    self.sleeper_count
                ),
            ));
        }
        if self.mode_count == 0 || self.mode_count > MAX_MODES {
            return Err(reject(
                "track.modeCount",
                format!(
                    "must be between 1 and {MAX_MODES} (state size and cost per step grow with \
                     it), got {}",
                    self.mode_count
                ),
            ));
        }
        if self.mode_count < self.sleeper_count {
            // Below one mode per sleeper the shortest rail wave is longer than two bays: the
            // rail cannot bend between the pads, the pad forces alias onto the few modes there
            // are, and the contact forces come out wrong without any sign of it (N = 350,
            // K = 100 gives S1's rear peak 395 kN instead of 181.7 kN).
            return Err(reject(
                "track.modeCount",
                format!(
                    "{} rail modes are fewer than the {} sleepers of track.sleeperCount: with \
                     fewer rail modes than sleepers the rail's deflection under a wheel and \
                     between the pads cannot be resolved and the forces are silently wrong; \
                     use track.modeCount >= track.sleeperCount (K = N is the paper's choice)",
                    self.mode_count, self.sleeper_count
                ),
            ));
        }
        Ok(())
    }

    /// Checks that the stiffest rail mode can be integrated by RK4 at `max_step`.
    pub fn validate_step(&self, max_step: f64) -> Result<(), ParameterError> {
        let omega = self.rail_mode_frequency(self.mode_count);
        if omega * max_step > MAX_RK4_OMEGA_STEP {
            let stable_modes = ((MAX_RK4_OMEGA_STEP / max_step)
                / (self.rail_bending_stiffness / self.rail_mass_per_length).sqrt())
            .sqrt()
                * self.rail_length()
                / PI;
            return Err(reject(
                "track.modeCount",
                format!(
                    "rail mode {} vibrates at {:.0} Hz, too fast for RK4 at solver.maxStep = {} s \
                     (ω·h = {:.2} > {MAX_RK4_OMEGA_STEP}); use at most {} modes or a smaller \
                     solver.maxStep",
                    self.mode_count,
                    omega / (2.0 * PI),
                    max_step,
                    omega * max_step,
                    stable_modes.floor()
                ),
            ));
        }
        Ok(())
    }
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams {
            hertz_coefficient: 87e9,
        }
    }
}

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams {
            max_step: 78e-6,
            method: SolverMethod::default(),
        }
    }
}

impl Default for Parameters {
    /// Table 1 with scenario S1.
    fn default() -> Self {
        crate::model::scenarios::Scenario::S1.parameters()
    }
}

/// Checks the flats of one wheel (`wheel` is 1 for the front, 2 for the rear wheel).
pub fn validate_flats(
    wheel: usize,
    flats: &[Flat],
    circumference: f64,
) -> Result<(), ParameterError> {
    let name = |m: usize, field: &str| format!("wheel[{wheel}].flat[{m}].{field}");
    if flats.len() > MAX_FLATS_PER_WHEEL {
        return Err(reject(
            format!("wheel[{wheel}].flat"),
            format!(
                "at most {MAX_FLATS_PER_WHEEL} flats per wheel, got {}",
                flats.len()
            ),
        ));
    }
    for (index, flat) in flats.iter().enumerate() {
        let m = index + 1;
        non_negative(&name(m, "depth"), flat.depth)?;
        finite(&name(m, "length"), flat.length)?;
        finite(&name(m, "position"), flat.position)?;
        if flat.depth == 0.0 {
            continue;
        }
        positive(&name(m, "length"), flat.length)?;
        if flat.length > circumference {
            return Err(reject(
                name(m, "length"),
                format!(
                    "{} m is longer than the wheel circumference 2πR = {circumference:.4} m",
                    flat.length
                ),
            ));
        }
        if flat.depth >= flat.length {
            return Err(reject(
                name(m, "depth"),
                format!(
                    "{} m is not small against the flat length {} m: not a flat",
                    flat.depth, flat.length
                ),
            ));
        }
    }
    // Overlap on the wheel circle: two arcs [s0, s0 + L) modulo 2πR.
    for (i, a) in flats.iter().enumerate() {
        for (j, b) in flats.iter().enumerate().skip(i + 1) {
            if a.depth == 0.0 || b.depth == 0.0 {
                continue;
            }
            let gap = (b.position - a.position).rem_euclid(circumference);
            let overlap = gap < a.length || circumference - gap < b.length;
            if overlap {
                return Err(reject(
                    name(j + 1, "position"),
                    format!(
                        "flat {} overlaps flat {} on wheel {wheel} (flats must not overlap on \
                         the wheel circumference)",
                        j + 1,
                        i + 1
                    ),
                ));
            }
        }
    }
    Ok(())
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
                crate::model::motion::MAX_SLIP_VELOCITY,
                "m/s",
            )?;
        }
        self.solver.validate(&self.track)?;
        let circumference = self.vehicle.wheel_circumference();
        for (index, flats) in self.wheel_flats.iter().enumerate() {
            validate_flats(index + 1, flats, circumference)?;
        }
        validate_on_track(
            "vehicle.initialPosition",
            self.vehicle.initial_position,
            self.vehicle.wheelbase(),
            self.track.rail_length(),
        )
    }
}

/// `acceleration`: finite and within what adhesion could ever give, either sign.
pub fn validate_acceleration(value: f64) -> Result<(), ParameterError> {
    finite("acceleration", value)?;
    at_most("acceleration", value.abs(), limits::ACCELERATION, "m/s2")
}

/// `contact.hertzCoefficient`: positive and plausible.
pub fn validate_hertz_coefficient(value: f64) -> Result<(), ParameterError> {
    positive_at_most(
        "contact.hertzCoefficient",
        value,
        limits::HERTZ_COEFFICIENT,
        "N/m1.5",
    )
}

impl SolverParams {
    /// `solver.maxStep` and `solver.method` for a track with `track`'s rail modes.
    pub fn validate(&self, track: &TrackParams) -> Result<(), ParameterError> {
        validate_max_step(self.max_step)?;
        match self.method {
            // Only RK4 integrates the rail modes explicitly, so only RK4 limits their count;
            // the exponential scheme propagates them exactly over any step.
            SolverMethod::Rk4 => track.validate_step(self.max_step),
            SolverMethod::Exponential => Ok(()),
        }
    }
}

/// `solver.maxStep`: positive and not below `MIN_MAX_STEP`.
pub fn validate_max_step(max_step: f64) -> Result<(), ParameterError> {
    positive("solver.maxStep", max_step)?;
    if max_step < MIN_MAX_STEP {
        return Err(reject(
            "solver.maxStep",
            format!(
                "{max_step} s is below {MIN_MAX_STEP} s: far finer than any rail mode needs, and \
                 every simulated millisecond would cost millions of steps"
            ),
        ));
    }
    Ok(())
}

/// Both wheels strictly between the rail supports: the front wheel at `front` and the rear one
/// a wheelbase behind it on a rail of length `rail_length`.
pub fn validate_on_track(
    name: &str,
    front: f64,
    wheelbase: f64,
    rail_length: f64,
) -> Result<(), ParameterError> {
    let rear = front - wheelbase;
    if rear <= 0.0 || front >= rail_length {
        return Err(reject(
            name,
            format!(
                "the vehicle is not fully on the track: wheels at x = {rear} m and {front} m, \
                 the rail runs from 0 to {rail_length} m"
            ),
        ));
    }
    Ok(())
}
