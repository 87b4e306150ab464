//! Out-of-round wheels (MODEL.md "Real track"): the polygon orders of a wheel, their
//! parameters and the checks of one wheel's set. The radius deviation they make is `polygon`'s.

use super::checks::{finite, reject, ParameterError};
use serde::{Deserialize, Serialize};

/// Most polygon orders a wheel may carry (the FMUs expose three slots per wheel).
pub const MAX_POLYGONS_PER_WHEEL: usize = 3;

/// Highest polygon order accepted: a 0.42 m wheel of order 1000 has a wavelength of 2.6 mm,
/// already shorter than the contact patch; anything above is a typing error.
pub const MAX_POLYGON_ORDER: i64 = 1000;

/// One polygon order of a wheel: `r_j += a sin(n s_j / R + φ)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Polygon {
    /// `n ≥ 1`.
    pub order: i64,
    /// `a` (m); 0 means an unused slot.
    pub amplitude: f64,
    /// `φ` (rad).
    #[serde(default)]
    pub phase: f64,
}

/// Checks the polygons of one wheel (`wheel` is 1-based) of radius `wheel_radius`, naming
/// `wheel[j].polygon[m].*`.
pub fn validate_polygons(
    wheel: usize,
    polygons: &[Polygon],
    wheel_radius: f64,
) -> Result<(), ParameterError> {
    let name = |m: usize, field: &str| format!("wheel[{wheel}].polygon[{m}].{field}");
    if polygons.len() > MAX_POLYGONS_PER_WHEEL {
        return Err(reject(
            format!("wheel[{wheel}].polygon"),
            format!(
                "at most {MAX_POLYGONS_PER_WHEEL} polygon orders per wheel, got {}",
                polygons.len()
            ),
        ));
    }
    let mut sum = 0.0;
    for (index, polygon) in polygons.iter().enumerate() {
        let m = index + 1;
        if !(1..=MAX_POLYGON_ORDER).contains(&polygon.order) {
            return Err(reject(
                name(m, "order"),
                format!(
                    "must be between 1 and {MAX_POLYGON_ORDER}, got {}",
                    polygon.order
                ),
            ));
        }
        finite(&name(m, "amplitude"), polygon.amplitude)?;
        finite(&name(m, "phase"), polygon.phase)?;
        sum += polygon.amplitude.abs();
        // A deviation of a tenth of the radius is no longer a polygonal wear pattern.
        if sum >= 0.1 * wheel_radius {
            return Err(reject(
                name(m, "amplitude"),
                format!(
                    "the polygon amplitudes of wheel {wheel} add up to {sum} m, not small \
                     against the wheel radius {wheel_radius} m"
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polygon(order: i64, amplitude: f64) -> Polygon {
        Polygon {
            order,
            amplitude,
            phase: 0.0,
        }
    }

    #[test]
    fn bad_polygons_name_the_slot() {
        let cases = [
            (vec![polygon(0, 1e-4)], "wheel[2].polygon[1].order"),
            (
                vec![polygon(10, 1e-4), polygon(-3, 0.0)],
                "wheel[2].polygon[2].order",
            ),
            (vec![polygon(10, f64::NAN)], "wheel[2].polygon[1].amplitude"),
            (vec![polygon(10, 0.05)], "wheel[2].polygon[1].amplitude"),
            (vec![polygon(1, 0.0); 4], "wheel[2].polygon"),
        ];
        for (polygons, name) in cases {
            let error = validate_polygons(2, &polygons, 0.42).unwrap_err();
            assert_eq!(error.parameter, name, "{polygons:?}");
        }
        let mut phased = polygon(10, 5e-5);
        phased.phase = f64::INFINITY;
        assert_eq!(
            validate_polygons(1, &[phased], 0.42).unwrap_err().parameter,
            "wheel[1].polygon[1].phase"
        );
        assert!(validate_polygons(1, &[polygon(10, 5e-5), polygon(3, -1e-4)], 0.42).is_ok());
    }
}
