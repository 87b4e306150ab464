//! Cost of the rail-top profile (docs/design/rail-profile.md):
//! - loading a measured file of 10⁶ points;
//! - one `eta_and_slope` from the cache (generated and measured), and one without it;
//! - a step's share: per simulated 78 µs step at 100 km/h, one `prepare` over the bogie's
//!   wheels and 8 evaluations (RK4: two wheels, four stages), against one step of the
//!   monolithic model (S1's vehicle and track at the same speed).
//!
//! `cargo bench --bench rail_profile`. Same harness style as `throughput`: untimed set-up, a
//! warm-up, the best and the median of several timed runs. For instruction counts run the
//! binary under callgrind with `instructions` as argument: it then runs only the profile's
//! work of 10⁵ steps in `profile_steps` (FRA class 4; with `measured` also, the file of 10⁶
//! points instead), e.g. `valgrind --tool=callgrind --toggle-collect='*profile_steps*'
//! target/release/deps/rail_profile-<hash> instructions`; with `load` it loads the file of
//! 10⁶ points once in `load_file`.

use railvti::model::rail_profile::{
    GeneratedProfile, MeasuredProfile, RailProfile, Spectrum, SpectrumSettings,
};
use railvti::model::{InputSignal, Monolithic, Scenario};
use std::hint::black_box;
use std::io::Write;
use std::time::{Duration, Instant};

const STEP: f64 = 78e-6;
const SPEED: f64 = 100.0 / 3.6;
const WHEELBASE: f64 = 1.25;
const TIMED_RUNS: usize = 7;

/// Best and median of `TIMED_RUNS` runs after one warm-up.
fn time(mut run: impl FnMut()) -> (Duration, Duration) {
    run();
    let mut times: Vec<Duration> = (0..TIMED_RUNS)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed()
        })
        .collect();
    times.sort();
    (times[0], times[TIMED_RUNS / 2])
}

/// `steps` steps of the profile's work from x = 10 m: the interval both wheels cover during
/// the step prepared, then η and its slope at both wheels at the four RK4 stages.
#[inline(never)]
fn profile_steps(profile: &mut RailProfile, steps: usize) -> f64 {
    let mut sum = 0.0;
    for n in 0..steps {
        let front = 10.0 + n as f64 * SPEED * STEP;
        let reach = SPEED * STEP;
        black_box(profile.prepare(front - WHEELBASE, front + reach));
        for stage in [0.0, 0.5, 0.5, 1.0] {
            for x in [front + stage * reach, front - WHEELBASE + stage * reach] {
                let (eta, slope) = profile.eta_and_slope(black_box(x));
                sum += eta + slope;
            }
        }
    }
    sum
}

#[inline(never)]
fn load_file(path: &std::path::Path) -> MeasuredProfile {
    MeasuredProfile::load(path).expect("a valid file")
}

fn generated(spectrum: Spectrum) -> RailProfile {
    let settings = SpectrumSettings::new(spectrum, 1);
    RailProfile::new(None, GeneratedProfile::new(settings).ok(), 1.0).expect("valid profile")
}

/// A measured file of `points` points 1 mm apart from x = 0 (a 1 km scan at 1 mm).
fn write_file(path: &std::path::Path, points: usize) {
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).expect("temp file"));
    writeln!(file, "x,eta").expect("write");
    for i in 0..points {
        let x = i as f64 * 1e-3;
        writeln!(file, "{x:.3},{:.6e}", 1e-4 * (x * 0.7).sin()).expect("write");
    }
}

fn main() {
    let arguments: Vec<String> = std::env::args().collect();
    if arguments.iter().any(|a| a == "load") {
        let directory = std::env::temp_dir().join(format!("railvti-ir-{}", std::process::id()));
        std::fs::create_dir_all(&directory).expect("temp dir");
        let path = directory.join("profile.csv");
        write_file(&path, 1_000_000);
        black_box(load_file(&path));
        let _ = std::fs::remove_dir_all(&directory);
        return;
    }
    if arguments.iter().any(|a| a == "instructions") {
        let mut profile = if arguments.iter().any(|a| a == "measured") {
            let directory = std::env::temp_dir().join(format!("railvti-ir-{}", std::process::id()));
            std::fs::create_dir_all(&directory).expect("temp dir");
            let path = directory.join("profile.csv");
            write_file(&path, 1_000_000);
            let measured = MeasuredProfile::load(&path).expect("a valid file");
            let _ = std::fs::remove_dir_all(&directory);
            RailProfile::new(Some(measured), None, 1.0).expect("valid")
        } else {
            generated(Spectrum::Fra4)
        };
        black_box(profile_steps(&mut profile, 100_000));
        return;
    }
    let ns = |d: Duration, count: usize| d.as_secs_f64() * 1e9 / count as f64;

    println!("| case | best | median |\n|---|---|---|");
    let directory = std::env::temp_dir().join(format!("railvti-bench-{}", std::process::id()));
    std::fs::create_dir_all(&directory).expect("temp dir");
    let path = directory.join("profile.csv");
    write_file(&path, 1_000_000);
    let size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    let (best, median) = time(|| {
        black_box(MeasuredProfile::load(&path).expect("a valid file"));
    });
    println!(
        "| load 10⁶ points ({:.1} MB) | {:.0} ms | {:.0} ms |",
        size as f64 / 1e6,
        best.as_secs_f64() * 1e3,
        median.as_secs_f64() * 1e3
    );
    let measured = MeasuredProfile::load(&path).expect("a valid file");
    let _ = std::fs::remove_dir_all(&directory);

    let evaluations = 4_000_000;
    let positions: Vec<f64> = (0..4096).map(|i| 100.0 + i as f64 * 3.1e-4).collect();
    let mut cases: Vec<(String, RailProfile)> = vec![
        ("generated fra4".into(), generated(Spectrum::Fra4)),
        (
            "generated germanHigh".into(),
            generated(Spectrum::GermanHigh),
        ),
        (
            "measured, 10⁶ points".into(),
            RailProfile::new(Some(measured), None, 1.0).expect("valid"),
        ),
    ];
    for (name, profile) in &mut cases {
        profile.prepare(99.0, 102.0);
        let profile = &*profile;
        let (best, median) = time(|| {
            let mut sum = 0.0;
            for n in 0..evaluations {
                let (eta, slope) = profile.eta_and_slope(black_box(positions[n % 4096]));
                sum += eta + slope;
            }
            black_box(sum);
        });
        println!(
            "| eta_and_slope, {name}, cached | {:.1} ns | {:.1} ns |",
            ns(best, evaluations),
            ns(median, evaluations)
        );
    }
    let cold = generated(Spectrum::Fra4);
    let (best, median) = time(|| {
        for &x in &positions[..64] {
            black_box(cold.eta_and_slope(black_box(x)));
        }
    });
    println!(
        "| eta_and_slope, generated fra4, uncached | {:.0} ns | {:.0} ns |",
        ns(best, 64),
        ns(median, 64)
    );

    // A step's share at 100 km/h over 1 km.
    let steps = (1000.0 / (SPEED * STEP)) as usize;
    let mut profile_ns = 0.0;
    for spectrum in [Spectrum::Fra4, Spectrum::GermanHigh] {
        let (best, median) = time(|| {
            let mut profile = generated(spectrum);
            black_box(profile_steps(&mut profile, steps));
        });
        profile_ns = ns(best, steps);
        println!(
            "| profile work per step, {}, 100 km/h | {:.1} ns | {:.1} ns |",
            spectrum.name(),
            profile_ns,
            ns(median, steps)
        );
    }
    let mut params = Scenario::S1.parameters();
    params.speed = SPEED;
    let model_steps = 4000;
    let (best, median) = time(|| {
        let mut model = Monolithic::new(&params).expect("valid parameters");
        let speed = InputSignal::held(params.speed);
        for n in 1..=model_steps {
            model
                .advance(n as f64 * STEP, speed)
                .expect("the run does not fail");
        }
    });
    let model_ns = ns(best, model_steps);
    println!(
        "| model step (S1, N = K = 100, RK4, 100 km/h), incl. set-up | {:.0} ns | {:.0} ns |",
        model_ns,
        ns(median, model_steps)
    );
    println!(
        "\nprofile work (germanHigh) / model step: {:.1} %",
        100.0 * profile_ns / model_ns
    );
}
