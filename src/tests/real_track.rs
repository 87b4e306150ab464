//! The real track through the FMU variables (MODEL.md "Real track", "Support defects"): the
//! generated profile's `wheel[j].railProfile` against the library, through a saved and
//! restored FMU state; R2 through `wheel[1].polygon[1].*`; R3 through `track.defect[1].*`;
//! bad values refused by `fmi2ExitInitializationMode` or by the set call.

use super::driver::Fmu;
use crate::fmi::exports::*;
use crate::fmi::types::fmi2Status;
use crate::model::rail_profile::{RailProfile, Spectrum, SpectrumSettings};

const STEP: f64 = 78e-6;

fn start(fmu: &Fmu) -> fmi2Status {
    unsafe {
        assert_eq!(
            fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 1.0),
            fmi2Status::Ok
        );
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        fmi2ExitInitializationMode(fmu.c)
    }
}

fn step(fmu: &Fmu, n: usize, h: f64) {
    let status = unsafe { fmi2DoStep(fmu.c, n as f64 * h, h, 1) };
    assert_eq!(status, fmi2Status::Ok, "step {n}");
}

/// `wheel[j].railProfile` of every FMU that holds a track is the library's η at
/// `wheel[j].position`, bit for bit, and a restored FMU state continues with the same bits.
#[test]
fn rail_profile_outputs_are_the_librarys_profile() {
    let mut reference =
        RailProfile::from_settings(None, Some(SpectrumSettings::new(Spectrum::Fra3, 4)), 1.5)
            .expect("valid");
    for model in ["VehicleTrack", "Track", "WagonTrack", "Track4"] {
        let fmu = Fmu::new(model);
        let wheels = (1..=4)
            .filter(|j| fmu.has(&format!("wheel[{j}].railProfile")))
            .count();
        assert!(wheels >= 2, "{model}");
        let ports = fmu.has("wheel[1].treadDisplacement");
        fmu.set_integer("track.profile.spectrum", 3);
        fmu.set_integer("track.profile.seed", 4);
        assert_eq!(fmu.set_real("track.profile.scale", 1.5), fmi2Status::Ok);
        assert_eq!(start(&fmu), fmi2Status::Ok, "{model}");
        let h = 1e-3;
        let mut saved = None;
        let mut trace = Vec::new();
        for n in 0..200 {
            if n == 100 {
                saved = Some(fmu.get_state());
            }
            step(&fmu, n, h);
            if ports {
                // A track's wheels move with the speed input; their positions are its inputs.
                for j in 1..=wheels {
                    let x = fmu.get_real(&format!("wheel[{j}].position"));
                    let next = x + 19.444 * h;
                    assert_eq!(
                        fmu.set_real(&format!("wheel[{j}].position"), next),
                        fmi2Status::Ok
                    );
                }
            }
            let mut values = Vec::new();
            for j in 1..=wheels {
                let x = fmu.get_real(&format!("wheel[{j}].position"));
                let eta = fmu.get_real(&format!("wheel[{j}].railProfile"));
                reference.prepare(x - 1.0, x + 1.0);
                assert_eq!(eta.to_bits(), reference.eta(x).to_bits(), "{model} at {x}");
                values.push(eta.to_bits());
                values.push(fmu.get_real(&format!("wheel[{j}].contactForce")).to_bits());
            }
            trace.push(values);
        }
        assert!(
            trace.iter().any(|v| f64::from_bits(v[0]).abs() > 1e-5),
            "{model}"
        );
        let state = saved.expect("saved");
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        if !ports {
            for (n, expected) in trace.iter().enumerate().skip(100) {
                step(&fmu, n, h);
                let again: Vec<u64> = (1..=wheels)
                    .flat_map(|j| {
                        [
                            fmu.get_real(&format!("wheel[{j}].railProfile")).to_bits(),
                            fmu.get_real(&format!("wheel[{j}].contactForce")).to_bits(),
                        ]
                    })
                    .collect();
                assert_eq!(&again, expected, "{model}, restored, step {n}");
            }
        }
        fmu.free_state(state);
    }
}

/// MODEL.md R2 through `wheel[1].polygon[1].*` of VehicleTrack (the tolerance of the
/// library's check: 15 N).
#[test]
fn r2_through_the_polygon_variables() {
    let fmu = Fmu::new("VehicleTrack");
    for m in 1..=3 {
        assert_eq!(
            fmu.set_real(&format!("wheel[2].flat[{m}].depth"), 0.0),
            fmi2Status::Ok
        );
    }
    fmu.set_integer("wheel[1].polygon[1].order", 10);
    assert_eq!(
        fmu.set_real("wheel[1].polygon[1].amplitude", 0.05e-3),
        fmi2Status::Ok
    );
    assert_eq!(start(&fmu), fmi2Status::Ok);
    let (mut low, mut high, mut rear) = (f64::MAX, f64::MIN, f64::MIN);
    for n in 0..(0.3 / STEP) as usize {
        step(&fmu, n, STEP);
        if (n + 1) as f64 * STEP >= 0.1 {
            let p1 = fmu.get_real("wheel[1].contactForce");
            (low, high) = (low.min(p1), high.max(p1));
            rear = rear.max(fmu.get_real("wheel[2].contactForce"));
        }
    }
    for (name, value, expected) in [
        ("minimum P_1", low, 92.88e3),
        ("peak P_1", high, 112.18e3),
        ("peak P_2", rear, 106.94e3),
    ] {
        assert!((value - expected).abs() <= 15.0, "{name}: {value} N");
    }
}

/// MODEL.md R3 (2 mm gap) through `track.defect[1].*` of VehicleTrack: pad 30 carries at most
/// 0.07 kN, pad 31 peaks at 73.59 kN (15 N, as the library's check).
#[test]
fn r3_through_the_defect_variables() {
    let mut peaks = Vec::new();
    for sleeper in [30, 31] {
        let fmu = Fmu::new("VehicleTrack");
        for m in 1..=3 {
            assert_eq!(
                fmu.set_real(&format!("wheel[2].flat[{m}].depth"), 0.0),
                fmi2Status::Ok
            );
        }
        fmu.set_integer("track.defect[1].sleeper", 30);
        assert_eq!(fmu.set_real("track.defect[1].gap", 2e-3), fmi2Status::Ok);
        fmu.set_integer("monitor.sleeper", sleeper);
        assert_eq!(start(&fmu), fmi2Status::Ok);
        let mut peak = f64::MIN;
        for n in 0..(0.7 / STEP).round() as usize {
            step(&fmu, n, STEP);
            peak = peak.max(fmu.get_real("monitor.padForce"));
        }
        peaks.push(peak);
    }
    assert!(peaks[0] <= 0.07e3 + 15.0, "pad 30: {} N", peaks[0]);
    assert!((peaks[1] - 73.59e3).abs() <= 15.0, "pad 31: {} N", peaks[1]);
}

/// A value the model cannot use fails `fmi2ExitInitializationMode` (the library names the
/// parameter, tests/model_profile.rs); one outside the variable's declared range or
/// enumeration is refused by the set call itself.
#[test]
fn bad_real_track_values_are_refused() {
    for model in ["VehicleTrack", "Track"] {
        for (name, value) in [
            ("track.profile.scale", -1.0),
            ("track.profile.minWavelength", 1e-3),
            ("track.defect[1].gap", -1e-3),
            ("track.defect[2].padStiffnessFactor", -2.0),
        ] {
            let fmu = Fmu::new(model);
            fmu.set_integer("track.defect[1].sleeper", 40);
            fmu.set_integer("track.defect[2].sleeper", 41);
            assert_eq!(fmu.set_real(name, value), fmi2Status::Ok, "{name}");
            assert_eq!(start(&fmu), fmi2Status::Error, "{model}: {name} = {value}");
        }
        let fmu = Fmu::new(model);
        let vr = fmu.vr("track.profile.spectrum");
        assert_eq!(
            unsafe { fmi2SetInteger(fmu.c, &vr, 1, &9) },
            fmi2Status::Error
        );
    }
    let fmu = Fmu::new("Vehicle");
    let vr = fmu.vr("wheel[1].polygon[1].order");
    assert_eq!(
        unsafe { fmi2SetInteger(fmu.c, &vr, 1, &0) },
        fmi2Status::Error
    );
    assert_eq!(
        fmu.set_real("wheel[1].polygon[1].amplitude", 0.1),
        fmi2Status::Ok
    );
    assert_eq!(start(&fmu), fmi2Status::Error);
}
