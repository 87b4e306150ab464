//! Cost of the support defects (MODEL.md "Support defects"): S1's car and flat, N = K = 100,
//! RK4 in 78 µs communication steps, with d defective sleepers in the window (d = 0 is the
//! nominal track's fast path), for sleepers with their own pad and ballast and for hanging
//! sleepers. The cost of one defective sleeper is the slope of the step time over d.
//!
//! `cargo bench --bench supports` (or `cargo test --release --bench supports` for a quicker
//! build in the test profile). A hand-written harness, as `throughput`: each case built
//! untimed, run once to warm up, then timed several times, best and median reported.

use railvti::model::params::SupportDefect;
use railvti::model::{InputSignal, Monolithic, Parameters, Scenario};
use std::hint::black_box;
use std::time::{Duration, Instant};

const COMMUNICATION_STEP: f64 = 78e-6;
/// Simulated span of a run (s): the window does not move in it, so d stays as placed.
const SPAN: f64 = 0.2;
const TIMED_RUNS: usize = 9;

/// `count` defective sleepers spread over the window's sleepers 1..=100.
fn defects(count: usize, hanging: bool) -> Vec<SupportDefect> {
    (0..count)
        .map(|k| {
            let sleeper = 1 + (k * 100 / count.max(1)) as i64;
            if hanging {
                SupportDefect::hanging(sleeper, 0.2e-3)
            } else {
                SupportDefect {
                    pad_stiffness_factor: 1.2,
                    pad_damping_factor: 0.9,
                    ballast_stiffness_factor: 0.8,
                    ballast_damping_factor: 1.1,
                    ..SupportDefect::nominal(sleeper)
                }
            }
        })
        .collect()
}

fn run_once(params: &Parameters) -> Duration {
    let mut model = Monolithic::new(params).expect("benchmark parameters are valid");
    let speed = InputSignal::held(params.speed);
    let steps = (SPAN / COMMUNICATION_STEP).round() as usize;
    let start = Instant::now();
    for n in 1..=steps {
        model
            .advance(n as f64 * COMMUNICATION_STEP, speed)
            .expect("the run does not fail");
    }
    let elapsed = start.elapsed();
    black_box(model.state());
    elapsed
}

/// Best and median µs per step.
fn time(params: &Parameters) -> (f64, f64) {
    run_once(params);
    let mut runs: Vec<Duration> = (0..TIMED_RUNS).map(|_| run_once(params)).collect();
    runs.sort();
    let steps = (SPAN / COMMUNICATION_STEP).round();
    let per_step = |d: Duration| d.as_secs_f64() * 1e6 / steps;
    (per_step(runs[0]), per_step(runs[TIMED_RUNS / 2]))
}

/// Least-squares slope of `y` over `x`.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / n, sy / n);
    let (num, den) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    num / den
}

fn main() {
    println!(
        "S1, N = K = 100, RK4, {} µs steps, {SPAN} s; best and median of {TIMED_RUNS} runs\n",
        COMMUNICATION_STEP * 1e6
    );
    println!("| defects | d in the window | µs per step (best) | µs per step (median) |");
    println!("|---|---:|---:|---:|");
    for hanging in [false, true] {
        let mut points = Vec::new();
        for count in [0, 1, 4, 16, 50, 100] {
            let mut params = Scenario::S1.parameters();
            params.track.defects = defects(count, hanging);
            let (best, median) = time(&params);
            let kind = if hanging {
                "hanging, 0.2 mm"
            } else {
                "pad and ballast factors"
            };
            println!("| {kind} | {count} | {best:.3} | {median:.3} |");
            points.push((count as f64, best));
        }
        let per_defect = slope(&points[1..]);
        println!(
            "| {} | slope | {per_defect:.4} µs per defective sleeper ({:.1} % of the nominal \
             step) | |",
            if hanging { "hanging" } else { "factors" },
            100.0 * per_defect / points[0].1
        );
    }
}
