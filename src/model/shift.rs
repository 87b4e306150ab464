//! The two changes of basis of a window shift (MODEL.md "Running any distance"; the closed
//! forms are in `Track::shift_window`), applied entry by entry: the K×K and N×N matrices are
//! never stored, so memory stays O(K + N) however far the window moves.
//!
//! A shift costs O(K² + N²), every bay the bogie runs (some 400 communication steps of 78 µs at
//! 70 km/h). Summed one row at a time, each row is one chain of dependent additions, and the
//! branches of the closed forms keep the compiler from vectorising it. So `LANES` consecutive
//! rows are summed side by side, each lane over the columns in column order with the
//! operations of the one-row loop, and the results are the bits of that loop (kept as
//! `rail_rows_one_by_one` and `sleeper_rows_one_by_one` for the rows beyond the last whole
//! group of lanes, and as the reference of the tests).

use super::simd::{self, CodePath, Kernel};
use std::f64::consts::PI;

/// Rows summed side by side (two AVX2 registers per sum; enough independent sums in flight to
/// hide the latency of an addition).
const LANES: usize = 8;

/// What the closed forms need, O(K + N) numbers, and the work space of a shift.
#[derive(Debug, Clone)]
pub(crate) struct ShiftTables {
    modes: usize,
    sleepers: usize,
    /// `sin θ_k`, `θ_k = kπ l_s/l = kπ/(N+1)`, k = 1..max(K, N).
    sin_bay: Vec<f64>,
    /// `cos θ_k`, k = 1..max(K, N).
    cos_bay: Vec<f64>,
    /// `1/p`, p = 0..2K (entry 0 unused).
    reciprocal: Vec<f64>,
    /// `1/(j − k)` (1-based or 0-based alike) at index `K − 1 − (j − k)`, 0 at `j = k`: the
    /// rows `k, k + 1, …` of column `j` read consecutive entries.
    difference_reciprocal: Vec<f64>,
    /// `g(p) = cot(pπ/(2(N+1)))` for odd `p`, 0 for even `p`, at index `p + N`, p = −N..2N.
    half_cot: Vec<f64>,
    /// `half_cot` in reverse order (the rows of a backward shift read `g(n − m)` for
    /// consecutive `m`).
    half_cot_reversed: Vec<f64>,
    /// Work space: the new rail coordinates and rates, the four new sleeper/ballast vectors.
    rail_work: Vec<f64>,
    sleeper_work: Vec<f64>,
    /// The code path the shift is built for.
    path: CodePath,
}

impl ShiftTables {
    pub(crate) fn new(modes: usize, sleepers: usize) -> Self {
        let n1 = sleepers as f64 + 1.0;
        let largest = modes.max(sleepers);
        let reciprocal: Vec<f64> = (0..=2 * modes)
            .map(|p| if p == 0 { 0.0 } else { 1.0 / p as f64 })
            .collect();
        // Index i holds 1/(j − k) for j − k = K − 1 − i.
        let difference_reciprocal = (0..(2 * modes).saturating_sub(1))
            .map(|i| {
                let difference = modes as i64 - 1 - i as i64;
                match difference {
                    d if d > 0 => reciprocal[d as usize],
                    d if d < 0 => -reciprocal[(-d) as usize],
                    _ => 0.0,
                }
            })
            .collect();
        let half_cot: Vec<f64> = (0..=3 * sleepers)
            .map(|index| {
                let p = index as i64 - sleepers as i64;
                if p % 2 == 0 {
                    0.0
                } else {
                    1.0 / (p as f64 * PI / (2.0 * n1)).tan()
                }
            })
            .collect();
        ShiftTables {
            modes,
            sleepers,
            sin_bay: (1..=largest).map(|k| (k as f64 * PI / n1).sin()).collect(),
            cos_bay: (1..=largest).map(|k| (k as f64 * PI / n1).cos()).collect(),
            reciprocal,
            difference_reciprocal,
            half_cot_reversed: half_cot.iter().rev().copied().collect(),
            half_cot,
            rail_work: vec![0.0; 2 * modes],
            sleeper_work: vec![0.0; 4 * sleepers],
            path: CodePath::detected(),
        }
    }

    /// `T_kk = (N/(N+1)) cos θ_k + sin θ_k/(kπ)` (0-based `k`).
    #[inline(always)]
    fn rail_diagonal(&self, k: usize) -> f64 {
        let n = self.sleepers as f64;
        (n / (n + 1.0)) * self.cos_bay[k] + self.sin_bay[k] * (1.0 / PI) * self.reciprocal[k + 1]
    }

    /// Moves the track state `state` (`2·positions` values, the layout of `Track`) by one bay,
    /// backwards if `backward`.
    pub(crate) fn apply(&mut self, state: &mut [f64], positions: usize, backward: bool) {
        let path = self.path;
        simd::avx2(
            path,
            Shifted {
                tables: self,
                state,
                positions,
                backward,
            },
        );
    }
}

/// The shift as a kernel of `simd`.
struct Shifted<'a> {
    tables: &'a mut ShiftTables,
    state: &'a mut [f64],
    positions: usize,
    backward: bool,
}

impl Kernel for Shifted<'_> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        apply_rows(self.tables, self.state, self.positions, self.backward, true);
    }
}

/// The shift: the whole groups of `LANES` rows side by side if `side_by_side`, the other rows
/// (all of them otherwise: the tests' reference) one at a time.
#[inline(always)]
fn apply_rows(
    tables: &mut ShiftTables,
    state: &mut [f64],
    positions: usize,
    backward: bool,
    side_by_side: bool,
) {
    let whole_groups = |rows: usize| if side_by_side { rows - rows % LANES } else { 0 };
    let (k_modes, n) = (tables.modes, tables.sleepers);
    // Rail: displacements (q) and rates (q̇) through the same matrix.
    let mut rail_work = std::mem::take(&mut tables.rail_work);
    {
        let (rail_new, rate_new) = rail_work.split_at_mut(k_modes);
        let q = &state[..k_modes];
        let q_rate = &state[positions..positions + k_modes];
        let whole = whole_groups(k_modes);
        if backward {
            rail_rows_by_lanes::<true>(tables, q, q_rate, whole, rail_new, rate_new);
        } else {
            rail_rows_by_lanes::<false>(tables, q, q_rate, whole, rail_new, rate_new);
        }
        rail_rows_one_by_one(
            tables,
            q,
            q_rate,
            backward,
            whole..k_modes,
            rail_new,
            rate_new,
        );
    }
    state[..k_modes].copy_from_slice(&rail_work[..k_modes]);
    state[positions..positions + k_modes].copy_from_slice(&rail_work[k_modes..]);
    tables.rail_work = rail_work;

    // Sleepers and ballast: a, b, ȧ, ḃ through the same matrix.
    let starts = [
        k_modes,
        k_modes + n,
        positions + k_modes,
        positions + k_modes + n,
    ];
    let mut work = std::mem::take(&mut tables.sleeper_work);
    let whole = whole_groups(n);
    if backward {
        sleeper_rows_by_lanes::<true>(tables, state, starts, whole, &mut work);
    } else {
        sleeper_rows_by_lanes::<false>(tables, state, starts, whole, &mut work);
    }
    sleeper_rows_one_by_one(tables, state, starts, backward, whole..n, &mut work);
    for (v, &start) in starts.iter().enumerate() {
        state[start..start + n].copy_from_slice(&work[v * n..(v + 1) * n]);
    }
    tables.sleeper_work = work;
}

/// Rail rows `0..whole` (a multiple of `LANES`) of `q' = T q` and `q̇' = T q̇`, `LANES` rows at a
/// time: the entries and sums of `rail_rows_one_by_one`, in the same order.
#[inline(always)]
fn rail_rows_by_lanes<const BACKWARD: bool>(
    tables: &ShiftTables,
    q: &[f64],
    q_rate: &[f64],
    whole: usize,
    rail_new: &mut [f64],
    rate_new: &mut [f64],
) {
    let k_modes = tables.modes;
    let (sin, reciprocal) = (&tables.sin_bay, &tables.reciprocal);
    let inv_pi = 1.0 / PI;
    for first in (0..whole).step_by(LANES) {
        let mut sin_k = [0.0; LANES];
        let mut diagonal = [0.0; LANES];
        // (−1)^{j+k} (1-based) at j = 0, flipped column after column.
        let mut parity = [0.0; LANES];
        for l in 0..LANES {
            let k = first + l;
            sin_k[l] = sin[k];
            diagonal[l] = tables.rail_diagonal(k);
            parity[l] = if k % 2 == 0 { 1.0 } else { -1.0 };
        }
        let mut displacement = [0.0; LANES];
        let mut rate = [0.0; LANES];
        for j in 0..k_modes {
            let start = k_modes - 1 - j + first;
            let differences = &tables.difference_reciprocal[start..start + LANES];
            let sums = &reciprocal[j + first + 2..j + first + 2 + LANES];
            let (sin_j, q_j, rate_j) = (sin[j], q[j], q_rate[j]);
            for l in 0..LANES {
                let signed_sin = parity[l] * sin_k[l];
                let value = inv_pi
                    * ((signed_sin - sin_j) * differences[l] + (signed_sin + sin_j) * sums[l]);
                let value = if BACKWARD { parity[l] * value } else { value };
                let entry = if j == first + l { diagonal[l] } else { value };
                displacement[l] += entry * q_j;
                rate[l] += entry * rate_j;
                parity[l] = -parity[l];
            }
        }
        rail_new[first..first + LANES].copy_from_slice(&displacement);
        rate_new[first..first + LANES].copy_from_slice(&rate);
    }
}

/// Rail rows `rows` of `q' = T q` and `q̇' = T q̇`, one row at a time (`Track::shift_window`:
/// `T_kj` forwards, `T_kj (−1)^{j+k}` backwards).
#[inline(always)]
fn rail_rows_one_by_one(
    tables: &ShiftTables,
    q: &[f64],
    q_rate: &[f64],
    backward: bool,
    rows: std::ops::Range<usize>,
    rail_new: &mut [f64],
    rate_new: &mut [f64],
) {
    let k_modes = tables.modes;
    let (sin, reciprocal) = (&tables.sin_bay, &tables.reciprocal);
    let inv_pi = 1.0 / PI;
    for k in rows {
        let (k1, sin_k) = (k + 1, sin[k]);
        let (mut displacement, mut rate) = (0.0, 0.0);
        for j in 0..k_modes {
            let j1 = j + 1;
            let entry = if j == k {
                tables.rail_diagonal(k)
            } else {
                let parity = if (j1 + k1) % 2 == 0 { 1.0 } else { -1.0 };
                let signed_sin = parity * sin_k;
                let inverse_difference = if j1 > k1 {
                    reciprocal[j1 - k1]
                } else {
                    -reciprocal[k1 - j1]
                };
                let value = inv_pi
                    * ((signed_sin - sin[j]) * inverse_difference
                        + (signed_sin + sin[j]) * reciprocal[j1 + k1]);
                if backward {
                    parity * value
                } else {
                    value
                }
            };
            displacement += entry * q[j];
            rate += entry * q_rate[j];
        }
        rail_new[k] = displacement;
        rate_new[k] = rate;
    }
}

/// Sleeper rows `0..whole` (a multiple of `LANES`) of `a' = U a` (`Uᵀ` backwards) for the four
/// vectors a, b, ȧ, ḃ at `starts`, `LANES` rows at a time: the entries and sums of
/// `sleeper_rows_one_by_one`, in the same order.
#[inline(always)]
fn sleeper_rows_by_lanes<const BACKWARD: bool>(
    tables: &ShiftTables,
    state: &[f64],
    starts: [usize; 4],
    whole: usize,
    work: &mut [f64],
) {
    let n = tables.sleepers;
    let n1_inv = 1.0 / (n as f64 + 1.0);
    let (sin, half_cot) = (&tables.sin_bay, &tables.half_cot);
    let reversed = &tables.half_cot_reversed;
    for first in (0..whole).step_by(LANES) {
        let mut sums = [[0.0; LANES]; 4];
        for col in 0..n {
            // Row m, column col (0-based) reads, forwards, sin θ_col and g(m + col + 2),
            // g(m − col); backwards sin θ_m and g(m + col + 2), g(col − m).
            let plus = &half_cot[first + col + 2 + n..first + col + 2 + n + LANES];
            let (minus, sin_column) = if BACKWARD {
                let at = 2 * n - col + first;
                (&reversed[at..at + LANES], &sin[first..first + LANES])
            } else {
                let at = first + n - col;
                (&half_cot[at..at + LANES], &sin[col..col + 1])
            };
            let cos_col = tables.cos_bay[col];
            let values = [
                state[starts[0] + col],
                state[starts[1] + col],
                state[starts[2] + col],
                state[starts[3] + col],
            ];
            for l in 0..LANES {
                let sin_l = if BACKWARD {
                    sin_column[l]
                } else {
                    sin_column[0]
                };
                let entry = n1_inv * sin_l * (plus[l] + minus[l]);
                let entry = if first + l == col {
                    entry + cos_col
                } else {
                    entry
                };
                for (sum, value) in sums.iter_mut().zip(values) {
                    sum[l] += entry * value;
                }
            }
        }
        for (v, sum) in sums.iter().enumerate() {
            work[v * n + first..v * n + first + LANES].copy_from_slice(sum);
        }
    }
}

/// Sleeper rows `rows` of `a' = U a` (`Uᵀ` backwards) for the four vectors at `starts`, one
/// row at a time (`Track::shift_window`).
#[inline(always)]
fn sleeper_rows_one_by_one(
    tables: &ShiftTables,
    state: &[f64],
    starts: [usize; 4],
    backward: bool,
    rows: std::ops::Range<usize>,
    work: &mut [f64],
) {
    let n = tables.sleepers;
    let n1_inv = 1.0 / (n as f64 + 1.0);
    let (sin, half_cot) = (&tables.sin_bay, &tables.half_cot);
    for m in rows {
        let m1 = m + 1;
        let mut sums = [0.0; 4];
        for col in 0..n {
            let n_1 = col + 1;
            // U_m,col forwards, U_col,m backwards.
            let (row, column) = if backward { (n_1, m1) } else { (m1, n_1) };
            let mut entry = n1_inv
                * sin[column - 1]
                * (half_cot[row + column + n] + half_cot[row + n - column]);
            if row == column {
                entry += tables.cos_bay[column - 1];
            }
            for (sum, &start) in sums.iter_mut().zip(&starts) {
                *sum += entry * state[start + col];
            }
        }
        for (v, sum) in sums.into_iter().enumerate() {
            work[v * n + m] = sum;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::test_values::values;

    #[test]
    fn rows_side_by_side_give_the_bits_of_one_row_at_a_time() {
        // Whole groups of lanes and remainders, K below, at and above N.
        for (modes, sleepers) in [(100, 100), (400, 100), (203, 37), (5, 3), (13, 21)] {
            let positions = modes + 2 * sleepers;
            for backward in [false, true] {
                let start = values(2 * positions, (modes * 7 + sleepers) as u64);
                let mut tables = ShiftTables::new(modes, sleepers);
                let mut by_lanes = start.clone();
                tables.apply(&mut by_lanes, positions, backward);
                let mut baseline = start.clone();
                apply_rows(&mut tables, &mut baseline, positions, backward, true);
                let mut reference = start.clone();
                apply_rows(&mut tables, &mut reference, positions, backward, false);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&by_lanes), bits(&reference), "K {modes} N {sleepers}");
                assert_eq!(bits(&baseline), bits(&reference), "K {modes} N {sleepers}");
                assert_ne!(
                    bits(&reference),
                    bits(&start),
                    "the shift changed the state"
                );
            }
        }
    }
}
