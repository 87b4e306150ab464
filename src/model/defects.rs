//! Wheel defects: haversine flats (MODEL.md "the wheel flat").

use super::params::Flat;
use std::f64::consts::PI;

/// The flats of one wheel, ready for evaluation at any rolled distance.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelProfile {
    flats: Vec<Flat>,
    circumference: f64,
}

impl WheelProfile {
    /// Flats of depth 0 are dropped (an empty FMU slot means "no flat").
    pub fn new(flats: &[Flat], wheel_radius: f64) -> Self {
        WheelProfile {
            flats: flats.iter().copied().filter(|f| f.depth > 0.0).collect(),
            circumference: 2.0 * PI * wheel_radius,
        }
    }

    /// Defect depth `r(s)` at the contact point after rolling `s`:
    /// `u = (s − s₀) mod 2πR`, `r = D/2·(1 − cos(2πu/L))` for `0 ≤ u < L` (flats add up).
    pub fn depth(&self, rolled: f64) -> f64 {
        self.flats
            .iter()
            .map(|flat| {
                let u = (rolled - flat.position).rem_euclid(self.circumference);
                if u < flat.length {
                    0.5 * flat.depth * (1.0 - (2.0 * PI * u / flat.length).cos())
                } else {
                    0.0
                }
            })
            .sum()
    }

    /// `dr/ds`, used for the tread velocity `ẇ_w − v·dr/ds`.
    pub fn slope(&self, rolled: f64) -> f64 {
        self.flats
            .iter()
            .map(|flat| {
                let u = (rolled - flat.position).rem_euclid(self.circumference);
                if u < flat.length {
                    PI * flat.depth / flat.length * (2.0 * PI * u / flat.length).sin()
                } else {
                    0.0
                }
            })
            .sum()
    }
}
