//! The unchecked kernels give the bits of the checked loops; the AVX2 sums give the bits of
//! the portable ones.

use super::*;
use crate::model::scenarios::Scenario;
use crate::model::test_values::values;

/// The unchecked loops of `multiply_terms` give the bits of the checked general loop for
/// every column count they are compiled for, every start and one to three terms; operands
/// that do not fit take the general loop.
#[test]
fn unchecked_products_give_the_bits_of_the_checked_loop() {
    let stride = 3 * LANES;
    for (rows, cols) in [
        (1, 1),
        (2, 2),
        (3, 3),
        (4, 4),
        (6, 6),
        (4, 12),
        (12, 4),
        (20, 20),
        (14, 14),
        (5, 14),
        (14, 5),
        (18, 18),
        (7, 18),
        (18, 7),
        (5, 9),
    ] {
        let matrices: Vec<Vec<f64>> = (0..3)
            .map(|t| values(rows * cols * stride, 10 + t))
            .collect();
        let xs: Vec<Vec<f64>> = (0..3).map(|t| values(cols * stride, 20 + t)).collect();
        let base = values(rows * stride, 30);
        let start = values(rows * stride, 40);
        for init in [Init::Zero, Init::Accumulate, Init::From(&base)] {
            let mut fast = [start.clone(), start.clone(), start.clone()];
            let mut checked = fast.clone();
            multiply(&mut fast[0], &matrices[0], &xs[0], rows, cols, stride, init);
            multiply_general(
                &mut checked[0],
                [&matrices[0]],
                [&xs[0]],
                rows,
                cols,
                stride,
                init,
            );
            let (m, x) = ([&matrices[0][..], &matrices[1]], [&xs[0][..], &xs[1]]);
            multiply_terms(&mut fast[1], m, x, rows, cols, stride, init);
            multiply_general(&mut checked[1], m, x, rows, cols, stride, init);
            let (m, x) = (
                [&matrices[0][..], &matrices[1], &matrices[2]],
                [&xs[0][..], &xs[1], &xs[2]],
            );
            multiply_terms(&mut fast[2], m, x, rows, cols, stride, init);
            multiply_general(&mut checked[2], m, x, rows, cols, stride, init);
            for (terms, (f, c)) in fast.iter().zip(&checked).enumerate() {
                let same = f.iter().zip(c).all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(same, "{rows} × {cols}, {} terms", terms + 1);
                assert!(f.iter().zip(&start).any(|(a, b)| a != b), "{rows} × {cols}");
            }
        }
        // No rows, or no columns: nothing changes (and nothing panics).
        for (no_rows, no_cols) in [(0, cols), (rows, 0)] {
            let mut untouched = start.clone();
            let (m, x) = ([&matrices[0][..]], [&xs[0][..]]);
            multiply_terms(&mut untouched, m, x, no_rows, no_cols, stride, Init::Zero);
            assert_eq!(untouched, start, "{no_rows} × {no_cols}");
        }
        // One input too short: `multiply_terms` does not take the unchecked loops for it.
        let short = &xs[0][..cols * stride - 1];
        let (m, shape) = ([&matrices[0][..]], (rows, cols));
        assert!(!operands_fit(
            &start,
            rows,
            &m,
            &[short],
            shape,
            stride,
            Init::Zero
        ));
        assert!(operands_fit(
            &start,
            rows,
            &m,
            &[&xs[0][..]],
            shape,
            stride,
            Init::Zero
        ));
    }
}

/// The update's unchecked loop gives the bits of its checked loop for every rail count it
/// is compiled for (and one beyond, which takes the checked loop), from either start.
#[test]
fn update_gives_the_bits_of_the_checked_loop() {
    let stride = 3 * LANES;
    let inverse_step = 1.0 / 78e-6;
    for (rows, cols) in [
        (1, 1),
        (3, 1),
        (4, 2),
        (5, 3),
        (6, 4),
        (7, 5),
        (8, 6),
        (9, 7),
        (10, 8),
        (11, 9),
    ] {
        let inputs: Vec<Vec<f64>> = (0..4)
            .map(|t| values(rows * cols * stride, 10 + t))
            .collect();
        let inputs = [&inputs[0][..], &inputs[1], &inputs[2], &inputs[3]];
        let weights: Vec<Vec<f64>> = (0..3).map(|t| values(cols * stride, 20 + t)).collect();
        let weights = [&weights[0][..], &weights[1], &weights[2]];
        let base = values(2 * rows * stride, 30);
        let start = values(2 * rows * stride, 40);
        for init in [Init::Zero, Init::Accumulate, Init::From(&base)] {
            let (mut fast, mut checked) = (start.clone(), start.clone());
            let states = 2 * rows;
            update(
                &mut fast,
                inputs,
                weights,
                cols,
                states,
                stride,
                inverse_step,
                init,
            );
            update_general(
                &mut checked,
                inputs,
                weights,
                rows,
                cols,
                stride,
                inverse_step,
                init,
            );
            let same = fast
                .iter()
                .zip(&checked)
                .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(same, "{rows} × {cols}");
            // Every displacement and rate row changed.
            for (row, (f, s)) in fast.chunks(stride).zip(start.chunks(stride)).enumerate() {
                assert!(
                    f.iter().zip(s).all(|(a, b)| a != b),
                    "{rows} × {cols}, row {row}"
                );
            }
        }
        let short = [weights[0], weights[1], &weights[2][..cols * stride - 1]];
        let (states, shape) = (2 * rows, (rows, cols));
        assert!(!operands_fit(
            &start,
            states,
            &inputs,
            &short,
            shape,
            stride,
            Init::Zero
        ));
        assert!(operands_fit(
            &start,
            states,
            &inputs,
            &weights,
            shape,
            stride,
            Init::Zero
        ));
    }
}

/// The update that sums the rows of `e^{hL} z` the early product left out gives the bits
/// of `e^{hL} z` in one product followed by `update` from it, for every block shape the
/// step has at K ≤ 4N (one pass or two, `fused_update`), and so does its checked form.
#[test]
fn propagate_update_gives_the_bits_of_multiply_then_update() {
    let stride = 3 * LANES;
    let inverse_step = 1.0 / 78e-6;
    let mut fused = 0;
    for (rails, states) in [(1, 2), (1, 6), (2, 8), (3, 10), (4, 12)] {
        let matrix = values(states * states * stride, 60);
        // Rows `from..to` of each lane group's matrix (the layout of `store`).
        let rows = |from: usize, to: usize| -> Vec<f64> {
            let size = states * states * LANES;
            matrix
                .chunks_exact(size)
                .flat_map(|m| m[from * states * LANES..to * states * LANES].to_vec())
                .collect()
        };
        let z = values(states * stride, 61);
        let inputs: Vec<Vec<f64>> = (0..4)
            .map(|t| values(states / 2 * rails * stride, 62 + t))
            .collect();
        let inputs = [&inputs[0][..], &inputs[1], &inputs[2], &inputs[3]];
        let weights: Vec<Vec<f64>> = (0..3).map(|t| values(rails * stride, 70 + t)).collect();
        let weights = [&weights[0][..], &weights[1], &weights[2]];
        let mut propagated = vec![0.0; states * stride];
        multiply(
            &mut propagated,
            &matrix,
            &z,
            states,
            states,
            stride,
            Init::Zero,
        );
        let mut expected = vec![0.0; states * stride];
        update(
            &mut expected,
            inputs,
            weights,
            rails,
            states,
            stride,
            inverse_step,
            Init::From(&propagated),
        );
        let early = early_rows(rails, states);
        let mut early_values = vec![0.0; early * stride];
        let early_matrix = rows(0, early);
        multiply(
            &mut early_values,
            &early_matrix,
            &z,
            early,
            states,
            stride,
            Init::Zero,
        );
        let rest = rows(early, states);
        let operands = UpdateOperands {
            early_rows: &early_values,
            propagation: &rest,
            inputs,
            weights,
        };
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let mut got = z.clone();
        propagate_update(&mut got, operands, (rails, states, stride), inverse_step);
        assert_eq!(bits(&got), bits(&expected), "r = {rails}, s = {states}");
        assert!(expected.iter().all(|x| x.is_finite() && *x != 0.0));
        let mut checked = z.clone();
        let shape = (rails, states, stride);
        propagate_update_two_pass(&mut checked, operands, shape, inverse_step);
        assert_eq!(bits(&checked), bits(&expected), "checked, r = {rails}");
        if fused_update(rails, states) {
            fused += 1;
            assert_eq!(early, rails);
        } else {
            assert_eq!(early, states);
        }
    }
    assert_eq!(fused, 3);
}

/// The AVX2 rotation chains give the mode shapes of the portable loop bit for bit, at many
/// positions and for mode counts with and without a remainder of four.
#[test]
fn avx2_rotation_gives_the_bits_of_the_portable_chains() {
    let path = CodePath::detected();
    if !path.has_avx2_fma() {
        eprintln!("no AVX2 on this CPU: nothing to compare");
        return;
    }
    let params = Scenario::S1.parameters();
    for modes in [1, 3, 4, 7, 100, 398, 400, 801] {
        let mut track_params = params.track.clone();
        track_params.mode_count = modes;
        let track = Track::new(&track_params);
        let length = track.rail_length();
        let xs = [0.013 * length, 0.37 * length, 0.5 * length, 0.9871 * length];
        let (mut portable, mut vector) = (vec![vec![0.0; modes]; 4], vec![vec![0.0; modes]; 4]);
        let [a, b, c, d] = &mut portable[..] else {
            unreachable!()
        };
        track.mode_shapes(xs, [a, b, c, d]);
        let [a, b, c, d] = &mut vector[..] else {
            unreachable!()
        };
        mode_shapes(&track, path, xs, [a, b, c, d]);
        for (p, v) in portable.iter().zip(&vector) {
            let same = p.iter().zip(v).all(|(p, v)| p.to_bits() == v.to_bits());
            assert!(same, "K = {modes}");
            // Not a trivially equal pair: the shape has values of both signs.
            assert!(modes < 100 || (p.iter().any(|&v| v > 0.1) && p.iter().any(|&v| v < -0.1)));
        }
    }
}

/// The AVX2 rail sums give the bits of two `dot`s, for lengths around whole chunks of
/// eight and a state longer than the shapes (the stage at t: all rows of the block).
#[test]
fn avx2_rail_sums_give_the_bits_of_two_dots() {
    let path = CodePath::detected();
    if !path.has_avx2_fma() {
        eprintln!("no AVX2 on this CPU: nothing to compare");
        return;
    }
    // Values of one magnitude (as shapes and states are): a different rounding shows.
    let values = |count, seed| -> Vec<f64> {
        values(count, seed)
            .iter()
            .map(|v| (1e3 * v).sin())
            .collect()
    };
    for len in 0..=41 {
        let (first, second, state) = (values(len, 1), values(len, 2), values(3 * len + 1, 3));
        let expected = [dot(&first, &state), dot(&second, &state)];
        let pair = dot_pair(path, [&first, &second], &state);
        assert_eq!(pair.map(f64::to_bits), expected.map(f64::to_bits), "{len}");
        if len > 8 {
            // Unequal shapes take two `dot`s.
            let short = &second[..len - 3];
            let pair = dot_pair(path, [&first, short], &state);
            let expected = [expected[0], dot(short, &state)];
            assert_eq!(pair.map(f64::to_bits), expected.map(f64::to_bits), "{len}");
        }
    }
}
