//! The checked side of the block products: the lengths the unchecked kernels need
//! (`operands_fit`), and the products with checked indexing, for any shape (the kernels'
//! fallback) and as the reference the kernels are tested against (the same sums in the same
//! order).

use super::layout::LANES;

/// What the sums of `multiply` start from.
#[derive(Clone, Copy)]
pub(super) enum Init<'a> {
    Zero,
    /// `out` itself (`out += matrix·x`).
    Accumulate,
    /// Another vector of the layout of `out` (`out = base + matrix·x`).
    From(&'a [f64]),
}

/// `multiply_terms` for any shape, term after term, with checked indexing.
#[inline(always)]
pub(super) fn multiply_general<const T: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    cols: usize,
    stride: usize,
    init: Init,
) {
    let size = rows * cols * LANES;
    if size == 0 {
        // No rows or no columns: nothing to sum (and no chunks to split the matrix into).
        return;
    }
    for (term, (matrix, x)) in matrices.iter().zip(&xs).enumerate() {
        let init = if term == 0 { init } else { Init::Accumulate };
        for (lane_group, block_matrix) in matrix.chunks_exact(size).enumerate() {
            let lane = lane_group * LANES;
            for (i, row_matrix) in block_matrix.chunks_exact(cols * LANES).enumerate() {
                let at = i * stride + lane;
                let target = &mut out[at..at + LANES];
                let mut sum = [0.0; LANES];
                match init {
                    Init::Zero => {}
                    Init::Accumulate => sum.copy_from_slice(target),
                    Init::From(base) => sum.copy_from_slice(&base[at..at + LANES]),
                }
                for (j, entry) in row_matrix.chunks_exact(LANES).enumerate() {
                    let value = &x[j * stride + lane..j * stride + lane + LANES];
                    for l in 0..LANES {
                        sum[l] = entry[l].mul_add(value[l], sum[l]);
                    }
                }
                target.copy_from_slice(&sum);
            }
        }
    }
}

/// What the update adds to a group's state besides the state itself (`propagate_update`).
#[derive(Clone, Copy)]
pub(super) struct UpdateOperands<'a> {
    /// The early rows of `e^{hL} z` (`early_rows`, computed before the stages).
    pub(super) early_rows: &'a [f64],
    /// The other rows of `e^{hL}` (`GroupPropagators::propagation`).
    pub(super) propagation: &'a [f64],
    /// `[D1, D2, D3, hV1]` and the weights `[w1, w2, w3]` of `update`.
    pub(super) inputs: [&'a [f64]; 4],
    pub(super) weights: [&'a [f64]; 3],
}

/// `update` for any shape, with checked indexing (the same sums).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn update_general(
    out: &mut [f64],
    inputs: [&[f64]; 4],
    weights: [&[f64]; 3],
    rows: usize,
    cols: usize,
    stride: usize,
    inverse_step: f64,
    init: Init,
) {
    let size = rows * cols * LANES;
    let [d1, d2, d3, v1] = inputs;
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        let weight = |w: usize, j: usize, l: usize| weights[w][j * stride + lane + l];
        for i in 0..rows {
            let row = lane_group * size + i * cols * LANES;
            let (at_displacement, at_rate) = (i * stride + lane, (rows + i) * stride + lane);
            let base = |out: &[f64], at: usize| {
                let mut sum = [0.0; LANES];
                match init {
                    Init::Zero => {}
                    Init::Accumulate => sum.copy_from_slice(&out[at..at + LANES]),
                    Init::From(base) => sum.copy_from_slice(&base[at..at + LANES]),
                }
                sum
            };
            let mut displacement = base(out, at_displacement);
            let mut rate_sum = [0.0; LANES];
            for (sum, matrices) in [
                (&mut displacement, [d1, d2, d3]),
                (&mut rate_sum, [v1, d1, d2]),
            ] {
                for (w, matrix) in matrices.into_iter().enumerate() {
                    for j in 0..cols {
                        for (l, s) in sum.iter_mut().enumerate() {
                            *s = matrix[row + j * LANES + l].mul_add(weight(w, j, l), *s);
                        }
                    }
                }
            }
            let mut rate = base(out, at_rate);
            for (r, s) in rate.iter_mut().zip(rate_sum) {
                *r = s.mul_add(inverse_step, *r);
            }
            out[at_displacement..at_displacement + LANES].copy_from_slice(&displacement);
            out[at_rate..at_rate + LANES].copy_from_slice(&rate);
        }
    }
}

/// Whether the operands of a block product (`multiply_terms`, `update`) hold what its loops
/// read and write: `out` (and a `From` base) `out_rows × stride` values, each input
/// `cols × stride`, each matrix `rows × cols × stride`, `stride` a multiple of `LANES`.
#[inline(always)]
pub(super) fn operands_fit(
    out: &[f64],
    out_rows: usize,
    matrices: &[&[f64]],
    xs: &[&[f64]],
    (rows, cols): (usize, usize),
    stride: usize,
    init: Init,
) -> bool {
    let (Some(vector), Some(input), Some(matrix)) = (
        out_rows.checked_mul(stride),
        cols.checked_mul(stride),
        rows.checked_mul(cols)
            .and_then(|entries| entries.checked_mul(stride)),
    ) else {
        return false;
    };
    let base_fits = match init {
        Init::From(base) => base.len() >= vector,
        Init::Zero | Init::Accumulate => true,
    };
    stride.is_multiple_of(LANES)
        && out.len() >= vector
        && base_fits
        && xs.iter().all(|x| x.len() >= input)
        && matrices.iter().all(|m| m.len() >= matrix)
}
