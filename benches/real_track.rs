//! What a rail-top profile generated from a spectrum costs (issue "Real track": at most 10 %
//! per simulated second), and that any distance runs at constant memory: the monolithic
//! quarter car as an FMU host drives it (`advance` in 78 µs communication steps, the outputs
//! read after every step), RK4 at 78 µs on VehicleTrack.fmu's travelling window (N = K = 100),
//! perfect wheels, at 100 km/h.
//!
//! - Cost: the same 2 s on a perfect rail and on FRA class 4 (seed 1), in alternating rounds,
//!   each case in a process of its own (this binary again, with `--case`); best and median of
//!   the rounds, and the ratio of the bests.
//! - Memory: 10 km (360 s) on FRA class 4 in one process, the resident memory (VmRSS) and the
//!   state length printed at every kilometre, and the wall time per simulated second of each
//!   kilometre: the generated profile keeps a bounded window of its samples, the track travels
//!   with the car, so neither grows with the distance.
//!
//! `cargo bench --bench real_track` (`-- --rounds N`, default 5; `-- --skip-distance` for the
//! cost alone). A benchmark, not a test: it prints figures and asserts nothing.

use railvti::model::params::{Parameters, ProfileSpectrum, TrackProfile};
use railvti::model::{InputSignal, Monolithic, Scenario};
use std::hint::black_box;
use std::time::Instant;

const COMMUNICATION_STEP: f64 = 78e-6;
const SPEED: f64 = 100.0 / 3.6;
const COST_SPAN: f64 = 2.0;
const DISTANCE: f64 = 10_000.0;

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

/// S1's car with perfect wheels at 100 km/h on the default travelling window, on a perfect
/// rail or on FRA class 4.
fn parameters(profiled: bool) -> Parameters {
    let mut params = Scenario::S1.parameters();
    params.wheel_flats = [Vec::new(), Vec::new()];
    params.speed = SPEED;
    params.track.travelling = true;
    if profiled {
        params.track.profile = TrackProfile {
            spectrum: ProfileSpectrum::Fra4,
            seed: 1,
            ..TrackProfile::default()
        };
    }
    params
}

/// Steps `model` from `from` to `to` (s) in communication steps, reading the outputs.
fn run(model: &mut Monolithic, from: usize, to: usize, speed: InputSignal) {
    for n in from + 1..=to {
        model
            .advance(n as f64 * COMMUNICATION_STEP, speed)
            .expect("the run does not fail");
        black_box(model.outputs());
    }
}

/// In the child: one timed run of the cost case, ms per simulated second.
fn cost(profiled: bool) -> f64 {
    let params = parameters(profiled);
    let mut model = Monolithic::new(&params).expect("valid benchmark parameters");
    let speed = InputSignal::held(params.speed);
    let steps = (COST_SPAN / COMMUNICATION_STEP).round() as usize;
    // A warm-up of a tenth of the run (caches, branch predictors, the profile's first samples).
    run(&mut model, 0, steps / 10, speed);
    let start = Instant::now();
    run(&mut model, steps / 10, steps, speed);
    let simulated = (steps - steps / 10) as f64 * COMMUNICATION_STEP;
    start.elapsed().as_secs_f64() * 1e3 / simulated
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn distance() {
    let params = parameters(true);
    let mut model = Monolithic::new(&params).expect("valid benchmark parameters");
    let speed = InputSignal::held(params.speed);
    let per_km = (1000.0 / SPEED / COMMUNICATION_STEP).round() as usize;
    println!(
        "\n10 km at 100 km/h on FRA class 4 (seed 1), one process: {} steps per km\n",
        per_km
    );
    println!("| km | resident memory (kB) | state length | ms per simulated s over this km |");
    println!("|---:|---:|---:|---:|");
    println!("| 0 | {} | {} | |", resident_kb(), model.state().len());
    let kilometres = (DISTANCE / 1000.0).round() as usize;
    for km in 1..=kilometres {
        let start = Instant::now();
        run(&mut model, (km - 1) * per_km, km * per_km, speed);
        let ms = start.elapsed().as_secs_f64() * 1e3 / (per_km as f64 * COMMUNICATION_STEP);
        println!(
            "| {km} | {} | {} | {ms:.1} |",
            resident_kb(),
            model.state().len()
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(at) = args.iter().position(|a| a == "--case") {
        let profiled = args.get(at + 1).is_some_and(|a| a == "profiled");
        println!("{}", cost(profiled));
        return;
    }
    let rounds = args
        .iter()
        .position(|a| a == "--rounds")
        .and_then(|at| args.get(at + 1))
        .and_then(|n| n.parse().ok())
        .unwrap_or(5usize);
    let exe = std::env::current_exe().expect("the benchmark's own path");
    let measure = |case: &str| -> f64 {
        let output = std::process::Command::new(&exe)
            .args(["--case", case])
            .output()
            .expect("the case runs");
        String::from_utf8_lossy(&output.stdout)
            .lines()
            .last()
            .and_then(|line| line.parse().ok())
            .unwrap_or(f64::NAN)
    };
    let (mut perfect, mut profiled) = (Vec::new(), Vec::new());
    for _ in 0..rounds {
        perfect.push(measure("perfect"));
        profiled.push(measure("profiled"));
    }
    let best = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    let (best_perfect, best_profiled) = (best(&perfect), best(&profiled));
    println!(
        "The quarter car at 100 km/h, N = K = 100, RK4 at 78 µs, {COST_SPAN} s per run, \
         {rounds} alternating rounds, each run in a process of its own\n"
    );
    println!("| rail | ms per simulated s (best) | (median) |");
    println!("|---|---:|---:|");
    println!(
        "| perfect | {best_perfect:.2} | {:.2} |",
        median(&mut perfect.clone())
    );
    println!(
        "| FRA class 4, generated | {best_profiled:.2} | {:.2} |",
        median(&mut profiled.clone())
    );
    println!(
        "\nthe generated profile adds {:+.1} % (bests), {:+.1} % (medians)",
        100.0 * (best_profiled / best_perfect - 1.0),
        100.0 * (median(&mut profiled) / median(&mut perfect) - 1.0)
    );
    if !args.iter().any(|a| a == "--skip-distance") {
        distance();
    }
}
