//! A wheel impact load detector on the line (`detector.position`, `detector.cribCount`,
//! `detector.gaugeOffset`): consecutive cribs of shear-bridge circuits on the rail.

use super::checks::{finite, reject, ParameterError};
use serde::{Deserialize, Serialize};

/// Farthest a detector may sit from the origin (bays): the window's largest offset
/// (`window::MAX_OFFSET`), beyond which positions on the line are not resolved.
const MAX_OFFSET: f64 = 1e9;

/// Most cribs one detector holds. A site covers at least one wheel circumference
/// (2πR = 2.64 m for Table 1, 4.4 bays of 0.6 m) and usually more; 16 bays are 9.6 m.
pub const MAX_CRIBS: usize = 16;

/// Default distance of each gauge from its sleeper, as a fraction of the bay: a quarter bay
/// (0.15 m for `l_s = 0.6 m`), about a sleeper's half width, so the gauges sit at the edges of
/// the clear crib as on a real site, as far from the pads' point forces as the weighing zone
/// (half a bay between the gauges) allows.
pub const DEFAULT_GAUGE_OFFSET: f64 = 0.25;

/// A detector: `crib_count` consecutive bays of the line, the first starting at the sleeper
/// nearest `position`; in each crib two shear gauges, `gauge_offset` bays from the sleeper
/// on either side.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Detector {
    /// Where the first crib starts on the line (m); the crib starts at the sleeper nearest it.
    pub position: f64,
    /// Consecutive cribs (bays between two sleepers), 1 to `MAX_CRIBS`.
    pub crib_count: usize,
    /// Each gauge's distance from its sleeper, in bays: `0 < gaugeOffset < 0.5`.
    #[serde(default = "default_gauge_offset")]
    pub gauge_offset: f64,
}

fn default_gauge_offset() -> f64 {
    DEFAULT_GAUGE_OFFSET
}

impl Default for Detector {
    /// One wheel circumference of Table 1 and more: 6 cribs from x = 12 m.
    fn default() -> Self {
        Detector {
            position: 12.0,
            crib_count: 6,
            gauge_offset: DEFAULT_GAUGE_OFFSET,
        }
    }
}

impl Detector {
    /// Rejects a detector the model cannot place, naming the parameter. Where it sits on the
    /// line is free: a crib the track window does not hold reads 0.
    pub fn validate(&self, sleeper_spacing: f64) -> Result<(), ParameterError> {
        finite("detector.position", self.position)?;
        if (self.position / sleeper_spacing).abs() > MAX_OFFSET {
            return Err(reject(
                "detector.position",
                format!(
                    "{} m is beyond the line this model resolves ({MAX_OFFSET:e} bays)",
                    self.position
                ),
            ));
        }
        if !(1..=MAX_CRIBS).contains(&self.crib_count) {
            return Err(reject(
                "detector.cribCount",
                format!("must be 1 to {MAX_CRIBS} cribs, got {}", self.crib_count),
            ));
        }
        finite("detector.gaugeOffset", self.gauge_offset)?;
        if !(self.gauge_offset > 0.0 && self.gauge_offset < 0.5) {
            return Err(reject(
                "detector.gaugeOffset",
                format!(
                    "must lie strictly between 0 and 0.5 bays (a gauge in the crib, clear of \
                     the sleepers), got {}",
                    self.gauge_offset
                ),
            ));
        }
        Ok(())
    }

    /// The line sleeper at which the first crib starts (crib c spans the bay from sleeper
    /// `first + c` to `first + c + 1`, c from 0).
    pub fn first_sleeper(&self, sleeper_spacing: f64) -> i64 {
        (self.position / sleeper_spacing).round() as i64
    }
}
