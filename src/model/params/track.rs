//! The track's parameters (MODEL.md "Track", Table 1) and the bounds on its size.

use super::checks::{finite, non_negative_at_most, positive_at_most, reject, ParameterError};
use super::limits::{DAMPING, STIFFNESS};
use super::profile::TrackProfile;
use super::supports::{SupportDefect, MAX_GAP, MAX_LINE_SLEEPER};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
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
    /// The rail-top profile `η(x)` along the line (MODEL.md "Real track"); the default is the
    /// perfect rail.
    #[serde(default, skip_serializing_if = "TrackProfile::is_default")]
    pub profile: TrackProfile,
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
            profile: TrackProfile::default(),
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
        self.profile.validate()?;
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

// ---- support defects against the track (MODEL.md "Support defects") ----

/// What is wrong with one defect on its own (`check_defect`): the field at fault and why.
#[derive(Debug, Clone, PartialEq)]
pub struct DefectProblem {
    /// The field's name (`gap`, `padStiffnessFactor`, …, `sleeper`).
    pub field: &'static str,
    pub message: String,
}

fn problem(field: &'static str, message: String) -> DefectProblem {
    DefectProblem { field, message }
}

/// Checks one defect against the track it is for: the gap and the factors finite and not
/// negative, the stiffness and damping they give within the limits of any track, a sleeper
/// with a static support (a pad, or a ballast without a gap), and the sleeper within the
/// window's limits (1..N on a fixed rail; on the line within `±MAX_LINE_SLEEPER`).
pub fn check_defect(defect: &SupportDefect, track: &TrackParams) -> Result<(), DefectProblem> {
    let n = track.sleeper_count as i64;
    if !track.travelling && !(1..=n).contains(&defect.sleeper) {
        return Err(problem(
            "sleeper",
            format!(
                "sleeper {} does not exist on the fixed rail (track.travelling = false has \
                 sleepers 1 to {n})",
                defect.sleeper
            ),
        ));
    }
    if defect.sleeper <= -MAX_LINE_SLEEPER || defect.sleeper > MAX_LINE_SLEEPER + n {
        return Err(problem(
            "sleeper",
            format!(
                "sleeper {} is beyond the line the travelling window can reach (sleepers {} \
                 to {})",
                defect.sleeper,
                1 - MAX_LINE_SLEEPER,
                MAX_LINE_SLEEPER + n
            ),
        ));
    }
    let gap = defect.gap;
    if !gap.is_finite() {
        return Err(problem(
            "gap",
            format!("must be a finite number, got {gap}"),
        ));
    }
    if gap < 0.0 {
        return Err(problem(
            "gap",
            format!("must not be negative (0 means no gap), got {gap} m"),
        ));
    }
    if gap > MAX_GAP {
        return Err(problem(
            "gap",
            format!("{gap} m is beyond any hanging sleeper (at most {MAX_GAP} m)"),
        ));
    }
    let nominal = [
        (track.pad_stiffness, STIFFNESS, "N/m"),
        (track.pad_damping, DAMPING, "N.s/m"),
        (track.ballast_stiffness, STIFFNESS, "N/m"),
        (track.ballast_damping, DAMPING, "N.s/m"),
    ];
    for ((field, factor), (value, limit, unit)) in defect.factors().into_iter().zip(nominal) {
        if !factor.is_finite() {
            return Err(problem(
                field,
                format!("must be a finite number, got {factor}"),
            ));
        }
        if factor < 0.0 {
            return Err(problem(
                field,
                format!("must not be negative (1 is nominal), got {factor}"),
            ));
        }
        if factor * value > limit {
            return Err(problem(
                field,
                format!(
                    "{factor} times the nominal {value:e} {unit} is beyond any track (at most \
                     {limit:e} {unit})"
                ),
            ));
        }
    }
    let ballast_holds = gap == 0.0 && defect.ballast_stiffness_factor > 0.0;
    if defect.pad_stiffness_factor == 0.0 && !ballast_holds {
        return Err(problem(
            "padStiffnessFactor",
            format!(
                "sleeper {} would have no static support: no pad stiffness and {}",
                defect.sleeper,
                if gap > 0.0 {
                    "a gap under it"
                } else {
                    "no ballast stiffness"
                }
            ),
        ));
    }
    Ok(())
}

/// Checks a list of defects (`check_defect` for each, naming it `track.defect[k].field`, k its
/// 1-based place in the list) and that no sleeper is listed twice.
pub fn validate_defects(
    defects: &[SupportDefect],
    track: &TrackParams,
) -> Result<(), ParameterError> {
    let name = |k: usize, field: &str| format!("track.defect[{}].{field}", k + 1);
    let mut seen: HashMap<i64, usize> = HashMap::with_capacity(defects.len());
    for (k, defect) in defects.iter().enumerate() {
        check_defect(defect, track).map_err(|p| reject(name(k, p.field), p.message))?;
        if let Some(first) = seen.insert(defect.sleeper, k) {
            return Err(reject(
                name(k, "sleeper"),
                format!(
                    "sleeper {} is listed twice (track.defect[{}] and track.defect[{}]); give \
                     each sleeper one entry",
                    defect.sleeper,
                    first + 1,
                    k + 1
                ),
            ));
        }
    }
    Ok(())
}

/// The support defects must stay stable under RK4 at `max_step`, which integrates the whole
/// sleeper explicitly: the oscillator of one sleeper of mass `M_s` on its pad and ballast
/// stiffness and damping, `M_s ẍ + c ẋ + k x = 0`, must have `|λ|·h ≤ MAX_RK4_OMEGA_STEP` for
/// both roots `λ`.
pub fn validate_defect_step(
    defects: &[SupportDefect],
    track: &TrackParams,
    max_step: f64,
) -> Result<(), ParameterError> {
    use super::track::MAX_RK4_OMEGA_STEP;
    for (k, d) in defects.iter().enumerate() {
        let stiffness = d.pad_stiffness_factor * track.pad_stiffness
            + d.ballast_stiffness_factor * track.ballast_stiffness;
        let damping = d.pad_damping_factor * track.pad_damping
            + d.ballast_damping_factor * track.ballast_damping;
        let mass = track.sleeper_mass;
        // |λ| of m λ² + c λ + k = 0: √(k/m) when underdamped, else the larger real root.
        let discriminant = damping * damping - 4.0 * mass * stiffness;
        let largest = if discriminant <= 0.0 {
            (stiffness / mass).sqrt()
        } else {
            (damping + discriminant.sqrt()) / (2.0 * mass)
        };
        finite("solver.maxStep", largest * max_step)?;
        if largest * max_step > MAX_RK4_OMEGA_STEP {
            return Err(reject(
                format!("track.defect[{}]", k + 1),
                format!(
                    "sleeper {}'s support ({stiffness:.4e} N/m, {damping:.4e} N.s/m on a \
                     {mass} kg sleeper) is too stiff for solver.maxStep = {max_step} s \
                     (|λ|·h = {:.2} > {MAX_RK4_OMEGA_STEP}); use smaller factors or a \
                     smaller solver.maxStep",
                    d.sleeper,
                    largest * max_step
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bad_field_is_named() {
        let track = TrackParams::default();
        let cases: [(SupportDefect, &str); 9] = [
            (SupportDefect::hanging(30, -1e-3), "track.defect[1].gap"),
            (SupportDefect::hanging(30, f64::NAN), "track.defect[1].gap"),
            (SupportDefect::hanging(30, 0.5), "track.defect[1].gap"),
            (
                SupportDefect {
                    pad_stiffness_factor: -0.5,
                    ..SupportDefect::nominal(30)
                },
                "track.defect[1].padStiffnessFactor",
            ),
            (
                SupportDefect {
                    pad_damping_factor: f64::INFINITY,
                    ..SupportDefect::nominal(30)
                },
                "track.defect[1].padDampingFactor",
            ),
            (
                SupportDefect {
                    ballast_stiffness_factor: 1e6,
                    ..SupportDefect::nominal(30)
                },
                "track.defect[1].ballastStiffnessFactor",
            ),
            (
                SupportDefect {
                    ballast_damping_factor: f64::NAN,
                    ..SupportDefect::nominal(30)
                },
                "track.defect[1].ballastDampingFactor",
            ),
            (
                SupportDefect {
                    pad_stiffness_factor: 0.0,
                    ..SupportDefect::hanging(30, 1e-3)
                },
                "track.defect[1].padStiffnessFactor",
            ),
            (
                SupportDefect::nominal(MAX_LINE_SLEEPER + 101),
                "track.defect[1].sleeper",
            ),
        ];
        for (defect, parameter) in cases {
            let error = validate_defects(&[defect], &track).expect_err("refused");
            assert_eq!(error.parameter, parameter, "{error}");
        }
        let fixed = TrackParams {
            travelling: false,
            ..TrackParams::default()
        };
        for sleeper in [0, 101, -3] {
            let error = validate_defects(&[SupportDefect::nominal(sleeper)], &fixed)
                .expect_err("not on the fixed rail");
            assert_eq!(error.parameter, "track.defect[1].sleeper");
        }
        validate_defects(&[SupportDefect::nominal(-3)], &track).expect("on the line");
        let twice = [
            SupportDefect::nominal(5),
            SupportDefect::hanging(7, 1e-3),
            SupportDefect::hanging(5, 2e-3),
        ];
        let error = validate_defects(&twice, &track).expect_err("twice");
        assert_eq!(error.parameter, "track.defect[3].sleeper");
        assert!(error.message.contains("track.defect[1]"), "{error}");
    }

    #[test]
    fn a_support_too_stiff_for_the_step_is_refused() {
        let track = TrackParams::default();
        let stiff = [SupportDefect {
            pad_stiffness_factor: 500.0,
            ballast_stiffness_factor: 500.0,
            ..SupportDefect::nominal(30)
        }];
        validate_defect_step(&stiff, &track, 78e-6).expect_err("too stiff");
        validate_defect_step(&stiff, &track, 5e-6).expect("fine at 5 µs");
        let hanging = [SupportDefect::hanging(30, 2e-3)];
        validate_defect_step(&hanging, &track, 78e-6).expect("nominal stiffness");
    }
}
