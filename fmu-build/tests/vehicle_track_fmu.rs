//! VehicleTrack.fmu through the FMI interface: MODEL.md's static check values and S4 through our
//! importer (fmu-build's `CsFmu`), and S4 through fmi-rs's own co-simulation importer as an
//! independent client. Needs `target/fmu/VehicleTrack.fmu` (`fmu-build package`, which the test
//! command runs first).

use std::path::PathBuf;

use fmi_rs::fmi2::builder::FMU2Builder;
use fmi_rs::fmi2::types::fmi2Status;
use fmu_build::package::{validate_fmu, workspace_root};
use fmu_build::settings::communication_steps;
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

/// S4 through fmi-rs's own importer (`FMU2<CS>`: its loader, its calls, its logger, and the value
/// references of its own parse of the XML), a client independent of ours: every output at every
/// communication point equals our importer's run bit for bit, and the peaks are MODEL.md's S4
/// check values.
#[test]
fn s4_through_fmi_rs_own_importer_equals_ours() {
    let scenario = Scenario::S4;
    let (stop, step) = (scenario.duration(), 78e-6);
    let ours = run_fmu(&fmu(), &start_values(&scenario.parameters()), stop, step).expect("runs");

    let builder = FMU2Builder::new(&fmu()).expect("unpacks and parses");
    let variables = &builder.model_description.modelVariables;
    let vr = |name: &str| {
        variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.valueReference)
            .unwrap_or_else(|| panic!("{name} is not in fmi-rs's parse"))
    };
    let fmu = builder.instantiate_cs("s4 fmi-rs").expect("instantiates");
    let ok = |status: fmi2Status, what: &str| assert!(status == fmi2Status::Ok, "{what} failed");
    ok(
        fmu.setupExperiment(None, 0.0, Some(stop)),
        "fmi2SetupExperiment",
    );
    for (name, value) in start_values(&scenario.parameters()) {
        let status = match value {
            StartValue::Real(x) => fmu.setReal(&[vr(&name)], &[x]),
            StartValue::Integer(i) => fmu.setInteger(&[vr(&name)], &[i]),
            StartValue::Boolean(b) => fmu.setBoolean(&[vr(&name)], &[i32::from(b)]),
        };
        ok(status, &name);
    }
    ok(fmu.enterInitializationMode(), "fmi2EnterInitializationMode");
    ok(fmu.exitInitializationMode(), "fmi2ExitInitializationMode");
    let outputs: Vec<u32> = ours.names.iter().map(|n| vr(n)).collect();
    let mut row = vec![0.0; outputs.len()];
    ok(fmu.getReal(&outputs, &mut row), "fmi2GetReal");
    assert_eq!(row, ours.rows[0], "initial outputs");
    for (k, (time, h)) in communication_steps(stop, step).into_iter().enumerate() {
        ok(fmu.doStep(time, h, i32::from(true)), "fmi2DoStep");
        ok(fmu.getReal(&outputs, &mut row), "fmi2GetReal");
        assert_eq!(row, ours.rows[k + 1], "outputs at t = {}", time + h);
    }
    ok(fmu.terminate(), "fmi2Terminate");
    let column = |name: &str| ours.column(name).expect("recorded");
    let peak = column("wheel[1].contactForce")
        .into_iter()
        .fold(f64::MIN, f64::max);
    assert_rel("peak P1", peak, 221.6e3, 0.005);
    assert_eq!(ours.rows.len(), communication_steps(stop, step).len() + 1);
}
