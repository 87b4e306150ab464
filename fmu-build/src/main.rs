//! `fmu-build xml | package | run`: generates the model descriptions, packages the FMUs.

use std::process::ExitCode;

use fmu_build::package;

const USAGE: &str = "usage: fmu-build <xml | package | run>
  xml      write modelDescription/<ModelIdentifier>.xml for every FMU
  package  build the release binary and write target/fmu/<ModelIdentifier>.fmu
  run      run the main simulation job";

fn main() -> ExitCode {
    let command = std::env::args().nth(1).unwrap_or_default();
    let root = package::workspace_root();
    let adapters = railvti::fmus::adapters();
    let result = match command.as_str() {
        "xml" => package::write_model_descriptions(adapters, &root.join("modelDescription")),
        "package" => package::package(adapters, &root.join("target").join("fmu")),
        "run" => Err("fmu-build run: not yet available".to_owned()),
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
