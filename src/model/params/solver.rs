//! The integration settings (`solver.maxStep`, `solver.method`).

use super::checks::{positive, reject, ParameterError};
use super::supports::SupportDefect;
use super::track::validate_defect_step;
use super::track::TrackParams;
use serde::{Deserialize, Serialize};

/// Smallest `solver.maxStep` accepted (s).
pub const MIN_MAX_STEP: f64 = 1e-8;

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
    /// contact and the flat, not by the highest rail mode. Not with support defects (yet):
    /// a track with any is refused.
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

impl Default for SolverParams {
    fn default() -> Self {
        SolverParams {
            max_step: 78e-6,
            method: SolverMethod::default(),
        }
    }
}

impl SolverParams {
    /// `solver.maxStep` and `solver.method` for a track with `track`'s rail modes.
    pub fn validate(&self, track: &TrackParams) -> Result<(), ParameterError> {
        validate_max_step(self.max_step)?;
        match self.method {
            // Only RK4 integrates the rail modes explicitly, so only RK4 limits their count;
            // the exponential scheme propagates them exactly over any step. RK4 integrates a
            // defective sleeper's support explicitly too.
            SolverMethod::Rk4 => {
                validate_defect_step(&track.defects, track, self.max_step)?;
                track.validate_step(self.max_step)
            }
            SolverMethod::Exponential => refuse_support_defects(&track.defects),
        }
    }
}

/// The exponential scheme propagates the uniform track blocks only; it does not yet force
/// them with the corrections of support defects (MODEL.md "Support defects"), so a track
/// with any defect other than the nominal support is refused rather than run without it.
fn refuse_support_defects(defects: &[SupportDefect]) -> Result<(), ParameterError> {
    let Some((k, defect)) = defects.iter().enumerate().find(|(_, d)| !d.is_nominal()) else {
        return Ok(());
    };
    Err(reject(
        "solver.method",
        format!(
            "the exponential scheme does not support defects of the track yet, and              track.defect[{}] (sleeper {}) is one; use solver.method = rk4 for a track with              hanging sleepers or local pad and ballast factors",
            k + 1,
            defect.sleeper
        ),
    ))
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
