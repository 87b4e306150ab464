//! End to end: build the binary with the toy oscillator, package it, validate the archive
//! and drive it through fmi-rs's importer (dlopen, the host's logger, every call in C).

use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::{fmi2Status, fmi2StatusKind};
use fmi_rs::fmi2::{CS, FMU2};
use fmu_build::package;
use railvti::fmi::FmuAdapter;
use railvti::fmus::toy::{ToyOscillator, PANICKING_FORCE};

/// Built once for all tests of this file (a separate target directory: the outer cargo
/// holds the lock of the main one).
fn toy_fmu() -> &'static PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let target = package::workspace_root().join("target").join("toy-fmu");
        let library = package::build_library(false, &["toy-fmu"], Some(&target))
            .unwrap_or_else(|e| panic!("{e}"));
        package::write_fmu(ToyOscillator.description(), &library, &target)
            .unwrap_or_else(|e| panic!("{e}"))
    })
}

#[derive(Default)]
struct Recorder {
    messages: Mutex<Vec<(fmi2Status, String, String)>>,
}

impl Logger for Recorder {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}
    fn log_message(&self, status: fmi2Status, category: &str, message: &str) {
        if let Ok(mut messages) = self.messages.lock() {
            messages.push((status, category.to_owned(), message.to_owned()));
        }
    }
}

impl Recorder {
    fn text(&self) -> String {
        self.messages
            .lock()
            .map(|m| {
                m.iter()
                    .map(|(s, c, t)| format!("{s:?} [{c}] {t}"))
                    .collect::<Vec<_>>()
                    .join("\n")
            })
            .unwrap_or_default()
    }
}

fn instantiate(
    name: &str,
    guid: &str,
    logging_on: bool,
) -> (Result<Arc<FMU2<CS>>, String>, Arc<Recorder>, FMU2Builder) {
    let builder = FMU2Builder::new(toy_fmu()).unwrap();
    let recorder = Arc::new(Recorder::default());
    let fmu = FMU2::<CS>::new(
        builder.unzipdir.path(),
        "ToyOscillator",
        name,
        guid,
        false,
        logging_on,
        false,
        recorder.clone(),
        false,
    )
    .map_err(|e| e.to_string());
    (fmu, recorder, builder)
}

fn vr(name: &str) -> u32 {
    ToyOscillator.description().index_of(name).unwrap() as u32
}

#[test]
fn archive_is_valid_and_complete() {
    let problems = package::validate_fmu(toy_fmu()).unwrap();
    assert_eq!(problems, Vec::<String>::new());
    let file = std::fs::File::open(toy_fmu()).unwrap();
    let archive = zip::ZipArchive::new(file).unwrap();
    let names: Vec<String> = archive
        .file_names()
        .map(|name| name.map(|n| n.into_owned()))
        .collect::<Result<_, _>>()
        .unwrap();
    for expected in [
        "modelDescription.xml",
        "binaries/linux64/ToyOscillator.so",
        "documentation/index.html",
        "documentation/licenses/LICENSE-MIT.txt",
        "documentation/licenses/LICENSE-APACHE.txt",
        "resources/",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "{expected} in {names:?}"
        );
    }
    assert!(names.iter().all(|n| !n.contains('\\')));
}

#[test]
fn simulates_through_a_real_importer() {
    let builder = FMU2Builder::new(toy_fmu()).unwrap();
    let fmu = builder.instantiate_cs("oscillator").unwrap();
    assert_eq!(fmu.getVersion(), "2.0");
    assert_eq!(fmu.getTypesPlatform(), "default");
    assert_eq!(fmu.setupExperiment(None, 0.0, Some(1.0)), fmi2Status::Ok);
    assert_eq!(fmu.setReal(&[vr("toy.mass")], &[2.0]), fmi2Status::Ok);
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    let mut values = [0.0; 2];
    assert_eq!(
        fmu.getReal(&[vr("position"), vr("toy.period")], &mut values),
        fmi2Status::Ok
    );
    assert_eq!(values[0], 0.01);
    assert!((values[1] - 2.0 * std::f64::consts::PI * (2.0f64 / 100.0).sqrt()).abs() < 1e-12);
    let mut time = 0.0;
    for _ in 0..200 {
        assert_eq!(fmu.doStep(time, 5e-3, 1), fmi2Status::Ok);
        time += 5e-3;
    }
    let mut last = 0.0;
    assert_eq!(
        fmu.getRealStatus(&fmi2StatusKind::LastSuccessfulTime, &mut last),
        fmi2Status::Ok
    );
    assert_eq!(last, time);
    // Past the stop time of 1 s.
    assert_eq!(fmu.doStep(time, 0.5, 1), fmi2Status::Error);
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
}

#[test]
fn wrong_guid_gives_null_and_a_log_line() {
    let (fmu, recorder, _dir) = instantiate("x", "{00000000-0000-0000-0000-000000000000}", false);
    assert!(fmu.is_err());
    assert!(
        recorder.text().contains("matches no model"),
        "{}",
        recorder.text()
    );
}

#[test]
fn calls_out_of_state_and_bad_values_are_logged_errors() {
    let guid = ToyOscillator.description().guid();
    let (fmu, recorder, _dir) = instantiate("%s%n%s%n", &guid, false);
    let fmu = fmu.unwrap();
    assert_eq!(fmu.doStep(0.0, 1e-3, 1), fmi2Status::Error);
    assert_eq!(
        fmu.setInteger(&[vr("toy.substeps")], &[1_000_000_000]),
        fmi2Status::Error
    );
    assert_eq!(
        fmu.setReal(&[vr("toy.mass")], &[f64::NAN]),
        fmi2Status::Error
    );
    assert_eq!(fmu.setReal(&[4711], &[1.0]), fmi2Status::Error);
    let text = recorder.text();
    assert!(
        text.contains("fmi2DoStep is not allowed in state instantiated"),
        "{text}"
    );
    assert!(
        text.contains("toy.substeps (value reference 3): 1000000000 is outside [1, 1000]"),
        "{text}"
    );
    assert!(
        text.contains("toy.mass (value reference 0): NaN is not a finite number"),
        "{text}"
    );
    assert!(text.contains("unknown Real value reference 4711"), "{text}");
    assert!(
        text.lines()
            .all(|l| l.starts_with("fmi2Error [logStatusError]")),
        "{text}"
    );
    // A panic inside the model is an fmi2Error with a log line, not a crash.
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    assert_eq!(
        fmu.setReal(&[vr("force")], &[PANICKING_FORCE]),
        fmi2Status::Ok
    );
    assert_eq!(fmu.doStep(0.0, 1e-3, 1), fmi2Status::Error);
    assert!(recorder
        .text()
        .contains("internal error: the toy panics on purpose"));
    assert_eq!(fmu.reset(), fmi2Status::Ok);
}

#[test]
fn debug_logging_follows_the_categories() {
    let guid = ToyOscillator.description().guid();
    let (fmu, recorder, _dir) = instantiate("logged", &guid, true);
    let fmu = fmu.unwrap();
    assert!(recorder
        .text()
        .contains("[logEvents] fmi2Instantiate: instance of ToyOscillator created"));
    assert_eq!(fmu.enterInitializationMode(), fmi2Status::Ok);
    assert!(recorder.text().contains("entered initialization mode"));
    assert_eq!(fmu.exitInitializationMode(), fmi2Status::Ok);
    let before = recorder.text().lines().count();
    assert_eq!(fmu.terminate(), fmi2Status::Ok);
    assert!(recorder.text().lines().count() > before);
}
