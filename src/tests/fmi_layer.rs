//! Tests of the FMI layer on the toy oscillator, through the exported C functions.

use std::ffi::CString;
use std::ptr;

use super::driver::NO_LOGGER;
use crate::fmi::exports::*;
use crate::fmi::types::{fmi2Component, fmi2Status};
use crate::fmi::FmuAdapter;
use crate::fmi2Instantiate;
use crate::fmus::toy::{ToyOscillator, FAILING_FORCE, PANICKING_FORCE};

fn toy() -> &'static crate::fmi::FmuDescription {
    ToyOscillator.description()
}

fn vr(name: &str) -> u32 {
    toy().index_of(name).map(|i| i as u32).unwrap_or(u32::MAX)
}

fn instantiate(guid: &str) -> fmi2Component {
    let name = CString::new("toy").unwrap();
    let guid = CString::new(guid).unwrap();
    let location = CString::new("file:///tmp/some%20dir/resources").unwrap();
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            location.as_ptr(),
            &NO_LOGGER,
            0,
            0,
        )
    }
}

fn initialized() -> fmi2Component {
    let c = instantiate(&toy().guid());
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::Ok);
    }
    c
}

fn get(c: fmi2Component, name: &str) -> f64 {
    let mut value = f64::NAN;
    let status = unsafe { fmi2GetReal(c, &vr(name), 1, &mut value) };
    assert_eq!(status, fmi2Status::Ok, "{name}");
    value
}

fn set(c: fmi2Component, name: &str, value: f64) -> fmi2Status {
    unsafe { fmi2SetReal(c, &vr(name), 1, &value) }
}

#[test]
fn model_description_is_valid_for_fmi_rs() {
    assert_eq!(toy().problems(), Vec::<String>::new());
    let xml = toy().model_description_xml();
    let parsed = fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml).unwrap();
    let problems: Vec<String> = parsed
        .validate()
        .iter()
        .map(|p| p.message.clone())
        .collect();
    assert_eq!(problems, Vec::<String>::new(), "{xml}");
    assert_eq!(parsed.guid, toy().guid());
    assert!(xml.contains(r#"<DisplayUnit name="kN" factor="0.001"/>"#));
    assert!(xml.contains("&lt;&amp;&gt;"));
    // springForce depends on the input force (index 7), position on nothing.
    assert!(xml.contains(&format!(
        r#"<Unknown index="{}" dependencies="{}"/>"#,
        vr("springForce") + 1,
        vr("force") + 1
    )));
    assert!(xml.contains(&format!(
        r#"<Unknown index="{}" dependencies=""/>"#,
        vr("position") + 1
    )));
}

#[test]
fn guid_is_deterministic_and_follows_the_interface() {
    let guid = toy().guid();
    assert_eq!(guid, toy().clone().guid());
    assert_eq!(guid.len(), 38);
    let hyphens: Vec<usize> = guid.match_indices('-').map(|(i, _)| i).collect();
    assert_eq!(hyphens, vec![9, 14, 19, 24]);
    let mut changed = toy().clone();
    if let Some(variable) = changed.variables.get_mut(0) {
        variable.description.push('!');
    }
    assert_ne!(changed.guid(), guid);
}

#[test]
fn problems_catch_inconsistent_tables() {
    use crate::fmi::{Causality::*, Variability::*, Variable};
    let mut broken = toy().clone();
    broken
        .variables
        .push(Variable::real("in2", "no start", Input, Continuous));
    broken
        .variables
        .push(Variable::real("out2", "bad unit", Output, Continuous).unit("furlong", None));
    broken.variables.push(
        Variable::real("out3", "bad dependency", Output, Continuous).depends_on(&["toy.mass"]),
    );
    broken
        .variables
        .push(Variable::real("p2", "bad variability", Parameter, Continuous).start(1.0));
    assert_eq!(broken.problems().len(), 4, "{:?}", broken.problems());
}

#[test]
fn instantiate_refuses_bad_arguments() {
    assert!(instantiate("{00000000-0000-0000-0000-000000000000}").is_null());
    let guid = CString::new(toy().guid()).unwrap();
    let name = CString::new("x").unwrap();
    let empty = CString::new("").unwrap();
    unsafe {
        assert!(fmi2Instantiate(
            name.as_ptr(),
            0,
            guid.as_ptr(),
            ptr::null(),
            &NO_LOGGER,
            0,
            0
        )
        .is_null());
        assert!(fmi2Instantiate(
            empty.as_ptr(),
            1,
            guid.as_ptr(),
            ptr::null(),
            &NO_LOGGER,
            0,
            0
        )
        .is_null());
        assert!(
            fmi2Instantiate(ptr::null(), 1, guid.as_ptr(), ptr::null(), &NO_LOGGER, 0, 0).is_null()
        );
        assert!(
            fmi2Instantiate(name.as_ptr(), 1, ptr::null(), ptr::null(), &NO_LOGGER, 0, 0).is_null()
        );
        assert!(fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            ptr::null(),
            ptr::null(),
            0,
            0
        )
        .is_null());
        // A NULL resource location is tolerated.
        let c = fmi2Instantiate(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            ptr::null(),
            &NO_LOGGER,
            0,
            0,
        );
        assert!(!c.is_null());
        fmi2FreeInstance(c);
        fmi2FreeInstance(ptr::null_mut());
    }
}

#[test]
fn lifecycle_steps_and_reads() {
    let c = initialized();
    unsafe {
        let x0 = get(c, "position");
        assert_eq!(x0, 0.01);
        let period = get(c, "toy.period");
        assert!((period - 2.0 * std::f64::consts::PI / 10.0).abs() < 1e-12);
        let mut t = 0.0;
        for _ in 0..100 {
            assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2Status::Ok);
            t += 1e-3;
        }
        let mut last = 0.0;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut last), fmi2Status::Ok);
        assert_eq!(last, t);
        // After 0.1 s (a quarter period of 0.628 s is 0.157 s) the mass has moved up.
        assert!(get(c, "position") < x0);
        let mut terminated = 1;
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut terminated), fmi2Status::Ok);
        assert_eq!(terminated, 0);
        let mut status = fmi2Status::Ok;
        assert_eq!(fmi2GetStatus(c, 0, &mut status), fmi2Status::Discard);
        assert_eq!(fmi2GetStatus(c, 17, &mut status), fmi2Status::Error);
        // Output derivative of order 1 = velocity.
        let order = 1;
        let mut dx = 0.0;
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, &vr("position"), 1, &order, &mut dx),
            fmi2Status::Ok
        );
        assert_eq!(dx, get(c, "velocity"));
        let order = 2;
        assert_eq!(
            fmi2GetRealOutputDerivatives(c, &vr("position"), 1, &order, &mut dx),
            fmi2Status::Error
        );
        assert_eq!(fmi2Terminate(c), fmi2Status::Ok);
        assert_eq!(fmi2DoStep(c, t, 1e-3, 1), fmi2Status::Error);
        assert!(get(c, "position").is_finite());
        assert_eq!(fmi2Reset(c), fmi2Status::Ok);
        let mut x = 0.0;
        assert_eq!(
            fmi2GetReal(c, &vr("position"), 1, &mut x),
            fmi2Status::Error
        );
        fmi2FreeInstance(c);
    }
}

#[test]
fn calls_outside_their_state_are_refused() {
    let c = instantiate(&toy().guid());
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Error);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::Error);
        // FMI 2.0 §4.2.4: no directional derivatives before initialization mode.
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            fmi2Status::Error
        );
        let mut x = 0.0;
        assert_eq!(
            fmi2GetReal(c, &vr("position"), 1, &mut x),
            fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::Ok);
        // Readable in initializationMode: start values, 0 for calculated outputs.
        assert_eq!(fmi2GetReal(c, &vr("position"), 1, &mut x), fmi2Status::Ok);
        assert_eq!(x, 0.0);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::Error
        );
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::Error);
        assert_eq!(fmi2CancelStep(c), fmi2Status::Error);
        assert_eq!(fmi2GetFMUstate(c, ptr::null_mut()), fmi2Status::Error);
        fmi2FreeInstance(c);
    }
}

#[test]
fn set_rules_and_value_checks() {
    let c = instantiate(&toy().guid());
    unsafe {
        assert_eq!(set(c, "toy.mass", 2.0), fmi2Status::Ok);
        assert_eq!(set(c, "toy.mass", f64::NAN), fmi2Status::Error);
        assert_eq!(set(c, "toy.mass", f64::INFINITY), fmi2Status::Error);
        assert_eq!(set(c, "toy.mass", 1e9), fmi2Status::Error);
        assert_eq!(set(c, "position", 1.0), fmi2Status::Error);
        assert_eq!(set(c, "toy.period", 1.0), fmi2Status::Error);
        let big = 1_000_000_000;
        assert_eq!(
            fmi2SetInteger(c, &vr("toy.substeps"), 1, &big),
            fmi2Status::Error
        );
        let fine = 20;
        assert_eq!(
            fmi2SetInteger(c, &vr("toy.substeps"), 1, &fine),
            fmi2Status::Ok
        );
        // Wrong type, unknown vr, NULL arrays.
        assert_eq!(
            fmi2SetInteger(c, &vr("toy.mass"), 1, &fine),
            fmi2Status::Error
        );
        assert_eq!(fmi2SetReal(c, &999, 1, &1.0), fmi2Status::Error);
        assert_eq!(fmi2SetReal(c, ptr::null(), 1, &1.0), fmi2Status::Error);
        assert_eq!(
            fmi2SetReal(c, &vr("toy.mass"), 1, ptr::null()),
            fmi2Status::Error
        );
        assert_eq!(fmi2SetReal(c, ptr::null(), 0, ptr::null()), fmi2Status::Ok);
        let yes = 1;
        assert_eq!(fmi2SetBoolean(c, &0, 1, &yes), fmi2Status::Error);
        assert_eq!(
            fmi2SetBoolean(c, ptr::null(), 0, ptr::null()),
            fmi2Status::Ok
        );
        // A refused call changes nothing, even for the valid part of it.
        let vrs = [vr("toy.damping"), vr("toy.mass")];
        assert_eq!(
            fmi2SetReal(c, vrs.as_ptr(), 2, [5.0, -1.0].as_ptr()),
            fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::Ok);
        assert_eq!(get(c, "toy.damping"), 1.0);
        assert_eq!(get(c, "toy.mass"), 2.0);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::Ok);
        // stepComplete: fixed parameters are frozen, tunable ones and inputs are not.
        assert_eq!(set(c, "toy.mass", 3.0), fmi2Status::Error);
        assert_eq!(set(c, "toy.stiffness", 400.0), fmi2Status::Ok);
        assert_eq!(set(c, "force", 1.0), fmi2Status::Ok);
        fmi2FreeInstance(c);
    }
}

#[test]
fn do_step_checks_its_arguments() {
    let c = initialized();
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.0, 1), fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, -1e-3, 1), fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, f64::NAN, 1), fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.5, 1e-3, 1), fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1.5, 1), fmi2Status::Error);
        // Argument errors leave the instance usable; the stop time is reachable exactly.
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), fmi2Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.5 + 1e-12, 0.5, 1), fmi2Status::Ok);
        let mut last = 0.0;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut last), fmi2Status::Ok);
        assert_eq!(last, 0.5 + 1e-12 + 0.5);
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_failing_or_panicking_step_puts_the_instance_in_error() {
    for force in [FAILING_FORCE, PANICKING_FORCE] {
        let c = initialized();
        unsafe {
            assert_eq!(set(c, "force", force), fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Error);
            // Error state: values readable, no more steps, Reset allowed.
            assert!(get(c, "position").is_finite());
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Error);
            assert_eq!(set(c, "force", 0.0), fmi2Status::Error);
            assert_eq!(fmi2Reset(c), fmi2Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Ok);
            fmi2FreeInstance(c);
        }
    }
}

#[test]
fn initialization_errors_are_reported() {
    let c = instantiate(&toy().guid());
    unsafe {
        assert_eq!(set(c, "toy.stiffness", 0.0), fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::Error);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), fmi2Status::Error);
        assert_eq!(fmi2Reset(c), fmi2Status::Ok);
        fmi2FreeInstance(c);
    }
}

#[test]
fn input_derivatives_shape_the_next_step_only() {
    let run = |with_slope: bool| unsafe {
        let c = initialized();
        if with_slope {
            let order = 1;
            let slope = 1000.0;
            assert_eq!(
                fmi2SetRealInputDerivatives(c, &vr("force"), 1, &order, &slope),
                fmi2Status::Ok
            );
        }
        assert_eq!(fmi2DoStep(c, 0.0, 1e-2, 1), fmi2Status::Ok);
        let after_one = get(c, "position");
        assert_eq!(fmi2DoStep(c, 1e-2, 1e-2, 1), fmi2Status::Ok);
        let after_two = get(c, "position");
        fmi2FreeInstance(c);
        (after_one, after_two)
    };
    let (plain_1, plain_2) = run(false);
    let (sloped_1, sloped_2) = run(true);
    assert!(sloped_1 > plain_1);
    // The second step ran with the same (zero) derivative in both runs, from different states.
    assert!((sloped_2 - plain_2) > 0.0);
    unsafe {
        let c = initialized();
        let order = 3;
        let slope = 1.0;
        assert_eq!(
            fmi2SetRealInputDerivatives(c, &vr("force"), 1, &order, &slope),
            fmi2Status::Error
        );
        let order = 1;
        assert_eq!(
            fmi2SetRealInputDerivatives(c, &vr("toy.mass"), 1, &order, &slope),
            fmi2Status::Error
        );
        fmi2FreeInstance(c);
    }
}

#[test]
fn debug_logging_accepts_known_categories_only() {
    let c = instantiate(&toy().guid());
    let known = [
        CString::new("logEvents").unwrap(),
        CString::new("logAll").unwrap(),
    ];
    let pointers: Vec<_> = known.iter().map(|s| s.as_ptr()).collect();
    let unknown = CString::new("logNothing").unwrap();
    unsafe {
        assert_eq!(
            fmi2SetDebugLogging(c, 1, 2, pointers.as_ptr()),
            fmi2Status::Ok
        );
        assert_eq!(fmi2SetDebugLogging(c, 0, 0, ptr::null()), fmi2Status::Ok);
        assert_eq!(
            fmi2SetDebugLogging(c, 1, 1, &unknown.as_ptr()),
            fmi2Status::Error
        );
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, ptr::null()), fmi2Status::Error);
        fmi2FreeInstance(c);
    }
}

#[test]
fn platform_and_version() {
    let text =
        |p: *const std::ffi::c_char| unsafe { std::ffi::CStr::from_ptr(p) }.to_str().unwrap();
    assert_eq!(text(fmi2GetTypesPlatform()), "default");
    assert_eq!(text(fmi2GetVersion()), "2.0");
}

#[test]
fn types_agree_with_fmi_rs() {
    use fmi_rs::fmi2::types as reference;
    for (ours, theirs) in [
        (fmi2Status::Ok, reference::fmi2Status::Ok),
        (fmi2Status::Warning, reference::fmi2Status::Warning),
        (fmi2Status::Discard, reference::fmi2Status::Discard),
        (fmi2Status::Error, reference::fmi2Status::Error),
        (fmi2Status::Fatal, reference::fmi2Status::Fatal),
        (fmi2Status::Pending, reference::fmi2Status::Pending),
    ] {
        assert_eq!(ours as i32, theirs as i32);
    }
    assert_eq!(reference::fmi2Type::CoSimulation as i32, 1);
    assert_eq!(std::mem::size_of::<crate::fmi::types::fmi2Boolean>(), 4);
}
