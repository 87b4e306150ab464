//! The response at one sleeper (MODEL.md eq. 7 and eq. 10) from a probe made once for it.

use super::equations::Track;
use super::modes::dot;
use super::supports::SupportLaw;
use std::f64::consts::PI;

/// Response at one sleeper (MODEL.md eq. 7 and eq. 10).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SleeperResponse {
    /// Rail pad force `F_p,i` (N, compression positive).
    pub pad_force: f64,
    /// Ballast force `F_sb,i = F_b,i + S_i` (MODEL.md eq. 10).
    pub ballast_force: f64,
    /// Rail displacement above the sleeper `w_r(x_i)` (m).
    pub rail_displacement: f64,
    /// `w_s,i` (m).
    pub sleeper_displacement: f64,
    /// `w_b,i` (m).
    pub ballast_displacement: f64,
}

/// What is needed to evaluate one sleeper's response quickly at every output instant.
#[derive(Debug, Clone, PartialEq)]
pub struct SleeperProbe {
    /// Sleeper of the line (any integer: sleeper `i` sits at `x = i·l_s`).
    pub line_sleeper: i64,
    /// The window offset `o` this probe was made for.
    pub offset: i64,
    /// 1-based index in the window, `None` while the window does not hold the sleeper (it is
    /// then at rest and its response is 0).
    pub sleeper: Option<usize>,
    /// `sin(kπx_i/l)`, k = 1..K.
    rail_shape: Vec<f64>,
    /// `S_im = sin(mπi/(N+1))`, m = 1..N.
    sleeper_row: Vec<f64>,
    /// `S_im·λ_m`, m = 1..N, with `λ_m` the eigenvalues of the ballast shear operator: its row
    /// at sleeper i in the DST-I basis, so that `S_i` (MODEL.md, paper eq. 10) is two sums.
    shear_row: Vec<f64>,
    /// The sleeper's pad and ballast (its support defect's, else the nominal ones).
    law: SupportLaw,
}

impl Track {
    /// A probe for sleeper `sleeper` (1-based, `1 ≤ sleeper ≤ N`) of the window at `o = 0`.
    pub fn sleeper_probe(&self, sleeper: usize) -> Option<SleeperProbe> {
        if sleeper == 0 || sleeper > self.sleepers {
            return None;
        }
        Some(self.line_probe(sleeper as i64, 0, Some(sleeper)))
    }

    /// A probe for sleeper `line_sleeper` of the line, which is window sleeper `local` (or
    /// outside the window: `None`) while the window offset is `offset`.
    pub fn line_probe(&self, line_sleeper: i64, offset: i64, local: Option<usize>) -> SleeperProbe {
        let local = local.filter(|&i| (1..=self.sleepers).contains(&i));
        let n1 = self.sleepers as f64 + 1.0;
        let (rail_shape, sleeper_row) = match local {
            Some(i) => (
                self.mode_shape_at(i as f64 * self.params.sleeper_spacing),
                (1..=self.sleepers)
                    .map(|m| (PI * (m * i) as f64 / n1).sin())
                    .collect(),
            ),
            None => (Vec::new(), Vec::new()),
        };
        let shear_row = sleeper_row
            .iter()
            .zip(&self.shear_eigenvalue)
            .map(|(row, eigenvalue)| row * eigenvalue)
            .collect();
        SleeperProbe {
            line_sleeper,
            offset,
            sleeper: local,
            rail_shape,
            sleeper_row,
            shear_row,
            law: self.support_law(line_sleeper),
        }
    }

    /// Pad force, ballast force (eq. 10) and displacements at the probed sleeper (all 0 for a
    /// sleeper outside the window, which is at rest).
    pub fn sleeper_response(&self, state: &[f64], probe: &SleeperProbe) -> SleeperResponse {
        if probe.sleeper.is_none() {
            return SleeperResponse::default();
        }
        let (k_modes, n) = (self.modes, self.sleepers);
        let p = &self.params;
        let rates = self.positions_len();
        let row = &probe.sleeper_row;
        let rail = dot(&state[..k_modes], &probe.rail_shape);
        let rail_rate = dot(&state[rates..rates + k_modes], &probe.rail_shape);
        let a = &state[k_modes..k_modes + n];
        let b = &state[k_modes + n..rates];
        let a_rate = &state[rates + k_modes..rates + k_modes + n];
        let b_rate = &state[rates + k_modes + n..];
        let sleeper = dot(a, row);
        let sleeper_rate = dot(a_rate, row);
        let ballast = dot(b, row);
        let ballast_rate = dot(b_rate, row);
        // S_i = Σ_m S_im λ_m (K_w b_m + C_w ḃ_m) (MODEL.md, paper eq. 10): two sums over the
        // shear row, each in independent partial sums (`dot`).
        let shear = p.ballast_shear_stiffness * dot(b, &probe.shear_row)
            + p.ballast_shear_damping * dot(b_rate, &probe.shear_row);
        let law = &probe.law;
        let ballast_spring = law.ballast_force(sleeper - ballast, sleeper_rate - ballast_rate);
        SleeperResponse {
            pad_force: law.pad_force(rail - sleeper, rail_rate - sleeper_rate),
            ballast_force: ballast_spring + shear,
            rail_displacement: rail,
            sleeper_displacement: sleeper,
            ballast_displacement: ballast,
        }
    }
}
