//! Directional derivatives (FMI 2.0 §2.1.9) through `fmi2GetDirectionalDerivative`: the toy's
//! exact ones, and Track.fmu's against central differences, with RK4 and with the exponential
//! scheme on a moving window.

use std::ptr;

use super::driver::{running, Fmu};
use crate::fmi::exports::*;
use crate::fmi::types::fmi2Status;

#[test]
fn directional_derivative_of_the_toy() {
    let fmu = Fmu::new("ToyOscillator");
    let (spring, force, position) = (fmu.vr("springForce"), fmu.vr("force"), fmu.vr("position"));
    unsafe {
        let mut out = [f64::NAN; 2];
        // Not allowed in instantiated (§4.2.4).
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &1.0, out.as_mut_ptr()),
            fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        // initializationMode: from the simulation the current values would start.
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &2.0, out.as_mut_ptr()),
            fmi2Status::Ok
        );
        assert_eq!(out[0], 2.0);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Status::Ok);
        fmu.run(0, 5, true);
        let unknowns = [spring, position];
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                2,
                &force,
                1,
                &1.0,
                out.as_mut_ptr()
            ),
            fmi2Status::Ok
        );
        assert_eq!(out, [1.0, 0.0]);
        // Refused: unknown is an input or a parameter, known is an output or a parameter,
        // an unknown vr, an Integer, a non-finite seed, NULL arrays.
        let mass = fmu.vr("toy.mass");
        let substeps = fmu.vr("toy.substeps");
        for (unknown, known) in [
            (force, force),
            (mass, force),
            (spring, position),
            (spring, mass),
            (spring, 999),
            (999, force),
            (substeps, force),
            (spring, substeps),
        ] {
            let mut value = 7.0;
            assert_eq!(
                fmi2GetDirectionalDerivative(fmu.c, &unknown, 1, &known, 1, &1.0, &mut value),
                fmi2Status::Error,
                "{unknown} / {known}"
            );
            assert_eq!(value, 7.0, "nothing written on refusal");
        }
        let mut value = 0.0;
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &f64::NAN, &mut value),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, ptr::null(), 1, &force, 1, &1.0, &mut value),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, ptr::null(), &mut value),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &1.0, ptr::null_mut()),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            fmi2Status::Ok
        );
        // No knowns: the derivative along the zero direction.
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                &spring,
                1,
                ptr::null(),
                0,
                ptr::null(),
                &mut value
            ),
            fmi2Status::Ok
        );
        assert_eq!(value, 0.0);
    }
}

/// Track.fmu's exact partial derivatives against central differences through fmi2SetReal /
/// fmi2GetReal (the outputs react to the inputs at once; no step).
#[test]
fn directional_derivatives_of_track_match_finite_differences() {
    check_track_directional_derivatives(&running("Track", 20));
}

/// The same with `solver.method = exponential` and more rail modes than RK4 allows at the
/// default step (70 on 30 sleepers), with the wheels driven along the line so that the window
/// has moved (the outputs are those of the shifted modal state).
#[test]
fn directional_derivatives_of_track_match_finite_differences_with_the_exponential_scheme() {
    let fmu = Fmu::new("Track");
    fmu.small();
    fmu.set_integer("track.modeCount", 70);
    fmu.set_integer("solver.method", 2);
    // Sleeper 40 (24 m) is beyond the first window (sleepers 1-30).
    fmu.set_integer("monitor.sleeper", 40);
    fmu.initialize(1.0);
    let h = 1e-3;
    let speed = fmu.get_real("speed");
    let starts = [
        fmu.get_real("wheel[1].position"),
        fmu.get_real("wheel[2].position"),
    ];
    assert_eq!(fmu.get_real("monitor.padForce"), 0.0);
    // 0.6 s at 70 km/h: 11.7 m, the window moves by some 15 bays.
    for k in 0..600 {
        for (j, start) in starts.iter().enumerate() {
            let position = start + speed * h * k as f64;
            let name = format!("wheel[{}].position", j + 1);
            assert_eq!(fmu.set_real(&name, position), fmi2Status::Ok);
        }
        let status = unsafe { fmi2DoStep(fmu.c, h * k as f64, h, 1) };
        assert_eq!(status, fmi2Status::Ok, "step {k}");
    }
    assert!(
        fmu.get_real("monitor.padForce").abs() > 1.0,
        "sleeper 40 is in the window"
    );
    assert!(fmu.get_real("wheel[1].contactForce") > 5e4);
    check_track_directional_derivatives(&fmu);
}

/// Track.fmu's exact partial derivatives at its current instant against central differences.
fn check_track_directional_derivatives(fmu: &Fmu) {
    let unknowns: Vec<u32> = [
        "wheel[1].contactForce",
        "wheel[1].railDisplacement",
        "wheel[2].contactForce",
        "wheel[2].railDisplacement",
    ]
    .iter()
    .map(|n| fmu.vr(n))
    .collect();
    let knowns = [
        ("wheel[1].treadDisplacement", 1e-9),
        ("wheel[1].position", 1e-6),
        ("wheel[2].treadDisplacement", 1e-9),
        ("wheel[2].position", 1e-6),
        ("speed", 1e-4),
    ];
    let mut checked = 0;
    for (known, epsilon) in knowns {
        let vr = fmu.vr(known);
        let mut exact = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &vr,
                1,
                &1.0,
                exact.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2Status::Ok);
        let read = || -> Vec<f64> {
            let mut out = vec![0.0; unknowns.len()];
            let status =
                unsafe { fmi2GetReal(fmu.c, unknowns.as_ptr(), unknowns.len(), out.as_mut_ptr()) };
            assert_eq!(status, fmi2Status::Ok);
            out
        };
        let value = fmu.get_real(known);
        assert_eq!(fmu.set_real(known, value + epsilon), fmi2Status::Ok);
        let plus = read();
        assert_eq!(fmu.set_real(known, value - epsilon), fmi2Status::Ok);
        let minus = read();
        assert_eq!(fmu.set_real(known, value), fmi2Status::Ok);
        for (i, &unknown) in unknowns.iter().enumerate() {
            let difference = (plus[i] - minus[i]) / (2.0 * epsilon);
            let scale = exact[i].abs().max(difference.abs());
            let tolerance = 1e-5 * scale + 1e-9;
            assert!(
                (exact[i] - difference).abs() <= tolerance,
                "∂{}/∂{known}: exact {} vs difference {}",
                fmu.description.variables[unknown as usize].name,
                exact[i],
                difference
            );
            if exact[i] != 0.0 {
                checked += 1;
            }
        }
    }
    // k_H for each wheel, and the rail-slope terms.
    assert!(checked >= 2, "only {checked} non-zero derivatives");
    // A direction: Σ_j ∂/∂u_j · dv_j.
    let all: Vec<u32> = knowns.iter().map(|(n, _)| fmu.vr(n)).collect();
    let seed = [1.0, 0.0, 2.0, 0.0, 0.0];
    let mut combined = vec![0.0; unknowns.len()];
    let mut parts = [vec![0.0; unknowns.len()], vec![0.0; unknowns.len()]];
    unsafe {
        fmi2GetDirectionalDerivative(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            all.as_ptr(),
            all.len(),
            seed.as_ptr(),
            combined.as_mut_ptr(),
        );
        for (part, k) in parts.iter_mut().zip([0, 2]) {
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &all[k],
                1,
                &1.0,
                part.as_mut_ptr(),
            );
        }
    }
    for i in 0..unknowns.len() {
        assert_eq!(combined[i], parts[0][i] + 2.0 * parts[1][i]);
    }
}
