//! Support defects on the line (MODEL.md "Support defects") with the travelling window: a
//! list of nominal defects is the nominal track, and a stiffness field with hanging sleepers
//! gives with the window of N = K = 100 what a fixed rail long enough for the run gives.

use railvti::model::params::SupportDefect;
use railvti::model::window::Advanced;
use railvti::model::{InputSignal, Monolithic, Parameters, Scenario};

const STEP: f64 = 78e-6;

/// Every factor 1 and no gap, on every sleeper the window passes: the same bits as no defects
/// (they are not placed, so the uniform blocks run unchanged), with the window moving.
#[test]
fn factors_of_one_are_the_nominal_track_bit_for_bit() {
    let nominal = Scenario::S1.parameters();
    let mut listed = nominal.clone();
    listed.track.defects = (-20..=200).map(SupportDefect::nominal).collect();
    let mut a = Monolithic::new(&nominal).expect("valid");
    let mut b = Monolithic::new(&listed).expect("valid");
    assert_eq!(a.dynamic_state(), b.dynamic_state());
    for n in 1..=2000 {
        let end = n as f64 * 1e-3;
        let speed = InputSignal::held(nominal.speed);
        assert_eq!(a.advance(end, speed), Ok(Advanced::Completed));
        assert_eq!(b.advance(end, speed), Ok(Advanced::Completed));
    }
    assert!(a.window().offset() > 20, "offset {}", a.window().offset());
    let (sa, sb) = (a.dynamic_state(), b.dynamic_state());
    assert!(sa.iter().zip(&sb).all(|(x, y)| x.to_bits() == y.to_bits()));
}

/// A reproducible field: pad and ballast stiffness and damping factors in [0.6, 1.4] on
/// sleepers 5..=150, and every 15th sleeper from 20 hanging over a gap of 0.1–0.5 mm.
fn stiffness_field() -> Vec<SupportDefect> {
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut uniform = move || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    (5..=150)
        .map(|sleeper| {
            let mut factor = || 0.6 + 0.8 * uniform();
            let mut d = SupportDefect {
                sleeper,
                gap: 0.0,
                pad_stiffness_factor: factor(),
                pad_damping_factor: factor(),
                ballast_stiffness_factor: factor(),
                ballast_damping_factor: factor(),
            };
            if sleeper >= 20 && sleeper % 15 == 5 {
                d.gap = 1e-4 + 4e-4 * uniform();
            }
            d
        })
        .collect()
}

/// Contact forces at every step and the response of sleeper `sleeper`.
struct Record {
    forces: Vec<[f64; 2]>,
    pad: Vec<f64>,
    ballast: Vec<f64>,
    shifts: usize,
}

fn record(params: &Parameters, duration: f64, sleeper: i64) -> Record {
    let mut model = Monolithic::new(params).expect("valid");
    let mut probe = model.sleeper_probe(sleeper).expect("a sleeper of the line");
    let steps = (duration / STEP).round() as usize;
    let mut out = Record {
        forces: Vec::with_capacity(steps),
        pad: Vec::with_capacity(steps),
        ballast: Vec::with_capacity(steps),
        shifts: 0,
    };
    let mut offset = model.window().offset();
    for n in 1..=steps {
        let advanced = model
            .advance(n as f64 * STEP, InputSignal::held(params.speed))
            .expect("runs");
        assert_eq!(advanced, Advanced::Completed);
        model.refresh_probe(&mut probe);
        if model.window().offset() != offset {
            out.shifts += 1;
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

/// S1's car and flat over the field for 2.5 s (49 m, the front wheel from sleeper 17 to 98;
/// the window follows once the bogie is past its centre, at t ≈ 1 s), the window of
/// N = K = 100 against a fixed rail of N = K = 180
/// holding the whole field and run, with tests/model_window.rs's tolerances: contact forces
/// within 0.3 % of the static load at every instant and 0.05 % in RMS; pad and ballast force at
/// the hanging sleeper 80 (passed at t ≈ 1.95 s) within 0.5 % of their peak.
#[test]
fn a_stiffness_field_with_the_window_moving_matches_a_long_fixed_rail() {
    let duration = 2.5;
    let sleeper = 80;
    let mut window_params = Scenario::S1.parameters();
    window_params.track.defects = stiffness_field();
    let mut fixed_params = window_params.clone();
    fixed_params.track.travelling = false;
    fixed_params.track.sleeper_count = 180;
    fixed_params.track.mode_count = 180;
    assert!(window_params.track.defects[75].gap > 0.0);
    assert_eq!(window_params.track.defects[75].sleeper, sleeper);
    let window = record(&window_params, duration, sleeper);
    let fixed = record(&fixed_params, duration, sleeper);
    assert!(window.shifts > 35, "{} shifts", window.shifts);
    assert_eq!(fixed.shifts, 0);
    let load = 102_514.5;
    let (mut max_diff, mut sum_sq) = (0.0f64, 0.0);
    for (a, b) in window.forces.iter().zip(&fixed.forces) {
        for j in 0..2 {
            let d = (a[j] - b[j]).abs();
            max_diff = max_diff.max(d);
            sum_sq += d * d;
        }
    }
    let rms = (sum_sq / (2 * window.forces.len()) as f64).sqrt();
    println!(
        "window vs fixed over the field: max |dP| {:.4} % of W, RMS {:.5} % of W, {} shifts",
        100.0 * max_diff / load,
        100.0 * rms / load,
        window.shifts
    );
    assert!(max_diff < 3e-3 * load, "max difference {max_diff} N");
    assert!(rms < 5e-4 * load, "RMS difference {rms} N");
    // The field changes the forces: the same run on the nominal track is further off.
    let mut nominal_params = fixed_params.clone();
    nominal_params.track.defects.clear();
    let nominal = record(&nominal_params, duration, sleeper);
    let field_effect = nominal
        .pad
        .iter()
        .zip(&fixed.pad)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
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
        assert!(peak > 2e4, "{name} force at sleeper {sleeper}: peak {peak}");
        assert!(worst < 5e-3 * peak, "{name}: {worst} N of {peak} N");
    }
    println!("the field changes pad 80's force by up to {field_effect:.0} N");
    assert!(field_effect > 0.05 * 2e4, "{field_effect} N");
}

/// The exponential scheme does not force its blocks with the corrections yet: a track with a
/// defect is refused by name, one with only nominal entries runs as the nominal track.
#[test]
fn the_exponential_scheme_refuses_support_defects() {
    use railvti::model::params::SolverMethod;
    use railvti::model::ModelError;
    let mut params = Scenario::S1.parameters();
    params.solver.method = SolverMethod::Exponential;
    params.track.defects = vec![SupportDefect::nominal(12), SupportDefect::hanging(30, 2e-3)];
    match Monolithic::new(&params) {
        Err(ModelError::Parameter(error)) => {
            assert_eq!(error.parameter, "solver.method");
            assert!(
                error.message.contains("track.defect[2] (sleeper 30)"),
                "{error}"
            );
            assert!(error.message.contains("solver.method = rk4"), "{error}");
        }
        other => panic!("not refused: {:?}", other.err()),
    }
    params.track.defects[1] = SupportDefect {
        ballast_damping_factor: 1.5,
        ..SupportDefect::nominal(30)
    };
    assert!(Monolithic::new(&params).is_err());
    params.track.defects.truncate(1);
    Monolithic::new(&params).expect("a nominal entry is no defect");
    params.solver.method = SolverMethod::Rk4;
    params.track.defects.push(SupportDefect::hanging(30, 2e-3));
    Monolithic::new(&params).expect("RK4 runs them");
}

/// The static start with defects under the front wheel (x_0 = 10 m, sleepers 15–17): sleeper
/// 15 over a 0.1 mm gap that the load closes, sleeper 16 over a 2 mm one that stays open,
/// sleeper 17 on a soft pad and a stiff ballast. The active-set solve gives an equilibrium of
/// the non-linear right-hand side to round-off, with each gap on the side it must be.
#[test]
fn the_static_start_with_gaps_is_an_equilibrium_to_round_off() {
    let mut params = Scenario::S1.parameters();
    params.wheel_flats = [vec![], vec![]];
    params.speed = 0.0;
    params.track.defects = vec![
        SupportDefect::hanging(15, 1e-4),
        SupportDefect::hanging(16, 2e-3),
        SupportDefect {
            pad_stiffness_factor: 0.5,
            ballast_stiffness_factor: 2.0,
            ..SupportDefect::nominal(17)
        },
    ];
    let mut model = Monolithic::new(&params).expect("valid");
    let elongation = |model: &Monolithic, sleeper: i64| {
        let probe = model.sleeper_probe(sleeper).expect("on the line");
        let r = model.sleeper_response(&probe);
        (r.sleeper_displacement - r.ballast_displacement, r.pad_force)
    };
    let (closed, _) = elongation(&model, 15);
    let (open, hanging_pad) = elongation(&model, 16);
    assert!(
        closed > 1e-4,
        "sleeper 15: δ_b = {closed} m, the gap is closed"
    );
    assert!(open < 2e-3, "sleeper 16: δ_b = {open} m, the gap is open");
    // An open gap: the pad carries nothing at rest (the track has no weight in the model).
    assert!(hanging_pad.abs() < 1e-6, "pad 16 {hanging_pad} N");
    let rate = model.derivative();
    let n = model.state().len();
    let track_len = model.track().state_len();
    let scale = 2.0 / (params.track.rail_mass_per_length * params.track.rail_length()) * 102514.5;
    let worst = rate[n - track_len / 2..]
        .iter()
        .fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(worst < 1e-9 * scale, "track acceleration {worst} m/s2");
    for (i, a) in rate[5..10].iter().enumerate() {
        assert!(a.abs() < 1e-9 * 9.81, "vehicle acceleration {i}: {a}");
    }
}
