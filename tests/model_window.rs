//! The travelling window (MODEL.md "Running any distance"): the shift operators against their
//! definitions, evaluated by brute force.

use railvti::model::params::TrackParams;
use railvti::model::track::{Shift, Track};
use std::f64::consts::PI;

/// A deterministic pseudo-random sequence in [−1, 1).
fn pseudo_random(count: usize, seed: u64) -> Vec<f64> {
    let mut x = seed;
    (0..count)
        .map(|_| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((x >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

fn track(sleepers: usize, modes: usize) -> Track {
    Track::new(&TrackParams {
        sleeper_count: sleepers,
        mode_count: modes,
        ..TrackParams::default()
    })
}

/// `(2/l) ∫₀^l w'(ξ) sin(kπξ/l) dξ` for the shifted rail `w'`, by composite Simpson on a fine grid
/// (w' has a kink at l − l_s resp. l_s, where a grid node sits).
fn projected_by_quadrature(q: &[f64], sleepers: usize, shift: Shift) -> Vec<f64> {
    let spacing = TrackParams::default().sleeper_spacing;
    let l = (sleepers as f64 + 1.0) * spacing;
    let rail = |x: f64| -> f64 {
        if !(0.0..=l).contains(&x) {
            return 0.0;
        }
        q.iter()
            .enumerate()
            .map(|(j, qj)| qj * ((j + 1) as f64 * PI * x / l).sin())
            .sum()
    };
    let shifted = |xi: f64| match shift {
        Shift::Forward => rail(xi + spacing),
        Shift::Backward => rail(xi - spacing),
    };
    let intervals = 1600 * (sleepers + 1); // even, and a multiple of N + 1
    let h = l / intervals as f64;
    (1..=q.len())
        .map(|k| {
            let f = |i: usize| {
                let xi = i as f64 * h;
                shifted(xi) * (k as f64 * PI * xi / l).sin()
            };
            let mut sum = f(0) + f(intervals);
            for i in 1..intervals {
                sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i);
            }
            2.0 / l * sum * h / 3.0
        })
        .collect()
}

#[test]
fn rail_shift_is_the_projection_of_the_shifted_rail() {
    for (sleepers, modes) in [(12, 12), (12, 31), (7, 28)] {
        let mut t = track(sleepers, modes);
        let len = t.state_len();
        let positions = len / 2;
        for shift in [Shift::Forward, Shift::Backward] {
            let state0 = pseudo_random(len, 7 + modes as u64);
            let mut state = state0.clone();
            t.shift_window(&mut state, shift);
            let expected = projected_by_quadrature(&state0[..modes], sleepers, shift);
            let expected_rate =
                projected_by_quadrature(&state0[positions..positions + modes], sleepers, shift);
            for k in 0..modes {
                assert!(
                    (state[k] - expected[k]).abs() < 1e-9,
                    "N = {sleepers}, K = {modes}, {shift:?}: q'_{} = {} against {}",
                    k + 1,
                    state[k],
                    expected[k]
                );
                assert!(
                    (state[positions + k] - expected_rate[k]).abs() < 1e-9,
                    "N = {sleepers}, K = {modes}, {shift:?}: rate {} against {}",
                    state[positions + k],
                    expected_rate[k]
                );
            }
        }
    }
}

#[test]
fn sleepers_and_ballast_move_by_one_sleeper_and_the_entering_one_is_at_rest() {
    for (sleepers, modes) in [(12, 12), (13, 40), (100, 100)] {
        let mut t = track(sleepers, modes);
        let len = t.state_len();
        for shift in [Shift::Forward, Shift::Backward] {
            let state0 = pseudo_random(len, 3 + sleepers as u64);
            let before = t.physical_state(&state0);
            let mut state = state0.clone();
            t.shift_window(&mut state, shift);
            let after = t.physical_state(&state);
            let pairs = [
                (&before.sleepers, &after.sleepers),
                (&before.ballast, &after.ballast),
                (&before.sleeper_rates, &after.sleeper_rates),
                (&before.ballast_rates, &after.ballast_rates),
            ];
            for (old, new) in pairs {
                for i in 0..sleepers {
                    let expected = match shift {
                        Shift::Forward if i + 1 < sleepers => old[i + 1],
                        Shift::Backward if i > 0 => old[i - 1],
                        _ => 0.0, // the sleeper that enters is undeformed and at rest
                    };
                    assert!(
                        (new[i] - expected).abs() < 1e-11,
                        "N = {sleepers}, {shift:?}, sleeper {}: {} against {expected}",
                        i + 1,
                        new[i]
                    );
                }
            }
        }
    }
}

#[test]
fn a_rail_wave_far_from_the_ends_is_carried_over_unchanged() {
    // A smooth bump in the middle of the window, well resolved by K modes: after a forward
    // shift it sits one bay further left, same shape.
    let (sleepers, modes) = (40, 120);
    let mut t = track(sleepers, modes);
    let spacing = TrackParams::default().sleeper_spacing;
    let l = (sleepers as f64 + 1.0) * spacing;
    let bump = |x: f64| (-((x - 0.5 * l) / 1.5).powi(2)).exp();
    let mut state = vec![0.0; t.state_len()];
    // Project the bump on the modes by Simpson.
    let intervals = 20_000;
    let h = l / intervals as f64;
    for k in 1..=modes {
        let f = |i: usize| {
            let x = i as f64 * h;
            bump(x) * (k as f64 * PI * x / l).sin()
        };
        let mut sum = f(0) + f(intervals);
        for i in 1..intervals {
            sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i);
        }
        state[k - 1] = 2.0 / l * sum * h / 3.0;
    }
    t.shift_window(&mut state, Shift::Forward);
    for x in [0.3 * l, 0.45 * l, 0.5 * l - spacing, 0.6 * l] {
        let shape = t.mode_shape_at(x);
        let rail = t.rail_displacement(&state, &shape);
        assert!(
            (rail - bump(x + spacing)).abs() < 1e-6,
            "at x = {x}: {rail} against {}",
            bump(x + spacing)
        );
    }
}
