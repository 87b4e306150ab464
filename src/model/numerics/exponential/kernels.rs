//! The step's kernels: the block products and the update, unchecked within lengths checked
//! once per product, and the AVX2 sums of the rail under both wheels and of the mode shapes'
//! rotation chains. Every `unsafe` of the exponential scheme is here.

use super::checked::{multiply_general, operands_fit, update_general, Init, UpdateOperands};
use super::layout::{early_rows, fused_update, LANES};
use crate::model::simd::CodePath;
use crate::model::track::{dot, ChainRotation, Chains, PortableRotation, Track};

/// `out[i][b] (+)= Σ_j matrix[i][j][b]·x[j][b]` for `rows × cols` matrices, `stride` blocks (a
/// multiple of `LANES`). `out` and `x` are `[row][block]`; `matrix` is stored per group of
/// `LANES` blocks, `[lane group][i][j][lane]` (`store`), so that the products stream through it
/// once, in order. For each group of `LANES` blocks a row is summed in the order j = 0, 1, …,
/// by fused multiply–adds, so every code path gives the same bits.
#[inline(always)]
pub(super) fn multiply(
    out: &mut [f64],
    matrix: &[f64],
    x: &[f64],
    rows: usize,
    cols: usize,
    stride: usize,
    init: Init,
) {
    multiply_terms(out, [matrix], [x], rows, cols, stride, init);
}

/// `out (+)= Σ_t matrices[t]·xs[t]`, the `T` products of `multiply` in one pass over the
/// blocks: each row summed over the terms in order, then over their columns, so the same bits
/// as `multiply` term after term (each partial row is what that would store and reload).
///
/// The usual block shapes run with the column count known at compile time (the columns of a
/// group of blocks then stay in registers) and without a bounds check per row (`operands_fit`
/// checks every length once). Any other shape, or operands that do not fit (never, by
/// construction), take the checked general loop.
#[inline(always)]
pub(super) fn multiply_terms<const T: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    cols: usize,
    stride: usize,
    init: Init,
) {
    if !operands_fit(out, rows, &matrices, &xs, (rows, cols), stride, init) {
        return multiply_general(out, matrices, xs, rows, cols, stride, init);
    }
    // SAFETY: `operands_fit` holds, the precondition of `multiply_fixed`.
    #[allow(unsafe_code)] // unchecked indexing, the lengths checked above
    unsafe {
        match cols {
            1 => multiply_fixed::<T, 1>(out, matrices, xs, rows, stride, init),
            2 => multiply_fixed::<T, 2>(out, matrices, xs, rows, stride, init),
            3 => multiply_fixed::<T, 3>(out, matrices, xs, rows, stride, init),
            4 => multiply_fixed::<T, 4>(out, matrices, xs, rows, stride, init),
            // Every state of a block (the full propagator, 2(r + 2) columns) or more than four
            // rail modes (r columns), for every r up to 8 (K ≤ 8N).
            5 => multiply_by_terms::<T, 5>(out, matrices, xs, rows, stride, init),
            6 => multiply_by_terms::<T, 6>(out, matrices, xs, rows, stride, init),
            7 => multiply_by_terms::<T, 7>(out, matrices, xs, rows, stride, init),
            8 => multiply_by_terms::<T, 8>(out, matrices, xs, rows, stride, init),
            10 => multiply_by_terms::<T, 10>(out, matrices, xs, rows, stride, init),
            12 => multiply_by_terms::<T, 12>(out, matrices, xs, rows, stride, init),
            14 => multiply_by_terms::<T, 14>(out, matrices, xs, rows, stride, init),
            16 => multiply_by_terms::<T, 16>(out, matrices, xs, rows, stride, init),
            18 => multiply_by_terms::<T, 18>(out, matrices, xs, rows, stride, init),
            20 => multiply_by_terms::<T, 20>(out, matrices, xs, rows, stride, init),
            _ => multiply_general(out, matrices, xs, rows, cols, stride, init),
        }
    }
}

/// `multiply_terms` for `COLS` columns per term.
///
/// # Safety
/// `operands_fit(out, rows, &matrices, &xs, (rows, COLS), stride, init)` holds.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths `operands_fit` checked
unsafe fn multiply_fixed<const T: usize, const COLS: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    stride: usize,
    init: Init,
) {
    let size = rows * COLS * LANES;
    let target_start = out.as_mut_ptr();
    // SAFETY: every `at + LANES` is within its operand (the caller's precondition).
    let lanes = |start: *const f64, at: usize| unsafe { read_lanes(start, at) };
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        let mut columns = [[[0.0; LANES]; COLS]; T];
        for (term, x) in columns.iter_mut().zip(&xs) {
            for (j, column) in term.iter_mut().enumerate() {
                *column = lanes(x.as_ptr(), j * stride + lane);
            }
        }
        for i in 0..rows {
            let at = i * stride + lane;
            let mut sum = match init {
                Init::Zero => [0.0; LANES],
                Init::Accumulate => lanes(target_start, at),
                Init::From(base) => lanes(base.as_ptr(), at),
            };
            for (matrix, term) in matrices.iter().zip(&columns) {
                let row = lane_group * size + i * COLS * LANES;
                for (j, column) in term.iter().enumerate() {
                    let entry = lanes(matrix.as_ptr(), row + j * LANES);
                    for l in 0..LANES {
                        sum[l] = entry[l].mul_add(column[l], sum[l]);
                    }
                }
            }
            // SAFETY: `at + LANES ≤ rows × stride ≤ out.len()` (the caller's precondition).
            unsafe { write_lanes(target_start, at, sum) };
        }
    }
}

/// `multiply_terms` for `COLS` > 4 columns: term after term (the columns of several terms
/// would not stay in registers), so the same bits.
///
/// # Safety
/// As `multiply_fixed`.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths `operands_fit` checked
unsafe fn multiply_by_terms<const T: usize, const COLS: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    stride: usize,
    init: Init,
) {
    for (term, (matrix, x)) in matrices.into_iter().zip(xs).enumerate() {
        let init = if term == 0 { init } else { Init::Accumulate };
        // SAFETY: each term's operands are among those the caller's precondition covers.
        unsafe { multiply_fixed::<1, COLS>(out, [matrix], [x], rows, stride, init) };
    }
}

/// `z⁺ = e^{hL} z + h Σ_i b_i(hL)·B g_i` (i = 1, 4, 5) of one group: `out` from `init`
/// (`e^{hL} z`) plus the inputs in φ-form `[D1, D2, D3, hV1]` (`GroupPropagators::inputs`)
/// times the weights `[w1, w2, w3]` (`phi_weights`, each r × blocks):
///
/// ```text
/// displacement row i:  out_i     = init_i     + D1_i·w1 + D2_i·w2 + D3_i·w3
/// rate row i:          out_{d+i} = init_{d+i} + (hV1_i·w1 + D1_i·w2 + D2_i·w3) / h
/// ```
///
/// The loads act on the rates only and the displacements' rate is the rates, so the rate rows
/// of `h·φ_{k+1}(hL)·B` are the displacement rows of `h·φ_k(hL)·B` divided by h (integration
/// by parts of `φ_k(Z) = ∫₀¹ e^{(1−θ)Z} θ^{k−1}/(k−1)! dθ`): four d × r matrices hold what
/// three s × r would, and both rows of `i` are summed in one pass, which reads D1 and D2 once.
/// Each row sums its terms in the order written, each over its columns in order, by fused
/// multiply–adds, so every code path gives the same bits.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn update(
    out: &mut [f64],
    inputs: [&[f64]; 4],
    weights: [&[f64]; 3],
    rails: usize,
    states: usize,
    stride: usize,
    inverse_step: f64,
    init: Init,
) {
    let rows = states / 2;
    let fits = operands_fit(out, states, &inputs, &weights, (rows, rails), stride, init);
    if !fits || 2 * rows != states {
        return update_general(
            out,
            inputs,
            weights,
            rows,
            rails,
            stride,
            inverse_step,
            init,
        );
    }
    // SAFETY: `operands_fit` holds, the precondition of `update_fixed`.
    #[allow(unsafe_code)] // unchecked indexing, the lengths checked above
    unsafe {
        match rails {
            1 => update_fixed::<1>(out, inputs, weights, rows, stride, inverse_step, init),
            2 => update_fixed::<2>(out, inputs, weights, rows, stride, inverse_step, init),
            3 => update_fixed::<3>(out, inputs, weights, rows, stride, inverse_step, init),
            4 => update_fixed::<4>(out, inputs, weights, rows, stride, inverse_step, init),
            5 => update_fixed::<5>(out, inputs, weights, rows, stride, inverse_step, init),
            6 => update_fixed::<6>(out, inputs, weights, rows, stride, inverse_step, init),
            7 => update_fixed::<7>(out, inputs, weights, rows, stride, inverse_step, init),
            8 => update_fixed::<8>(out, inputs, weights, rows, stride, inverse_step, init),
            _ => update_general(
                out,
                inputs,
                weights,
                rows,
                rails,
                stride,
                inverse_step,
                init,
            ),
        }
    }
}

/// `update` for `COLS` rail modes per block (the weights of a group of `LANES` blocks stay in
/// registers).
///
/// # Safety
/// `operands_fit(out, 2·rows, &inputs, &weights, (rows, COLS), stride, init)` holds.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths `operands_fit` checked
unsafe fn update_fixed<const COLS: usize>(
    out: &mut [f64],
    inputs: [&[f64]; 4],
    weights: [&[f64]; 3],
    rows: usize,
    stride: usize,
    inverse_step: f64,
    init: Init,
) {
    let size = rows * COLS * LANES;
    let target_start = out.as_mut_ptr();
    // SAFETY: every `at + LANES` is within its operand (the caller's precondition).
    let lanes = |start: *const f64, at: usize| unsafe { read_lanes(start, at) };
    let [d1, d2, d3, v1] = inputs.map(|m| m.as_ptr());
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        // SAFETY: each weight holds `COLS × stride` values (the precondition).
        let columns = unsafe { weight_columns::<COLS>(weights, stride, lane) };
        for i in 0..rows {
            let row = lane_group * size + i * COLS * LANES;
            let (at_displacement, at_rate) = (i * stride + lane, (rows + i) * stride + lane);
            let base = |at: usize| match init {
                Init::Zero => [0.0; LANES],
                Init::Accumulate => lanes(target_start, at),
                Init::From(base) => lanes(base.as_ptr(), at),
            };
            let bases = [base(at_displacement), base(at_rate)];
            // SAFETY: `row + COLS·LANES ≤ rows × COLS × stride`, the length of each input, and
            // both `at + LANES ≤ 2·rows × stride ≤ out.len()` (the precondition).
            unsafe {
                let [displacement, rate] =
                    update_row(bases, [d1, d2, d3, v1], &columns, row, inverse_step);
                write_lanes(target_start, at_displacement, displacement);
                write_lanes(target_start, at_rate, rate);
            }
        }
    }
}

/// The weights `[w1, w2, w3]` of `COLS` rail modes of the `LANES` blocks from `lane`.
///
/// # Safety
/// Each weight holds `COLS × stride` values and `lane + LANES ≤ stride`.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the lengths the caller checked
unsafe fn weight_columns<const COLS: usize>(
    weights: [&[f64]; 3],
    stride: usize,
    lane: usize,
) -> [[[f64; LANES]; COLS]; 3] {
    let mut columns = [[[0.0; LANES]; COLS]; 3];
    for (term, weight) in columns.iter_mut().zip(weights) {
        for (j, column) in term.iter_mut().enumerate() {
            // SAFETY: within the weight (the caller's precondition).
            *column = unsafe { read_lanes(weight.as_ptr(), j * stride + lane) };
        }
    }
    columns
}

/// One degree of freedom of `update` for `LANES` blocks: its displacement and rate rows from
/// `bases` (those of `e^{hL} z`), `D1·w1 + D2·w2 + D3·w3` and `(hV1·w1 + D1·w2 + D2·w3) / h`
/// added, the inputs `[D1, D2, D3, hV1]` read at `row`.
///
/// # Safety
/// Each input holds `row + COLS·LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the lengths the caller checked
unsafe fn update_row<const COLS: usize>(
    bases: [[f64; LANES]; 2],
    [d1, d2, d3, v1]: [*const f64; 4],
    columns: &[[[f64; LANES]; COLS]; 3],
    row: usize,
    inverse_step: f64,
) -> [[f64; LANES]; 2] {
    let [displacement, mut rate] = bases;
    // SAFETY (both): within each input (the caller's precondition).
    let displacement = unsafe { add_terms(displacement, [d1, d2, d3], columns, row) };
    let rate_sum = unsafe { add_terms([0.0; LANES], [v1, d1, d2], columns, row) };
    for l in 0..LANES {
        rate[l] = rate_sum[l].mul_add(inverse_step, rate[l]);
    }
    [displacement, rate]
}

/// `source[at..at + LANES]`.
///
/// # Safety
/// `source` is valid for reads of `at + LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // an unchecked read within the length the caller checked
unsafe fn read_lanes(source: *const f64, at: usize) -> [f64; LANES] {
    // SAFETY: within the source (the caller's precondition); `[f64; LANES]` has the
    // alignment of `f64`.
    unsafe { source.add(at).cast::<[f64; LANES]>().read() }
}

/// `target[at..at + LANES] = value`.
///
/// # Safety
/// `target` is valid for writes of `at + LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // an unchecked write within the length the caller checked
unsafe fn write_lanes(target: *mut f64, at: usize, value: [f64; LANES]) {
    // SAFETY: within the target (the caller's precondition); `[f64; LANES]` has the
    // alignment of `f64`.
    unsafe { target.add(at).cast::<[f64; LANES]>().write(value) };
}

/// `sum + Σ_t Σ_j matrices[t][row + j·LANES]·weights[t][j]`, term after term, each over its
/// columns in order (fused multiply–adds).
///
/// # Safety
/// Each matrix holds `row + COLS·LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the lengths the caller checked
unsafe fn add_terms<const COLS: usize>(
    mut sum: [f64; LANES],
    matrices: [*const f64; 3],
    weights: &[[[f64; LANES]; COLS]; 3],
    row: usize,
) -> [f64; LANES] {
    for (matrix, weight) in matrices.into_iter().zip(weights) {
        for (j, weight) in weight.iter().enumerate() {
            // SAFETY: within the matrix (the caller's precondition).
            let entry = unsafe { read_lanes(matrix, row + j * LANES) };
            for l in 0..LANES {
                sum[l] = entry[l].mul_add(weight[l], sum[l]);
            }
        }
    }
    sum
}

/// `z⁺ = e^{hL} z + h Σ_i b_i(hL)·B g_i` of one group, written over `z` (`[row][block]`,
/// `shape` = (r, s, stride)), for the shapes of `fused_update`: the early product gave the rail
/// rows of `e^{hL} z` and the others are summed here, in one pass per group of `LANES` blocks
/// that reads their state, sums each row of `e^{hL} z` and adds the update to it. The state is
/// read once and the other rows of `e^{hL} z` are never stored, so that at K = N more of the
/// step's vectors stay in the first-level cache beside its matrices. The bits of `multiply` then
/// `update`: the same sums in the same order. Other shapes, whose early product gave all of
/// `e^{hL} z` (the step adds their update to it where it is), and operands that do not fit
/// (never, by construction) take the two checked passes.
#[inline(always)]
pub(super) fn propagate_update(
    z: &mut [f64],
    operands: UpdateOperands,
    (rails, states, stride): (usize, usize, usize),
    inverse_step: f64,
) {
    let UpdateOperands {
        early_rows,
        propagation,
        inputs,
        weights,
    } = operands;
    // What the two passes would read and write: the other rows of e^{hL} z from `z`, then
    // the update of every row of `z`.
    let fits = fused_update(rails, states)
        && operands_fit(
            early_rows,
            rails,
            &[propagation],
            &[&*z],
            (states - rails, states),
            stride,
            Init::Zero,
        )
        && operands_fit(
            z,
            states,
            &inputs,
            &weights,
            (states / 2, rails),
            stride,
            Init::Zero,
        );
    if fits {
        // SAFETY: both `operands_fit` hold, the precondition of `propagate_update_fixed`.
        #[allow(unsafe_code)] // unchecked indexing, the lengths checked above
        unsafe {
            match (rails, states) {
                (1, 2) => return propagate_update_fixed::<1, 2>(z, operands, stride, inverse_step),
                (1, 6) => return propagate_update_fixed::<1, 6>(z, operands, stride, inverse_step),
                (2, 8) => return propagate_update_fixed::<2, 8>(z, operands, stride, inverse_step),
                _ => {}
            }
        }
    }
    propagate_update_two_pass(z, operands, (rails, states, stride), inverse_step);
}

/// `propagate_update` for any shape in two passes with checked indexing: `e^{hL} z` into a
/// vector of its own (the early rows, then the others), then `update` from it (the same sums).
pub(super) fn propagate_update_two_pass(
    z: &mut [f64],
    operands: UpdateOperands,
    (rails, states, stride): (usize, usize, usize),
    inverse_step: f64,
) {
    let early = early_rows(rails, states).min(states);
    let mut full = vec![0.0; states * stride];
    let (early_part, other_part) = full.split_at_mut(early * stride);
    let given = early_part.len().min(operands.early_rows.len());
    early_part[..given].copy_from_slice(&operands.early_rows[..given]);
    multiply(
        other_part,
        operands.propagation,
        z,
        states - early,
        states,
        stride,
        Init::Zero,
    );
    update(
        z,
        operands.inputs,
        operands.weights,
        rails,
        states,
        stride,
        inverse_step,
        Init::From(&full),
    );
}

/// `propagate_update` in one pass for blocks of `R` rail modes and `S` states.
///
/// # Safety
/// `z` holds `S × stride` values, `early_rows` and each weight `R × stride`, `propagation`
/// `(S − R) × S × stride`, each input `S/2 × R × stride`, `stride` a multiple of `LANES`.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths the caller checked
unsafe fn propagate_update_fixed<const R: usize, const S: usize>(
    z: &mut [f64],
    operands: UpdateOperands,
    stride: usize,
    inverse_step: f64,
) {
    let rows = S / 2;
    let (matrix_size, input_size) = ((S - R) * S * LANES, rows * R * LANES);
    let target = z.as_mut_ptr();
    // SAFETY: every `at + LANES` is within its operand (the caller's precondition).
    let lanes = |start: *const f64, at: usize| unsafe { read_lanes(start, at) };
    let UpdateOperands {
        early_rows,
        propagation,
        inputs,
        weights,
    } = operands;
    let [d1, d2, d3, v1] = inputs.map(|m| m.as_ptr());
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        // The whole state of these blocks, read before any of it is written.
        let mut state = [[0.0; LANES]; S];
        for (j, column) in state.iter_mut().enumerate() {
            *column = lanes(target, j * stride + lane);
        }
        // SAFETY: each weight holds `R × stride` values (the precondition).
        let columns = unsafe { weight_columns::<R>(weights, stride, lane) };
        // Where row R + k of e^{hL} is: `at(k) + S·LANES ≤ (S − R) × S × stride`, the length of
        // `propagation` (the precondition), for every k < S − R.
        let at = |k: usize| lane_group * matrix_size + k * S * LANES;
        let matrix = propagation.as_ptr();
        for i in 0..rows {
            let row = lane_group * input_size + i * R * LANES;
            let (at_displacement, at_rate) = (i * stride + lane, (rows + i) * stride + lane);
            // SAFETY (both products): i − R and S/2 + i − R are below S − R (above).
            let displacement_base = if i < R {
                lanes(early_rows.as_ptr(), at_displacement)
            } else {
                unsafe { row_product(matrix, at(i - R), &state) }
            };
            let rate_base = unsafe { row_product(matrix, at(rows + i - R), &state) };
            // `update_fixed`'s sums. SAFETY: `row + R·LANES ≤ S/2 × R × stride`, the length of
            // each input, and both `at + LANES ≤ S × stride ≤ z.len()` (the precondition).
            unsafe {
                let bases = [displacement_base, rate_base];
                let [displacement, rate] =
                    update_row(bases, [d1, d2, d3, v1], &columns, row, inverse_step);
                write_lanes(target, at_displacement, displacement);
                write_lanes(target, at_rate, rate);
            }
        }
    }
}

/// `Σ_j matrix[row + j·LANES]·state[j]`, summed over j in order from zero by fused
/// multiply–adds: `multiply_fixed`'s sum for one row. A function, not a closure, so that it is
/// compiled for the caller's code path wherever it is inlined.
///
/// # Safety
/// `matrix` holds `row + S·LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the length the caller checked
unsafe fn row_product<const S: usize>(
    matrix: *const f64,
    row: usize,
    state: &[[f64; LANES]; S],
) -> [f64; LANES] {
    let mut sum = [0.0; LANES];
    for (j, column) in state.iter().enumerate() {
        // SAFETY: within the matrix (the caller's precondition).
        let entry = unsafe { read_lanes(matrix, row + j * LANES) };
        for l in 0..LANES {
            sum[l] = entry[l].mul_add(column[l], sum[l]);
        }
    }
    sum
}

/// `[dot(a[0], b), dot(a[1], b)]`: both in one pass over `b` in AVX2 registers where `path`
/// has AVX2 and FMA (`dot_pair_avx2`, the same bits), else two `dot`s.
#[inline(always)]
pub(super) fn dot_pair(path: CodePath, a: [&[f64]; 2], b: &[f64]) -> [f64; 2] {
    #[cfg(target_arch = "x86_64")]
    if path.has_avx2_fma() {
        // SAFETY: a path with AVX2 is made only where the CPU has it.
        #[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
        return unsafe { dot_pair_avx2(a, b) };
    }
    let _ = path;
    a.map(|shape| dot(shape, b))
}

/// `[dot(a[0], b), dot(a[1], b)]` in one pass over `b` in AVX2 registers: `dot`'s eight
/// partial sums, each a multiplication then an addition as there, and its final sums, so the
/// same bits. In portable code LLVM pairs the two shapes' lanes and shuffles them (more
/// instructions than two `dot`s); the two `dot`s read `b` twice.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
unsafe fn dot_pair_avx2(a: [&[f64]; 2], b: &[f64]) -> [f64; 2] {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_setzero_pd, _mm256_storeu_pd,
    };
    const LANES: usize = 8;
    let len = a[0].len().min(b.len());
    if a[1].len().min(b.len()) != len {
        // Shapes of different lengths (not a case the step has): `dot` each.
        return a.map(|shape| dot(shape, b));
    }
    let (a0, a1, b) = (&a[0][..len], &a[1][..len], &b[..len]);
    let (a0_chunks, a0_tail) = a0.as_chunks::<LANES>();
    let (a1_chunks, a1_tail) = a1.as_chunks::<LANES>();
    let (b_chunks, b_tail) = b.as_chunks::<LANES>();
    // SAFETY (loads and stores): every pointer is that of a `[f64; 8]`, at lane 0 or 4.
    let halves = |values: &[f64; LANES]| -> [__m256d; 2] {
        let at = values.as_ptr();
        unsafe { [_mm256_loadu_pd(at), _mm256_loadu_pd(at.add(4))] }
    };
    let unload = |vectors: [__m256d; 2]| -> [f64; LANES] {
        let mut values = [0.0; LANES];
        let at = values.as_mut_ptr();
        unsafe {
            _mm256_storeu_pd(at, vectors[0]);
            _mm256_storeu_pd(at.add(4), vectors[1]);
        }
        values
    };
    let mut partial_0 = [_mm256_setzero_pd(); 2];
    let mut partial_1 = [_mm256_setzero_pd(); 2];
    for ((x0, x1), y) in a0_chunks.iter().zip(a1_chunks).zip(b_chunks) {
        let (x0, x1, y) = (halves(x0), halves(x1), halves(y));
        for half in 0..2 {
            partial_0[half] = _mm256_add_pd(partial_0[half], _mm256_mul_pd(x0[half], y[half]));
            partial_1[half] = _mm256_add_pd(partial_1[half], _mm256_mul_pd(x1[half], y[half]));
        }
    }
    // `dot`'s final sums.
    let tail = |x: &[f64]| -> f64 { x.iter().zip(b_tail).map(|(x, y)| x * y).sum() };
    [
        unload(partial_0).iter().sum::<f64>() + tail(a0_tail),
        unload(partial_1).iter().sum::<f64>() + tail(a1_tail),
    ]
}

/// `Track::mode_shapes` at the positions `xs`, its rotation chains in AVX2 registers where
/// `path` has AVX2 and FMA (`Avx2Rotation`, the bits of the portable chains).
#[inline(always)]
pub(super) fn mode_shapes<const M: usize>(
    track: &Track,
    path: CodePath,
    xs: [f64; M],
    shapes: [&mut [f64]; M],
) {
    #[cfg(target_arch = "x86_64")]
    if path.has_avx2_fma() {
        return track.mode_shapes_by(&Avx2Rotation { _on_avx2_path: () }, xs, shapes);
    }
    let _ = path;
    track.mode_shapes_by(&PortableRotation, xs, shapes);
}

/// The rotation chains of the mode shapes in AVX2 registers: the portable loop's
/// multiplications, additions and subtractions lane for lane (no fused multiply–add), so the
/// same bits. Made only by `mode_shapes`, on a path with AVX2.
#[cfg(target_arch = "x86_64")]
struct Avx2Rotation {
    _on_avx2_path: (),
}

#[cfg(target_arch = "x86_64")]
impl ChainRotation for Avx2Rotation {
    #[inline(always)]
    fn rotate_pair(
        &self,
        chains: [Chains; 2],
        first: &mut [[f64; 4]],
        second: &mut [[f64; 4]],
    ) -> [Chains; 2] {
        // SAFETY: an `Avx2Rotation` is made only on a path with AVX2 (`mode_shapes`).
        #[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
        unsafe {
            rotate_chain_pair_avx2(chains, first, second)
        }
    }
}

/// `track::rotate_chain_pair` in AVX2 registers: `sin' = sin·C + cos·S`, `cos' = cos·C −
/// sin·S` lane for lane, rounded after every operation as there.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
unsafe fn rotate_chain_pair_avx2(
    chains: [Chains; 2],
    first: &mut [[f64; 4]],
    second: &mut [[f64; 4]],
) -> [Chains; 2] {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_set1_pd, _mm256_storeu_pd,
        _mm256_sub_pd,
    };
    // SAFETY (loads and stores): every pointer is that of a `[f64; 4]`, four values.
    let load = |values: &[f64; 4]| -> __m256d { unsafe { _mm256_loadu_pd(values.as_ptr()) } };
    let unload = |vector: __m256d| -> [f64; 4] {
        let mut values = [0.0; 4];
        unsafe { _mm256_storeu_pd(values.as_mut_ptr(), vector) };
        values
    };
    let [(sin_0, cos_0), (sin_1, cos_1)] = chains;
    let (step_sin_0, step_cos_0) = (_mm256_set1_pd(sin_0[3]), _mm256_set1_pd(cos_0[3]));
    let (step_sin_1, step_cos_1) = (_mm256_set1_pd(sin_1[3]), _mm256_set1_pd(cos_1[3]));
    let (mut s0, mut c0, mut s1, mut c1) = (load(&sin_0), load(&cos_0), load(&sin_1), load(&cos_1));
    for (t0, t1) in first.iter_mut().zip(second.iter_mut()) {
        unsafe {
            _mm256_storeu_pd(t0.as_mut_ptr(), s0);
            _mm256_storeu_pd(t1.as_mut_ptr(), s1);
        }
        (s0, c0) = (
            _mm256_add_pd(_mm256_mul_pd(s0, step_cos_0), _mm256_mul_pd(c0, step_sin_0)),
            _mm256_sub_pd(_mm256_mul_pd(c0, step_cos_0), _mm256_mul_pd(s0, step_sin_0)),
        );
        (s1, c1) = (
            _mm256_add_pd(_mm256_mul_pd(s1, step_cos_1), _mm256_mul_pd(c1, step_sin_1)),
            _mm256_sub_pd(_mm256_mul_pd(c1, step_cos_1), _mm256_mul_pd(s1, step_sin_1)),
        );
    }
    [(unload(s0), unload(c0)), (unload(s1), unload(c1))]
}

#[cfg(test)]
mod tests;
