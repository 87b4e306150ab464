//! The exponential integrator (`solver.method = exponential`): the track blocks against the
//! right-hand side, exactness on the static equilibrium, MODEL.md's check values converged in
//! the mode count at the paper's step, agreement with RK4 at a small step, fourth order, the
//! sleeper-passing ripple, the split track, the code paths, and the RK4 path unchanged.

mod common;

use common::Lcg;
use railvti::model::params::{Parameters, SolverMethod, TrackParams};
use railvti::model::track::{PointLoad, Track};
use railvti::model::vehicle::Vehicle;
use railvti::model::InputSignal;
use railvti::model::{Monolithic, Scenario};

/// The paper's step.
const PAPER_STEP: f64 = 78e-6;

fn exponential(mut params: Parameters, modes: usize, step: f64) -> Parameters {
    params.track.mode_count = modes;
    params.solver.max_step = step;
    params.solver.method = SolverMethod::Exponential;
    params
}

fn rk4(mut params: Parameters, modes: usize, step: f64) -> Parameters {
    params.track.mode_count = modes;
    params.solver.max_step = step;
    params.solver.method = SolverMethod::Rk4;
    params
}

/// The extreme of samples `values` near `index`, refined by the vertex of the parabola through
/// it and its neighbours: the samples of a 78 µs output grid miss a sharp extreme by up to
/// 0.2 % (S4's minimum), which says nothing about the accuracy of the solution.
fn refined(values: &[f64], index: usize) -> f64 {
    if index == 0 || index + 1 >= values.len() {
        return values[index];
    }
    let (before, at, after) = (values[index - 1], values[index], values[index + 1]);
    let curvature = before - 2.0 * at + after;
    if curvature == 0.0 {
        return at;
    }
    at - (after - before).powi(2) / (8.0 * curvature)
}

/// Index of the largest (`sign` = 1) or smallest (`sign` = −1) value in `range`.
fn extreme_index(values: &[f64], range: std::ops::Range<usize>, sign: f64) -> usize {
    range
        .max_by(|&a, &b| (sign * values[a]).total_cmp(&(sign * values[b])))
        .unwrap_or(0)
}

/// Contact forces (front, rear) at every multiple of `sample` up to `duration`.
fn contact_history(params: &Parameters, duration: f64, sample: f64) -> Vec<[f64; 2]> {
    let mut model = Monolithic::new(params).expect("valid parameters");
    let samples = (duration / sample).round() as usize;
    let mut history = Vec::with_capacity(samples);
    for n in 1..=samples {
        model
            .advance(n as f64 * sample, InputSignal::held(params.speed))
            .expect("runs");
        let [front, rear] = model.outputs().wheels;
        history.push([front.contact_force, rear.contact_force]);
    }
    history
}

fn assert_rel(name: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = (actual - expected).abs() / expected.abs();
    eprintln!(
        "{name}: {actual:.6e} against {expected:.6e} ({:+.4} %)",
        100.0 * (actual - expected) / expected
    );
    assert!(
        error <= tolerance,
        "{name}: {actual} against {expected} (relative error {:.4} % > {:.4} %)",
        error * 100.0,
        tolerance * 100.0
    );
}

/// Each block's `M ẍ + C ẋ + K x = load_factor·g` is exactly `Track::derivative`, for K < N,
/// K = N, K = 2N + 5 (aliasing with both signs, a mode with nodes at every sleeper) and K = 4N.
#[test]
fn blocks_are_the_track_equations() {
    for (sleepers, modes) in [(12, 7), (12, 12), (12, 29), (12, 48)] {
        let params = TrackParams {
            sleeper_count: sleepers,
            mode_count: modes,
            ..TrackParams::default()
        };
        let mut track = Track::new(&params);
        let mut rng = Lcg(17 + modes as u64);
        let state: Vec<f64> = (0..track.state_len()).map(|_| 1e-3 * rng.next()).collect();
        let shapes = [3.1, 5.2].map(|x| track.mode_shape_at(x));
        let forces = [9.0e4, 1.1e5];
        let loads = [
            PointLoad {
                force: forces[0],
                shape: &shapes[0],
            },
            PointLoad {
                force: forces[1],
                shape: &shapes[1],
            },
        ];
        let mut rate = vec![0.0; track.state_len()];
        track.derivative(&state, &loads, &mut rate);
        let positions = track.positions_count();
        let blocks = track.blocks();
        let mut seen = vec![0usize; positions];
        let scale = rate.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for block in &blocks {
            let dof = block.dof();
            for &index in &block.state_index {
                seen[index] += 1;
            }
            for i in 0..dof {
                // M ẍ = load − C ẋ − K x, row i (the mass matrix is diagonal).
                let mut force = 0.0;
                if i < block.rail_modes.len() {
                    let k = block.rail_modes[i];
                    force +=
                        block.load_factor * (forces[0] * shapes[0][k] + forces[1] * shapes[1][k]);
                }
                for j in 0..dof {
                    let (x, v) = (
                        state[block.state_index[j]],
                        state[positions + block.state_index[j]],
                    );
                    force -= block.stiffness[i * dof + j] * x + block.damping[i * dof + j] * v;
                }
                let acceleration = force / block.mass[i * dof + i];
                let expected = rate[positions + block.state_index[i]];
                assert!(
                    (acceleration - expected).abs() <= 1e-9 * scale,
                    "N = {sleepers}, K = {modes}: {acceleration} against {expected}"
                );
            }
        }
        assert!(
            seen.iter().all(|&count| count == 1),
            "every value once: {seen:?}"
        );
    }
}

/// A constant load is propagated exactly: at standstill the static equilibrium of K = 4N
/// stays put to round-off over 1 000 steps of the paper's step (RK4 could not even run it).
#[test]
fn static_equilibrium_is_a_fixed_point() {
    let mut params = exponential(Parameters::default(), 400, PAPER_STEP);
    params.wheel_flats = [vec![], vec![]];
    params.speed = 0.0;
    let mut model = Monolithic::new(&params).expect("valid");
    let start = model.state().to_vec();
    let loads = Vehicle::new(&params.vehicle).static_wheel_loads(params.acceleration);
    model
        .advance(1000.0 * PAPER_STEP, InputSignal::held(0.0))
        .expect("runs");
    let largest = start.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let drift = model
        .state()
        .iter()
        .zip(&start)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(drift <= 1e-9 * largest, "drift {drift:e} of {largest:e}");
    for (wheel, load) in model.outputs().wheels.iter().zip(loads) {
        assert_rel("contact force at rest", wheel.contact_force, load, 1e-9);
    }
}

/// MODEL.md "Converged in the mode count": statics, S4 and S1 within 0.1 % with K = 4N at the
/// paper's step.
#[test]
fn converged_check_values_with_four_modes_per_bay_at_the_paper_step() {
    // Statics (the vehicle at rest: no moving-start damper forces).
    let mut statics = exponential(Parameters::default(), 400, PAPER_STEP);
    statics.wheel_flats = [vec![], vec![]];
    statics.speed = 0.0;
    let mut model = Monolithic::new(&statics).expect("valid");
    model
        .advance(100.0 * PAPER_STEP, InputSignal::held(0.0))
        .expect("runs");
    let front = model.outputs().wheels[0];
    assert_rel(
        "static rail under the front wheel",
        front.rail_displacement,
        1.12353e-3,
        1e-3,
    );
    assert_rel(
        "static front wheel centre",
        front.displacement,
        1.23509e-3,
        1e-3,
    );
    let probe = model.sleeper_probe(15).expect("sleeper 15");
    let at_15 = model.sleeper_response(&probe);
    assert_rel(
        "static rail at sleeper 15",
        at_15.rail_displacement,
        1.17311e-3,
        1e-3,
    );
    assert_rel(
        "static sleeper 15",
        at_15.sleeper_displacement,
        0.75125e-3,
        1e-3,
    );
    assert_rel(
        "static ballast 15",
        at_15.ballast_displacement,
        0.47309e-3,
        1e-3,
    );

    // S4.
    let s4 = exponential(Scenario::S4.parameters(), 400, PAPER_STEP);
    let history = contact_history(&s4, Scenario::S4.duration(), PAPER_STEP);
    let front: Vec<f64> = history.iter().map(|p| p[0]).collect();
    let rear: Vec<f64> = history.iter().map(|p| p[1]).collect();
    let all = 0..history.len();
    let extremes = [
        ("S4 peak P1", &front, 1.0, 219.97e3),
        ("S4 minimum P1", &front, -1.0, 18.57e3),
        ("S4 peak P2", &rear, 1.0, 127.28e3),
    ];
    for (name, values, sign, expected) in extremes {
        let index = extreme_index(values, all.clone(), sign);
        eprintln!("{name}: sampled {:.1} N", values[index]);
        assert_rel(name, refined(values, index), expected, 1e-3);
    }

    // S1: the rear wheel's peaks at the first flat passage and at the second, over sleeper 22.
    let s1 = exponential(Scenario::S1.parameters(), 400, PAPER_STEP);
    let history = contact_history(&s1, Scenario::S1.duration(), PAPER_STEP);
    let rear: Vec<f64> = history.iter().map(|p| p[1]).collect();
    // Sample n is at t = (n + 1)·78 µs.
    let peak_between = |from: f64, to: f64| {
        let range = (from / PAPER_STEP) as usize..(to / PAPER_STEP) as usize;
        let index = extreme_index(&rear, range, 1.0);
        eprintln!(
            "S1 rear peak at {:.4} s: sampled {:.1} N",
            (index + 1) as f64 * PAPER_STEP,
            rear[index]
        );
        refined(&rear, index)
    };
    assert_rel(
        "S1 first rear peak",
        peak_between(0.07, 0.12),
        182.96e3,
        1e-3,
    );
    assert_rel(
        "S1 second rear peak",
        peak_between(0.20, 0.26),
        181.19e3,
        1e-3,
    );
}

/// The largest relative difference of two contact-force histories, sample by sample.
fn largest_difference(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| (0..2).map(move |j| (x[j] - y[j]).abs() / y[j].abs()))
        .fold(0.0, f64::max)
}

/// S4 with K = 4N: the exponential scheme at the paper's step agrees with RK4 at 4 µs on
/// every contact-force sample (every 78 µs) within 0.05 %, and at 4 µs both agree to 1e-6.
#[test]
fn same_contact_forces_as_rk4_at_a_small_step() {
    let duration = Scenario::S4.duration();
    let reference = contact_history(
        &rk4(Scenario::S4.parameters(), 400, 4e-6),
        duration,
        PAPER_STEP,
    );
    let coarse = contact_history(
        &exponential(Scenario::S4.parameters(), 400, PAPER_STEP),
        duration,
        PAPER_STEP,
    );
    let fine = contact_history(
        &exponential(Scenario::S4.parameters(), 400, 4e-6),
        duration,
        PAPER_STEP,
    );
    let coarse_difference = largest_difference(&coarse, &reference);
    let fine_difference = largest_difference(&fine, &reference);
    eprintln!(
        "largest difference from RK4 at 4 µs over {} samples: exponential at 78 µs {:.4} %, \
         at 4 µs {:.2e} %",
        reference.len(),
        100.0 * coarse_difference,
        100.0 * fine_difference
    );
    assert!(coarse_difference <= 5e-4, "{coarse_difference}");
    assert!(fine_difference <= 1e-6, "{fine_difference}");
}

/// The error of the contact forces at fixed instants against a fine reference falls ≈ 16× per
/// halving of the step, on S4 with K = N and with K = 4N. The flat's edges are moved onto the
/// grid of the coarsest step (by 1.6 mm and 1.3 mm): its haversine profile has a jump in
/// curvature at both edges, and a step that straddles one is only third-order accurate for any
/// one-step scheme (RK4 too), which would blur the ratio.
#[test]
fn exponential_is_fourth_order_on_s4() {
    let duration = Scenario::S4.duration();
    let grid = 312e-6;
    let mut s4 = Scenario::S4.parameters();
    let flat = &mut s4.wheel_flats[0][0];
    flat.position = s4.speed * 213.0 * grid;
    flat.length = s4.speed * 22.0 * grid;
    for modes in [100, 400] {
        let history =
            |step: f64| contact_history(&exponential(s4.clone(), modes, step), duration, grid);
        let reference = history(PAPER_STEP / 64.0);
        let steps = [156e-6, 78e-6, 39e-6, 19.5e-6];
        let errors: Vec<f64> = steps
            .iter()
            .map(|&h| {
                history(h)
                    .iter()
                    .zip(&reference)
                    .flat_map(|(a, b)| (0..2).map(move |j| (a[j] - b[j]).abs()))
                    .fold(0.0, f64::max)
            })
            .collect();
        let ratios: Vec<f64> = errors.windows(2).map(|e| e[0] / e[1]).collect();
        eprintln!(
            "K = {modes}: largest contact-force error at 156/78/39/19.5 µs {errors:.3?} N, \
             ratios {ratios:.2?}"
        );
        for ratio in &ratios[1..] {
            assert!(
                (12.0..20.0).contains(ratio),
                "K = {modes}: ratios {ratios:?}"
            );
        }
    }
}

/// Amplitude of the `frequency` component of `values` sampled every `sample` from `start`,
/// by least squares on a constant, a linear trend and the sine and cosine.
#[allow(clippy::needless_range_loop)] // Gaussian elimination reads best with indices
fn amplitude_at(values: &[f64], start: f64, sample: f64, frequency: f64) -> f64 {
    use std::f64::consts::PI;
    let basis = |n: usize| {
        let t = start + n as f64 * sample;
        let phase = 2.0 * PI * frequency * t;
        [1.0, t, phase.sin(), phase.cos()]
    };
    // Normal equations, 4 × 4, solved by Gaussian elimination.
    let mut a = [[0.0f64; 5]; 4];
    for (n, value) in values.iter().enumerate() {
        let row = basis(n);
        for i in 0..4 {
            for j in 0..4 {
                a[i][j] += row[i] * row[j];
            }
            a[i][4] += row[i] * value;
        }
    }
    for col in 0..4 {
        let pivot = (col..4)
            .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        for row in 0..4 {
            if row != col {
                let factor = a[row][col] / a[col][col];
                for k in col..5 {
                    a[row][k] -= factor * a[col][k];
                }
            }
        }
    }
    let coefficient = |i: usize| a[i][4] / a[i][i];
    coefficient(2).hypot(coefficient(3))
}

/// Sleeper passing: a perfect wheel at 70 km/h with K = 4N shows the 32.4 Hz ripple (v/l_s)
/// of a converged RK4 run (K = 4N at 15 µs) within 5 % of its amplitude; with K = N it is
/// (almost) not there.
#[test]
fn sleeper_passing_ripple_with_four_modes_per_bay() {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    let load = Vehicle::new(&params.vehicle).static_wheel_loads(params.acceleration)[0];
    let frequency = params.speed / params.track.sleeper_spacing;
    let (from, duration, sample) = (0.1, 0.4, PAPER_STEP);
    let ripple = |p: &Parameters| {
        let history = contact_history(p, duration, sample);
        let first = (from / sample).round() as usize;
        let front: Vec<f64> = history[first - 1..].iter().map(|f| f[0]).collect();
        let (low, high) = front
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), v| (l.min(*v), h.max(*v)));
        let fundamental = amplitude_at(&front, first as f64 * sample, sample, frequency);
        // (half the peak-to-peak range, the amplitude of the 32.4 Hz component) / load
        (0.5 * (high - low) / load, fundamental / load)
    };
    let reference = ripple(&rk4(params.clone(), 400, 15e-6));
    let converged = ripple(&exponential(params.clone(), 400, PAPER_STEP));
    let paper_modes = ripple(&exponential(params.clone(), 100, PAPER_STEP));
    for (name, (range, fundamental)) in [
        ("RK4, K = 4N at 15 µs", reference),
        ("exponential, K = 4N at 78 µs", converged),
        ("exponential, K = N at 78 µs", paper_modes),
    ] {
        eprintln!(
            "{name}: ripple ±{:.4} % of the static load, {:.4} % at {frequency:.2} Hz",
            100.0 * range,
            100.0 * fundamental
        );
    }
    // MODEL.md: ±0.25–0.31 % of the static load.
    assert!((0.0025..0.0031).contains(&reference.0), "{reference:?}");
    assert_rel("ripple ±", converged.0, reference.0, 0.05);
    assert_rel("ripple at 32.4 Hz", converged.1, reference.1, 0.05);
    assert!(paper_modes.0 < 0.2 * reference.0, "K = N: {paper_modes:?}");
}

/// The split track (Track.fmu's model) with the exponential scheme against the monolithic
/// exponential model: S4's peak within 1 % (the coupling error of the split at 78 µs).
#[test]
fn split_track_runs_with_the_exponential_scheme() {
    let params = exponential(Scenario::S4.parameters(), 400, PAPER_STEP);
    let duration = 0.1;
    let mono = common::run_monolithic(&params, duration, PAPER_STEP).expect("runs");
    let split = common::run_split(
        &params,
        duration,
        PAPER_STEP,
        common::Coupling::GaussSeidelInterpolated,
    )
    .expect("runs");
    let (m, s) = (common::peak(&mono, 0), common::peak(&split, 0));
    assert_rel("split S4 peak P1", s, m, 0.01);
    assert_rel("monolithic S4 peak P1", m, 219.97e3, 1e-3);
}

/// `solver.maxStep` far beyond RK4's limit with any mode count: K = 8N at 78 µs (RK4 would
/// need 4 µs), and K = N at 312 µs.
#[test]
fn any_mode_count_at_any_step() {
    for (modes, step) in [(800, PAPER_STEP), (100, 4.0 * PAPER_STEP)] {
        let rk4_params = rk4(Scenario::S4.parameters(), modes, step);
        if modes > 100 {
            let refused = rk4_params.validate().expect_err("RK4 refuses it");
            assert_eq!(refused.parameter, "track.modeCount");
        }
        let params = exponential(Scenario::S4.parameters(), modes, step);
        params.validate().expect("accepted");
        let history = contact_history(&params, 0.1, 4.0 * PAPER_STEP);
        let peak = history.iter().fold(0.0f64, |m, p| m.max(p[0]));
        eprintln!("K = {modes} at {step:e} s: S4 peak P1 {peak:.1} N");
        // The 312 µs output grid samples the impact peak a little low.
        assert!((200e3..225e3).contains(&peak), "{peak}");
    }
}

/// A track driven through the exponential scheme by a prescribed tread, on the AVX2 and the
/// baseline code path: the same bits.
#[test]
fn code_paths_give_the_same_bits() {
    use railvti::model::numerics::exponential::{ContactForcing, ExponentialStepper};
    use railvti::model::numerics::{integrate, OdeSystem};
    struct Prescribed {
        hertz: f64,
    }
    // The exponential scheme needs only the contact forcing and the hook between steps (a
    // fixed rail here: no coordinate change).
    impl OdeSystem for Prescribed {
        fn derivative(&mut self, _: f64, _: &[f64], rate: &mut [f64]) {
            rate.fill(0.0);
        }
    }
    impl ContactForcing for Prescribed {
        fn load_positions(&self, time: f64) -> [f64; 2] {
            [20.0 + 19.4 * time, 18.75 + 19.4 * time]
        }
        fn contact_forces(
            &mut self,
            time: f64,
            _: &[f64],
            rail: [f64; 2],
            _: &mut [f64],
        ) -> [f64; 2] {
            let tread = 1.2e-3 + 1e-5 * (900.0 * time).sin();
            rail.map(|w| railvti::model::contact::hertz_force(self.hertz, tread - w))
        }
    }
    let params = TrackParams {
        mode_count: 250,
        ..TrackParams::default()
    };
    let track = Track::new(&params);
    let fast = ExponentialStepper::new(&track, 0, PAPER_STEP).expect("finite");
    let slow = fast.clone().baseline();
    let mut results = Vec::new();
    for mut stepper in [fast, slow] {
        let mut state = vec![0.0; track.state_len()];
        let mut time = 0.0;
        let mut system = Prescribed { hertz: 87e9 };
        integrate(
            &mut stepper,
            &mut system,
            &mut time,
            &mut state,
            0.05,
            PAPER_STEP,
            |_, _| Ok::<(), railvti::model::ModelError>(()),
        )
        .expect("runs");
        assert!(state.iter().any(|v| *v != 0.0));
        results.push(state.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    }
    assert_eq!(results[0], results[1]);
}

/// The RK4 path is the paper's scheme, unchanged bit for bit: S4's contact-force history at
/// 78 µs hashes to the value it had before the exponential scheme existed.
#[test]
fn rk4_reproduces_s4_bit_for_bit() {
    let params = Scenario::S4.parameters();
    assert_eq!(params.solver.method, SolverMethod::Rk4);
    let history = contact_history(&params, Scenario::S4.duration(), PAPER_STEP);
    let hash = history
        .iter()
        .flat_map(|p| p.iter())
        .fold(0xcbf2_9ce4_8422_2325u64, |h, v| {
            v.to_bits().to_le_bytes().iter().fold(h, |h, b| {
                (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
            })
        });
    let peak = history.iter().fold(0.0f64, |m, p| m.max(p[0]));
    eprintln!("S4 RK4 history hash {hash:#018x}, peak P1 {peak:?}");
    assert_eq!(hash, RK4_S4_HASH, "peak P1 {peak:?}");
}

/// FNV-1a 64 of the bits of S4's contact forces (front, rear at every 78 µs), as computed by
/// the RK4 code before the exponential scheme was added.
const RK4_S4_HASH: u64 = 0x9742_2a42_3ffd_4814;

/// FNV-1a 64 of the bits of a contact-force history.
fn history_hash(history: &[[f64; 2]]) -> u64 {
    history
        .iter()
        .flat_map(|p| p.iter())
        .fold(0xcbf2_9ce4_8422_2325u64, |h, v| {
            v.to_bits().to_le_bytes().iter().fold(h, |h, b| {
                (h ^ u64::from(*b)).wrapping_mul(0x0000_0100_0000_01b3)
            })
        })
}

/// The exponential scheme's bits are pinned too (K = N and K = 4N on S4 at 78 µs), so that a
/// faster implementation of the same sums is shown to be the same computation.
#[test]
fn exponential_bits_are_pinned() {
    let hashes = [100, 400].map(|modes| {
        let params = exponential(Scenario::S4.parameters(), modes, PAPER_STEP);
        let hash = history_hash(&contact_history(
            &params,
            Scenario::S4.duration(),
            PAPER_STEP,
        ));
        eprintln!("S4 exponential K = {modes}: history hash {hash:#018x}");
        hash
    });
    assert_eq!(hashes, [EXPONENTIAL_S4_K100_HASH, EXPONENTIAL_S4_K400_HASH]);
}

/// FNV-1a 64 of S4's contact forces with the exponential scheme (K = N, K = 4N at 78 µs).
/// Changed on purpose, every accuracy test passing: the block products became fused
/// multiply–adds, the rail displacement of a stage is summed over blocks padded to four
/// instead of eight (another order of the same sum), the last step of a call takes its end
/// time exactly for its stage at `t + h`, stages 3 and 5 add to stage 2 with regrouped
/// coefficients (five stored matrices instead of eight; S4's contact forces moved by at most
/// 1.5e-9 N, 7e-15 of the peak), and the update is summed in φ-form (four half-height input
/// matrices instead of three full ones; at most 2.2e-9 N, 1.0e-14 of the peak).
const EXPONENTIAL_S4_K100_HASH: u64 = 0x920a_ae8d_316c_4c45;
const EXPONENTIAL_S4_K400_HASH: u64 = 0x5630_dec2_100a_6dff;
