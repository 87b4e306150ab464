//! The exponential scheme (`solver.method = exponential`) on the travelling window (MODEL.md
//! "Running any distance"): the window's shift acts on the modal state between steps, the
//! per-block propagators stay those of the (uniform) line. Checked against the same scheme on a
//! fixed rail long enough for the whole run, and on a perfect wheel over some hundreds of
//! metres.

use railvti::model::params::{Parameters, SolverMethod};
use railvti::model::vehicle::Vehicle;
use railvti::model::window::Advanced;
use railvti::model::InputSignal;
use railvti::model::{Monolithic, Scenario};

const STEP: f64 = 78e-6;
const KMH: f64 = 1.0 / 3.6;

fn exponential(mut params: Parameters, sleepers: usize, modes: usize) -> Parameters {
    params.track.sleeper_count = sleepers;
    params.track.mode_count = modes;
    params.solver.method = SolverMethod::Exponential;
    params.solver.max_step = STEP;
    params
}

fn fixed(mut params: Parameters) -> Parameters {
    params.track.travelling = false;
    params
}

fn static_load(params: &Parameters) -> f64 {
    Vehicle::new(&params.vehicle).static_wheel_loads(0.0)[0]
}

/// Contact forces (front, rear) at every 78 µs step at 70 km/h, and the steps after which the
/// window had moved.
fn record(params: &Parameters, duration: f64) -> (Vec<[f64; 2]>, Vec<usize>) {
    let mut model = Monolithic::new(params).expect("valid");
    let steps = (duration / STEP).round() as usize;
    let mut forces = Vec::with_capacity(steps + 1);
    let mut shifts = Vec::new();
    let mut offset = model.window().offset();
    for n in 0..=steps {
        if n > 0 {
            let advanced = model
                .advance(n as f64 * STEP, InputSignal::held(70.0 * KMH))
                .expect("runs");
            assert_eq!(advanced, Advanced::Completed);
        }
        if model.window().offset() != offset {
            shifts.push(n);
            offset = model.window().offset();
        }
        let [front, rear] = model.outputs().wheels;
        forces.push([front.contact_force, rear.contact_force]);
    }
    (forces, shifts)
}

/// Local maxima above `threshold`, at least 100 samples apart.
fn peaks(values: &[f64], threshold: f64) -> Vec<(usize, f64)> {
    let mut found: Vec<(usize, f64)> = Vec::new();
    for i in 1..values.len() - 1 {
        let v = values[i];
        if v > threshold && v >= values[i - 1] && v > values[i + 1] {
            match found.last_mut() {
                Some(last) if i - last.0 < 100 => {
                    if v > last.1 {
                        *last = (i, v);
                    }
                }
                _ => found.push((i, v)),
            }
        }
    }
    found
}

/// Largest `|P[n+1] − 2P[n] + P[n−1]|` of either wheel at the samples `at` (the shift changes
/// the state between two samples: a step in the force shows here).
fn second_difference(forces: &[[f64; 2]], at: impl Iterator<Item = usize>) -> f64 {
    at.filter(|&n| n > 0 && n + 1 < forces.len())
        .flat_map(|n| (0..2).map(move |j| (n, j)))
        .map(|(n, j)| (forces[n + 1][j] - 2.0 * forces[n][j] + forces[n - 1][j]).abs())
        .fold(0.0f64, f64::max)
}

/// A perfect wheel over 300 m at 70 km/h (15.4 s, some 465 window shifts) with K = N: past the
/// start transient (0.5 s) both contact forces stay within 0.05 % of the static load
/// 102 514.5 N (K = N shows almost no sleeper-passing ripple), and the window behaves as with
/// RK4: the same largest excursion and the same small steps at the shifts (the projection onto
/// K modes, some 0.007 % of the load) within 0.001 % of the load.
#[test]
fn perfect_wheel_over_300_m_on_the_window() {
    let mut params = exponential(Scenario::S1.parameters(), 100, 100);
    params.wheel_flats = [vec![], vec![]];
    let mut rk4 = params.clone();
    rk4.solver.method = SolverMethod::Rk4;
    let load = static_load(&params);
    assert!((load - 102_514.5).abs() < 0.1, "static load {load}");
    let duration = 300.0 / (70.0 * KMH);
    let settled = (0.5 / STEP) as usize;
    let measure = |p: &Parameters| {
        let (forces, shifts) = record(p, duration);
        let spread = forces[settled..]
            .iter()
            .flat_map(|f| f.iter().map(|p| (p - load).abs()))
            .fold(0.0f64, f64::max);
        let at_shifts = second_difference(&forces, shifts.iter().copied().filter(|&n| n > settled));
        (shifts, spread, at_shifts)
    };
    let (shifts, spread, jump) = measure(&params);
    let (rk4_shifts, rk4_spread, rk4_jump) = measure(&rk4);
    for (name, spread, jump) in [("exponential", spread, jump), ("RK4", rk4_spread, rk4_jump)] {
        println!(
            "300 m, K = N, {name}: {} shifts, contact force within {:.5} % of W, largest second \
             difference at a shift {:.5} % of W",
            shifts.len(),
            100.0 * spread / load,
            100.0 * jump / load
        );
    }
    assert!(shifts.len() > 450, "{} shifts", shifts.len());
    assert_eq!(shifts, rk4_shifts);
    assert!(spread < 5e-4 * load, "off the static load by {spread} N");
    assert!(
        (spread - rk4_spread).abs() < 1e-5 * load,
        "{spread} N, RK4 {rk4_spread} N"
    );
    assert!(
        (jump - rk4_jump).abs() < 1e-5 * load,
        "{jump} N, RK4 {rk4_jump} N"
    );
    assert!(
        jump > 0.0 && jump < 5e-4 * load,
        "a step of {jump} N at a shift"
    );
}

/// Impact peaks of the window against the fixed rail, both wheels: the same count, the worst
/// relative difference returned.
fn worst_peak_difference(window: &[[f64; 2]], fixed: &[[f64; 2]], load: f64) -> f64 {
    let mut worst = 0.0f64;
    for j in 0..2 {
        let wheel = |f: &[[f64; 2]]| f.iter().map(|p| p[j]).collect::<Vec<_>>();
        let reference = peaks(&wheel(fixed), 1.3 * load);
        let found = peaks(&wheel(window), 1.3 * load);
        assert_eq!(reference.len(), found.len(), "wheel {}: impacts", j + 1);
        if j == 1 {
            // S1's flat is on the rear wheel: an impact every 2πR = 2.64 m.
            assert!(reference.len() > 20, "{} impacts", reference.len());
        }
        for (r, f) in reference.iter().zip(&found) {
            assert!(
                r.0.abs_diff(f.0) <= 1,
                "wheel {}: impact at {} and {}",
                j + 1,
                r.0,
                f.0
            );
            worst = worst.max((r.1 - f.1).abs() / r.1);
        }
    }
    worst
}

/// S1's flat at 70 km/h with the exponential scheme: the window of N = K = 100 against a fixed
/// rail of N = K = 400 (240 m) over 10 s (some 290 shifts), every impact peak within 0.1 %.
#[test]
fn flat_on_the_window_matches_a_long_fixed_rail_with_k_equal_n() {
    let duration = 10.0;
    let window_params = exponential(Scenario::S1.parameters(), 100, 100);
    let fixed_params = fixed(exponential(Scenario::S1.parameters(), 400, 400));
    let load = static_load(&window_params);
    let (window, shifts) = record(&window_params, duration);
    let (reference, _) = record(&fixed_params, duration);
    let worst = worst_peak_difference(&window, &reference, load);
    println!(
        "K = N, window against fixed: {} shifts, worst impact peak difference {:.4} %",
        shifts.len(),
        100.0 * worst
    );
    assert!(shifts.len() > 280, "{} shifts", shifts.len());
    assert!(worst < 1e-3, "peak off by {worst}");
}

/// The same with four modes per bay, beyond RK4's stability at 78 µs: the window of N = 100,
/// K = 400 against a fixed rail of N = 200, K = 800 (121 m) over 4 s (78 m, some 95 shifts),
/// every impact peak within 0.1 %.
#[test]
fn flat_on_the_window_matches_a_long_fixed_rail_with_four_modes_per_bay() {
    let duration = 4.0;
    let window_params = exponential(Scenario::S1.parameters(), 100, 400);
    let fixed_params = fixed(exponential(Scenario::S1.parameters(), 200, 800));
    let load = static_load(&window_params);
    let (window, shifts) = record(&window_params, duration);
    let (reference, _) = record(&fixed_params, duration);
    let worst = worst_peak_difference(&window, &reference, load);
    println!(
        "K = 4N, window against fixed: {} shifts, worst impact peak difference {:.4} %",
        shifts.len(),
        100.0 * worst
    );
    assert!(shifts.len() > 90, "{} shifts", shifts.len());
    assert!(worst < 1e-3, "peak off by {worst}");
}
