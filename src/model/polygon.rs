//! Out-of-round wheels (MODEL.md "Real track"): a polygonal wheel of order `n` has the radius
//! deviation `r_j += a sin(n s_j / R + φ)` (positive where the radius is smaller, as a flat),
//! turning with the wheel's own rolled distance `s_j`. Up to `MAX_POLYGONS_PER_WHEEL` orders
//! per wheel add up.

use std::fmt;

/// Polygon orders a wheel may carry at once.
pub const MAX_POLYGONS_PER_WHEEL: usize = 3;

/// One polygon order of a wheel: order `n ≥ 1`, amplitude `a` (m), phase `φ` (rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelPolygon {
    order: u32,
    amplitude: f64,
    phase: f64,
}

/// A polygon parameter the model cannot use.
#[derive(Debug, Clone, PartialEq)]
pub enum PolygonError {
    /// The order is below 1 (a 0th order would be a smaller wheel, not a polygon).
    OrderBelowOne { order: i64 },
    /// An amplitude, phase or radius is NaN or infinite.
    NotFinite { name: &'static str, value: f64 },
    /// More orders than a wheel may carry.
    TooMany { count: usize },
    /// The wheel radius is not positive.
    BadRadius { radius: f64 },
    /// The amplitudes add up to the wheel's radius or more.
    AmplitudeTooLarge { sum: f64, radius: f64 },
}

impl fmt::Display for PolygonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PolygonError::OrderBelowOne { order } => {
                write!(
                    f,
                    "wheel polygon order {order}: the order must be at least 1"
                )
            }
            PolygonError::NotFinite { name, value } => {
                write!(f, "wheel polygon {name} = {value}: must be finite")
            }
            PolygonError::TooMany { count } => write!(
                f,
                "{count} polygon orders on one wheel: at most {MAX_POLYGONS_PER_WHEEL}"
            ),
            PolygonError::BadRadius { radius } => {
                write!(f, "wheel radius {radius} m: must be finite and positive")
            }
            PolygonError::AmplitudeTooLarge { sum, radius } => write!(
                f,
                "wheel polygon amplitudes add up to {sum} m, not less than the wheel radius \
                 {radius} m"
            ),
        }
    }
}

impl std::error::Error for PolygonError {}

impl WheelPolygon {
    /// Any finite amplitude (a negative one is the phase turned by π) and phase.
    pub fn new(order: i64, amplitude: f64, phase: f64) -> Result<Self, PolygonError> {
        let order = u32::try_from(order)
            .ok()
            .filter(|&n| n >= 1)
            .ok_or(PolygonError::OrderBelowOne { order })?;
        for (name, value) in [("amplitude", amplitude), ("phase", phase)] {
            if !value.is_finite() {
                return Err(PolygonError::NotFinite { name, value });
            }
        }
        Ok(WheelPolygon {
            order,
            amplitude,
            phase,
        })
    }

    pub fn order(&self) -> u32 {
        self.order
    }

    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    pub fn phase(&self) -> f64 {
        self.phase
    }
}

/// The polygons of one wheel, ready for evaluation at any rolled distance.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfRoundWheel {
    polygons: Vec<WheelPolygon>,
    inverse_radius: f64,
}

impl OutOfRoundWheel {
    /// Polygons of amplitude 0 are dropped (an unused slot); their order must still be valid.
    pub fn new(polygons: &[WheelPolygon], wheel_radius: f64) -> Result<Self, PolygonError> {
        if !(wheel_radius.is_finite() && wheel_radius > 0.0) {
            return Err(PolygonError::BadRadius {
                radius: wheel_radius,
            });
        }
        if polygons.len() > MAX_POLYGONS_PER_WHEEL {
            return Err(PolygonError::TooMany {
                count: polygons.len(),
            });
        }
        let sum: f64 = polygons.iter().map(|p| p.amplitude.abs()).sum();
        if sum >= wheel_radius {
            return Err(PolygonError::AmplitudeTooLarge {
                sum,
                radius: wheel_radius,
            });
        }
        Ok(OutOfRoundWheel {
            polygons: polygons
                .iter()
                .copied()
                .filter(|p| p.amplitude != 0.0)
                .collect(),
            inverse_radius: 1.0 / wheel_radius,
        })
    }

    /// The wheel is round: `deviation` is zero everywhere.
    pub fn is_round(&self) -> bool {
        self.polygons.is_empty()
    }

    /// `r(s) = Σ a sin(n s/R + φ)` (m) after rolling `s` (m).
    #[inline]
    pub fn deviation(&self, rolled: f64) -> f64 {
        let turned = rolled * self.inverse_radius;
        self.polygons
            .iter()
            .map(|p| p.amplitude * (p.order as f64 * turned + p.phase).sin())
            .sum()
    }

    /// `r(s)` (m) and `dr/ds` (for the tread velocity `ẇ_w − (ω R) dr/ds`).
    #[inline]
    pub fn deviation_and_slope(&self, rolled: f64) -> (f64, f64) {
        let turned = rolled * self.inverse_radius;
        self.polygons.iter().fold((0.0, 0.0), |(value, slope), p| {
            let order = p.order as f64;
            let (sin, cos) = (order * turned + p.phase).sin_cos();
            (
                value + p.amplitude * sin,
                slope + p.amplitude * order * self.inverse_radius * cos,
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    const RADIUS: f64 = 0.42;

    #[test]
    fn polygon_parameters_are_checked() {
        for order in [0, -3, i64::from(u32::MAX) + 1] {
            assert_eq!(
                WheelPolygon::new(order, 1e-5, 0.0),
                Err(PolygonError::OrderBelowOne { order })
            );
        }
        assert!(matches!(
            WheelPolygon::new(3, f64::NAN, 0.0),
            Err(PolygonError::NotFinite {
                name: "amplitude",
                ..
            })
        ));
        assert!(matches!(
            WheelPolygon::new(3, 1e-5, f64::INFINITY),
            Err(PolygonError::NotFinite { name: "phase", .. })
        ));
        let p = WheelPolygon::new(1, 1e-5, 0.0).unwrap();
        assert_eq!(
            OutOfRoundWheel::new(&[p; 4], RADIUS),
            Err(PolygonError::TooMany { count: 4 })
        );
        for radius in [0.0, -0.42, f64::NAN] {
            assert!(matches!(
                OutOfRoundWheel::new(&[p], radius),
                Err(PolygonError::BadRadius { .. })
            ));
        }
        let huge = WheelPolygon::new(2, -0.3, 0.0).unwrap();
        assert!(matches!(
            OutOfRoundWheel::new(&[huge, huge], RADIUS),
            Err(PolygonError::AmplitudeTooLarge { .. })
        ));
        for error in [
            PolygonError::OrderBelowOne { order: 0 },
            PolygonError::TooMany { count: 4 },
        ] {
            assert!(!error.to_string().is_empty());
        }
        // Three orders are allowed; unused slots (amplitude 0) drop out.
        let unused = WheelPolygon::new(1, 0.0, 0.0).unwrap();
        let wheel = OutOfRoundWheel::new(&[unused, unused, unused], RADIUS).unwrap();
        assert!(wheel.is_round());
        assert_eq!(wheel.deviation_and_slope(1.7), (0.0, 0.0));
    }

    /// MODEL.md R2: a 10th-order polygon, a = 0.05 mm, φ = 0: ten waves per turn, the radius
    /// smallest a quarter wave in, and at 70 km/h a passing frequency of n v / (2πR) = 73.7 Hz.
    #[test]
    fn polygon_r2_has_ten_lobes_per_turn() {
        let polygon = WheelPolygon::new(10, 0.05e-3, 0.0).unwrap();
        let wheel = OutOfRoundWheel::new(&[polygon], RADIUS).unwrap();
        let circumference = 2.0 * PI * RADIUS;
        let quarter_wave = circumference / 40.0;
        assert!((wheel.deviation(quarter_wave) - 0.05e-3).abs() < 1e-15);
        assert!((wheel.deviation(3.0 * quarter_wave) + 0.05e-3).abs() < 1e-15);
        // Upward zero crossings over one turn.
        let steps = 100_000;
        let mut crossings = 0;
        let mut previous = wheel.deviation(1e-9);
        for i in 1..=steps {
            let value = wheel.deviation(1e-9 + circumference * i as f64 / steps as f64);
            if previous < 0.0 && value >= 0.0 {
                crossings += 1;
            }
            previous = value;
        }
        assert_eq!(crossings, 10);
        // One turn later the wheel is the same.
        for s in [0.1, 2.0, 50.0, 10_000.0] {
            assert!((wheel.deviation(s + circumference) - wheel.deviation(s)).abs() < 1e-15);
        }
        let speed = 70.0 / 3.6;
        let frequency = polygon.order() as f64 * speed / circumference;
        assert!((frequency - 73.7).abs() < 0.05, "{frequency} Hz");
    }

    #[test]
    fn polygon_orders_add_and_slope_is_the_derivative() {
        let polygons = [
            WheelPolygon::new(1, 0.1e-3, 0.3).unwrap(),
            WheelPolygon::new(3, -0.02e-3, 1.0).unwrap(),
            WheelPolygon::new(18, 0.01e-3, -2.0).unwrap(),
        ];
        let wheel = OutOfRoundWheel::new(&polygons, RADIUS).unwrap();
        for s in [0.0, 0.37, 1.9, 123.4, -5.0] {
            let by_hand: f64 = polygons
                .iter()
                .map(|p| p.amplitude() * (p.order() as f64 * s / RADIUS + p.phase()).sin())
                .sum();
            let (value, slope) = wheel.deviation_and_slope(s);
            assert!((value - by_hand).abs() < 1e-17);
            assert_eq!(value, wheel.deviation(s));
            let h = 1e-6;
            let numeric = (wheel.deviation(s + h) - wheel.deviation(s - h)) / (2.0 * h);
            assert!(
                (slope - numeric).abs() < 1e-9,
                "s = {s}: {slope} vs {numeric}"
            );
        }
    }
}
