//! The wheel flats (MODEL.md "the wheel flat"): their parameters and the checks of one
//! wheel's set.

use super::checks::{finite, non_negative, positive, reject, ParameterError};
use serde::{Deserialize, Serialize};

/// Most flats a wheel may carry (the FMUs expose three slots per wheel).
pub const MAX_FLATS_PER_WHEEL: usize = 3;

/// One haversine wheel flat (MODEL.md "the wheel flat").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Flat {
    /// `D` (m); 0 means no flat.
    pub depth: f64,
    /// `L` (m).
    pub length: f64,
    /// `s_0`: rolled distance at which the leading edge first reaches the rail (m).
    pub position: f64,
}

/// Checks the flats of one wheel (`wheel` is 1 for the front, 2 for the rear wheel).
pub fn validate_flats(
    wheel: usize,
    flats: &[Flat],
    circumference: f64,
) -> Result<(), ParameterError> {
    let name = |m: usize, field: &str| format!("wheel[{wheel}].flat[{m}].{field}");
    if flats.len() > MAX_FLATS_PER_WHEEL {
        return Err(reject(
            format!("wheel[{wheel}].flat"),
            format!(
                "at most {MAX_FLATS_PER_WHEEL} flats per wheel, got {}",
                flats.len()
            ),
        ));
    }
    for (index, flat) in flats.iter().enumerate() {
        let m = index + 1;
        non_negative(&name(m, "depth"), flat.depth)?;
        finite(&name(m, "length"), flat.length)?;
        finite(&name(m, "position"), flat.position)?;
        if flat.depth == 0.0 {
            continue;
        }
        positive(&name(m, "length"), flat.length)?;
        if flat.length > circumference {
            return Err(reject(
                name(m, "length"),
                format!(
                    "{} m is longer than the wheel circumference 2πR = {circumference:.4} m",
                    flat.length
                ),
            ));
        }
        if flat.depth >= flat.length {
            return Err(reject(
                name(m, "depth"),
                format!(
                    "{} m is not small against the flat length {} m: not a flat",
                    flat.depth, flat.length
                ),
            ));
        }
    }
    // Overlap on the wheel circle: two arcs [s0, s0 + L) modulo 2πR.
    for (i, a) in flats.iter().enumerate() {
        for (j, b) in flats.iter().enumerate().skip(i + 1) {
            if a.depth == 0.0 || b.depth == 0.0 {
                continue;
            }
            let gap = (b.position - a.position).rem_euclid(circumference);
            let overlap = gap < a.length || circumference - gap < b.length;
            if overlap {
                return Err(reject(
                    name(j + 1, "position"),
                    format!(
                        "flat {} overlaps flat {} on wheel {wheel} (flats must not overlap on \
                         the wheel circumference)",
                        j + 1,
                        i + 1
                    ),
                ));
            }
        }
    }
    Ok(())
}
