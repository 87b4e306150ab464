//! Nonlinear Hertz wheel–rail contact with loss of contact (MODEL.md "Wheel–rail contact").

/// Contact force `P = C_H·max(0, δ)^{3/2}` for the compression `δ = w_w − w_r − r` (m).
pub fn hertz_force(hertz_coefficient: f64, compression: f64) -> f64 {
    if compression > 0.0 {
        hertz_coefficient * compression * compression.sqrt()
    } else {
        0.0
    }
}

/// `dP/dδ = 1.5·C_H·√δ` (0 without contact).
pub fn hertz_stiffness(hertz_coefficient: f64, compression: f64) -> f64 {
    if compression > 0.0 {
        1.5 * hertz_coefficient * compression.sqrt()
    } else {
        0.0
    }
}

/// Compression under a static force `P ≥ 0`: `δ = (P/C_H)^{2/3}` (the exact inverse of
/// `hertz_force`, so the static solve needs no iteration).
pub fn hertz_compression(hertz_coefficient: f64, force: f64) -> f64 {
    if force > 0.0 {
        (force / hertz_coefficient).powf(2.0 / 3.0)
    } else {
        0.0
    }
}
