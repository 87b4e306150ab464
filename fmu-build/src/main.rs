//! `fmu-build xml | package | run | split | convergence | ssp`: generates the model
//! descriptions and reference pages, packages the FMUs, runs the main job, the split pair with a
//! coupling scheme and the convergence table, and writes the SSP (see README.md).

use std::process::ExitCode;

use fmu_build::master::{self, RunSettings, Scheme};
use fmu_build::{braking, main_job, package, ssp};
use railvti::model::Scenario;

/// The command line without `--platforms LIST` (which may stand anywhere after the command).
fn args() -> impl Iterator<Item = String> {
    let mut skip_next = false;
    std::env::args().filter(move |arg| {
        let skip = skip_next || arg.starts_with("--platforms");
        skip_next = arg == "--platforms";
        !skip
    })
}

/// `--platforms linux64,win64` (or `--platforms=…`): the platforms `package` builds; None
/// for the default (the host's and, on Linux, win64 where its toolchain is installed).
fn platforms() -> Result<Option<Vec<package::Platform>>, String> {
    let mut list = None;
    let mut all = std::env::args();
    while let Some(arg) = all.next() {
        if arg == "--platforms" {
            list = Some(
                all.next()
                    .ok_or("--platforms needs a list, e.g. linux64,win64")?,
            );
        } else if let Some(value) = arg.strip_prefix("--platforms=") {
            list = Some(value.to_owned());
        }
    }
    list.map(|list| package::Platform::parse_list(&list))
        .transpose()
}

/// The value after `option` (`--consist FILE`, `--out DIR`) on the command line, if given.
fn option_value(option: &str) -> Result<Option<String>, String> {
    let mut all = args();
    while let Some(arg) = all.next() {
        if arg == option {
            return all
                .next()
                .map(Some)
                .ok_or(format!("{option} needs a value"));
        }
    }
    Ok(None)
}

/// `package --consist FILE.toml [--out DIR]`: the consist's FMU and its split pair, in DIR
/// (default target/fmu).
fn consist_package(root: &std::path::Path, file: &str) -> Result<Vec<std::path::PathBuf>, String> {
    let out = option_value("--out")?
        .map_or_else(|| root.join("target").join("fmu"), std::path::PathBuf::from);
    let platforms = platforms()?;
    package::package_consist(std::path::Path::new(file), &out, platforms.as_deref())
}

/// The optional `[scenario]` argument at `position` (S1–S4).
fn scenario_arg(position: usize, default: Scenario) -> Result<Scenario, String> {
    match args().nth(position) {
        Some(name) => Scenario::from_name(&name).ok_or(format!("unknown scenario {name}")),
        None => Ok(default),
    }
}

/// The optional `[step_s]` argument at `position`: a positive communication step in seconds.
fn step_arg(position: usize) -> Result<f64, String> {
    match args().nth(position) {
        Some(text) => text
            .parse::<f64>()
            .ok()
            .filter(|h| h.is_finite() && *h > 0.0)
            .ok_or(format!("bad communication step {text}")),
        None => Ok(78e-6),
    }
}

/// `run S5 [step]` / `split S5 [step]`: braking over a flat, the brake model coupled to
/// VehicleTrack.fmu or to Vehicle.fmu + Track.fmu.
fn braking_job(root: &std::path::Path, split: bool) -> Result<(), String> {
    let step = step_arg(3)?;
    let fmu_dir = root.join("target").join("fmu");
    let start = std::time::Instant::now();
    let (run, params) = braking::run_s5(&fmu_dir, step, split)?;
    let wall = start.elapsed().as_secs_f64();
    let label = if split {
        "Vehicle.fmu + Track.fmu (recommended scheme)"
    } else {
        "VehicleTrack.fmu"
    };
    let report = braking::s5_report(&run, &params, label)?;
    let out = root.join("out");
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let csv = out.join(if split { "S5-split.csv" } else { "S5.csv" });
    run.write_csv(&csv)?;
    println!(
        "\n{report}\n(communication step {step} s, {wall:.1} s wall for the braking run; \
         time histories: {})\n",
        csv.display()
    );
    Ok(())
}

fn is_s5() -> bool {
    args()
        .nth(2)
        .is_some_and(|name| name.eq_ignore_ascii_case("S5"))
}

/// `run [scenario] [step]`.
fn main_job(root: &std::path::Path) -> Result<(), String> {
    if is_s5() {
        return braking_job(root, false);
    }
    let scenario = scenario_arg(2, Scenario::S1)?;
    let step = step_arg(3)?;
    let fmu = root.join("target").join("fmu").join("VehicleTrack.fmu");
    let start = std::time::Instant::now();
    let (table, csv, svg) = main_job::run(scenario, &fmu, step, &root.join("out"))?;
    println!(
        "\n{} through {} at a communication step of {} s ({:.2} s wall):\n\n{table}\ntime histories: {}\ncontact forces: {}\n",
        scenario.name(),
        fmu.display(),
        step,
        start.elapsed().as_secs_f64(),
        csv.display(),
        svg.display()
    );
    Ok(())
}

/// `split [scenario] [step] [scheme]`: the scenario through Vehicle.fmu + Track.fmu.
fn split_job(root: &std::path::Path) -> Result<(), String> {
    if is_s5() {
        return braking_job(root, true);
    }
    let scenario = scenario_arg(2, Scenario::S1)?;
    let step = step_arg(3)?;
    let scheme = match args().nth(4) {
        Some(name) => parse_scheme(&name)?,
        None => Scheme::Recommended,
    };
    let fmu_dir = root.join("target").join("fmu");
    let settings = RunSettings::new(&scenario.parameters(), scenario.duration(), step);
    let start = std::time::Instant::now();
    let (recording, iterations) = master::run_split_counted(&fmu_dir, &settings, scheme)?;
    let out = root.join("out");
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let csv = out.join(format!("{}-split-{}.csv", scenario.name(), scheme.name()));
    recording.write_csv(&csv)?;
    println!(
        "\n{} through Vehicle.fmu + Track.fmu ({} scheme) at a communication step of {} s ({:.2} s wall):\n\n{}\ntime histories: {}\n",
        scenario.name(),
        scheme.name(),
        step,
        start.elapsed().as_secs_f64(),
        main_job::summary(&recording),
        csv.display()
    );
    if let Some(stats) = iterations {
        println!(
            "fixed-point iterations per communication step: mean {:.2}, max {} ({} steps)\n",
            stats.mean, stats.max, stats.steps
        );
    }
    Ok(())
}

fn parse_scheme(name: &str) -> Result<Scheme, String> {
    Scheme::from_name(name).ok_or(format!(
        "unknown scheme {name} ({})",
        Scheme::ALL.map(Scheme::name).join(", ")
    ))
}

/// `convergence [scenario] [scheme]`: every scheme (or one) and step against VehicleTrack.fmu.
fn convergence_job(root: &std::path::Path) -> Result<(), String> {
    let scenario = scenario_arg(2, Scenario::S4)?;
    let schemes = match args().nth(3) {
        Some(name) => vec![parse_scheme(&name)?],
        None => Scheme::ALL.to_vec(),
    };
    let start = std::time::Instant::now();
    let table = master::convergence(
        &root.join("target").join("fmu"),
        &scenario.parameters(),
        scenario.duration(),
        &schemes,
    )?;
    println!(
        "\n{}: front contact force of the split pair against VehicleTrack.fmu at the same \
         communication step ({:.1} s wall):\n\n{table}",
        scenario.name(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

const USAGE: &str = "usage: fmu-build <xml | package [--consist FILE.toml [--out DIR]]
                 | run [S1|S2|S3|S4|S5] [step_s]
                 | split [S1|S2|S3|S4|S5] [step_s] [recommended|gauss-seidel|jacobi|iterative
                                           |iterative-three-point]
                 | convergence [S4] [scheme] | ssp>  [--platforms linux64,win64]
  xml      write modelDescription/<ModelIdentifier>.xml and
           docs/reference/<ModelIdentifier>.md for every FMU
  package  build the release binaries and write target/fmu/<ModelIdentifier>.fmu
           (every command that packages: on Linux linux64 and, where its cross toolchain
           is installed, win64; --platforms linux64 for a quick local build,
           --platforms linux64,win64 to insist on both)
  package --consist FILE.toml [--out DIR]
           the consist file's FMUs instead (docs/guide/consists.md): <name>.fmu and its
           split pair <name>Vehicle.fmu + <name>Track.fmu in DIR (default target/fmu)
  run      package, then run a MODEL.md scenario (default S1, step 78 us) through
           target/fmu/VehicleTrack.fmu; prints a table, writes out/<scenario>.csv;
           S5 (braking over a flat) couples a brake model and prints the stopping
           distance and time and each flat passage's peak against a constant-speed run
  split    package, then run the scenario through Vehicle.fmu + Track.fmu coupled by a
           master (default recommended scheme; iterative = strong coupling with state
           rollback, prints its fixed-point iterations per step; iterative-three-point =
           the same with the tread input also through three points);
           writes out/<scenario>-split-<scheme>.csv
  convergence  package, then compare every scheme (or the one given) at 312, 156, 78,
           39 us with VehicleTrack.fmu at the same step (default S4)
  ssp      package, then write target/fmu/VehicleTrack-split.ssp";

fn main() -> ExitCode {
    let command = args().nth(1).unwrap_or_default();
    let root = package::workspace_root();
    let adapters = railvti::fmus::adapters();
    let build_fmus = |out: &std::path::Path| {
        platforms().and_then(|platforms| match platforms {
            Some(platforms) => package::package_for(adapters, out, &platforms),
            None => package::package(adapters, out),
        })
    };
    let result = match command.as_str() {
        "xml" => package::write_model_descriptions(adapters, &root.join("modelDescription")),
        "scenarios" => fmu_build::scenarios::write(&root),
        "package" => match option_value("--consist") {
            Ok(Some(file)) => consist_package(&root, &file),
            Ok(None) => build_fmus(&root.join("target").join("fmu")),
            Err(message) => Err(message),
        },
        "run" => build_fmus(&root.join("target").join("fmu"))
            .and_then(|paths| main_job(&root).map(|()| paths)),
        "split" => build_fmus(&root.join("target").join("fmu"))
            .and_then(|paths| split_job(&root).map(|()| paths)),
        "convergence" => build_fmus(&root.join("target").join("fmu"))
            .and_then(|paths| convergence_job(&root).map(|()| paths)),
        "ssp" => build_fmus(&root.join("target").join("fmu")).and_then(|_| {
            let fmu_dir = root.join("target").join("fmu");
            ssp::write_ssp(&fmu_dir, &fmu_dir.join("VehicleTrack-split.ssp")).map(|p| vec![p])
        }),
        _ => Err(USAGE.to_owned()),
    };
    match result {
        Ok(paths) => {
            for path in &paths {
                println!("{}", path.display());
            }
            if paths.is_empty() {
                println!("no FMU is registered in railvti::fmus::adapters()");
            }
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("{message}");
            ExitCode::FAILURE
        }
    }
}
