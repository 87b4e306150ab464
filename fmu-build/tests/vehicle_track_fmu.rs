//! VehicleTrack.fmu through fmi-rs's importer: MODEL.md's static check values and S4 through
//! the FMI interface. Needs `target/fmu/VehicleTrack.fmu` (`fmu-build package`, which the
//! test command runs first).

use std::path::PathBuf;

use fmu_build::package::{validate_fmu, workspace_root};
use fmu_build::simulate::{run_fmu, Instance};
use railvti::fmus::parameters::{start_values, StartValue};
use railvti::model::{Parameters, Scenario};

fn fmu() -> PathBuf {
    let path = workspace_root().join("target/fmu/VehicleTrack.fmu");
    assert!(
        path.exists(),
        "{} is missing: run `cargo run --release -p fmu-build -- package` first",
        path.display()
    );
    path
}

fn assert_rel(name: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = (actual - expected).abs() / expected.abs();
    assert!(
        error <= tolerance,
        "{name}: {actual} against {expected} (relative error {error:.2e})"
    );
}

#[test]
fn archive_validates_with_fmi_rs() {
    assert_eq!(
        validate_fmu(&fmu()).expect("readable"),
        Vec::<String>::new()
    );
}

#[test]
fn static_check_values_through_fmi() {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    // At rest: with speed the moving start adds damper forces to the pad and ballast forces.
    params.speed = 0.0;
    let mut values = start_values(&params);
    values.push(("monitor.sleeper".into(), StartValue::Integer(15)));
    let instance = Instance::load(&fmu(), "statics").expect("loads");
    instance.initialize(0.1, &values).expect("initializes");
    let names = [
        ("wheel[1].contactForce", 102514.5),
        ("wheel[2].contactForce", 102514.5),
        ("wheel[1].bearingForce", 97609.5),
        ("wheel[2].bearingForce", 97609.5),
        ("wheel[1].displacement", 1.21798e-3),
        ("wheel[1].railDisplacement", 1.10642e-3),
        ("bogie.displacement", 1.34177e-3),
        ("carBody.displacement", 32.4897e-3),
        ("monitor.padForce", 50.347e3),
        ("monitor.ballastForce", 63.629e3),
        ("monitor.railDisplacement", 1.16898e-3),
        ("monitor.sleeperDisplacement", 0.74942e-3),
        ("monitor.ballastDisplacement", 0.47278e-3),
    ];
    let vrs: Vec<u32> = names
        .iter()
        .map(|(n, _)| instance.vr(n).expect("declared"))
        .collect();
    let got = instance.get_reals(&vrs).expect("readable");
    for ((name, expected), value) in names.iter().zip(got) {
        assert_rel(name, value, *expected, 1e-4);
    }
}

#[test]
fn s4_through_fmi() {
    let scenario = Scenario::S4;
    let recording = run_fmu(
        &fmu(),
        &start_values(&scenario.parameters()),
        scenario.duration(),
        78e-6,
    )
    .expect("runs");
    let column = |name: &str| recording.column(name).expect("recorded");
    let max = |v: Vec<f64>| v.into_iter().fold(f64::MIN, f64::max);
    let min = |v: Vec<f64>| v.into_iter().fold(f64::MAX, f64::min);
    assert_rel(
        "peak P1",
        max(column("wheel[1].contactForce")),
        221.6e3,
        0.005,
    );
    assert_rel(
        "min P1",
        min(column("wheel[1].contactForce")),
        18.3e3,
        0.005,
    );
    assert_rel(
        "peak P2",
        max(column("wheel[2].contactForce")),
        127.1e3,
        0.005,
    );
    assert_rel(
        "peak F1",
        max(column("wheel[1].bearingForce")),
        145.3e3,
        0.005,
    );
    assert_rel(
        "peak w_w1",
        max(column("wheel[1].displacement")),
        2.056e-3,
        0.005,
    );
    let end = recording.times.last().copied().unwrap_or(0.0);
    assert!((end - 0.25).abs() < 1e-12, "ends at {end}");
}
