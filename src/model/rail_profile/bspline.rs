//! The uniform cubic B-spline that joins a generated profile's grid samples: C2 (value, slope
//! and curvature continuous across the grid nodes), local (four samples per cell) and cheap.
//!
//! The cell `[x_i, x_{i+1}]` with `u = (x − x_i)/dx ∈ [0, 1)` reads the control points
//! `c_{i−1} … c_{i+2}`: `s(u) = Σ b_m(u) c_{i−1+m}` with `b_0 = (1−u)³/6`,
//! `b_1 = (3u³ − 6u² + 4)/6`, `b_2 = (−3u³ + 3u² + 3u + 1)/6`, `b_3 = u³/6`.
//!
//! The spline approximates rather than interpolates: control points `c_i = sin(ω i + φ)` give
//! `gain(ω) · sin(ω u + φ)` plus images at `2πm ± ω` (m ≥ 1) of relative size
//! `(ω/(2πm ∓ ω))⁴`. Dividing each sinusoid's amplitude by `gain(ω)` before sampling (done
//! where the sinusoids are made) makes the fundamental exact; only the images are left.

use std::f64::consts::PI;

/// The cell's polynomial `a0 + a1 u + a2 u² + a3 u³` from its control points `c`.
#[inline(always)]
pub fn cell_polynomial([c0, c1, c2, c3]: [f64; 4]) -> [f64; 4] {
    [
        (c0 + 4.0 * c1 + c2) * (1.0 / 6.0),
        0.5 * (c2 - c0),
        0.5 * (c0 + c2) - c1,
        (c3 - c0) * (1.0 / 6.0) + 0.5 * (c1 - c2),
    ]
}

/// Value of a cell's polynomial at `u`, in Horner form.
#[inline(always)]
pub fn value([a0, a1, a2, a3]: [f64; 4], u: f64) -> f64 {
    ((a3 * u + a2) * u + a1) * u + a0
}

/// Value and `ds/du` of a cell's polynomial at `u`.
#[inline(always)]
pub fn value_and_derivative([a0, a1, a2, a3]: [f64; 4], u: f64) -> (f64, f64) {
    let value = ((a3 * u + a2) * u + a1) * u + a0;
    let derivative = (3.0 * a3 * u + 2.0 * a2) * u + a1;
    (value, derivative)
}

/// Gain of the spline for a sinusoid of `ω` rad per grid step: the Fourier transform of the
/// cubic B-spline, `sinc⁴(ω/2) = (sin(ω/2)/(ω/2))⁴`.
pub fn gain(omega: f64) -> f64 {
    let half = 0.5 * omega;
    if half.abs() < 1e-8 {
        1.0
    } else {
        (half.sin() / half).powi(4)
    }
}

/// Amplitude of the largest image (m = 1, `2π − ω`) relative to the fundamental, `(ω/(2π − ω))⁴`
/// for `0 ≤ ω < π`; its slope relative to the fundamental's is the cube of the ratio, its
/// curvature the square.
pub fn image_ratio(omega: f64) -> f64 {
    omega / (2.0 * PI - omega)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the basis functions summed directly.
    fn by_basis(c: [f64; 4], u: f64) -> f64 {
        let b0 = (1.0 - u).powi(3) / 6.0;
        let b1 = (3.0 * u.powi(3) - 6.0 * u * u + 4.0) / 6.0;
        let b2 = (-3.0 * u.powi(3) + 3.0 * u * u + 3.0 * u + 1.0) / 6.0;
        let b3 = u.powi(3) / 6.0;
        b0 * c[0] + b1 * c[1] + b2 * c[2] + b3 * c[3]
    }

    #[test]
    fn profile_bspline_horner_form_is_the_basis_sum() {
        let c = [0.3, -1.2, 2.5, 0.7];
        for k in 0..=10 {
            let u = k as f64 / 10.0;
            assert!((value(cell_polynomial(c), u) - by_basis(c, u)).abs() < 1e-14);
            let h = 1e-6;
            let numeric = (by_basis(c, u + h) - by_basis(c, u - h)) / (2.0 * h);
            assert!((value_and_derivative(cell_polynomial(c), u).1 - numeric).abs() < 1e-8);
        }
        // Partition of unity: a constant is reproduced exactly.
        assert_eq!(value(cell_polynomial([2.0; 4]), 0.37), 2.0);
    }

    /// Value, slope and curvature agree where two cells meet (C2).
    #[test]
    fn profile_bspline_is_c2_across_a_node() {
        let samples = [0.3, -1.2, 2.5, 0.7, -0.4];
        let left = [samples[0], samples[1], samples[2], samples[3]];
        let right = [samples[1], samples[2], samples[3], samples[4]];
        let (v_left, d_left) = value_and_derivative(cell_polynomial(left), 1.0);
        let (v_right, d_right) = value_and_derivative(cell_polynomial(right), 0.0);
        assert!((v_left - v_right).abs() < 1e-14);
        assert!((d_left - d_right).abs() < 1e-14);
        let curvature = |c: [f64; 4], u: f64| {
            let [_, _, a2, a3] = cell_polynomial(c);
            2.0 * a2 + 6.0 * a3 * u
        };
        assert!((curvature(left, 1.0) - curvature(right, 0.0)).abs() < 1e-14);
    }

    /// A sampled sinusoid through the spline is `gain(ω)` times the sinusoid, to the images.
    #[test]
    fn profile_bspline_gain_is_sinc_to_the_fourth() {
        let omega = 2.0 * PI / 16.0;
        let phase = 0.4;
        let control = |i: i64| (omega * i as f64 + phase).sin();
        let mut worst: f64 = 0.0;
        for i in 0..16_i64 {
            for k in 0..8 {
                let u = k as f64 / 8.0;
                let c = [control(i - 1), control(i), control(i + 1), control(i + 2)];
                let exact = gain(omega) * (omega * (i as f64 + u) + phase).sin();
                worst = worst.max((value(cell_polynomial(c), u) - exact).abs());
            }
        }
        // Images at 2πm ∓ ω: (1/15)⁴ + (1/17)⁴ + (1/31)⁴ + … = 3.4e-5 of the amplitude at most.
        let bound: f64 = (1..100)
            .map(|m| {
                let image = 2.0 * PI * m as f64;
                (omega / (image - omega)).powi(4) + (omega / (image + omega)).powi(4)
            })
            .sum();
        assert!(worst <= bound, "{worst} > {bound}");
        assert!(worst > 0.1 * bound, "the images are real: {worst}");
    }
}
