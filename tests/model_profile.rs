//! MODEL.md "Real track" in the model: the rail-top profile `η(x)` and out-of-round wheels in
//! the Hertz contact `P_j = C_H max(0, w_wj − w_r(x_j) − η(x_j) − r_j(s_j))^{3/2}`. Check values
//! R1 (a cosine dip given as points) and R2 (a polygonal wheel); η a function of the line
//! position alone (other steps, backwards, a restored state, window shifts); the window with a
//! generated profile and a hanging sleeper against a long fixed rail; the exponential scheme
//! against RK4 on a profile; the split pair against the monolithic model.

mod common;

use common::{run_monolithic, run_split, Coupling};
use railvti::model::params::{
    Parameters, Polygon, ProfileSpectrum, SolverMethod, SupportDefect, TrackProfile,
};
use railvti::model::rail_profile::{RailProfile, Spectrum, SpectrumSettings};
use railvti::model::vehicle::Vehicle;
use railvti::model::{InputSignal, ModelError, Monolithic, Scenario};
use std::f64::consts::PI;
use std::path::PathBuf;

const STEP: f64 = 78e-6;

/// R1's dip: `η = 0.25 mm (1 − cos(2π(x − 20)/0.6))` for 20 ≤ x ≤ 20.6 m.
fn dip(x: f64) -> f64 {
    if (20.0..=20.6).contains(&x) {
        0.25e-3 * (1.0 - (2.0 * PI * (x - 20.0) / 0.6).cos())
    } else {
        0.0
    }
}

/// The dip as a CSV of points `spacing` apart from 19.9 to 20.7 m (written once per name).
fn dip_file(name: &str, spacing: f64) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.csv"));
    let count = (0.8 / spacing).round() as usize;
    let mut text = String::from("x,eta\n");
    for i in 0..=count {
        let x = 19.9 + i as f64 * spacing;
        text.push_str(&format!("{x:.9},{:.15e}\n", dip(x)));
    }
    std::fs::write(&path, text).expect("the test's temporary folder is writable");
    path
}

/// R1–R3's car: S1's setup with perfect wheels (Table 1, 70 km/h, x_0 = 10 m, N = K = 100).
fn perfect_car() -> Parameters {
    let mut p = Scenario::S1.parameters();
    p.wheel_flats = [vec![], vec![]];
    p
}

fn with_dip(spacing: f64, name: &str) -> Parameters {
    let mut p = perfect_car();
    p.track.profile = TrackProfile {
        file: Some(dip_file(name, spacing)),
        ..TrackProfile::default()
    };
    p
}

/// One run sampled every `sample` up to `duration`.
struct Run {
    times: Vec<f64>,
    forces: Vec<[f64; 2]>,
    positions: Vec<[f64; 2]>,
    profile: Vec<[f64; 2]>,
}

fn run(params: &Parameters, duration: f64, sample: f64) -> Run {
    let mut model = Monolithic::new(params).expect("valid");
    let samples = (duration / sample).round() as usize;
    let mut out = Run {
        times: Vec::new(),
        forces: Vec::new(),
        positions: Vec::new(),
        profile: Vec::new(),
    };
    for n in 1..=samples {
        let t = n as f64 * sample;
        model
            .advance(t, InputSignal::held(params.speed))
            .expect("runs");
        let o = model.outputs();
        out.times.push(t);
        out.forces.push(o.wheels.map(|w| w.contact_force));
        out.positions.push(o.wheels.map(|w| w.position));
        out.profile.push(o.wheels.map(|w| w.rail_profile));
    }
    out
}

/// (smallest, largest, time of the largest) of wheel `j`'s force within `[from, to]` s.
fn extremes(run: &Run, j: usize, from: f64, to: f64) -> (f64, f64, f64) {
    let mut found = (f64::MAX, f64::MIN, 0.0);
    for (t, f) in run.times.iter().zip(&run.forces) {
        if (from..=to).contains(t) {
            found.0 = found.0.min(f[j]);
            if f[j] > found.1 {
                found = (found.0, f[j], *t);
            }
        }
    }
    found
}

/// `value` (N) within `tolerance` (N) of MODEL.md's `expected_kn`.
fn assert_near(name: &str, value: f64, expected_kn: f64, tolerance: f64) {
    assert!(
        (value - expected_kn * 1e3).abs() <= tolerance,
        "{name}: {:.3} kN, MODEL.md {expected_kn} kN (±{tolerance} N)",
        value / 1e3
    );
}

/// R1: the dip from points 10 µm apart (within 0.3 nm of the formula: the analytic dip), and
/// from points 1 mm apart within 5 N of it at every sample. MODEL.md's values are given to
/// 10 N; RK4 at the paper's step holds them within 15 N (as R3's test).
#[test]
fn r1_cosine_dip_given_as_points() {
    let analytic = run(&with_dip(1e-5, "r1-dip-10um"), 0.7, STEP);
    for (x, eta) in analytic.positions.iter().zip(&analytic.profile) {
        for j in 0..2 {
            assert!((eta[j] - dip(x[j])).abs() < 1e-12, "η at {}", x[j]);
        }
    }
    let (min1, max1, at1) = extremes(&analytic, 0, 0.0, 0.7);
    let (min2, max2, _) = extremes(&analytic, 1, 0.0, 0.7);
    println!(
        "R1: P_1 {:.3} .. {:.3} kN (peak at {at1:.4} s), P_2 {:.3} .. {:.3} kN",
        min1 / 1e3,
        max1 / 1e3,
        min2 / 1e3,
        max2 / 1e3
    );
    assert_near("R1 peak P_1", max1, 111.21, 15.0);
    assert_near("R1 minimum P_1", min1, 93.50, 15.0);
    assert_near("R1 peak P_2", max2, 111.04, 15.0);
    assert_near("R1 minimum P_2", min2, 94.39, 15.0);
    assert!((at1 - 0.5327).abs() < 1e-3, "peak at {at1} s");

    let coarse = run(&with_dip(1e-3, "r1-dip-1mm"), 0.7, STEP);
    let worst = coarse
        .forces
        .iter()
        .zip(&analytic.forces)
        .flat_map(|(a, b)| [(a[0] - b[0]).abs(), (a[1] - b[1]).abs()])
        .fold(0.0, f64::max);
    println!("R1 from points 1 mm apart: largest difference {worst:.3} N");
    assert!(worst < 5.0, "{worst} N");
    // Not a test that cannot fail: without the dip the forces stay near the static load.
    let flat = run(&perfect_car(), 0.7, STEP);
    assert!(extremes(&flat, 0, 0.0, 0.7).1 < 103.5e3);
}

/// R2: a 10th-order polygon on wheel 1, `a = 0.05 mm`, `φ = 0`, on a perfect rail. The car
/// body's slow mode carries the start over the whole run, so R2 also pins the moving start:
/// the polygon held at its angle of t = 0 (a start with the polygon turning gives
/// 92.08 … 113.32 kN, P_2 107.96 kN).
#[test]
fn r2_polygonal_wheel() {
    let mut p = perfect_car();
    p.wheel_polygons[0] = vec![Polygon {
        order: 10,
        amplitude: 0.05e-3,
        phase: 0.0,
    }];
    let r2 = run(&p, 0.3, STEP);
    let (min1, max1, _) = extremes(&r2, 0, 0.1, 0.3);
    let (_, max2, _) = extremes(&r2, 1, 0.1, 0.3);
    println!(
        "R2: P_1 {:.3} .. {:.3} kN, P_2 up to {:.3} kN",
        min1 / 1e3,
        max1 / 1e3,
        max2 / 1e3
    );
    assert_near("R2 minimum P_1", min1, 92.88, 15.0);
    assert_near("R2 peak P_1", max1, 112.18, 15.0);
    assert_near("R2 peak P_2", max2, 106.94, 15.0);
    // The frequency: upward crossings of the mean of P_1 over 0.1–0.3 s.
    let window: Vec<(f64, f64)> = r2
        .times
        .iter()
        .zip(&r2.forces)
        .filter(|(t, _)| (0.1..=0.3).contains(*t))
        .map(|(t, f)| (*t, f[0]))
        .collect();
    let mean = window.iter().map(|w| w.1).sum::<f64>() / window.len() as f64;
    let crossings: Vec<f64> = window
        .windows(2)
        .filter(|w| w[0].1 < mean && w[1].1 >= mean)
        .map(|w| w[0].0 + (mean - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0))
        .collect();
    let frequency = (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0]);
    println!("R2: {frequency:.2} Hz over {} cycles", crossings.len() - 1);
    assert!((frequency - 73.7).abs() < 0.5, "{frequency} Hz");
    // n v / (2πR), MODEL.md's 73.7 Hz.
    let expected = 10.0 * p.speed / (2.0 * PI * p.vehicle.wheel_radius);
    assert!((expected - 73.7).abs() < 0.05);
}

fn fra4(seed: u64) -> TrackProfile {
    TrackProfile {
        spectrum: ProfileSpectrum::Fra4,
        seed,
        ..TrackProfile::default()
    }
}

/// η of every output is the standalone profile's η at the wheel's line position, bit for bit:
/// at another step, running backwards, after window shifts and from a restored state.
#[test]
fn rail_profile_depends_on_the_line_position_alone() {
    let mut reference =
        RailProfile::from_settings(None, Some(SpectrumSettings::new(Spectrum::Fra4, 11)), 1.0)
            .expect("valid");
    let mut check = |run: &Run, what: &str| {
        for (x, eta) in run.positions.iter().zip(&run.profile) {
            for j in 0..2 {
                reference.prepare(x[j] - 1.0, x[j] + 1.0);
                assert_eq!(eta[j].to_bits(), reference.eta(x[j]).to_bits(), "{what}");
            }
        }
    };
    let mut p = perfect_car();
    p.track.profile = fra4(11);
    let forward = run(&p, 1.5, 1e-3);
    check(&forward, "forward at 78 µs");
    let mut finer = p.clone();
    finer.solver.max_step = 50e-6;
    let other = run(&finer, 1.5, 1e-3);
    check(&other, "forward at 50 µs");
    assert_eq!(other.positions, forward.positions);

    // Forwards 1.5 s (the window moves), then backwards past the start.
    let mut model = Monolithic::new(&p).expect("valid");
    model
        .advance(1.5, InputSignal::held(p.speed))
        .expect("runs");
    assert!(model.window().offset() > 0);
    let saved = model.dynamic_state();
    let mut backwards = Run {
        times: vec![],
        forces: vec![],
        positions: vec![],
        profile: vec![],
    };
    for n in 1..=1500 {
        model
            .advance(1.5 + n as f64 * 1e-3, InputSignal::held(-p.speed))
            .expect("runs backwards");
        let o = model.outputs();
        backwards.positions.push(o.wheels.map(|w| w.position));
        backwards.profile.push(o.wheels.map(|w| w.rail_profile));
        backwards.forces.push(o.wheels.map(|w| w.contact_force));
    }
    check(&backwards, "backwards");
    // A model restored from the saved state continues with the same bits.
    let mut restored = Monolithic::new(&p).expect("valid");
    restored.restore_dynamic_state(&saved).expect("restores");
    for n in 1..=1500 {
        restored
            .advance(1.5 + n as f64 * 1e-3, InputSignal::held(-p.speed))
            .expect("runs backwards");
        let o = restored.outputs();
        assert_eq!(
            o.wheels.map(|w| w.contact_force.to_bits()),
            backwards.forces[n - 1].map(f64::to_bits),
            "restored, sample {n}"
        );
    }
    // The profile is felt: its forces differ from the perfect rail's by more than a kN.
    let flat = run(&perfect_car(), 1.5, 1e-3);
    let largest = forward
        .forces
        .iter()
        .zip(&flat.forces)
        .map(|(a, b)| (a[0] - b[0]).abs())
        .fold(0.0, f64::max);
    assert!(largest > 1e3, "{largest} N");
}

/// η = 0 and round wheels leave S1–S4 bit for bit as they were: a profile of scale 0 and a
/// polygon of amplitude 0 are the perfect rail and the round wheel.
#[test]
fn switched_off_profile_and_polygons_keep_the_bits() {
    for scenario in Scenario::ALL {
        let plain = scenario.parameters();
        let mut off = plain.clone();
        off.track.profile = TrackProfile {
            scale: 0.0,
            ..fra4(3)
        };
        off.wheel_polygons = [
            vec![Polygon {
                order: 7,
                amplitude: 0.0,
                phase: 1.0,
            }],
            vec![],
        ];
        let duration = scenario.duration().min(0.1);
        let (a, b) = (run(&plain, duration, 1e-3), run(&off, duration, 1e-3));
        for (x, y) in a.forces.iter().zip(&b.forces) {
            assert_eq!(x.map(f64::to_bits), y.map(f64::to_bits), "{scenario:?}");
        }
    }
}

/// MODEL.md "Running any distance" with a real track: 4 s at 70 km/h over FRA class 4 and a
/// hanging sleeper (0.5 mm under sleeper 60, 36 m down the line), the window of N = K = 100
/// against a fixed rail of N = K = 200 (120 m): the limits of tests/model_window.rs — contact
/// forces within 0.3 % of the static load at every instant, RMS within 0.05 %.
#[test]
fn window_with_a_profile_and_a_hanging_sleeper_matches_a_long_fixed_rail() {
    let mut window = perfect_car();
    window.track.profile = fra4(5);
    window.track.defects = vec![SupportDefect::hanging(60, 0.5e-3)];
    let mut fixed = window.clone();
    fixed.track.travelling = false;
    fixed.track.sleeper_count = 200;
    fixed.track.mode_count = 200;
    let (a, b) = (run(&window, 4.0, STEP), run(&fixed, 4.0, STEP));
    let load = Vehicle::new(&window.vehicle).static_wheel_loads(0.0)[0];
    let (mut worst, mut sum_sq, mut count) = (0.0f64, 0.0, 0usize);
    let (mut low, mut high) = (f64::MAX, f64::MIN);
    for (x, y) in a.forces.iter().zip(&b.forces) {
        for j in 0..2 {
            let d = (x[j] - y[j]).abs();
            worst = worst.max(d);
            sum_sq += d * d;
            count += 1;
            low = low.min(y[j]);
            high = high.max(y[j]);
        }
    }
    let rms = (sum_sq / count as f64).sqrt();
    println!(
        "window vs fixed over FRA 4 and a hanging sleeper: max |dP| {:.4} % of W, RMS {:.5} % \
         of W; P {:.1} .. {:.1} kN",
        100.0 * worst / load,
        100.0 * rms / load,
        low / 1e3,
        high / 1e3
    );
    assert!(worst < 3e-3 * load, "{worst} N");
    assert!(rms < 5e-4 * load, "{rms} N");
    // The track is felt: the forces range well away from the static load.
    assert!(high - low > 5e3, "{low} .. {high}");
}

/// The exponential scheme on a generated profile with a polygon: every 78 µs sample within
/// 0.05 % of RK4 at 4 µs (the tolerance of tests/model_exponential.rs).
#[test]
fn exponential_scheme_agrees_with_rk4_on_a_profile() {
    let mut p = perfect_car();
    p.track.profile = TrackProfile {
        spectrum: ProfileSpectrum::Fra4,
        seed: 2,
        scale: 2.0,
        ..TrackProfile::default()
    };
    p.wheel_polygons[1] = vec![Polygon {
        order: 5,
        amplitude: 0.03e-3,
        phase: 0.4,
    }];
    let mut reference = p.clone();
    reference.solver.max_step = 4e-6;
    let mut exponential = p.clone();
    exponential.solver.method = SolverMethod::Exponential;
    let (a, b) = (run(&exponential, 0.3, STEP), run(&reference, 0.3, STEP));
    let worst = a
        .forces
        .iter()
        .zip(&b.forces)
        .flat_map(|(x, y)| [(x[0] - y[0]).abs() / y[0], (x[1] - y[1]).abs() / y[1]])
        .fold(0.0, f64::max);
    println!("exponential vs RK4 at 4 µs: {:.4} %", 100.0 * worst);
    assert!(worst < 5e-4, "{worst}");
}

/// The split pair (η in the track subsystem) gives R1's peaks within 0.5 % of the monolithic
/// model at a 0.1 ms communication step.
#[test]
fn split_pair_feels_the_profile() {
    let p = with_dip(1e-3, "split-dip-1mm");
    let split = run_split(&p, 0.7, 1e-4, Coupling::GaussSeidelInterpolated).expect("runs");
    let mono = run_monolithic(&p, 0.7, 1e-4).expect("runs");
    for j in 0..2 {
        let peak = |r: &common::SplitRun| r.contact.iter().map(|f| f[j]).fold(f64::MIN, f64::max);
        let (s, m) = (peak(&split), peak(&mono));
        println!(
            "wheel {}: split {:.3} kN, monolithic {:.3} kN",
            j + 1,
            s / 1e3,
            m / 1e3
        );
        assert!((s - m).abs() < 5e-3 * m, "wheel {}", j + 1);
        assert!(m > 110e3, "the dip is felt: {m}");
    }
}

/// A bad file or value is refused naming the parameter, the file and the line.
#[test]
fn bad_profiles_are_refused_with_the_file_and_the_line() {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bad-profile.csv");
    std::fs::write(&path, "x,eta\n0,0\n1,0.001\n1,0\n").expect("writable");
    let mut p = perfect_car();
    p.track.profile.file = Some(path);
    let Err(ModelError::Parameter(error)) = Monolithic::new(&p) else {
        panic!("a bad file is refused");
    };
    assert_eq!(error.parameter, "track.profile.file");
    assert!(
        error.message.contains("bad-profile.csv") && error.message.contains("line 4"),
        "{error}"
    );
    let mut p = perfect_car();
    p.track.profile = TrackProfile {
        min_wavelength: 200.0,
        max_wavelength: 0.0,
        spectrum: ProfileSpectrum::GermanLow,
        ..TrackProfile::default()
    };
    let Err(ModelError::Parameter(error)) = Monolithic::new(&p) else {
        panic!("a band upside down is refused");
    };
    assert_eq!(error.parameter, "track.profile.minWavelength", "{error}");
    let mut p = perfect_car();
    p.wheel_polygons[1] = vec![Polygon {
        order: 0,
        amplitude: 1e-5,
        phase: 0.0,
    }];
    let Err(ModelError::Parameter(error)) = Monolithic::new(&p) else {
        panic!("a polygon of order 0 is refused");
    };
    assert_eq!(error.parameter, "wheel[2].polygon[1].order");
}

/// MODEL.md "Initial state" includes η and r_j: on a generated profile with polygonal wheels
/// every wheel of the quarter car and of a wagon starts at its static load (to round-off), and
/// the moving start keeps the first millisecond near it.
#[test]
fn static_start_includes_the_profile_and_the_polygons() {
    use railvti::model::params::ConsistParameters;
    let polygon = Polygon {
        order: 3,
        amplitude: 0.08e-3,
        phase: 1.1,
    };
    let mut quarter = perfect_car();
    quarter.track.profile = fra4(8);
    quarter.wheel_polygons = [vec![polygon], vec![polygon]];
    let mut wagon = ConsistParameters::default();
    wagon.consist.cars[0].wheel_flats.clear();
    wagon.consist.cars[0].wheel_polygons = vec![vec![polygon]; 4];
    wagon.track.profile = fra4(8);
    let quarter_model = Monolithic::new(&quarter).expect("valid");
    let wagon_model = Monolithic::with_consist(&wagon).expect("valid");
    for mut model in [quarter_model, wagon_model] {
        let loads = model.consist_static_loads();
        let outputs = model.consist_outputs();
        for (wheel, load) in outputs.wheels.iter().zip(&loads) {
            assert!(wheel.rail_profile.abs() > 1e-6, "the profile is there");
            assert!(wheel.flat_depth.abs() > 1e-6, "the polygon is there");
            assert!(
                (wheel.contact_force - load).abs() < 1e-6 * load,
                "{} against {load}",
                wheel.contact_force
            );
        }
        let speed = model.speed();
        model.advance(1e-3, InputSignal::held(speed)).expect("runs");
        for (wheel, load) in model.consist_outputs().wheels.iter().zip(&loads) {
            assert!(
                (wheel.contact_force - load).abs() < 0.02 * load,
                "after 1 ms: {} against {load}",
                wheel.contact_force
            );
        }
    }
}
