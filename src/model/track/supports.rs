//! Support defects as local corrections of the uniform track (MODEL.md "Support defects").
//!
//! The uniform blocks stay as they are (the DST-I basis, the fast path). A defective sleeper
//! `i` of the window adds, to the nominal pad and ballast forces there, their differences
//! from its own law:
//!
//! ```text
//! ΔF_p,i = k_p δ_p + c_p δ̇_p − (K_p δ_p + C_p δ̇_p),      δ_p = w_r(x_i) − w_s,i
//! ΔF_b,i = F_b(δ_b, δ̇_b) − (K_b δ_b + C_b δ̇_b),           δ_b = w_s,i − w_b,i
//! F_b = k_b (δ_b − g) + c_b δ̇_b  for δ_b − g > 0, else 0  (a hanging sleeper, g > 0)
//! F_b = k_b δ_b + c_b δ̇_b                                 (g = 0: bonded, as nominal)
//! ```
//!
//! `ΔF_p,i` acts on the rail at `x_i` (up) and on sleeper `i` (down), `ΔF_b,i` on sleeper `i`
//! (up) and its ballast block (down): in the block basis they add
//! `(2/(N+1)) Σ_i S_im ΔF_p,i` to the modal pad force `f_m` (which the rail modes and the
//! sleeper mode feel) and `(2/(N+1)) Σ_i S_im ΔF_b,i` to the modal ballast force. The
//! elongations at sleeper `i` are `δ_p = Σ_m S_im (Q_m − a_m)`, `δ_b = Σ_m S_im (a_m − b_m)`
//! (`Q_m` the rail at the sleepers in the block basis). So each defective sleeper in the
//! window costs four sums and two updates over the N sleeper modes per evaluation, and the
//! uniform track without defects costs nothing more. The track's right-hand side with the
//! corrections is in `supported.rs`.

use crate::model::params::{SupportDefect, TrackParams};
use std::f64::consts::PI;
use std::sync::Arc;

/// The support of one sleeper: its pad and ballast stiffness and damping and the gap under it
/// (MODEL.md "Support defects").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SupportLaw {
    pub pad_stiffness: f64,
    pub pad_damping: f64,
    pub ballast_stiffness: f64,
    pub ballast_damping: f64,
    /// `g` (m); 0: the sleeper rests on the ballast, bonded (the nominal law).
    pub gap: f64,
}

impl SupportLaw {
    /// The nominal support of Table 1.
    pub fn nominal(p: &TrackParams) -> Self {
        SupportLaw {
            pad_stiffness: p.pad_stiffness,
            pad_damping: p.pad_damping,
            ballast_stiffness: p.ballast_stiffness,
            ballast_damping: p.ballast_damping,
            gap: 0.0,
        }
    }

    /// The support of `defect` on the track of `p`.
    pub fn of(defect: &SupportDefect, p: &TrackParams) -> Self {
        SupportLaw {
            pad_stiffness: defect.pad_stiffness_factor * p.pad_stiffness,
            pad_damping: defect.pad_damping_factor * p.pad_damping,
            ballast_stiffness: defect.ballast_stiffness_factor * p.ballast_stiffness,
            ballast_damping: defect.ballast_damping_factor * p.ballast_damping,
            gap: defect.gap,
        }
    }

    /// Pad force `k_p δ_p + c_p δ̇_p` for the pad compression `δ_p = w_r − w_s` and its rate.
    #[inline(always)]
    pub fn pad_force(&self, compression: f64, rate: f64) -> f64 {
        self.pad_stiffness * compression + self.pad_damping * rate
    }

    /// Ballast force for the compression `δ_b = w_s − w_b` and its rate: bonded without a gap,
    /// else acting only while the gap is closed.
    #[inline(always)]
    pub fn ballast_force(&self, compression: f64, rate: f64) -> f64 {
        if self.gap == 0.0 {
            return self.ballast_stiffness * compression + self.ballast_damping * rate;
        }
        let closed = compression - self.gap;
        if closed > 0.0 {
            self.ballast_stiffness * closed + self.ballast_damping * rate
        } else {
            0.0
        }
    }

    /// `dF_b/dδ_b` at rest (the static solve's law, piecewise linear).
    pub(super) fn is_closed_at(&self, compression: f64) -> bool {
        self.gap == 0.0 || compression - self.gap > 0.0
    }
}

/// Elongations of the pads and the ballast in the block basis, per sleeper mode: `Q_m − a_m`,
/// `Q̇_m − ȧ_m`, `a_m − b_m`, `ȧ_m − ḃ_m` (the module docs).
#[derive(Debug, Clone, Copy)]
pub struct ModalElongations<'a> {
    pub pad: &'a [f64],
    pub pad_rate: &'a [f64],
    pub ballast: &'a [f64],
    pub ballast_rate: &'a [f64],
}

/// A defective sleeper of the window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PlacedSupport {
    /// 1-based index in the window.
    pub(super) local: usize,
    pub(super) law: SupportLaw,
    /// Whether its pad, its ballast differs from the nominal one (else that correction is 0).
    pub(super) pad: bool,
    pub(super) ballast: bool,
}

/// The support defects of the line and those the window holds now.
#[derive(Debug, Clone)]
pub(super) struct Supports {
    /// Every defect of the line, by sleeper (ascending), shared between clones.
    line: Arc<[(i64, SupportLaw)]>,
    nominal: SupportLaw,
    sleepers: usize,
    /// `sin(jπ/(N+1))`, j = 0 .. 2(N+1): the DST-I rows `S_im` by table.
    sines: Vec<f64>,
    /// The window offset the placed defects are for.
    pub(super) offset: i64,
    pub(super) placed: Vec<PlacedSupport>,
    /// `S_im`, m = 1..N, of each placed defect (`placed.len() × N`).
    pub(super) rows: Vec<f64>,
    /// Work space of the right-hand side: the elongations (4 × N) and the modal corrections.
    pub(super) elongations: Vec<f64>,
    pub(super) pad_correction: Vec<f64>,
    pub(super) ballast_correction: Vec<f64>,
}

impl Supports {
    pub(super) fn new(p: &TrackParams) -> Self {
        let n = p.sleeper_count;
        let mut line: Vec<(i64, SupportLaw)> = p
            .defects
            .iter()
            .map(|d| (d.sleeper, SupportLaw::of(d, p)))
            .collect();
        line.sort_by_key(|(sleeper, _)| *sleeper);
        let period = 2 * (n + 1);
        let mut supports = Supports {
            line: line.into(),
            nominal: SupportLaw::nominal(p),
            sleepers: n,
            sines: (0..period)
                .map(|j| (PI * j as f64 / (n as f64 + 1.0)).sin())
                .collect(),
            offset: 0,
            placed: Vec::new(),
            rows: Vec::new(),
            elongations: vec![0.0; 4 * n],
            pad_correction: vec![0.0; n],
            ballast_correction: vec![0.0; n],
        };
        supports.place(0);
        supports
    }

    /// Places the defects for the window at offset `offset` (sleepers `offset + 1 ..
    /// offset + N`): O(log D + d·N) for d of the D defects of the line in the window.
    pub(super) fn place(&mut self, offset: i64) {
        self.offset = offset;
        self.placed.clear();
        self.rows.clear();
        let n = self.sleepers;
        let first = self.line.partition_point(|(s, _)| *s <= offset);
        let period = self.sines.len();
        for &(sleeper, law) in self.line[first..].iter() {
            let Some(local) = sleeper
                .checked_sub(offset)
                .and_then(|i| usize::try_from(i).ok())
                .filter(|&i| (1..=n).contains(&i))
            else {
                break;
            };
            let nominal = self.nominal;
            let pad = law.pad_stiffness != nominal.pad_stiffness
                || law.pad_damping != nominal.pad_damping;
            let ballast = law.gap != 0.0
                || law.ballast_stiffness != nominal.ballast_stiffness
                || law.ballast_damping != nominal.ballast_damping;
            if !pad && !ballast {
                // Every factor 1 and no gap: the nominal support, no correction. Not placing
                // it keeps the uniform fast path (and its bits) where only such sleepers are.
                continue;
            }
            self.placed.push(PlacedSupport {
                local,
                law,
                pad,
                ballast,
            });
            // S_im = sin(mπi/(N+1)) = sines[(m·i) mod 2(N+1)].
            let mut j = 0;
            for _ in 0..n {
                j += local;
                if j >= period {
                    j -= period;
                }
                self.rows.push(self.sines[j]);
            }
        }
    }

    /// The law of sleeper `sleeper` of the line, if it is defective.
    pub(super) fn law(&self, sleeper: i64) -> Option<SupportLaw> {
        self.line
            .binary_search_by_key(&sleeper, |(s, _)| *s)
            .ok()
            .map(|at| self.line[at].1)
    }

    /// The nominal law.
    pub(super) fn nominal(&self) -> SupportLaw {
        self.nominal
    }

    /// The modal corrections of the pad and ballast forces (module docs) for the elongations
    /// `e`, into `pad` and `ballast` (N values each, overwritten).
    #[inline(always)]
    pub(super) fn corrections(&self, e: &ModalElongations, pad: &mut [f64], ballast: &mut [f64]) {
        pad.fill(0.0);
        ballast.fill(0.0);
        let n = self.sleepers;
        let scale = 2.0 / (n as f64 + 1.0);
        let nominal = self.nominal;
        for (placed, row) in self.placed.iter().zip(self.rows.chunks_exact(n)) {
            let [pad_c, pad_rate, ballast_c, ballast_rate] =
                dot4(row, [e.pad, e.pad_rate, e.ballast, e.ballast_rate]);
            let pad_change = if placed.pad {
                placed.law.pad_force(pad_c, pad_rate) - nominal.pad_force(pad_c, pad_rate)
            } else {
                0.0
            };
            let ballast_change = if placed.ballast {
                placed.law.ballast_force(ballast_c, ballast_rate)
                    - nominal.ballast_force(ballast_c, ballast_rate)
            } else {
                0.0
            };
            let (pad_weight, ballast_weight) = (scale * pad_change, scale * ballast_change);
            for ((p, b), s) in pad.iter_mut().zip(ballast.iter_mut()).zip(row) {
                *p += pad_weight * s;
                *b += ballast_weight * s;
            }
        }
    }
}

/// `[Σ row·x_0, …, Σ row·x_3]`, each in four independent partial sums (so it vectorises).
#[inline(always)]
fn dot4(row: &[f64], xs: [&[f64]; 4]) -> [f64; 4] {
    const LANES: usize = 4;
    let n = row.len();
    let mut partial = [[0.0; LANES]; 4];
    let whole = n - n % LANES;
    let mut i = 0;
    while i < whole {
        for (sum, x) in partial.iter_mut().zip(&xs) {
            for lane in 0..LANES {
                sum[lane] += row[i + lane] * x[i + lane];
            }
        }
        i += LANES;
    }
    let mut out = [0.0; 4];
    for ((value, sum), x) in out.iter_mut().zip(&partial).zip(&xs) {
        *value = (sum[0] + sum[1]) + (sum[2] + sum[3]);
        for j in whole..n {
            *value += row[j] * x[j];
        }
    }
    out
}
