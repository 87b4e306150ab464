//! The travelling window through the FMUs (MODEL.md "Running any distance"): VehicleTrack.fmu
//! and Vehicle.fmu + Track.fmu with a window of N = K = 100 sleepers against a fixed rail long
//! enough for the whole run (N = K = 400, 240 m), S1's flat at 70 km/h, every output at every
//! 78 µs communication point. Needs `target/fmu/*.fmu` (`cargo run --release -p fmu-build --
//! package`).

use fmu_build::master::{run_monolithic, run_split, RunSettings, Scheme};
use fmu_build::package::workspace_root;
use fmu_build::simulate::Recording;
use railvti::fmus::parameters::StartValue;
use railvti::model::{Parameters, Scenario};

const STEP: f64 = 78e-6;
/// MODEL.md Table 1: `W = ((M_c + M_t)/2 + M_w) g`.
const STATIC_LOAD: f64 = 102_514.5;

fn settings(travelling: bool, stop: f64, sleeper: i32) -> RunSettings {
    let mut params: Parameters = Scenario::S1.parameters();
    params.track.travelling = travelling;
    if !travelling {
        params.track.sleeper_count = 400;
        params.track.mode_count = 400;
    }
    let mut settings = RunSettings::new(&params, stop, STEP);
    settings
        .extra_start_values
        .push(("monitor.sleeper".into(), StartValue::Integer(sleeper)));
    settings
}

fn column(recording: &Recording, name: &str) -> Vec<f64> {
    recording
        .column(name)
        .unwrap_or_else(|| panic!("{name} is not recorded"))
}

/// Local maxima above 1.3 W, at least 100 samples apart.
fn impacts(values: &[f64]) -> Vec<f64> {
    let mut found: Vec<(usize, f64)> = Vec::new();
    for i in 1..values.len() - 1 {
        let v = values[i];
        if v > 1.3 * STATIC_LOAD && v >= values[i - 1] && v > values[i + 1] {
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
    found.into_iter().map(|(_, v)| v).collect()
}

/// The criteria of the travelling window against the long fixed rail, and the figures.
fn assert_window_matches(what: &str, window: &Recording, fixed: &Recording, min_impacts: usize) {
    assert_eq!(window.times.len(), fixed.times.len());
    let (mut worst, mut sum_sq, mut count) = (0.0f64, 0.0, 0usize);
    for name in ["wheel[1].contactForce", "wheel[2].contactForce"] {
        for (a, b) in column(window, name).iter().zip(column(fixed, name)) {
            let d = (a - b).abs();
            worst = worst.max(d);
            sum_sq += d * d;
            count += 1;
        }
    }
    let rms = (sum_sq / count as f64).sqrt();
    let (reference, found) = (
        impacts(&column(fixed, "wheel[2].contactForce")),
        impacts(&column(window, "wheel[2].contactForce")),
    );
    let worst_peak = reference
        .iter()
        .zip(&found)
        .map(|(r, f)| (r - f).abs() / r)
        .fold(0.0, f64::max);
    println!(
        "{what}: contact forces within {:.3} % of W at every point, RMS {:.4} %; {} impacts, \
         peaks within {:.3} %",
        100.0 * worst / STATIC_LOAD,
        100.0 * rms / STATIC_LOAD,
        reference.len(),
        100.0 * worst_peak
    );
    assert!(worst < 3e-3 * STATIC_LOAD, "{what}: {worst} N");
    assert!(rms < 5e-4 * STATIC_LOAD, "{what}: RMS {rms} N");
    assert_eq!(reference.len(), found.len(), "{what}: impact count");
    assert!(
        reference.len() >= min_impacts,
        "{what}: {} impacts",
        reference.len()
    );
    assert!(worst_peak < 1e-3, "{what}: a peak off by {worst_peak}");
    for name in ["monitor.padForce", "monitor.ballastForce"] {
        let (a, b) = (column(window, name), column(fixed, name));
        let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let off = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        println!(
            "{what}: {name} peak {:.1} kN, within {:.3} % of it",
            peak / 1e3,
            100.0 * off / peak
        );
        assert!(peak > 3e4, "{what}: {name} never loaded ({peak} N)");
        assert!(
            off < 5e-3 * peak,
            "{what}: {name} off by {off} N of {peak} N"
        );
        assert_eq!(
            a[0], 0.0,
            "{what}: {name}: the sleeper ahead starts at rest"
        );
    }
}

/// VehicleTrack.fmu, 10 s (194 m, about 290 window moves); monitored sleeper 200, 120 m down
/// the line (passed at t ≈ 5.7 s).
#[test]
fn vehicle_track_fmu_window_matches_a_long_fixed_rail_over_10_s() {
    let fmu = workspace_root().join("target/fmu/VehicleTrack.fmu");
    let window = run_monolithic(&fmu, &settings(true, 10.0, 200)).expect("window run");
    let fixed = run_monolithic(&fmu, &settings(false, 10.0, 200)).expect("fixed run");
    let last = column(&window, "wheel[1].position");
    assert!(
        last[last.len() - 1] > 200.0,
        "front wheel at {} m",
        last[last.len() - 1]
    );
    assert_window_matches("VehicleTrack.fmu, 10 s", &window, &fixed, 70);
}

/// Vehicle.fmu + Track.fmu with the recommended master, the same 10 s: Track.fmu's window
/// follows the wheel position inputs. Window and long rail both through the split pair, so the
/// comparison is about the window, not the coupling.
#[test]
fn split_fmus_window_matches_a_long_fixed_rail_over_10_s() {
    let dir = workspace_root().join("target/fmu");
    let window = run_split(&dir, &settings(true, 10.0, 200), Scheme::Recommended).expect("window");
    let fixed = run_split(&dir, &settings(false, 10.0, 200), Scheme::Recommended).expect("fixed");
    assert_window_matches("Vehicle.fmu + Track.fmu, 10 s", &window, &fixed, 70);
}
