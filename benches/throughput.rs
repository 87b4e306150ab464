//! Throughput of the monolithic model as an FMU host drives it: `advance` in communication
//! steps of 78 µs (one RK4 step each at the default `solver.maxStep`), for scenario S1, for
//! growing tracks N = K, to show the cost per step grows linearly with the track size, and for
//! runs of 1, 10 and 100 simulated seconds at 70 km/h with the travelling window, to show that
//! neither the cost per simulated second nor the resident memory grows with the distance.
//!
//! `cargo bench --bench throughput`. A hand-written harness (no criterion) keeps the
//! dependency tree short; each case is built untimed, run once to warm caches and the branch
//! predictors, then timed several times; the best run is the least disturbed by other load,
//! the median shows how noisy the machine was.

use railvti::model::{InputSignal, Monolithic, Parameters, Scenario};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Communication step of the host, equal to the paper's RK4 step.
const COMMUNICATION_STEP: f64 = 78e-6;
/// Simulated span of the track-size cases (s): long enough for a stable timing, short enough
/// that N = 800 stays well under a second per run.
const SPAN: f64 = 0.2;
const WARM_UP_RUNS: usize = 1;
const TIMED_RUNS: usize = 7;
/// Sleeper whose response an FMU reports (S1's flat meets the rail above it).
const PROBED_SLEEPER: i64 = 22;

struct Case {
    name: String,
    params: Parameters,
    duration: f64,
    /// Read the outputs and the probed sleeper after every step, as an FMU's `fmi2GetReal`.
    read_outputs: bool,
    timed_runs: usize,
}

struct Timing {
    best: Duration,
    median: Duration,
    steps: usize,
    /// Resident memory at the end of the runs (kB), largest over the runs.
    resident_kb: u64,
}

/// `VmRSS` of this process (kB), 0 where /proc is not there.
fn resident_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            status
                .lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

/// Number of `advance` calls of one run (the last one may be shorter).
fn communication_steps(duration: f64) -> usize {
    // The slack keeps an exact multiple from gaining a zero-length last step.
    (duration / COMMUNICATION_STEP * (1.0 - 1e-12)).ceil() as usize
}

/// One run from the initial state; only the stepping is timed, not the set-up. Also returns
/// the resident memory at its end, with the model alive.
fn run_once(case: &Case) -> (Duration, u64) {
    let mut model = Monolithic::new(&case.params).expect("benchmark parameters are valid");
    let mut probe = model
        .sleeper_probe(PROBED_SLEEPER)
        .expect("the track has sleeper 22");
    let speed = InputSignal::held(case.params.speed);
    let steps = communication_steps(case.duration);
    let start = Instant::now();
    for n in 1..=steps {
        let t = (n as f64 * COMMUNICATION_STEP).min(case.duration);
        model.advance(t, speed).expect("the run does not fail");
        if case.read_outputs {
            model.refresh_probe(&mut probe);
            black_box(model.outputs());
            black_box(model.sleeper_response(&probe));
        }
    }
    let elapsed = start.elapsed();
    black_box(model.state());
    (elapsed, resident_kb())
}

fn time(case: &Case) -> Timing {
    for _ in 0..WARM_UP_RUNS {
        run_once(case);
    }
    let results: Vec<(Duration, u64)> = (0..case.timed_runs).map(|_| run_once(case)).collect();
    let mut runs: Vec<Duration> = results.iter().map(|r| r.0).collect();
    runs.sort();
    Timing {
        best: runs[0],
        median: runs[runs.len() / 2],
        steps: communication_steps(case.duration),
        resident_kb: results.iter().map(|r| r.1).max().unwrap_or(0),
    }
}

fn track_case(size: usize) -> Case {
    let mut params = Scenario::S1.parameters();
    params.track.sleeper_count = size;
    params.track.mode_count = size;
    params.vehicle.initial_position = 10.0;
    params.solver.max_step = COMMUNICATION_STEP;
    Case {
        name: format!("N = K = {size}"),
        params,
        duration: SPAN,
        read_outputs: false,
        timed_runs: TIMED_RUNS,
    }
}

/// 70 km/h with the travelling window (N = K = 100, S1's flat) for `seconds`, outputs read at
/// every step as an FMU host does.
fn distance_case(seconds: f64) -> Case {
    let params = Scenario::S1.parameters();
    Case {
        name: format!(
            "70 km/h, travelling, {seconds} s ({:.0} m)",
            seconds * params.speed
        ),
        params,
        duration: seconds,
        read_outputs: true,
        timed_runs: if seconds > 50.0 { 3 } else { 5 },
    }
}

fn main() {
    // Arguments (`cargo bench` passes `--bench`) are ignored: every case always runs.
    let s1 = Scenario::S1;
    let mut cases = vec![
        Case {
            name: "S1".into(),
            params: s1.parameters(),
            duration: s1.duration(),
            read_outputs: false,
            timed_runs: TIMED_RUNS,
        },
        Case {
            name: "S1, outputs read every step".into(),
            params: s1.parameters(),
            duration: s1.duration(),
            read_outputs: true,
            timed_runs: TIMED_RUNS,
        },
    ];
    let sizes = [100, 200, 400, 800];
    cases.extend(sizes.iter().map(|&n| track_case(n)));

    println!(
        "Monolithic::advance in {} µs communication steps; best and median of {TIMED_RUNS} runs \
         after {WARM_UP_RUNS} warm-up\n",
        COMMUNICATION_STEP * 1e6
    );
    println!("| case | N | K | simulated s | ms per simulated s (best) | ms per simulated s (median) | µs per RK4 step (best) |");
    println!("|---|---:|---:|---:|---:|---:|---:|");
    let mut per_step = Vec::new();
    for case in &cases {
        let timing = time(case);
        let ms_per_second = |d: Duration| d.as_secs_f64() * 1e3 / case.duration;
        let us_per_step = timing.best.as_secs_f64() * 1e6 / timing.steps as f64;
        println!(
            "| {} | {} | {} | {:.4} | {:.2} | {:.2} | {:.2} |",
            case.name,
            case.params.track.sleeper_count,
            case.params.track.mode_count,
            case.duration,
            ms_per_second(timing.best),
            ms_per_second(timing.median),
            us_per_step
        );
        if !case.name.starts_with("S1") {
            per_step.push((case.params.track.sleeper_count, us_per_step));
        }
    }

    // Doubling N = K should double the cost of a step: the block-diagonal track is O(N + K).
    println!("\n| N → 2N | cost per step ratio |");
    println!("|---|---:|");
    for pair in per_step.windows(2) {
        let ((n0, c0), (n1, c1)) = (pair[0], pair[1]);
        println!("| {n0} → {n1} | {:.2} |", c1 / c0);
    }

    // Any distance: the window moves a bay every 31 ms at 70 km/h; neither the cost per
    // simulated second nor the memory may grow with the distance run.
    println!(
        "\nTravelling window, 78 µs communication steps, outputs read at every step (best and \
         median of 5 runs, 3 for 100 s):\n"
    );
    println!("| case | ms per simulated s (best) | ms per simulated s (median) | resident memory at the end (kB) |");
    println!("|---|---:|---:|---:|");
    let mut best = Vec::new();
    for seconds in [1.0, 10.0, 100.0] {
        let case = distance_case(seconds);
        let timing = time(&case);
        let ms = |d: Duration| d.as_secs_f64() * 1e3 / case.duration;
        best.push(ms(timing.best));
        println!(
            "| {} | {:.2} | {:.2} | {} |",
            case.name,
            ms(timing.best),
            ms(timing.median),
            timing.resident_kb
        );
    }
    let (low, high) = best
        .iter()
        .fold((f64::MAX, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
    println!(
        "\nspread of the best figures: {:.1} %",
        100.0 * (high - low) / low
    );
}
