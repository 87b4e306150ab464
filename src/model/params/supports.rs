//! Support defects of the track (MODEL.md "Support defects"): hanging (voided) sleepers and
//! sleepers with their own pad and ballast stiffness and damping, given on the line (sleeper
//! `i` at `x_i = i·l_s`). The checks of a list of them against a track are in `track.rs`,
//! beside `TrackParams`, which holds the list.

use serde::{Deserialize, Serialize};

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
