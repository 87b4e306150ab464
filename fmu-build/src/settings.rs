//! What a run of the masters is given: parameters, stop time, communication step, speed
//! profile, and the grid of communication steps every master walks.

use railvti::fmus::parameters::{start_values, StartValue};
use railvti::model::params::Parameters;

/// The communication steps `(start, length)` from 0 to `stop` in steps of `step`: as many
/// steps of `step` as fit to round-off, the last one ending exactly at `stop`.
pub fn communication_steps(stop: f64, step: f64) -> Vec<(f64, f64)> {
    let count = (stop / step).round().max(1.0) as usize;
    (0..count)
        .map(|n| {
            let time = n as f64 * step;
            let h = if n + 1 == count { stop - time } else { step };
            (time, h)
        })
        .collect()
}

/// The speed input: `v(t) = initial + acceleration · t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedProfile {
    pub initial: f64,
    pub acceleration: f64,
}

impl SpeedProfile {
    pub fn constant(speed: f64) -> SpeedProfile {
        SpeedProfile {
            initial: speed,
            acceleration: 0.0,
        }
    }

    pub fn at(&self, time: f64) -> f64 {
        self.initial + self.acceleration * time
    }
}

/// Everything a run needs besides the FMUs.
#[derive(Debug, Clone)]
pub struct RunSettings {
    pub params: Parameters,
    pub stop: f64,
    pub step: f64,
    pub speed: SpeedProfile,
    /// Constant added to every tread displacement passed to Track, from initialization on:
    /// Track takes its datum at initialization, so a shifted vehicle datum must not matter.
    pub tread_offset: f64,
    /// Further start values, set after those of `params` (e.g. `monitor.sleeper`).
    pub extra_start_values: Vec<(String, StartValue)>,
}

impl RunSettings {
    pub fn new(params: &Parameters, stop: f64, step: f64) -> RunSettings {
        RunSettings {
            params: params.clone(),
            stop,
            step,
            speed: SpeedProfile::constant(params.speed),
            tread_offset: 0.0,
            extra_start_values: Vec::new(),
        }
    }

    pub fn start_values(&self) -> Vec<(String, StartValue)> {
        let mut params = self.params.clone();
        params.speed = self.speed.initial;
        let mut values = start_values(&params);
        values.extend(self.extra_start_values.iter().cloned());
        values
    }

    /// The communication steps `(start, length)` from 0 to `stop`.
    pub fn steps(&self) -> Vec<(f64, f64)> {
        communication_steps(self.stop, self.step)
    }
}
