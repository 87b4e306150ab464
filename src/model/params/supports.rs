//! Support defects of the track (MODEL.md "Support defects"): hanging (voided) sleepers and
//! sleepers with their own pad and ballast stiffness and damping, given on the line (sleeper
//! `i` at `x_i = i·l_s`), and the checks of a list of them.

use super::checks::{finite, reject, ParameterError};
use super::limits::{DAMPING, STIFFNESS};
use super::track::TrackParams;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Largest gap under a hanging sleeper accepted (m): 0.1 m is far beyond any voided sleeper
/// (a few millimetres); a larger value is a unit error.
pub const MAX_GAP: f64 = 0.1;

/// The largest `|sleeper|` of the line a defect may name: the travelling window's offset is
/// bounded by `window::MAX_OFFSET` = 10⁹ sleepers, so sleepers beyond `±10⁹ + N` are never in
/// any window.
pub const MAX_LINE_SLEEPER: i64 = 1_000_000_000;

/// One sleeper of the line with its own support (MODEL.md "Support defects").
///
/// - `gap > 0`: a hanging sleeper. The ballast spring and damper under it act only while the gap
///   is closed: `F_b = k_b (δ − g) + c_b δ̇` for `δ − g > 0`, else 0, with `δ = w_s − w_b`.
/// - `gap = 0`: the sleeper rests on the ballast as on the nominal track (bonded: the ballast
///   also takes tension, `F_b = k_b δ + c_b δ̇`), with the factors below.
///
/// The factors multiply the nominal values of Table 1 (1 = nominal): `k_p = f·K_p`,
/// `c_p = f·C_p`, `k_b = f·K_b`, `c_b = f·C_b`. All factors 1 and no gap is the nominal track.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct SupportDefect {
    /// Sleeper of the line (any integer on a travelling window; 1..N on a fixed rail).
    pub sleeper: i64,
    /// `g ≥ 0` (m): the gap between sleeper and ballast (0: no gap).
    #[serde(default)]
    pub gap: f64,
    #[serde(default = "nominal_factor")]
    pub pad_stiffness_factor: f64,
    #[serde(default = "nominal_factor")]
    pub pad_damping_factor: f64,
    #[serde(default = "nominal_factor")]
    pub ballast_stiffness_factor: f64,
    #[serde(default = "nominal_factor")]
    pub ballast_damping_factor: f64,
}

fn nominal_factor() -> f64 {
    1.0
}

impl SupportDefect {
    /// Sleeper `sleeper` with the nominal support (every factor 1, no gap).
    pub fn nominal(sleeper: i64) -> Self {
        SupportDefect {
            sleeper,
            gap: 0.0,
            pad_stiffness_factor: 1.0,
            pad_damping_factor: 1.0,
            ballast_stiffness_factor: 1.0,
            ballast_damping_factor: 1.0,
        }
    }

    /// Sleeper `sleeper` hanging over a gap of `gap` (m), its pad and ballast nominal.
    pub fn hanging(sleeper: i64, gap: f64) -> Self {
        SupportDefect {
            gap,
            ..SupportDefect::nominal(sleeper)
        }
    }

    /// Every factor 1 and no gap: the nominal support (no defect at all).
    pub fn is_nominal(&self) -> bool {
        *self
            == SupportDefect {
                sleeper: self.sleeper,
                ..SupportDefect::nominal(self.sleeper)
            }
    }

    /// The four factors in the order of the FMU variables and the file's columns.
    pub fn factors(&self) -> [(&'static str, f64); 4] {
        [
            ("padStiffnessFactor", self.pad_stiffness_factor),
            ("padDampingFactor", self.pad_damping_factor),
            ("ballastStiffnessFactor", self.ballast_stiffness_factor),
            ("ballastDampingFactor", self.ballast_damping_factor),
        ]
    }
}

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
