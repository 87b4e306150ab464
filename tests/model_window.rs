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

// ---------------------------------------------------------------------------------------------
// The window in the monolithic model

use railvti::model::vehicle::Vehicle;
use railvti::model::window::Advanced;
use railvti::model::InputSignal;
use railvti::model::{Monolithic, Parameters, Scenario};

const STEP: f64 = 78e-6;
const KMH: f64 = 1.0 / 3.6;

fn static_load(params: &Parameters) -> f64 {
    Vehicle::new(&params.vehicle).static_wheel_loads(0.0)[0]
}

/// S1–S4 with the travelling window (the default) and with the fixed rail give the same bits:
/// the window never moves in them.
#[test]
fn scenarios_are_bit_identical_with_and_without_the_travelling_window() {
    for scenario in Scenario::ALL {
        let mut travelling = scenario.parameters();
        travelling.track.travelling = true;
        let mut fixed = travelling.clone();
        fixed.track.travelling = false;
        let mut a = Monolithic::new(&travelling).expect("valid");
        let mut b = Monolithic::new(&fixed).expect("valid");
        let steps = (scenario.duration() / 1e-3).ceil() as usize;
        for n in 1..=steps {
            let end = (n as f64 * 1e-3).min(scenario.duration());
            let speed = InputSignal::held(travelling.speed);
            assert_eq!(a.advance(end, speed), Ok(Advanced::Completed));
            assert_eq!(b.advance(end, speed), Ok(Advanced::Completed));
            assert_eq!(a.window().offset(), 0, "{scenario:?}");
        }
        let (sa, sb) = (a.dynamic_state(), b.dynamic_state());
        assert!(
            sa.iter().zip(&sb).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{scenario:?}"
        );
    }
}

/// A run on the line: contact forces at every step and the monitored sleeper's response.
struct Record {
    forces: Vec<[f64; 2]>,
    pad: Vec<f64>,
    ballast: Vec<f64>,
    shifts: Vec<usize>,
}

fn record(
    params: &Parameters,
    duration: f64,
    sleeper: i64,
    speed: impl Fn(f64) -> InputSignal,
) -> Record {
    let mut model = Monolithic::new(params).expect("valid");
    let mut probe = model.sleeper_probe(sleeper).expect("a sleeper of the line");
    let steps = (duration / STEP).round() as usize;
    let mut out = Record {
        forces: Vec::with_capacity(steps + 1),
        pad: Vec::with_capacity(steps + 1),
        ballast: Vec::with_capacity(steps + 1),
        shifts: Vec::new(),
    };
    let mut offset = 0;
    for n in 0..=steps {
        if n > 0 {
            let t = (n - 1) as f64 * STEP;
            let advanced = model.advance(n as f64 * STEP, speed(t)).expect("runs");
            assert_eq!(advanced, Advanced::Completed);
            model.refresh_probe(&mut probe);
        }
        if model.window().offset() != offset {
            out.shifts.push(n);
            offset = model.window().offset();
        }
        let o = model.outputs();
        out.forces
            .push([o.wheels[0].contact_force, o.wheels[1].contact_force]);
        let r = model.sleeper_response(&probe);
        out.pad.push(r.pad_force);
        out.ballast.push(r.ballast_force);
    }
    out
}

/// Local maxima above `threshold`, at least 100 samples apart.
fn peaks(values: impl Iterator<Item = f64> + Clone, threshold: f64) -> Vec<(usize, f64)> {
    let v: Vec<f64> = values.collect();
    let mut found: Vec<(usize, f64)> = Vec::new();
    for i in 1..v.len() - 1 {
        if v[i] > threshold && v[i] >= v[i - 1] && v[i] > v[i + 1] {
            match found.last_mut() {
                Some(last) if i - last.0 < 100 => {
                    if v[i] > last.1 {
                        *last = (i, v[i]);
                    }
                }
                _ => found.push((i, v[i])),
            }
        }
    }
    found
}

/// MODEL.md "Running any distance": 10 s at 70 km/h with S1's flat, the window of N = K = 100
/// against a fixed rail long enough for the whole run (N = K = 400, 240 m): contact forces
/// within 0.3 % of the static load at every instant, RMS within 0.05 %, every impact peak
/// within 0.1 %; pad and ballast force at sleeper 200 (120 m down the line, passed at
/// t ≈ 5.7 s) within 0.5 % of their peak. (The same comparison runs through the FMUs in
/// fmu-build/tests; here on the library, where it is cheap.)
#[test]
fn window_matches_a_long_fixed_track_over_10_s() {
    let duration = 10.0;
    let sleeper = 200;
    let window_params = Scenario::S1.parameters();
    let mut fixed_params = window_params.clone();
    fixed_params.track.travelling = false;
    fixed_params.track.sleeper_count = 400;
    fixed_params.track.mode_count = 400;
    let speed = |_t: f64| InputSignal::held(70.0 * KMH);
    let window = record(&window_params, duration, sleeper, speed);
    let fixed = record(&fixed_params, duration, sleeper, speed);
    let load = static_load(&window_params);
    assert!(window.shifts.len() > 280, "{} shifts", window.shifts.len());
    let (mut max_diff, mut sum_sq, mut count, mut at) = (0.0f64, 0.0, 0usize, (0, 0));
    for (n, (a, b)) in window.forces.iter().zip(&fixed.forces).enumerate() {
        for j in 0..2 {
            let d = (a[j] - b[j]).abs();
            if d > max_diff {
                at = (n, j);
            }
            max_diff = max_diff.max(d);
            sum_sq += d * d;
            count += 1;
        }
    }
    println!(
        "largest difference at t = {:.5} s, wheel {}, force {:.0} N",
        at.0 as f64 * STEP,
        at.1 + 1,
        fixed.forces[at.0][at.1]
    );
    let rms = (sum_sq / count as f64).sqrt();
    println!(
        "window vs fixed, 10 s: max |dP| {:.4} % of W, RMS {:.5} % of W, {} shifts",
        100.0 * max_diff / load,
        100.0 * rms / load,
        window.shifts.len()
    );
    assert!(max_diff < 3e-3 * load, "max difference {max_diff} N");
    assert!(rms < 5e-4 * load, "RMS difference {rms} N");
    for j in 0..2 {
        let reference = peaks(fixed.forces.iter().map(|f| f[j]), 1.3 * load);
        let found = peaks(window.forces.iter().map(|f| f[j]), 1.3 * load);
        assert_eq!(
            reference.len(),
            found.len(),
            "wheel {}: impact count",
            j + 1
        );
        if j == 1 {
            // The rear wheel's flat comes round every 2πR = 2.64 m: about 73 impacts.
            assert!(reference.len() > 60, "{} impacts", reference.len());
        }
        let worst = reference
            .iter()
            .zip(&found)
            .map(|(r, f)| (r.1 - f.1).abs() / r.1)
            .fold(0.0, f64::max);
        println!(
            "wheel {}: {} impacts, worst peak difference {:.4} %",
            j + 1,
            reference.len(),
            100.0 * worst
        );
        assert!(worst < 1e-3, "wheel {}: peak off by {worst}", j + 1);
    }
    for (name, a, b) in [
        ("pad", &window.pad, &fixed.pad),
        ("ballast", &window.ballast, &fixed.ballast),
    ] {
        let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        println!(
            "sleeper {sleeper}: {name} peak {peak:.0} N, worst difference {:.4} % of it",
            100.0 * worst / peak
        );
        assert!(peak > 3e4, "{name} force at sleeper {sleeper}: peak {peak}");
        assert!(
            worst < 5e-3 * peak,
            "{name}: {worst} N against a peak of {peak} N"
        );
        // Until the window reaches it the sleeper is at rest: exactly 0.
        assert_eq!(a[0], 0.0);
    }
}

/// Largest second difference `|P[n+1] − 2P[n] + P[n−1]|` of either wheel's contact force at
/// the given sample indices (at a shift the state changes between two samples: a step in the
/// force would show here).
fn second_differences(forces: &[[f64; 2]], at: impl Iterator<Item = usize>) -> f64 {
    let mut worst = 0.0f64;
    for n in at {
        if n == 0 || n + 1 >= forces.len() {
            continue;
        }
        let (before, now, after) = (forces[n - 1], forces[n], forces[n + 1]);
        for ((a, b), c) in after.iter().zip(now).zip(before) {
            worst = worst.max((a - 2.0 * b + c).abs());
        }
    }
    worst
}

/// A perfect wheel over 1 km at 70 km/h (51 s, some 1 650 window shifts): no step in the
/// contact force at the shifts beyond what a long fixed track shows at the same places
/// (0.05 % of the static load). The fixed reference (N = K = 400, 240 m) covers the first
/// 10 s: a uniform track far from its ends is the same everywhere, so its largest second
/// difference over those 194 m is what "the same places" show.
#[test]
fn a_kilometre_with_a_perfect_wheel_has_no_steps_at_the_shifts() {
    let mut params = Scenario::S1.parameters();
    params.wheel_flats = [vec![], vec![]];
    let speed = |_t: f64| InputSignal::held(70.0 * KMH);
    let kilometre = 1000.0 / (70.0 * KMH);
    let window = record(&params, kilometre, 22, speed);
    let mut fixed_params = params.clone();
    fixed_params.track.travelling = false;
    fixed_params.track.sleeper_count = 400;
    fixed_params.track.mode_count = 400;
    let fixed = record(&fixed_params, 10.0, 22, speed);
    let load = static_load(&params);
    // Past the start transient (the first 0.5 s).
    let settled = (0.5 / STEP) as usize;
    let fixed_worst = second_differences(&fixed.forces, settled..fixed.forces.len());
    let at_shifts = second_differences(&window.forces, window.shifts.iter().copied());
    let elsewhere = second_differences(&window.forces, settled..window.forces.len());
    let spread = window
        .forces
        .iter()
        .skip(settled)
        .flat_map(|f| f.iter().map(|p| (p - load).abs()))
        .fold(0.0f64, f64::max);
    println!(
        "1 km: {} shifts; largest second difference at a shift {:.4} % of W, anywhere {:.4} %, \
         fixed track {:.4} %; contact force within {:.4} % of W",
        window.shifts.len(),
        100.0 * at_shifts / load,
        100.0 * elsewhere / load,
        100.0 * fixed_worst / load,
        100.0 * spread / load
    );
    assert!(window.shifts.len() > 1600, "{} shifts", window.shifts.len());
    assert!(
        at_shifts <= fixed_worst + 5e-4 * load,
        "a step of {at_shifts} N at a shift (fixed track: {fixed_worst} N)"
    );
    // And the run stays a quasi-static ride on a perfect wheel all the way.
    assert!(
        spread < 5e-3 * load,
        "contact force off the static load by {spread} N"
    );
}

/// The speed of MODEL.md's standstill case: braking from 70 km/h at 1 m/s² to rest, 5 s at
/// rest, traction at 1 m/s² back to 30 km/h (then held).
fn brake_stop_go(t: f64) -> (f64, f64) {
    let v0 = 70.0 * KMH;
    let stop = v0; // s, at 1 m/s²
    let restart = stop + 5.0;
    let v_end = 30.0 * KMH;
    if t < stop {
        (v0 - t, -1.0)
    } else if t < restart {
        (0.0, 0.0)
    } else if t < restart + v_end {
        (t - restart, 1.0)
    } else {
        (v_end, 0.0)
    }
}

/// Braking to standstill, 5 s at rest, traction back to 30 km/h, with and without the speed's
/// derivative, at a communication step that does not divide the stop time (the last braking
/// step's speed polynomial crosses zero; the speed at a step's end comes out as −1e-16 m/s
/// and the like): never an error; the distance run equals the integral of the speed given to
/// 1 mm; at rest the contact forces settle to the static load within 0.01 %.
#[test]
fn braking_to_standstill_and_moving_off_again() {
    let params = Scenario::S1.parameters();
    let load = static_load(&params);
    let h = 1e-3;
    let duration = 70.0 * KMH + 5.0 + 30.0 * KMH + 1.0;
    for with_derivative in [true, false] {
        let mut model = Monolithic::new(&params).expect("valid");
        let steps = (duration / h).round() as usize;
        let mut distance = 0.0; // ∫ v dt of the signal given, step by step
        let mut rest_forces = Vec::new();
        let x0 = model.outputs().wheels[0].position;
        for n in 0..steps {
            let t = n as f64 * h;
            let (v, a) = brake_stop_go(t);
            let signal = if with_derivative {
                InputSignal::linear(v, a)
            } else {
                InputSignal::held(v)
            };
            distance += signal.integral(h);
            let advanced = model
                .advance((n + 1) as f64 * h, signal)
                .unwrap_or_else(|e| panic!("t = {t}: {e}"));
            assert_eq!(advanced, Advanced::Completed);
            let t_end = (n + 1) as f64 * h;
            // The last second of the standstill.
            if t_end > 70.0 * KMH + 4.0 && t_end <= 70.0 * KMH + 5.0 {
                let o = model.outputs();
                rest_forces.push([o.wheels[0].contact_force, o.wheels[1].contact_force]);
            }
        }
        let travelled = model.outputs().wheels[0].position - x0;
        println!(
            "derivative {with_derivative}: travelled {travelled:.6} m, integral {distance:.6} m, \
             window offset {}",
            model.window().offset()
        );
        assert!(
            (travelled - distance).abs() < 1e-3,
            "{travelled} against {distance}"
        );
        if with_derivative {
            // 70 km/h to rest at 1 m/s²: v0²/2 = 189.04 m; then 30 km/h reached after 34.72 m.
            let held = steps as f64 * h - (70.0 * KMH + 5.0 + 30.0 * KMH);
            let exact = (70.0 * KMH).powi(2) / 2.0 + (30.0 * KMH).powi(2) / 2.0 + 30.0 * KMH * held;
            assert!(
                (travelled - exact).abs() < 1e-3,
                "{travelled} against {exact}"
            );
        }
        let worst = rest_forces
            .iter()
            .flat_map(|f| f.iter().map(|p| (p - load).abs()))
            .fold(0.0f64, f64::max);
        println!(
            "at rest: contact forces within {:.5} % of the static load",
            100.0 * worst / load
        );
        assert!(!rest_forces.is_empty());
        assert!(worst < 1e-4 * load, "at rest {worst} N off the static load");
    }
}

/// Running backwards over a flat: 20 m forward at 20 km/h, then 40 m back, through the start
/// (the line goes on behind it: wheels at negative x, sleepers of negative index). The flat
/// (S1's, on the rear wheel) hits the rail on the way back too, at the same rolled distances.
#[test]
fn reversing_over_a_flat() {
    let params = {
        let mut p = Scenario::S1.parameters();
        p.speed = 20.0 * KMH;
        p
    };
    let load = static_load(&params);
    let v = 20.0 * KMH;
    let (forward, back) = (20.0 / v, 40.0 / v);
    // Reverse in 2 s of constant deceleration around the turning point.
    let turn = 1.0;
    let speed = move |t: f64| -> InputSignal {
        if t < forward - turn {
            InputSignal::held(v)
        } else if t < forward + turn {
            InputSignal::linear(v - (t - (forward - turn)) * v / turn, -v / turn)
        } else {
            InputSignal::held(-v)
        }
    };
    let duration = forward + back;
    let run = record(&params, duration, -10, speed);
    let rear = run.forces.iter().map(|f| f[1]);
    let impacts = peaks(rear, 1.3 * load);
    let turning_sample = ((forward + turn) / STEP) as usize;
    let backwards: Vec<_> = impacts
        .iter()
        .filter(|(n, _)| *n > turning_sample)
        .collect();
    let forwards: Vec<_> = impacts
        .iter()
        .filter(|(n, _)| *n < ((forward - turn) / STEP) as usize)
        .collect();
    println!(
        "{} impacts forward (peak {:.1} kN), {} backward (peak {:.1} kN); {} window moves",
        forwards.len(),
        forwards.iter().map(|p| p.1).fold(0.0, f64::max) / 1e3,
        backwards.len(),
        backwards.iter().map(|p| p.1).fold(0.0, f64::max) / 1e3,
        run.shifts.len()
    );
    // The flat returns every 2πR = 2.64 m: the 14 m run forward before braking and the 36 m
    // back after the turn give 5 and 13.
    assert!(forwards.len() >= 5, "{} forward impacts", forwards.len());
    assert!(
        backwards.len() >= 13,
        "{} backward impacts",
        backwards.len()
    );
    // At the same speed the impacts going back are as strong as going forward (within 10 %:
    // the flat meets the rail at another place relative to the sleepers).
    let mean = |p: &[&(usize, f64)]| p.iter().map(|x| x.1).sum::<f64>() / p.len() as f64;
    let (f, b) = (mean(&forwards), mean(&backwards));
    assert!((f - b).abs() < 0.1 * f, "forward {f} N, backward {b} N");
    // The window went back with the vehicle: sleeper −10 (6 m behind the line's origin) was
    // reached and loaded.
    let pad_peak = run.pad.iter().fold(0.0f64, |m, p| m.max(p.abs()));
    assert!(pad_peak > 2e4, "pad force at sleeper -10: {pad_peak} N");
}
