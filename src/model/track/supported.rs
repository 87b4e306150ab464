//! The track's right-hand side with support defects in the window (MODEL.md "Support
//! defects"): the uniform sums of `equations.rs` plus the local corrections of `supports.rs`,
//! and the placement of the defects as the window moves.

use super::equations::{Loads, Track};
use super::supports::{ModalElongations, SupportLaw};

impl Track {
    /// Places the support defects for the window at offset `o` (sleepers `o + 1 … o + N` of
    /// the line; MODEL.md "Running any distance"): the travelling window calls this when it
    /// moves, a runner before it steps. Nothing to do when they are placed for `o` already.
    pub fn place_supports(&mut self, offset: i64) {
        if self.supports.offset != offset {
            self.supports.place(offset);
        }
    }

    /// How many defective sleepers the window holds now.
    pub fn supports_in_window(&self) -> usize {
        self.supports.placed.len()
    }

    /// Whether any support defect acts in the window now (the right-hand side then adds the
    /// corrections; the exponential scheme refuses a track with defects, `SolverParams`).
    #[inline(always)]
    pub fn has_supports(&self) -> bool {
        !self.supports.placed.is_empty()
    }

    /// The support law of sleeper `sleeper` of the line: its defect's, else the nominal one.
    pub fn support_law(&self, sleeper: i64) -> SupportLaw {
        self.supports
            .law(sleeper)
            .unwrap_or_else(|| self.supports.nominal())
    }

    /// The modal corrections of the pad and ballast forces for the elongations `e` (module
    /// docs), into `pad` and `ballast` (N values each, overwritten).
    #[inline(always)]
    pub fn support_corrections(&self, e: &ModalElongations, pad: &mut [f64], ballast: &mut [f64]) {
        self.supports.corrections(e, pad, ballast);
    }

    /// Time derivative of the track state with the support defects in the window (the
    /// corrections of the module docs added to `derivative`'s sums).
    pub(super) fn supported_derivative(&mut self, state: &[f64], loads: Loads, rate: &mut [f64]) {
        let (k_modes, n) = (self.modes, self.sleepers);
        let positions = self.positions_len();
        let (q, q_rate) = (&state[..k_modes], &state[positions..positions + k_modes]);
        // Q_m and Q̇_m, the rail at the sleepers per sleeper mode.
        self.rail_at_sleepers.fill(0.0);
        self.rail_rate_at_sleepers.fill(0.0);
        for ((alias, qk), qk_rate) in self.alias.iter().zip(q).zip(q_rate) {
            if let Some(m) = alias.sleeper_mode {
                self.rail_at_sleepers[m] += alias.sign * qk;
                self.rail_rate_at_sleepers[m] += alias.sign * qk_rate;
            }
        }
        let a = &state[k_modes..k_modes + n];
        let b = &state[k_modes + n..positions];
        let a_rate = &state[positions + k_modes..positions + k_modes + n];
        let b_rate = &state[positions + k_modes + n..];
        let supports = &mut self.supports;
        {
            let (pad, rest) = supports.elongations.split_at_mut(n);
            let (pad_rate, rest) = rest.split_at_mut(n);
            let (ballast, ballast_rate) = rest.split_at_mut(n);
            for m in 0..n {
                pad[m] = self.rail_at_sleepers[m] - a[m];
                pad_rate[m] = self.rail_rate_at_sleepers[m] - a_rate[m];
                ballast[m] = a[m] - b[m];
                ballast_rate[m] = a_rate[m] - b_rate[m];
            }
        }
        let mut pad_correction = std::mem::take(&mut supports.pad_correction);
        let mut ballast_correction = std::mem::take(&mut supports.ballast_correction);
        {
            let e = &supports.elongations;
            let elongations = ModalElongations {
                pad: &e[..n],
                pad_rate: &e[n..2 * n],
                ballast: &e[2 * n..3 * n],
                ballast_rate: &e[3 * n..],
            };
            supports.corrections(&elongations, &mut pad_correction, &mut ballast_correction);
        }

        let p = &self.params;
        let (d_positions, d_rates) = rate.split_at_mut(positions);
        d_positions.copy_from_slice(&state[positions..]);
        let (q_acc, rest) = d_rates.split_at_mut(k_modes);
        let (a_acc, b_acc) = rest.split_at_mut(n);
        let (inv_ms, inv_mb) = (1.0 / p.sleeper_mass, 1.0 / p.ballast_mass);
        for m in 0..n {
            let rail = self.rail_at_sleepers[m];
            let rail_rate = self.rail_rate_at_sleepers[m];
            let pad = p.pad_stiffness * (rail - a[m])
                + p.pad_damping * (rail_rate - a_rate[m])
                + pad_correction[m];
            let ballast = p.ballast_stiffness * (a[m] - b[m])
                + p.ballast_damping * (a_rate[m] - b_rate[m])
                + ballast_correction[m];
            a_acc[m] = (pad - ballast) * inv_ms;
            b_acc[m] = (ballast
                - self.ballast_support_stiffness[m] * b[m]
                - self.ballast_support_damping[m] * b_rate[m])
                * inv_mb;
            self.pad_force_modal[m] = pad;
        }
        self.supports.pad_correction = pad_correction;
        self.supports.ballast_correction = ballast_correction;

        // Rail modes: q̈_k = −ω_k² q_k + 2/(m_r l)·[Σ_j P_j sin(kπx_j/l) − Σ_i F_p,i sin(kπx_i/l)].
        let pad_projection = 0.5 * (n as f64 + 1.0);
        let factor = self.modal_force_factor;
        for (k, ((acc, qk), omega_sq)) in q_acc
            .iter_mut()
            .zip(q)
            .zip(&self.rail_stiffness_per_mass)
            .enumerate()
        {
            let generalized: f64 = match loads {
                Loads::Points(loads) => loads.iter().map(|l| l.force * l.shape[k]).sum(),
                Loads::Generalized(generalized) => generalized[k],
            };
            let alias = self.alias[k];
            let pad = alias
                .sleeper_mode
                .map_or(0.0, |m| alias.sign * self.pad_force_modal[m]);
            *acc = -omega_sq * qk + factor * (generalized - pad_projection * pad);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::{SupportDefect, TrackParams};
    use crate::model::track::PointLoad;

    /// The corrected right-hand side with a defect whose law is the nominal one (forced through
    /// the correction, which the placement otherwise skips) is the uniform right-hand side to
    /// round-off: the corrections are differences of forces of the size of the nominal ones.
    #[test]
    fn a_nominal_law_through_the_corrections_is_the_uniform_track_to_round_off() {
        let nominal_params = TrackParams::default();
        let mut uniform = Track::new(&nominal_params);
        let mut params = nominal_params.clone();
        params.defects = (20..=40)
            .map(|sleeper| SupportDefect {
                pad_stiffness_factor: 2.0,
                ..SupportDefect::nominal(sleeper)
            })
            .collect();
        let mut corrected = Track::new(&params);
        assert_eq!(corrected.supports_in_window(), 21);
        let nominal = corrected.supports.nominal();
        for placed in corrected.supports.placed.iter_mut() {
            placed.law = nominal;
            placed.pad = true;
            placed.ballast = true;
        }
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let state: Vec<f64> = (0..uniform.state_len())
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                1e-3 * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
            })
            .collect();
        let shape = uniform.mode_shape_at(20.3);
        let loads = [PointLoad {
            force: 1e5,
            shape: &shape,
        }];
        let mut a = vec![0.0; state.len()];
        let mut b = vec![0.0; state.len()];
        uniform.derivative(&state, &loads, &mut a);
        corrected.derivative(&state, &loads, &mut b);
        let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0f64, f64::max);
        assert!(worst <= 1e-13 * scale, "{worst} against {scale}");
    }

    /// Defects whose factors are all 1 and gaps 0 are not placed: the window holds none.
    #[test]
    fn nominal_defects_are_not_placed() {
        let mut params = TrackParams::default();
        params.defects = (1..=100).map(SupportDefect::nominal).collect();
        params.defects[49].gap = 1e-3;
        let track = Track::new(&params);
        assert_eq!(track.supports_in_window(), 1);
        assert_eq!(track.support_law(50).gap, 1e-3);
        assert_eq!(track.support_law(51), SupportLaw::nominal(&params));
    }
}
