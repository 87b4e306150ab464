//! Enumerations (FMI 2.0 §2.2.3, accessed as Integers §2.1.7): `solver.method` in the XML, the
//! description checks, reading and setting it, and serialized states that carry it.

use super::driver::{adapter, edited, running, value_offset, Fmu};
use crate::fmi::exports::*;
use crate::fmi::types::fmi2Status;
use crate::fmi::{Causality, FmuAdapter, VariableKind};
use crate::fmus::toy::ToyOscillator;

#[test]
fn solver_method_is_an_enumeration_in_the_xml() {
    for model in ["VehicleTrack", "Track"] {
        let description = adapter(model).description();
        let xml = description.model_description_xml();
        assert!(xml.contains(r#"<SimpleType name="SolverMethod""#), "{xml}");
        assert!(xml.contains(r#"<Item name="rk4" value="1""#));
        assert!(xml.contains(r#"<Item name="exponential" value="2""#));
        assert!(xml.contains(r#"<Enumeration declaredType="SolverMethod" start="1"/>"#));
        // Schema order (§2.2.1): units, type definitions, log categories.
        let types = xml.find("<TypeDefinitions>").unwrap();
        assert!(xml.find("</UnitDefinitions>").unwrap() < types);
        assert!(types < xml.find("<LogCategories>").unwrap());
        let parsed = fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml).unwrap();
        let problems: Vec<String> = parsed.validate().into_iter().map(|p| p.message).collect();
        assert_eq!(problems, Vec::<String>::new());
        assert!(matches!(
            description.variables[description.index_of("solver.method").unwrap()].kind,
            VariableKind::Enumeration { start: Some(1), .. }
        ));
    }
    // The vehicle alone has no rail modes to choose a scheme for.
    assert!(adapter("Vehicle")
        .description()
        .index_of("solver.method")
        .is_none());
}

#[test]
fn description_problems_catch_bad_enumerations() {
    use crate::fmi::{EnumerationItem, EnumerationType, Variability, Variable};
    static TWICE: EnumerationType = EnumerationType {
        name: "Twice",
        description: "an item value used twice",
        items: &[
            EnumerationItem {
                name: "a",
                value: 1,
                description: "",
            },
            EnumerationItem {
                name: "b",
                value: 1,
                description: "",
            },
        ],
    };
    let mut broken = ToyOscillator.description().clone();
    broken.variables.push(
        Variable::enumeration(
            "e1",
            "bad start",
            Causality::Parameter,
            Variability::Fixed,
            &TWICE,
        )
        .start_integer(7),
    );
    let problems = broken.problems().join("\n");
    assert!(
        problems.contains("e1: 7 is not an item of the enumeration Twice"),
        "{problems}"
    );
    assert!(
        problems.contains("enumeration Twice: item name or value"),
        "{problems}"
    );
    broken.variables.push(Variable::enumeration(
        "e2",
        "no start",
        Causality::Parameter,
        Variability::Fixed,
        &TWICE,
    ));
    assert!(broken
        .problems()
        .join("\n")
        .contains("e2: start is required"));
}

#[test]
fn solver_method_is_read_and_set_as_an_integer_item() {
    for model in ["VehicleTrack", "Track"] {
        let fmu = Fmu::new(model);
        fmu.small();
        let vr = fmu.vr("solver.method");
        let set = |value: i32| unsafe { fmi2SetInteger(fmu.c, &vr, 1, &value) };
        let get = || {
            let mut value = -7;
            let status = unsafe { fmi2GetInteger(fmu.c, &vr, 1, &mut value) };
            assert_eq!(status, fmi2Status::Ok);
            value
        };
        assert_eq!(set(2), fmi2Status::Ok);
        assert_eq!(set(1), fmi2Status::Ok);
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 1.0),
                fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        }
        assert_eq!(get(), 1);
        let mut real = 0.0;
        assert_eq!(
            unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut real) },
            fmi2Status::Error
        );
        assert_eq!(
            unsafe { fmi2SetReal(fmu.c, &vr, 1, &2.0) },
            fmi2Status::Error
        );
        // Only item values are accepted; a refused call changes nothing.
        for bad in [0, 3, -1, i32::MIN, i32::MAX] {
            assert_eq!(set(bad), fmi2Status::Error, "{model}: {bad}");
            assert_eq!(get(), 1);
        }
        // Two values in one call, the second bad: neither is stored.
        let both = [vr, vr];
        let values = [2, 5];
        assert_eq!(
            unsafe { fmi2SetInteger(fmu.c, both.as_ptr(), 2, values.as_ptr()) },
            fmi2Status::Error
        );
        assert_eq!(get(), 1);
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2Status::Ok);
        assert_eq!(get(), 1);
        // Fixed: not settable once initialized.
        assert_eq!(set(2), fmi2Status::Error);
        assert_eq!(get(), 1);
    }
}

#[test]
fn serialized_states_keep_and_check_the_enumeration() {
    let fmu = running("VehicleTrack", 3);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let at = value_offset(&bytes, fmu.vr("solver.method") as usize);
    assert_eq!(bytes[at - 1], 2, "type tag Integer");
    assert_eq!(i32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()), 1);
    let (status, copy) = fmu.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    fmu.free_state(copy);
    // A value that is no item is refused even with a valid checksum.
    for bad in [0, 3, -5] {
        let corrupted = edited(&bytes, |b| {
            b[at..at + 4].copy_from_slice(&i32::to_le_bytes(bad))
        });
        let (status, out) = fmu.deserialize(&corrupted);
        assert_eq!(status, fmi2Status::Error, "{bad}");
        assert!(out.is_null());
    }
    fmu.free_state(state);
}
