//! The vehicle's parameters (MODEL.md "Vehicle", Table 1).

use super::checks::{finite, non_negative_at_most, positive_at_most, ParameterError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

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
        use super::limits::*;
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
