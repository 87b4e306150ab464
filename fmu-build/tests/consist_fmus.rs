//! FMUs of consist files (`fmu-build package --consist`), written into a temporary folder with
//! the release binary the suite built (`cargo run --release -p fmu-build -- package`) and
//! driven through real importers: MODEL.md's W2 through the 3-wagon FMU, W1 through a 1-wagon
//! consist FMU beside WagonTrack.fmu in the same process, and the refusals of an archive whose
//! consist file is missing, corrupt, invalid or another consist's.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use fmi_rs::fmi2::log::Logger;
use fmi_rs::fmi2::types::fmi2Status;
use fmi_rs::fmi2::{CS, FMU2};
use fmu_build::importer::CsFmu;
use fmu_build::package::{self, host_platform, write_archives, write_fmu_with_resources};
use railvti::fmi::FmuAdapter;
use railvti::fmus::consist_file::ConsistFile;
use railvti::fmus::consist_fmus::consist_adapters;
use railvti::model::WagonScenario;

/// The tolerance of MODEL.md's check values in tests/model_wagons.rs (relative).
const CHECK_TOLERANCE: f64 = 0.005;

const THREE_WAGONS: &str = include_str!("../../examples/consists/three_wagons.toml");

/// W1's setup as a consist file: one default wagon, S4's flat on wheel 1, fixed rail of
/// N = K = 150, front wheel at 30 m, 27 km/h.
const ONE_WAGON: &str = "name = \"OneWagon\"\ninitialPosition = 30.0\nspeed = 7.5\n\
    [track]\ntravelling = false\nsleeperCount = 150\nmodeCount = 150\n\
    [[cars]]\n[[cars.flats]]\nwheel = 1\ndepth = 1e-3\nlength = 0.0528\nposition = 0.5\n";

/// The release binary of this host (built by the packaging step of the suite).
fn release_library() -> PathBuf {
    let library = package::workspace_root()
        .join("target/release")
        .join(host_platform().library);
    assert!(
        library.is_file(),
        "{} is missing: run `cargo run --release -p fmu-build -- package` first",
        library.display()
    );
    library
}

/// A folder of this test run under target/.
fn scratch(name: &str) -> PathBuf {
    let dir = package::workspace_root()
        .join("target/consist-fmus")
        .join(format!("{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The three FMUs of the consist file `text`, packaged as `fmu-build package --consist` does,
/// and WagonTrack.fmu beside them, once for all tests.
fn packaged(text: &str) -> Vec<PathBuf> {
    let consist = ConsistFile::parse(text).unwrap_or_else(|e| panic!("{e}"));
    let adapters = consist_adapters(&consist);
    let adapters: Vec<&dyn FmuAdapter> = adapters.iter().map(|a| a.as_ref()).collect();
    write_archives(
        &adapters,
        &[(host_platform(), release_library())],
        &scratch("archives"),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn archives() -> &'static (Vec<PathBuf>, Vec<PathBuf>, PathBuf) {
    static ARCHIVES: OnceLock<(Vec<PathBuf>, Vec<PathBuf>, PathBuf)> = OnceLock::new();
    ARCHIVES.get_or_init(|| {
        let wagon_track = railvti::fmus::consist_track::WagonTrack;
        let whole = write_archives(
            &[&wagon_track],
            &[(host_platform(), release_library())],
            &scratch("builtin"),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        (
            packaged(THREE_WAGONS),
            packaged(ONE_WAGON),
            whole[0].clone(),
        )
    })
}

/// Every wheel's contact force at each step, with the static loads, run for `duration`.
struct Run {
    static_loads: Vec<f64>,
    forces: Vec<Vec<f64>>,
}

struct Driven {
    fmu: CsFmu,
    forces: Vec<u32>,
    run: Run,
}

impl Driven {
    fn new(
        path: &Path,
        name: &str,
        values: &[(String, railvti::fmus::parameters::StartValue)],
    ) -> Driven {
        let fmu = CsFmu::load(path, name).unwrap_or_else(|e| panic!("{e}"));
        fmu.initialize(WagonScenario::W2.duration(), values)
            .unwrap_or_else(|e| panic!("{e}"));
        let wheels = (1..)
            .take_while(|j| fmu.has(&format!("wheel[{j}].contactForce")))
            .count();
        let vrs = |field: &str| {
            let names: Vec<String> = (1..=wheels)
                .map(|j| format!("wheel[{j}].{field}"))
                .collect();
            fmu.vrs(&names).unwrap()
        };
        let (forces, loads) = (vrs("contactForce"), vrs("staticLoad"));
        let static_loads = fmu.get_reals(&loads).unwrap();
        let first = fmu.get_reals(&forces).unwrap();
        Driven {
            fmu,
            forces,
            run: Run {
                static_loads,
                forces: vec![first],
            },
        }
    }

    fn step(&mut self, time: f64, step: f64) {
        self.fmu
            .do_step(time, step)
            .unwrap_or_else(|e| panic!("{e}"));
        self.run
            .forces
            .push(self.fmu.get_reals(&self.forces).unwrap());
    }

    /// Peak and minimum of wheel `j` (1-based).
    fn extremes(&self, j: usize) -> (f64, f64) {
        let column = self.run.forces.iter().map(|f| f[j - 1]);
        (
            column.clone().fold(f64::MIN, f64::max),
            column.fold(f64::MAX, f64::min),
        )
    }
}

fn assert_rel(name: &str, actual: f64, expected: f64) {
    let error = (actual - expected).abs() / expected.abs();
    eprintln!(
        "{name}: {actual:.2} against {expected:.2} ({:+.4} %)",
        100.0 * (actual - expected) / expected
    );
    assert!(
        error <= CHECK_TOLERANCE,
        "{name}: {actual} against {expected} ({:.3} %)",
        error * 100.0
    );
}

/// W2 through ThreeWagons.fmu at its start values (the file's), and W1 through OneWagon.fmu
/// and WagonTrack.fmu set to W1's fixed rail, stepped in turn in one process: each instance
/// gives its own consist's results, and the two of one wagon agree bit for bit.
#[test]
fn w2_and_w1_through_consist_fmus_side_by_side_in_one_process() {
    let (three, one, wagon_track) = archives();
    let fixed_rail = vec![(
        "track.travelling".to_owned(),
        railvti::fmus::parameters::StartValue::Boolean(false),
    )];
    let mut fmus = [
        Driven::new(&three[0], "three", &[]),
        Driven::new(&one[0], "one", &[]),
        Driven::new(wagon_track, "builtin", &fixed_rail),
    ];
    let step = 78e-6;
    let steps = (WagonScenario::W2.duration() / step).round() as usize;
    for n in 0..steps {
        for fmu in &mut fmus {
            fmu.step(n as f64 * step, step);
        }
    }
    let [three, one, builtin] = &fmus;
    assert_eq!(three.run.static_loads.len(), 12);
    for (j, load) in three
        .run
        .static_loads
        .iter()
        .chain(&one.run.static_loads)
        .enumerate()
    {
        assert!((load - 102_514.5).abs() < 0.1, "static load {j}: {load} N");
    }
    // MODEL.md W2.
    let (peak_7, min_7) = three.extremes(7);
    assert_rel("W2 peak P7", peak_7, 181.51e3);
    assert_rel("W2 min P7", min_7, 16.41e3);
    assert_rel("W2 peak P8", three.extremes(8).0, 130.06e3);
    assert_rel("W2 peak P9", three.extremes(9).0, 105.02e3);
    assert_rel("W2 peak P10", three.extremes(10).0, 104.19e3);
    for j in [1, 2, 3, 4, 5, 6, 11, 12] {
        assert!(
            three.extremes(j).0 <= 103.0e3,
            "W2 wheel {j}: {}",
            three.extremes(j).0
        );
    }
    // MODEL.md W1 (over 0.3 s rather than 0.25 s: the impact is at 0.0726 s).
    let (peak_1, min_1) = one.extremes(1);
    assert_rel("W1 peak P1", peak_1, 221.61e3);
    assert_rel("W1 min P1", min_1, 18.27e3);
    assert_rel("W1 peak P2", one.extremes(2).0, 127.16e3);
    assert_eq!(
        one.run.forces, builtin.run.forces,
        "OneWagon.fmu against WagonTrack.fmu"
    );
}

#[derive(Default)]
struct Recorder {
    messages: Mutex<Vec<String>>,
}

impl Logger for Recorder {
    fn log_call(&self, _status: fmi2Status, _message: &str) {}
    fn log_message(&self, status: fmi2Status, _category: &str, message: &str) {
        if let Ok(mut messages) = self.messages.lock() {
            messages.push(format!("{status:?}: {message}"));
        }
    }
}

/// ThreeWagons.fmu's description with `resources` instead of its consist file: fmi2Instantiate
/// returns NULL and logs an error that contains each of `expected`.
fn refused(case: &str, resources: &[(String, Vec<u8>)], expected: &[&str]) {
    let consist = ConsistFile::parse(THREE_WAGONS).unwrap();
    let adapters = consist_adapters(&consist);
    let description = adapters[0].description();
    let archive = write_fmu_with_resources(
        description,
        &[(host_platform(), release_library())],
        resources,
        &scratch(case),
    )
    .unwrap();
    let builder = fmi_rs::fmi2::builder::FMU2Builder::new(&archive).unwrap();
    let recorder = Arc::new(Recorder::default());
    let fmu = FMU2::<CS>::new(
        builder.unzipdir.path(),
        &description.model_identifier,
        case,
        &description.guid(),
        false,
        false,
        false,
        recorder.clone(),
        false,
    );
    assert!(fmu.is_err(), "{case}: instantiated");
    let log = recorder.messages.lock().unwrap().join("\n");
    eprintln!("{case}: {log}");
    assert!(
        log.contains("Error: fmi2Instantiate: fmuGUID"),
        "{case}: {log}"
    );
    for text in expected {
        assert!(log.contains(text), "{case}: {text:?} not in {log}");
    }
}

fn consist_file(text: &str) -> Vec<(String, Vec<u8>)> {
    vec![("consist.toml".to_owned(), text.as_bytes().to_vec())]
}

#[test]
fn a_missing_corrupt_invalid_or_foreign_consist_file_is_refused_naming_it() {
    let guid = consist_adapters(&ConsistFile::parse(THREE_WAGONS).unwrap())[0]
        .description()
        .guid();
    refused(
        "missing",
        &[],
        &["resources/consist.toml is missing", &guid],
    );
    refused(
        "corrupt",
        &consist_file("name = \"ThreeWagons\"\n[[cars]\n"),
        &["resources/consist.toml: line 2", &guid],
    );
    refused(
        "invalid",
        &consist_file(&THREE_WAGONS.replace("depth = 0.4e-3", "depth = -0.4e-3")),
        &["resources/consist.toml: wheel[7].flat[1].depth", &guid],
    );
    refused(
        "foreign",
        &consist_file(&THREE_WAGONS.replace("depth = 0.4e-3", "depth = 0.5e-3")),
        &["do not belong together", &guid],
    );
}
