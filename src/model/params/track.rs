//! The track's parameters (MODEL.md "Track", Table 1) and the bounds on its size.

use super::checks::{non_negative_at_most, positive_at_most, reject, ParameterError};
use super::supports::{validate_defects, SupportDefect};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Largest sleeper count accepted: 10 000 sleepers at 0.6 m is a 6 km track, far beyond any
/// wheel-flat study, and keeps the state (2·(K + 2N) values) and the cost per step bounded.
pub const MAX_SLEEPERS: usize = 10_000;

/// Largest rail mode count accepted. The integrator's stability limit (checked separately
/// against `solver.maxStep`) is usually the tighter bound.
pub const MAX_MODES: usize = 40_000;

/// Largest `ω·h` of the stiffest rail mode: classical RK4 is stable for an undamped oscillator
/// up to `ω·h = 2√2 ≈ 2.83`; we keep a margin.
pub const MAX_RK4_OMEGA_STEP: f64 = 2.5;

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
    /// Sleepers of the line with their own support: hanging sleepers and local pad and ballast
    /// stiffness and damping (MODEL.md "Support defects"); empty for the uniform track.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub defects: Vec<SupportDefect>,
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
            defects: Vec::new(),
        }
    }
}

impl TrackParams {
    /// Checks every track parameter on its own (the step-size limit is checked by `Parameters`).
    pub fn validate(&self) -> Result<(), ParameterError> {
        use super::limits::*;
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
        validate_defects(&self.defects, self)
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
