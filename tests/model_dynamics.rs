//! Dynamics of the physics core: MODEL.md's S4 check values, fourth-order convergence, the
//! fast track against a plain evaluation of MODEL.md's sums, the split run, loss of contact.

mod common;

use common::{dense_track_rate, peak, run_monolithic, run_split, Coupling, Lcg};
use railvti::model::numerics::{integrate, OdeSystem, Rk4};
use railvti::model::params::{Flat, Parameters, TrackParams};
use railvti::model::track::{PointLoad, Track};
use railvti::model::{InputSignal, ModelError};
use railvti::model::{Monolithic, Scenario};
use std::f64::consts::PI;

struct Extremes {
    peak_front: f64,
    peak_front_time: f64,
    min_front: f64,
    peak_rear: f64,
    peak_front_bearing: f64,
    peak_front_displacement: f64,
}

fn extremes(params: &Parameters, duration: f64, step: f64) -> Extremes {
    let mut model = Monolithic::new(params).expect("valid parameters");
    let mut e = Extremes {
        peak_front: 0.0,
        peak_front_time: 0.0,
        min_front: f64::MAX,
        peak_rear: 0.0,
        peak_front_bearing: 0.0,
        peak_front_displacement: 0.0,
    };
    let steps = (duration / step).round() as usize;
    for n in 1..=steps {
        let t = n as f64 * step;
        model
            .advance(t, InputSignal::held(params.speed))
            .expect("runs");
        let o = model.outputs();
        let [front, rear] = o.wheels;
        if front.contact_force > e.peak_front {
            e.peak_front = front.contact_force;
            e.peak_front_time = t;
        }
        e.min_front = e.min_front.min(front.contact_force);
        e.peak_rear = e.peak_rear.max(rear.contact_force);
        e.peak_front_bearing = e.peak_front_bearing.max(front.bearing_force);
        e.peak_front_displacement = e.peak_front_displacement.max(front.displacement);
    }
    e
}

fn assert_rel(name: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = (actual - expected).abs() / expected.abs();
    assert!(
        error <= tolerance,
        "{name}: {actual} against {expected} (relative error {:.3} % > {:.3} %)",
        error * 100.0,
        tolerance * 100.0
    );
}

#[test]
fn s4_reproduces_model_md_check_values() {
    let e = extremes(&Scenario::S4.parameters(), Scenario::S4.duration(), 78e-6);
    assert_rel("peak P1", e.peak_front, 221.6e3, 0.005);
    assert!(
        (e.peak_front_time - 0.0727).abs() < 1e-3,
        "peak at {}",
        e.peak_front_time
    );
    assert_rel("min P1", e.min_front, 18.3e3, 0.005);
    assert_rel("peak P2", e.peak_rear, 127.1e3, 0.005);
    assert_rel("peak front bearing", e.peak_front_bearing, 145.3e3, 0.005);
    assert_rel(
        "peak front wheel displacement",
        e.peak_front_displacement,
        2.056e-3,
        0.005,
    );
}

/// A smooth case (perfect wheels, the car body released 1 mm from equilibrium): the error at
/// a fixed instant drops ≈ 16× per halving of the step.
#[test]
fn rk4_is_fourth_order() {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    params.track.sleeper_count = 30;
    params.track.mode_count = 30;
    params.vehicle.initial_position = 8.0;
    let end = 0.01;
    let front_force = |step: f64| {
        let mut p = params.clone();
        p.solver.max_step = step;
        let mut model = Monolithic::new(&p).expect("valid");
        // Kick the wheels: start the front wheel 5 µm low.
        let mut state = model.state().to_vec();
        state[3] += 5e-6;
        model.set_state(&state).expect("same layout");
        model
            .advance(end, InputSignal::held(p.speed))
            .expect("runs");
        model.outputs().wheels[0].contact_force
    };
    let reference = front_force(78e-6 / 32.0);
    let errors: Vec<f64> = [78e-6, 39e-6, 19.5e-6]
        .iter()
        .map(|&h| (front_force(h) - reference).abs())
        .collect();
    eprintln!("RK4 errors at 78, 39, 19.5 µs: {errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (12.0..20.0).contains(&ratio),
            "error ratio per halving {ratio:.2} (errors {errors:?})"
        );
    }
}

fn random_state(track: &Track, seed: u64) -> Vec<f64> {
    let mut rng = Lcg(seed);
    (0..track.state_len()).map(|_| 1e-3 * rng.next()).collect()
}

fn small_track(sleepers: usize, modes: usize) -> TrackParams {
    TrackParams {
        sleeper_count: sleepers,
        mode_count: modes,
        ..TrackParams::default()
    }
}

fn max_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// For K < N, K = N, K = 2N and K > 2(N + 1) (aliasing with both signs and modes with nodes at
/// every sleeper) the fast right-hand side equals MODEL.md's sums evaluated literally.
#[test]
fn fast_track_equals_dense_sums_for_any_mode_count() {
    for (sleepers, modes) in [(7, 3), (7, 7), (7, 14), (7, 37), (12, 24)] {
        let params = small_track(sleepers, modes);
        let mut track = Track::new(&params);
        let state = random_state(&track, 42 + modes as u64);
        let loads = [(1.234, 1.1e5), (2.9, 0.7e5)];
        let shapes: Vec<Vec<f64>> = loads.iter().map(|l| track.mode_shape_at(l.0)).collect();
        let point_loads: Vec<PointLoad> = loads
            .iter()
            .zip(&shapes)
            .map(|(l, s)| PointLoad {
                force: l.1,
                shape: s,
            })
            .collect();
        let mut fast = vec![0.0; state.len()];
        track.derivative(&state, &point_loads, &mut fast);
        let fast = track.physical_state(&fast);
        let dense = dense_track_rate(&params, &track.physical_state(&state), &loads);
        let pairs = [
            (&fast.rail_mode_rates, &dense.rail_mode_rates, "rail"),
            (&fast.sleeper_rates, &dense.sleeper_rates, "sleeper"),
            (&fast.ballast_rates, &dense.ballast_rates, "ballast"),
            (&fast.sleepers, &dense.sleepers, "sleeper rate"),
        ];
        for (f, d, what) in pairs {
            let scale = max_abs(d);
            for (a, b) in f.iter().zip(d.iter()) {
                assert!(
                    (a - b).abs() <= 1e-11 * scale,
                    "N = {sleepers}, K = {modes}, {what}: {a} vs {b}"
                );
            }
        }
    }
}

/// The same, over a run: the fast track under two moving loads integrated by RK4 against the
/// dense sums integrated the same way, for K = 2N.
#[test]
fn fast_track_run_equals_dense_run_for_k_twice_n() {
    let params = small_track(10, 20);
    let track = Track::new(&params);
    let start = random_state(&track, 7);
    let speed = 20.0;
    let positions = move |t: f64| [3.0 + speed * t, 3.0 + speed * t - 1.25];

    struct Fast {
        track: Track,
        positions: Box<dyn Fn(f64) -> [f64; 2]>,
    }
    impl OdeSystem for Fast {
        fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            let x = (self.positions)(t);
            let shapes = x.map(|x| self.track.mode_shape_at(x));
            let loads = [
                PointLoad {
                    force: 1e5,
                    shape: &shapes[0],
                },
                PointLoad {
                    force: 0.8e5,
                    shape: &shapes[1],
                },
            ];
            self.track.derivative(y, &loads, dy);
        }
    }
    struct Dense {
        track: Track,
        params: TrackParams,
        positions: Box<dyn Fn(f64) -> [f64; 2]>,
    }
    impl OdeSystem for Dense {
        // State in physical coordinates, laid out as the fast state.
        fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            let x = (self.positions)(t);
            let (k, n) = (self.params.mode_count, self.params.sleeper_count);
            let phys = railvti::model::track::PhysicalTrackState {
                rail_modes: y[..k].to_vec(),
                sleepers: y[k..k + n].to_vec(),
                ballast: y[k + n..k + 2 * n].to_vec(),
                rail_mode_rates: y[k + 2 * n..2 * k + 2 * n].to_vec(),
                sleeper_rates: y[2 * k + 2 * n..2 * k + 3 * n].to_vec(),
                ballast_rates: y[2 * k + 3 * n..].to_vec(),
            };
            let r = dense_track_rate(&self.params, &phys, &[(x[0], 1e5), (x[1], 0.8e5)]);
            let flat: Vec<f64> = [
                r.rail_modes,
                r.sleepers,
                r.ballast,
                r.rail_mode_rates,
                r.sleeper_rates,
                r.ballast_rates,
            ]
            .concat();
            dy.copy_from_slice(&flat);
            let _ = &self.track;
        }
    }
    let mut fast = Fast {
        track: track.clone(),
        positions: Box::new(positions),
    };
    let mut dense = Dense {
        track: track.clone(),
        params: params.clone(),
        positions: Box::new(positions),
    };
    let mut fast_state = start.clone();
    let p = track.physical_state(&start);
    let mut dense_state = [
        p.rail_modes.clone(),
        p.sleepers.clone(),
        p.ballast.clone(),
        p.rail_mode_rates.clone(),
        p.sleeper_rates.clone(),
        p.ballast_rates.clone(),
    ]
    .concat();
    let (mut t1, mut t2) = (0.0, 0.0);
    let ok = |_: f64, _: &[f64]| -> Result<(), ModelError> { Ok(()) };
    integrate(
        &mut Rk4::default(),
        &mut fast,
        &mut t1,
        &mut fast_state,
        0.02,
        78e-6,
        ok,
    )
    .ok();
    integrate(
        &mut Rk4::default(),
        &mut dense,
        &mut t2,
        &mut dense_state,
        0.02,
        78e-6,
        ok,
    )
    .ok();
    let f = track.physical_state(&fast_state);
    let fast_flat = [f.rail_modes, f.sleepers, f.ballast].concat();
    let scale = max_abs(&dense_state);
    for (a, b) in fast_flat.iter().zip(&dense_state) {
        assert!((a - b).abs() <= 1e-10 * scale, "{a} vs {b}");
    }
}

/// `Σ_i sin(kπx_i/l) sin(mπx_i/l) = (N+1)/2·δ_km` for K ≤ N (MODEL.md eq. 19), not for K > N.
#[test]
fn pad_coupling_is_diagonal_exactly_when_k_at_most_n() {
    let n = 9usize;
    let coupling = |k: usize, m: usize| -> f64 {
        (1..=n)
            .map(|i| {
                let x = i as f64 / (n as f64 + 1.0);
                (k as f64 * PI * x).sin() * (m as f64 * PI * x).sin()
            })
            .sum()
    };
    for k in 1..=n {
        for m in 1..=n {
            let expected = if k == m { 0.5 * (n as f64 + 1.0) } else { 0.0 };
            assert!(
                (coupling(k, m) - expected).abs() < 1e-12,
                "k = {k}, m = {m}"
            );
        }
    }
    // Mode N + 2 aliases onto mode N with a negative sign.
    assert!((coupling(n + 2, n) + 0.5 * (n as f64 + 1.0)).abs() < 1e-12);
}

#[test]
fn split_run_matches_monolithic_s4_peak() {
    let params = Scenario::S4.parameters();
    let duration = 0.1; // the impact is at 0.0727 s
    let mono = run_monolithic(&params, duration, 78e-6).expect("runs");
    let split =
        run_split(&params, duration, 78e-6, Coupling::GaussSeidelInterpolated).expect("runs");
    let (m, s) = (peak(&mono, 0), peak(&split, 0));
    eprintln!("S4 peak P1: monolithic {m:.1} N, split {s:.1} N");
    assert_rel("split S4 peak P1", s, m, 0.01);
}

/// MODEL.md "Initial state": a perfect wheel at 70 km/h stays within 0.5 % of the static load
/// over the first 100 ms, monolithic and split.
#[test]
fn moving_start_keeps_perfect_wheel_quiet() {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    let load = 102514.5;
    let mono = run_monolithic(&params, 0.1, 78e-6).expect("runs");
    let split = run_split(&params, 0.1, 78e-6, Coupling::GaussSeidelInterpolated).expect("runs");
    for (name, run) in [("monolithic", &mono), ("split", &split)] {
        let worst = run
            .contact
            .iter()
            .flat_map(|c| c.iter())
            .map(|p| (p - load).abs() / load)
            .fold(0.0, f64::max);
        eprintln!(
            "{name}: largest deviation from the static load {:.4} %",
            worst * 100.0
        );
        assert!(worst < 0.005, "{name}: deviation {:.3} %", worst * 100.0);
    }
}

/// A flat deep enough to lift the wheel: intervals of zero contact force, no NaN, and the
/// wheel lands again.
#[test]
fn deep_flat_lifts_the_wheel_and_it_lands_again() {
    let mut params = Parameters::default();
    params.wheel_flats = [
        vec![Flat {
            depth: 2e-3,
            length: 0.1,
            position: 1.0,
        }],
        vec![],
    ];
    let run = run_monolithic(&params, 0.12, 78e-6).expect("no divergence");
    let front: Vec<f64> = run.contact.iter().map(|c| c[0]).collect();
    assert!(front.iter().all(|p| p.is_finite() && *p >= 0.0));
    let first_zero = front
        .iter()
        .position(|&p| p == 0.0)
        .expect("contact is lost");
    let landing = front[first_zero..]
        .iter()
        .position(|&p| p > 0.0)
        .expect("the wheel lands again")
        + first_zero;
    assert!(
        front[landing..].iter().any(|&p| p > 102514.5),
        "impact on landing"
    );
    // At 70 km/h the flat reaches the rail at s = 1 m, t ≈ 51 ms.
    assert!(run.times[first_zero] > 0.05 && run.times[first_zero] < 0.06);
}

/// A communication step that would take hours is refused at once (a host must never hang),
/// and the model can go on with a sensible step afterwards.
#[test]
fn absurdly_long_step_is_refused_without_moving() {
    let mut params = Parameters::default();
    params.speed = 0.0;
    let mut model = Monolithic::new(&params).expect("valid");
    let before = model.dynamic_state();
    let error = model
        .advance(1e6, InputSignal::held(0.0))
        .expect_err("refused");
    assert!(error.to_string().contains("RK4 steps"), "{error}");
    // Refused before anything moved: not a single step was taken.
    assert_eq!(model.dynamic_state(), before);
    model
        .advance(0.01, InputSignal::held(0.0))
        .expect("goes on");
}

/// A wheel far too light for the step (contact and primary suspension then vibrate beyond
/// RK4's stability limit at 78 µs) makes the run blow up: reported as an error with its time,
/// never returned as data; the failed call leaves the model as it was.
#[test]
fn divergence_is_reported_not_returned() {
    let mut params = Scenario::S4.parameters();
    params.vehicle.wheel_mass = 0.5;
    let mut model = Monolithic::new(&params).expect("valid parameters");
    let mut outcome = Ok(());
    let mut before = model.dynamic_state();
    for n in 1..=4000 {
        before = model.dynamic_state();
        outcome = model
            .advance(n as f64 * 78e-6, InputSignal::held(params.speed))
            .map(|_| ());
        if outcome.is_err() {
            break;
        }
    }
    let error = outcome.expect_err("diverges");
    assert!(
        matches!(error, railvti::model::ModelError::Diverged { .. }),
        "{error}"
    );
    assert!(error.to_string().contains("diverged"), "{error}");
    assert_eq!(model.dynamic_state(), before);
    assert!(model.dynamic_state().iter().all(|v| v.is_finite()));
    let o = model.outputs();
    assert!(o.wheels.iter().all(|w| w.contact_force.is_finite()));
}

/// The monitored sleeper's forces and displacements (`Track::sleeper_response`, from the modal
/// state) are MODEL.md's physical sums: `F_p,i`, `F_b,i + S_i` (paper eq. 10, the shear's second
/// difference with `w_b,0 = w_b,N+1 = 0`) and `w_r(x_i)`, `w_s,i`, `w_b,i`, at every sleeper,
/// the end sleepers included, for K < N, K = N and K > N.
#[test]
fn sleeper_response_is_the_physical_sums_at_every_sleeper() {
    for (sleepers, modes) in [(12, 5), (7, 7), (7, 16)] {
        let params = small_track(sleepers, modes);
        let track = Track::new(&params);
        let state = random_state(&track, 7 + modes as u64);
        let p = track.physical_state(&state);
        let rail_at = |modal: &[f64], x: f64| -> f64 {
            let l = track.rail_length();
            (1..=modes)
                .map(|k| modal[k - 1] * (k as f64 * PI * x / l).sin())
                .sum()
        };
        // Values of a sleeper row, 0 beyond the ends.
        let at = |row: &[f64], i: usize| -> f64 {
            if (1..=sleepers).contains(&i) {
                row[i - 1]
            } else {
                0.0
            }
        };
        let second_difference =
            |row: &[f64], i: usize| -> f64 { 2.0 * at(row, i) - at(row, i - 1) - at(row, i + 1) };
        for i in 1..=sleepers {
            let x = i as f64 * params.sleeper_spacing;
            let (rail, rail_rate) = (rail_at(&p.rail_modes, x), rail_at(&p.rail_mode_rates, x));
            let (sleeper, sleeper_rate) = (at(&p.sleepers, i), at(&p.sleeper_rates, i));
            let (ballast, ballast_rate) = (at(&p.ballast, i), at(&p.ballast_rates, i));
            let pad = params.pad_stiffness * (rail - sleeper)
                + params.pad_damping * (rail_rate - sleeper_rate);
            let spring = params.ballast_stiffness * (sleeper - ballast)
                + params.ballast_damping * (sleeper_rate - ballast_rate);
            let shear = params.ballast_shear_stiffness * second_difference(&p.ballast, i)
                + params.ballast_shear_damping * second_difference(&p.ballast_rates, i);
            let probe = track.sleeper_probe(i).expect("a sleeper of the track");
            let got = track.sleeper_response(&state, &probe);
            let close = |got: f64, expected: f64, scale: f64, what: &str| {
                assert!(
                    (got - expected).abs() <= 1e-12 * scale,
                    "N {sleepers} K {modes} sleeper {i} {what}: {got} against {expected}"
                );
            };
            let force_scale = params.pad_stiffness.max(params.ballast_shear_stiffness) * 1e-2;
            close(got.pad_force, pad, force_scale, "pad force");
            close(
                got.ballast_force,
                spring + shear,
                force_scale,
                "ballast force",
            );
            close(got.rail_displacement, rail, 1e-2, "rail");
            close(got.sleeper_displacement, sleeper, 1e-2, "sleeper");
            close(got.ballast_displacement, ballast, 1e-2, "ballast");
            assert!(shear.abs() > 1e-3 * force_scale, "the shear takes part");
        }
    }
}
