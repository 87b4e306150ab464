//! fmi2Reset (FMI 2.0 §2.1.6) repeats a run from the start values, and the published outputs
//! never carry a sign on zero.

use super::driver::Fmu;
use crate::fmi::exports::*;
use crate::fmi::types::fmi2Status;
use crate::fmi::Causality;

// ---- fmi2Reset -------------------------------------------------------------------------------

#[test]
fn reset_returns_to_start_values_and_repeats_the_run() {
    let fmu = Fmu::new("VehicleTrack");
    let start_values: Vec<(u32, f64)> = fmu.inputs();
    let run = |fmu: &Fmu| {
        fmu.small();
        fmu.initialize(1.0);
        fmu.run(0, 50, true)
    };
    let first = run(&fmu);
    unsafe {
        assert_eq!(fmi2Terminate(fmu.c), fmi2Status::Ok);
        assert_eq!(fmi2Reset(fmu.c), fmi2Status::Ok);
        // Instantiated: values are not readable, experiment set-up is allowed again.
        let mut x = 0.0;
        assert_eq!(
            fmi2GetReal(fmu.c, &fmu.vr("speed"), 1, &mut x),
            fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        for (vr, start) in &start_values {
            let mut value = f64::NAN;
            assert_eq!(fmi2GetReal(fmu.c, vr, 1, &mut value), fmi2Status::Ok);
            assert_eq!(value, *start);
        }
        // The small sizes set before the first run are gone too.
        let mut sleepers = 0;
        assert_eq!(
            fmi2GetInteger(fmu.c, &fmu.vr("track.sleeperCount"), 1, &mut sleepers),
            fmi2Status::Ok
        );
        assert_ne!(sleepers, 30);
        assert_eq!(fmi2Reset(fmu.c), fmi2Status::Ok);
    }
    let second = run(&fmu);
    assert!(first == second, "the run after fmi2Reset differs");
}

// ---- outputs are never -0 ---------------------------------------------------------------------

/// Every Real output and calculated parameter: a zero is +0, never -0 (a `-0` in a CSV or a
/// plot label reads as a sign that is not there). At rest without flats, where most zeros are.
#[test]
fn outputs_are_never_negative_zero() {
    let mut zeros = 0;
    for model in ["VehicleTrack", "Vehicle", "Track"] {
        let fmu = Fmu::new(model);
        fmu.small();
        assert_eq!(fmu.set_real("speed", 0.0), fmi2Status::Ok);
        for wheel in 1..=2 {
            let name = format!("wheel[{wheel}].flat[1].depth");
            if fmu.has(&name) {
                assert_eq!(fmu.set_real(&name, 0.0), fmi2Status::Ok);
            }
        }
        fmu.initialize(1.0);
        let computed: Vec<u32> = fmu
            .real_vrs()
            .into_iter()
            .filter(|&vr| {
                matches!(
                    fmu.description.variables[vr as usize].causality,
                    Causality::Output | Causality::CalculatedParameter
                )
            })
            .collect();
        for step in 0..5 {
            if step > 0 {
                let status = unsafe { fmi2DoStep(fmu.c, (step - 1) as f64 * 1e-3, 1e-3, 1) };
                assert_eq!(status, fmi2Status::Ok, "{model}");
            }
            for &vr in &computed {
                let value = fmu.get_real(&fmu.description.variables[vr as usize].name);
                let name = &fmu.description.variables[vr as usize].name;
                assert!(
                    !(value == 0.0 && value.is_sign_negative()),
                    "{model}: {name} is -0 after {step} steps"
                );
                zeros += usize::from(value == 0.0);
            }
        }
    }
    assert!(zeros > 0, "no zero output to check");
}
