//! The two integration schemes through the shipped binary: `VehicleTrack.fmu` loaded as a host
//! loads it (`importer::CsFmu`), S1 with N = 100 and K = N (or the K given), `fmi2DoStep` in
//! 78 µs communication steps and every Real output read after each (`fmi2GetReal`). The
//! exponential scheme steps at 78 µs, RK4 at the largest equal division of it that its
//! stability allows (78 µs at K = N). The model-level benchmark (`cargo bench --bench
//! exponential`) times the same step code in a binary of its own, where code and data fall
//! elsewhere; this one times the code a host runs.
//!
//! `cargo run --release -p fmu-build -- package` first, then
//! `cargo bench -p fmu-build --bench fmu_methods` (`-- 400` for K = 4N, `--rounds=N` for more
//! rounds). Each round runs every scheme once, in turn, each in a fresh instance that is
//! instantiated and initialized untimed; the schemes' ratio is taken within each round, so
//! other load on a shared machine, which changes from round to round, cancels in it.

use std::path::Path;
use std::time::{Duration, Instant};

use fmu_build::importer::CsFmu;
use railvti::fmus::parameters::start_values;
use railvti::model::params::SolverMethod;
use railvti::model::Scenario;

const COMMUNICATION_STEP: f64 = 78e-6;
/// Simulated seconds per run: at 27 km/h the wheels roll 1.5 m, the front flat (at 0.5 m) striking
/// the rail once.
const SPAN: f64 = 0.2;
const DEFAULT_ROUNDS: usize = 20;
const METHODS: [SolverMethod; 2] = [SolverMethod::Exponential, SolverMethod::Rk4];

/// One timed run of `method` with `modes` rail modes; the wall time of the stepping loop.
fn run_once(fmu_path: &Path, method: SolverMethod, modes: usize) -> Result<Duration, String> {
    let mut params = Scenario::S1.parameters();
    params.track.mode_count = modes;
    params.solver.method = method;
    params.solver.max_step = match method {
        SolverMethod::Exponential => COMMUNICATION_STEP,
        // The largest equal division of the communication step that RK4's stability allows
        // (as `cargo bench --bench exponential`).
        SolverMethod::Rk4 => {
            let stable = params.track.largest_rk4_step(modes);
            COMMUNICATION_STEP / (COMMUNICATION_STEP / stable).ceil()
        }
    };
    let values = start_values(&params);
    let fmu = CsFmu::load(fmu_path, "bench")?;
    fmu.initialize(SPAN, &values)?;
    let outputs: Vec<u32> = fmu.outputs().into_iter().map(|(_, vr)| vr).collect();
    let steps = (SPAN / COMMUNICATION_STEP).round() as usize;
    let start = Instant::now();
    for n in 0..steps {
        fmu.do_step(n as f64 * COMMUNICATION_STEP, COMMUNICATION_STEP)?;
        std::hint::black_box(fmu.get_reals(&outputs)?);
    }
    let elapsed = start.elapsed();
    fmu.terminate()?;
    Ok(elapsed)
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * q).round() as usize]
}

fn main() -> Result<(), String> {
    let rounds = match std::env::args().find_map(|a| a.strip_prefix("--rounds=").map(str::to_owned))
    {
        Some(text) => text
            .parse::<usize>()
            .ok()
            .filter(|&n| n > 0)
            .ok_or(format!("--rounds= takes a positive count, not {text}"))?,
        None => DEFAULT_ROUNDS,
    };
    let modes = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(100);
    let fmu_path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("target")
        .join("fmu")
        .join("VehicleTrack.fmu");
    println!(
        "VehicleTrack.fmu, S1 parameters, N = 100, K = {modes}, {SPAN} s in {} µs \
         communication steps (the exponential scheme at that step, RK4 at the largest equal \
         division of it that its stability allows), every Real output read after each; \
         {rounds} rounds after one warm-up round\n",
        COMMUNICATION_STEP * 1e6
    );
    for method in METHODS {
        run_once(&fmu_path, method, modes)?;
    }
    let mut times: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut ratios = Vec::new();
    for round in 0..rounds {
        // Alternate which scheme runs first, so that neither always follows the other.
        let order = if round % 2 == 0 { [0, 1] } else { [1, 0] };
        let mut this_round = [0.0; 2];
        for m in order {
            this_round[m] = run_once(&fmu_path, METHODS[m], modes)?.as_secs_f64() * 1e3 / SPAN;
        }
        times[0].push(this_round[0]);
        times[1].push(this_round[1]);
        ratios.push(this_round[0] / this_round[1]);
    }
    println!("| method | ms per simulated s (best) | (median) |");
    println!("|---|---:|---:|");
    for (m, method) in METHODS.iter().enumerate() {
        times[m].sort_by(f64::total_cmp);
        println!(
            "| {} | {:.1} | {:.1} |",
            method.name(),
            times[m][0],
            quantile(&times[m], 0.5)
        );
    }
    ratios.sort_by(f64::total_cmp);
    let faster = ratios.iter().filter(|&&r| r < 1.0).count();
    println!(
        "\nexponential / rk4 within a round: median {:.3} (quartiles {:.3} – {:.3}, range \
         {:.3} – {:.3}); the exponential scheme faster in {faster} of {rounds} rounds",
        quantile(&ratios, 0.5),
        quantile(&ratios, 0.25),
        quantile(&ratios, 0.75),
        ratios[0],
        ratios[ratios.len() - 1]
    );
    Ok(())
}
