//! The exponential scheme against RK4 as the rail mode count grows: N = 100 sleepers,
//! K = 100, 200, 400, 800 rail modes, S1 driven in 78 µs communication steps. The exponential
//! scheme steps at 78 µs whatever K; RK4 at the largest step its stability allows
//! (`ω_K·h ≤ 2.5`, an equal division of the 78 µs communication step).
//!
//! `cargo bench --bench exponential` (`-- 400 exponential` runs only the cases whose mode count
//! or method is named; e.g. for a profiler; `--span=4` runs 4 simulated seconds instead of 0.2,
//! long enough for the travelling window to move: it first moves when S1's bogie has run about
//! 21 m, after 1.1 s, then every 31 ms). Each case is built untimed (the set-up column times the
//! construction, which for the exponential scheme computes the block propagators), run once
//! to warm up, then timed once for each of `HEAP_OFFSETS`; the best run is the least disturbed
//! by other load on a shared machine and by where the model's vectors fell in memory, the
//! median shows how much both moved it.

use railvti::model::params::SolverMethod;
use railvti::model::{InputSignal, Monolithic, Parameters, Scenario};
use std::hint::black_box;
use std::time::{Duration, Instant};

const COMMUNICATION_STEP: f64 = 78e-6;
/// Simulated seconds per run unless `--span=` says otherwise.
const DEFAULT_SPAN: f64 = 0.2;
/// Bytes held allocated while each timed run builds and runs its model, one value per run, so
/// that the model's vectors fall at other places relative to the cache's sets. RK4 at K = N,
/// whose vectors nearly fill the first-level data cache, misses it up to 16 % more often at
/// some of these offsets than at others (cachegrind, the same instructions); the exponential
/// scheme, which streams its propagators through that cache whatever the layout, within 1 %.
/// A single layout could give one scheme the heap's luck.
const HEAP_OFFSETS: [usize; 8] = [0, 512, 1024, 1536, 2048, 2560, 3072, 3584];

struct Case {
    method: SolverMethod,
    modes: usize,
    step: f64,
    params: Parameters,
}

fn case(method: SolverMethod, modes: usize) -> Case {
    let mut params = Scenario::S1.parameters();
    params.track.mode_count = modes;
    params.solver.method = method;
    let step = match method {
        SolverMethod::Exponential => COMMUNICATION_STEP,
        SolverMethod::Rk4 => {
            let stable = params.track.largest_rk4_step(modes);
            COMMUNICATION_STEP / (COMMUNICATION_STEP / stable).ceil()
        }
    };
    params.solver.max_step = step;
    Case {
        method,
        modes,
        step,
        params,
    }
}

fn run_once(case: &Case, span: f64, heap_offset: usize) -> (Duration, Duration) {
    let offset = black_box(vec![0u8; heap_offset]);
    let built = Instant::now();
    let mut model = Monolithic::new(&case.params).expect("benchmark parameters are valid");
    let set_up = built.elapsed();
    let speed = InputSignal::held(case.params.speed);
    let steps = (span / COMMUNICATION_STEP).round() as usize;
    let start = Instant::now();
    for n in 1..=steps {
        model
            .advance(n as f64 * COMMUNICATION_STEP, speed)
            .expect("the run does not fail");
        black_box(model.outputs());
    }
    let elapsed = start.elapsed();
    black_box(model.state());
    drop(offset);
    (set_up, elapsed)
}

fn main() {
    let span = match std::env::args().find_map(|a| a.strip_prefix("--span=").map(str::to_owned)) {
        Some(text) => match text.parse::<f64>() {
            Ok(span) if span.is_finite() && span >= COMMUNICATION_STEP => span,
            _ => {
                eprintln!("--span= takes simulated seconds, at least one communication step");
                std::process::exit(2);
            }
        },
        None => DEFAULT_SPAN,
    };
    let filters: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let named = |modes: usize, method: SolverMethod| {
        let mode_named = filters.iter().any(|f| f.parse() == Ok(modes));
        let method_named = filters.iter().any(|f| f == method.name());
        let any_mode = !filters.iter().any(|f| f.parse::<usize>().is_ok());
        let any_method = !filters.iter().any(|f| f.parse::<usize>().is_err());
        (mode_named || any_mode) && (method_named || any_method)
    };
    let mut cases = Vec::new();
    for modes in [100, 200, 400, 800] {
        for method in [SolverMethod::Exponential, SolverMethod::Rk4] {
            if named(modes, method) {
                cases.push(case(method, modes));
            }
        }
    }
    println!(
        "S1 parameters, N = 100, {span} s in {} µs communication steps; best and median of \
         {} runs after one warm-up, each with the model at another heap offset (a shared \
         machine: the best is the figure)\n",
        COMMUNICATION_STEP * 1e6,
        HEAP_OFFSETS.len()
    );
    println!("| K | method | step (µs) | ms per simulated s (best) | (median) | µs per step (best) | set-up (ms) |");
    println!("|---:|---|---:|---:|---:|---:|---:|");
    for case in &cases {
        run_once(case, span, 0);
        let mut runs: Vec<(Duration, Duration)> = HEAP_OFFSETS
            .iter()
            .map(|&offset| run_once(case, span, offset))
            .collect();
        runs.sort_by_key(|r| r.1);
        let best = runs[0].1.as_secs_f64();
        let median = runs[runs.len() / 2].1.as_secs_f64();
        let set_up = runs.iter().map(|r| r.0).min().unwrap_or_default();
        let steps = span / case.step;
        println!(
            "| {} | {} | {:.1} | {:.1} | {:.1} | {:.2} | {:.1} |",
            case.modes,
            case.method.name(),
            case.step * 1e6,
            best * 1e3 / span,
            median * 1e3 / span,
            best * 1e6 / steps,
            set_up.as_secs_f64() * 1e3
        );
    }
}
