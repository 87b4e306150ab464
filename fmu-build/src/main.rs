//! `fmu-build xml | package | run`: generates the model descriptions, packages the FMUs.

use std::process::ExitCode;

use fmu_build::{main_job, package};
use railvti::model::Scenario;

/// `run [scenario] [step]`.
fn main_job(root: &std::path::Path) -> Result<(), String> {
    let mut args = std::env::args().skip(2);
    let scenario = match args.next() {
        Some(name) => Scenario::from_name(&name).ok_or(format!("unknown scenario {name}"))?,
        None => Scenario::S1,
    };
    let step = match args.next() {
        Some(text) => text
            .parse::<f64>()
            .ok()
            .filter(|h| h.is_finite() && *h > 0.0)
            .ok_or(format!("bad communication step {text}"))?,
        None => 78e-6,
    };
    let fmu = root.join("target").join("fmu").join("VehicleTrack.fmu");
    let start = std::time::Instant::now();
    let (table, csv) = main_job::run(scenario, &fmu, step, &root.join("out"))?;
    println!(
        "\n{} through {} at a communication step of {} s ({:.2} s wall):\n\n{table}\ntime histories: {}\n",
        scenario.name(),
        fmu.display(),
        step,
        start.elapsed().as_secs_f64(),
        csv.display()
    );
    Ok(())
}

const USAGE: &str = "usage: fmu-build <xml | package | run [S1|S2|S3|S4] [step_s]>
  xml      write modelDescription/<ModelIdentifier>.xml for every FMU
  package  build the release binary and write target/fmu/<ModelIdentifier>.fmu
  run      package, then run a MODEL.md scenario (default S1, step 78 us) through
           target/fmu/VehicleTrack.fmu; prints a table, writes out/<scenario>.csv";

fn main() -> ExitCode {
    let command = std::env::args().nth(1).unwrap_or_default();
    let root = package::workspace_root();
    let adapters = railvti::fmus::adapters();
    let result = match command.as_str() {
        "xml" => package::write_model_descriptions(adapters, &root.join("modelDescription")),
        "package" => package::package(adapters, &root.join("target").join("fmu")),
        "run" => package::package(adapters, &root.join("target").join("fmu"))
            .and_then(|paths| main_job(&root).map(|()| paths)),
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
