//! Wheel defects: haversine flats (MODEL.md "the wheel flat") and polygons (MODEL.md "Real
//! track": out-of-round wheels), which together make a wheel's radius deviation `r_j(s_j)`.

use super::error::ModelError;
use super::params::{Consist, Flat, ParameterError, Polygon};
use super::polygon::{OutOfRoundWheel, WheelPolygon};
use std::f64::consts::PI;

/// Every wheel's flats and polygons, front to rear over the consist.
pub fn consist_wheel_profiles(consist: &Consist) -> Result<Vec<WheelProfile>, ModelError> {
    consist
        .wheel_cars()
        .iter()
        .enumerate()
        .map(|(wheel, &(k, j))| {
            let car = &consist.cars[k];
            WheelProfile::with_polygons(
                wheel + 1,
                car.flats(j),
                car.polygons(j),
                car.vehicle.wheel_radius,
            )
        })
        .collect()
}

/// The flats and polygons of one wheel, ready for evaluation at any rolled distance.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelProfile {
    flats: Vec<Flat>,
    circumference: f64,
    /// `None`: a round wheel (no polygon term is evaluated, so a run without polygons keeps
    /// its bits).
    polygons: Option<OutOfRoundWheel>,
}

impl WheelProfile {
    /// Flats of depth 0 are dropped (an empty FMU slot means "no flat").
    pub fn new(flats: &[Flat], wheel_radius: f64) -> Self {
        WheelProfile {
            flats: flats.iter().copied().filter(|f| f.depth > 0.0).collect(),
            circumference: 2.0 * PI * wheel_radius,
            polygons: None,
        }
    }

    /// Flats and polygon orders of wheel `wheel` (1-based, for the messages); polygons of
    /// amplitude 0 are dropped (an unused FMU slot).
    pub fn with_polygons(
        wheel: usize,
        flats: &[Flat],
        polygons: &[Polygon],
        wheel_radius: f64,
    ) -> Result<Self, ModelError> {
        // The radius is the vehicle's parameter: a bad one is named so, not as a polygon's
        // (the polygons turn with it, so they are checked against it below).
        if !(wheel_radius.is_finite() && wheel_radius > 0.0) {
            return Err(ModelError::Parameter(ParameterError {
                parameter: "vehicle.wheelRadius".into(),
                message: format!("must be finite and positive, got {wheel_radius}"),
            }));
        }
        // Each polygon's own field named (order, amplitude, phase), before they are built.
        crate::model::params::validate_polygons(wheel, polygons, wheel_radius)
            .map_err(ModelError::Parameter)?;
        let mut profile = WheelProfile::new(flats, wheel_radius);
        let reject = |m: usize, error: &dyn std::fmt::Display| {
            ModelError::Parameter(ParameterError {
                parameter: format!("wheel[{wheel}].polygon[{m}]"),
                message: error.to_string(),
            })
        };
        let orders = polygons
            .iter()
            .enumerate()
            .map(|(i, p)| {
                WheelPolygon::new(p.order, p.amplitude, p.phase).map_err(|e| reject(i + 1, &e))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let wheel_polygons =
            OutOfRoundWheel::new(&orders, wheel_radius).map_err(|e| reject(1, &e))?;
        if !wheel_polygons.is_round() {
            profile.polygons = Some(wheel_polygons);
        }
        Ok(profile)
    }

    /// The wheel's radius deviation `r(s)` at the contact point after rolling `s`: its flats
    /// and its polygons (MODEL.md "Real track": `r_j += a_n sin(n s_j / R + φ_n)`).
    #[inline]
    pub fn depth(&self, rolled: f64) -> f64 {
        match &self.polygons {
            None => self.flat_depth(rolled),
            Some(polygons) => self.flat_depth(rolled) + polygons.deviation(rolled),
        }
    }

    /// `r` in the static solves of the moving start (MODEL.md "Initial state") after the
    /// start's shift made the wheel roll `rolled`: the flats turn with the wheel (a flat at
    /// the contact is met quasi-statically), the polygons stay at their angle of t = 0, so the
    /// start's rates are the perfect wheel's (MODEL.md's check value R2 is computed so).
    pub(crate) fn start_depth(&self, rolled: f64) -> f64 {
        match &self.polygons {
            None => self.flat_depth(rolled),
            Some(polygons) => self.flat_depth(rolled) + polygons.deviation(0.0),
        }
    }

    /// `dr/ds` of flats and polygons, used for the tread velocity `ẇ_w − v·dr/ds`.
    pub fn slope(&self, rolled: f64) -> f64 {
        match &self.polygons {
            None => self.flat_slope(rolled),
            Some(polygons) => self.flat_slope(rolled) + polygons.deviation_and_slope(rolled).1,
        }
    }

    /// Depth of the flats alone: `u = (s − s₀) mod 2πR`, `r = D/2·(1 − cos(2πu/L))` for
    /// `0 ≤ u < L` (flats add up).
    fn flat_depth(&self, rolled: f64) -> f64 {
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

    /// `dr/ds` of the flats alone.
    fn flat_slope(&self, rolled: f64) -> f64 {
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
