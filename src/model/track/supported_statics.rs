//! The static deflection with support defects in the window (MODEL.md "Initial state",
//! "Support defects"): the uniform blocks in closed form under the point loads and the
//! defects' correction forces, which an active-set iteration on the gap contacts finds.
//!
//! At rest the correction of defective sleeper `j` (`supports` module docs) is piecewise
//! linear in its elongations `e_j = (δ_p, δ_b)`: `ΔF_p = (k_p − K_p) δ_p`, and
//! `ΔF_b = (k_b − K_b) δ_b − k_b g` while the gap is closed (`δ_b > g`, or always without a
//! gap), `ΔF_b = −K_b δ_b` while it is open. The uniform track is linear, so the elongations
//! are `e = e₀ + A·ΔF`, with `e₀` those under the point loads alone and `A` the influence of
//! unit corrections, in closed form per block:
//!
//! ```text
//! F_m = (free_m + r_m/K_b + p_m/K_p) / D_m,    D_m = 1/K_p + 1/K_b + 1/(K_f + λ_m K_w) + β Σ 1/ω_k²
//! pad elongation (F_m − p_m)/K_p,   ballast elongation (F_m − r_m)/K_b   (per sleeper mode)
//! ```
//!
//! for the modal pad and ballast corrections `p_m`, `r_m`. For a set of closed gaps the
//! corrections solve `(I − D A) ΔF = D e₀ + c` (one LU of 2d × 2d for d defective sleepers);
//! the set is then updated from the elongations it gives, until it no longer changes. The
//! equilibrium is unique (the potential energy of the springs is convex in the displacements),
//! and each set's solution is exact, so the result holds to round-off (one step of iterative
//! refinement). The cost is O(d²·N) for `A` and O(d³) per iteration.

use super::equations::{StaticTerms, Track};
use crate::model::error::ModelError;
use crate::model::params::ParameterError;
use nalgebra::{DMatrix, DVector};

/// Iterations of the active set allowed before the static solve gives up (each one changes
/// the state of at least one gap; a few suffice in practice).
const MAX_ACTIVE_SET_ITERATIONS: usize = 100;

impl Track {
    /// Static deflection under point loads `(x, P)` with the support defects in the window,
    /// to round-off (module docs); `Err` says why it could not be found.
    pub fn checked_static_state(&self, loads: &[(f64, f64)]) -> Result<Vec<f64>, String> {
        let (k_modes, n) = (self.modes, self.sleepers);
        let p = &self.params;
        let (kp, kb) = (p.pad_stiffness, p.ballast_stiffness);
        let StaticTerms {
            generalized,
            free_rail,
            rail_flexibility,
            beta,
        } = self.static_terms(loads);
        let denominator: Vec<f64> = (0..n)
            .map(|m| {
                1.0 / kp
                    + 1.0 / kb
                    + 1.0 / self.ballast_support_stiffness[m]
                    + beta * rail_flexibility[m]
            })
            .collect();
        let supports = &self.supports;
        let placed = &supports.placed;
        let rows: Vec<&[f64]> = supports.rows.chunks_exact(n).collect();
        let d = placed.len();
        let scale = 2.0 / (n as f64 + 1.0);

        // Elongations under the point loads alone, at each defective sleeper.
        let nominal_force: Vec<f64> = (0..n).map(|m| free_rail[m] / denominator[m]).collect();
        let mut start = DVector::<f64>::zeros(2 * d);
        for (j, row) in rows.iter().enumerate() {
            let force: f64 = row.iter().zip(&nominal_force).map(|(s, f)| s * f).sum();
            start[2 * j] = force / kp;
            start[2 * j + 1] = force / kb;
        }
        // Influence of unit corrections (pad, ballast) at sleeper j on the elongations at i.
        let mut influence = DMatrix::<f64>::zeros(2 * d, 2 * d);
        for i in 0..d {
            for j in 0..=i {
                let w: f64 = scale
                    * (0..n)
                        .map(|m| rows[i][m] * rows[j][m] / denominator[m])
                        .sum::<f64>();
                let same = if i == j { 1.0 } else { 0.0 };
                let entries = [
                    (0, 0, w / (kp * kp) - same / kp),
                    (0, 1, w / (kp * kb)),
                    (1, 0, w / (kp * kb)),
                    (1, 1, w / (kb * kb) - same / kb),
                ];
                for (a, b, value) in entries {
                    influence[(2 * i + a, 2 * j + b)] = value;
                    influence[(2 * j + b, 2 * i + a)] = value;
                }
            }
        }

        let mut closed: Vec<bool> = placed
            .iter()
            .enumerate()
            .map(|(j, s)| s.law.is_closed_at(start[2 * j + 1]))
            .collect();
        let mut corrections = DVector::<f64>::zeros(2 * d);
        let mut settled = false;
        for _ in 0..MAX_ACTIVE_SET_ITERATIONS {
            // ΔF = D e + c for this set of closed gaps.
            let mut slope = DVector::<f64>::zeros(2 * d);
            let mut offset = DVector::<f64>::zeros(2 * d);
            for (j, s) in placed.iter().enumerate() {
                if s.pad {
                    slope[2 * j] = s.law.pad_stiffness - kp;
                }
                if s.ballast {
                    if closed[j] {
                        slope[2 * j + 1] = s.law.ballast_stiffness - kb;
                        offset[2 * j + 1] = -s.law.ballast_stiffness * s.law.gap;
                    } else {
                        slope[2 * j + 1] = -kb;
                    }
                }
            }
            let mut system = -DMatrix::from_diagonal(&slope) * &influence;
            for i in 0..2 * d {
                system[(i, i)] += 1.0;
            }
            let rhs = slope.component_mul(&start) + &offset;
            let lu = system.clone().lu();
            let mut solution = lu.solve(&rhs).ok_or_else(|| {
                "the static equilibrium with the support defects is singular (a sleeper \
                 without support)"
                    .to_string()
            })?;
            // One step of iterative refinement.
            let residual = &rhs - &system * &solution;
            if let Some(step) = lu.solve(&residual) {
                solution += step;
            }
            if !solution.iter().all(|v| v.is_finite()) {
                return Err("the static equilibrium with the support defects is not finite".into());
            }
            corrections = solution;
            let elongations = &start + &influence * &corrections;
            let next: Vec<bool> = placed
                .iter()
                .enumerate()
                .map(|(j, s)| s.law.is_closed_at(elongations[2 * j + 1]))
                .collect();
            if next == closed {
                settled = true;
                break;
            }
            closed = next;
        }
        if !settled {
            return Err(format!(
                "the static equilibrium with {d} hanging or defective sleepers did not settle \
                 which gaps are closed in {MAX_ACTIVE_SET_ITERATIONS} iterations"
            ));
        }

        // The state under the point loads and the corrections.
        let mut pad_modal = vec![0.0; n];
        let mut ballast_modal = vec![0.0; n];
        for (j, row) in rows.iter().enumerate() {
            let (pad, ballast) = (scale * corrections[2 * j], scale * corrections[2 * j + 1]);
            for (m, s) in row.iter().enumerate() {
                pad_modal[m] += pad * s;
                ballast_modal[m] += ballast * s;
            }
        }
        let mut pad_force = vec![0.0; n];
        let mut state = vec![0.0; self.state_len()];
        for m in 0..n {
            let force = (free_rail[m] + ballast_modal[m] / kb + pad_modal[m] / kp) / denominator[m];
            pad_force[m] = force;
            let ballast = force / self.ballast_support_stiffness[m];
            state[k_modes + m] = ballast + (force - ballast_modal[m]) / kb;
            state[k_modes + n + m] = ballast;
        }
        for (k, alias) in self.alias.iter().enumerate() {
            let pad = alias
                .sleeper_mode
                .map_or(0.0, |m| alias.sign * pad_force[m]);
            state[k] = (generalized[k] - beta * pad) / self.rail_stiffness_per_mass[k];
        }
        Ok(state)
    }
}

impl Track {
    /// Whether the static deflection under `loads` can be found (`checked_static_state`):
    /// what a runner checks before its moving start, naming `track.defect` when it cannot.
    pub fn check_static(&self, loads: &[(f64, f64)]) -> Result<(), ModelError> {
        if !self.has_supports() {
            return Ok(());
        }
        self.checked_static_state(loads)
            .map(|_| ())
            .map_err(|message| {
                ModelError::Parameter(ParameterError {
                    parameter: "track.defect".into(),
                    message,
                })
            })
    }
}
