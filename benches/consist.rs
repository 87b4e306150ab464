//! Cost of a wagon and of a 10-wagon consist against the quarter car, per simulated second:
//! the monolithic model as an FMU host drives it (`advance` in 78 µs communication steps, the
//! wheels' outputs read after every step), 70 km/h on a travelling window, one flat on the
//! first wheel, RK4 at 78 µs: the quarter car on VehicleTrack.fmu's N = K = 100, the wagon on
//! WagonTrack.fmu's N = K = 150 and on the smallest window that holds it (121), ten wagons
//! (40 wheels, 170.05 m) on the smallest that holds them (382). The right-hand side is
//! O(N + K·n) for n wheels, so the ratios follow the track size and the wheel count. The FMUs
//! add their FMI calls on top (`python benches/wagon_fmus.py`).
//!
//! `cargo bench --bench consist`. Hand-written harness as `throughput`: each case runs in a
//! process of its own (this binary again, with `--case I`), so that its peak resident memory
//! is its own; there it is built untimed, run once to warm up, then timed several times; best
//! and median are printed, with the model's state length and the process's peak resident
//! memory (VmHWM).

use railvti::model::params::SolverMethod;
use railvti::model::{
    Car, Consist, ConsistParameters, InputSignal, Monolithic, Parameters, Scenario, WagonScenario,
};
use std::hint::black_box;
use std::time::{Duration, Instant};

const COMMUNICATION_STEP: f64 = 78e-6;
const SPEED: f64 = 70.0 / 3.6;
const WARM_UP_RUNS: usize = 1;
const TIMED_RUNS: usize = 5;

struct Case {
    name: &'static str,
    params: ConsistParameters,
    duration: f64,
}

/// The peak resident memory of this process (kB, `VmHWM`), 0 where /proc is not there.
fn peak_resident_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            status
                .lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

fn quarter_car() -> ConsistParameters {
    let mut params: Parameters = Scenario::S1.parameters();
    params.speed = SPEED;
    ConsistParameters::from(&params)
}

/// `cars` default wagons, S4's flat on wheel 1, on a travelling window of `sleepers` sleepers
/// and as many modes (None: the smallest that holds them).
fn wagons(cars: usize, sleepers: Option<usize>) -> ConsistParameters {
    let mut params = WagonScenario::W1.parameters();
    let flats = params.consist.cars[0].wheel_flats.clone();
    params.consist = Consist::repeated(&Car::wagon(), cars);
    params.consist.cars[0].wheel_flats = flats;
    params.track.travelling = true;
    let sleepers = sleepers.unwrap_or_else(|| {
        params
            .consist
            .smallest_sleeper_count(params.track.sleeper_spacing)
    });
    params.track.sleeper_count = sleepers;
    params.track.mode_count = sleepers;
    params.initial_position = params.consist.span() + 30.0;
    params.speed = SPEED;
    params
}

/// The same case with the exponential scheme at the same step.
fn exponential(mut params: ConsistParameters) -> ConsistParameters {
    params.solver.method = SolverMethod::Exponential;
    params
}

/// One run from the initial state: only the stepping is timed. Also the state length.
fn run_once(case: &Case) -> (Duration, usize) {
    let mut model = Monolithic::with_consist(&case.params).expect("valid benchmark parameters");
    let speed = InputSignal::held(case.params.speed);
    let steps = (case.duration / COMMUNICATION_STEP).round() as usize;
    let start = Instant::now();
    for n in 1..=steps {
        model
            .advance(n as f64 * COMMUNICATION_STEP, speed)
            .expect("the run does not fail");
        black_box(model.consist_outputs());
    }
    let elapsed = start.elapsed();
    black_box(model.state());
    (elapsed, model.state().len())
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "quarter car (2 wheels), VehicleTrack's N = K",
            params: quarter_car(),
            duration: 1.0,
        },
        Case {
            name: "wagon (4 wheels), WagonTrack's N = K",
            params: wagons(1, Some(150)),
            duration: 1.0,
        },
        Case {
            name: "wagon (4 wheels), smallest window",
            params: wagons(1, None),
            duration: 1.0,
        },
        Case {
            name: "10 wagons (40 wheels), smallest window",
            params: wagons(10, None),
            duration: 0.5,
        },
        Case {
            name: "10 wagons (40 wheels), smallest window, exponential scheme",
            params: exponential(wagons(10, None)),
            duration: 0.5,
        },
    ]
}

/// In the child: one case, its figures as a tab-separated line.
fn measure(case: &Case) {
    for _ in 0..WARM_UP_RUNS {
        run_once(case);
    }
    let results: Vec<_> = (0..TIMED_RUNS).map(|_| run_once(case)).collect();
    let mut runs: Vec<Duration> = results.iter().map(|r| r.0).collect();
    runs.sort();
    let per_second = |d: Duration| d.as_secs_f64() * 1e3 / case.duration;
    println!(
        "{}\t{}\t{}\t{}",
        per_second(runs[0]),
        per_second(runs[runs.len() / 2]),
        results[0].1,
        peak_resident_kb()
    );
}

fn main() {
    let cases = cases();
    let args: Vec<String> = std::env::args().collect();
    if let Some(at) = args.iter().position(|a| a == "--case") {
        let index: usize = args[at + 1].parse().expect("a case index");
        let mut case = cases.into_iter().nth(index).expect("a case of the table");
        // `--duration S`: a shorter run, e.g. to count instructions under callgrind.
        if let Some(at) = args.iter().position(|a| a == "--duration") {
            case.duration = args[at + 1].parse().expect("a duration in s");
        }
        measure(&case);
        return;
    }
    println!(
        "Monolithic::advance in {} µs steps at 70 km/h, travelling window, consist outputs read \
         every step; best and median of {TIMED_RUNS} runs after {WARM_UP_RUNS} warm-up, each \
         case in a process of its own\n",
        COMMUNICATION_STEP * 1e6
    );
    println!(
        "| case | N = K | span (m) | simulated s | ms per simulated s (best) | (median) | \
         × quarter car | state length | peak resident memory (MiB) |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let exe = std::env::current_exe().expect("the benchmark's own path");
    let mut reference = None;
    for (index, case) in cases.iter().enumerate() {
        let output = std::process::Command::new(&exe)
            .args(["--case", &index.to_string()])
            .output()
            .expect("the case runs");
        let text = String::from_utf8_lossy(&output.stdout);
        let line = text.lines().last().unwrap_or_default().to_owned();
        let fields: Vec<f64> = line
            .split('\t')
            .map(|f| f.parse().expect("a number"))
            .collect();
        let (best, median, state, peak_kb) = (fields[0], fields[1], fields[2], fields[3]);
        let reference = *reference.get_or_insert(best);
        println!(
            "| {} | {} | {:.2} | {} | {:.1} | {:.1} | {:.2} | {} | {:.1} |",
            case.name,
            case.params.track.sleeper_count,
            case.params.consist.span(),
            case.duration,
            best,
            median,
            best / reference,
            state,
            peak_kb / 1024.0
        );
    }
}
