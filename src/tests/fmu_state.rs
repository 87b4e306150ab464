//! FMU states (FMI 2.0 §2.1.8) through the exported C functions, on the toy and the shipped
//! adapters: a state set again or deserialized continues bit-identically, also with the
//! exponential scheme and a moving window; pointers and the state table are checked.

use std::ptr;

use super::driver::{running, Fmu, MODELS};
use crate::fmi::exports::*;
use crate::fmi::types::{fmi2FMUstate, fmi2Status};

#[test]
fn get_and_set_continue_bit_identically() {
    for model in MODELS {
        let (before, after) = (40, 60);
        let fmu = running(model, before);
        let at_state = fmu.snapshot_bits();
        let state = fmu.get_state();
        let first = fmu.run(before, after, false);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        assert_eq!(
            fmu.snapshot_bits(),
            at_state,
            "{model}: values right after set"
        );
        assert!((fmu.time() - fmu.step_size() * before as f64).abs() < 1e-12);
        let second = fmu.run(before, after, false);
        assert!(
            first == second,
            "{model}: the run after SetFMUstate differs"
        );
        // A state may be set again; on another instance of the same model too.
        let other = Fmu::new(model);
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, state) }, fmi2Status::Ok);
        assert!(
            other.run(before, after, false) == first,
            "{model}: other instance"
        );
        // Overwriting an existing FMUstate (§2.1.8) with a later state.
        let mut reused = state;
        assert_eq!(
            unsafe { fmi2GetFMUstate(fmu.c, &mut reused) },
            fmi2Status::Ok
        );
        assert_eq!(reused, state);
        fmu.run(before + after, 5, true);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        assert!((fmu.time() - fmu.step_size() * (before + after) as f64).abs() < 1e-12);
        fmu.free_state(state);
    }
}

#[test]
fn serialized_states_continue_bit_identically() {
    for model in MODELS {
        let (before, after) = (30, 50);
        let fmu = running(model, before);
        let state = fmu.get_state();
        let bytes = fmu.serialize(state);
        assert_eq!(bytes.get(..8), Some(&b"RVTIFMU\0"[..]));
        let first = fmu.run(before, after, false);

        let fresh = Fmu::new(model);
        let (status, restored) = fresh.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok, "{model}");
        assert_eq!(fresh.serialize(restored), bytes, "{model}: round trip");
        assert_eq!(
            unsafe { fmi2SetFMUstate(fresh.c, restored) },
            fmi2Status::Ok
        );
        let second = fresh.run(before, after, false);
        assert!(
            first == second,
            "{model}: the run after DeSerialize differs"
        );
        fresh.free_state(restored);
        fmu.free_state(state);
    }
}

#[test]
fn states_before_initialization_and_after_termination() {
    for model in MODELS {
        let fmu = Fmu::new(model);
        fmu.small();
        let instantiated = fmu.get_state();
        let bytes = fmu.serialize(instantiated);
        fmu.initialize(1.0);
        let reference = fmu.run(0, 20, true);
        assert_eq!(unsafe { fmi2Terminate(fmu.c) }, fmi2Status::Ok);
        let terminated = fmu.get_state();
        let terminated_bytes = fmu.serialize(terminated);
        // Back to instantiated (with the small sizes set), then a run identical to the first.
        let (status, restored) = fmu.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, restored) }, fmi2Status::Ok);
        fmu.initialize(1.0);
        assert!(fmu.run(0, 20, true) == reference, "{model}");
        // A terminated state refuses steps once set.
        let (status, terminated_copy) = fmu.deserialize(&terminated_bytes);
        assert_eq!(status, fmi2Status::Ok);
        assert_eq!(
            unsafe { fmi2SetFMUstate(fmu.c, terminated_copy) },
            fmi2Status::Ok
        );
        assert_eq!(
            unsafe { fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1) },
            fmi2Status::Error
        );
        for state in [instantiated, terminated, restored, terminated_copy] {
            fmu.free_state(state);
        }
    }
}

#[test]
fn fmu_state_pointers_are_checked() {
    let track = running("Track", 3);
    let vehicle = running("Vehicle", 3);
    let vehicle_state = vehicle.get_state();
    let vehicle_bytes = vehicle.serialize(vehicle_state);
    unsafe {
        // NULL pointers.
        assert_eq!(fmi2GetFMUstate(track.c, ptr::null_mut()), fmi2Status::Error);
        assert_eq!(fmi2SetFMUstate(track.c, ptr::null_mut()), fmi2Status::Error);
        assert_eq!(fmi2FreeFMUstate(track.c, ptr::null_mut()), fmi2Status::Ok);
        let mut null: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2FreeFMUstate(track.c, &mut null), fmi2Status::Ok);
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(track.c, ptr::null_mut(), &mut size),
            fmi2Status::Error
        );
        let state = track.get_state();
        assert_eq!(
            fmi2SerializedFMUstateSize(track.c, state, ptr::null_mut()),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2SerializeFMUstate(track.c, state, ptr::null_mut(), 0),
            fmi2Status::Error
        );
        let bytes = track.serialize(state);
        let mut short = vec![0u8; bytes.len() - 1];
        assert_eq!(
            fmi2SerializeFMUstate(track.c, state, short.as_mut_ptr(), short.len()),
            fmi2Status::Error
        );
        let mut out: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(track.c, ptr::null(), bytes.len(), &mut out),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(track.c, bytes.as_ptr(), bytes.len(), ptr::null_mut()),
            fmi2Status::Error
        );
        assert!(out.is_null());

        // A state of another model: refused everywhere, not freed by the wrong instance.
        assert_eq!(fmi2SetFMUstate(track.c, vehicle_state), fmi2Status::Error);
        let mut foreign = vehicle_state;
        assert_eq!(fmi2GetFMUstate(track.c, &mut foreign), fmi2Status::Error);
        assert_eq!(
            fmi2SerializedFMUstateSize(track.c, vehicle_state, &mut size),
            fmi2Status::Error
        );
        assert_eq!(fmi2FreeFMUstate(track.c, &mut foreign), fmi2Status::Error);
        assert_eq!(foreign, vehicle_state);
        // Bytes of another model.
        let (status, refused) = track.deserialize(&vehicle_bytes);
        assert_eq!(status, fmi2Status::Error);
        assert!(refused.is_null());
        // An instance handle is no FMU state.
        assert_eq!(fmi2SetFMUstate(track.c, vehicle.c), fmi2Status::Error);
        // The refusals changed nothing.
        let reference = {
            let copy = running("Track", 3);
            copy.run(3, 10, false)
        };
        assert!(track.run(3, 10, false) == reference);

        vehicle.free_state(vehicle_state);
        track.free_state(state);
    }
}

#[test]
fn fmu_state_calls_follow_the_state_table() {
    let fmu = running("ToyOscillator", 2);
    let state = fmu.get_state();
    unsafe {
        // Error state (§4.2.4): FMU states may be got and set, a set state leaves it.
        assert_eq!(
            fmu.set_real("force", crate::fmus::toy::FAILING_FORCE),
            fmi2Status::Ok
        );
        assert_eq!(
            fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1),
            fmi2Status::Error
        );
        let error_state = fmu.get_state();
        let bytes = fmu.serialize(error_state);
        assert_eq!(fmi2SetFMUstate(fmu.c, state), fmi2Status::Ok);
        assert_eq!(
            fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1),
            fmi2Status::Ok
        );
        let (status, copy) = fmu.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok);
        assert_eq!(fmi2SetFMUstate(fmu.c, copy), fmi2Status::Ok);
        assert_eq!(
            fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1),
            fmi2Status::Error
        );
        for s in [state, error_state, copy] {
            fmu.free_state(s);
        }
    }
}

/// With `solver.method = exponential` (70 rail modes on 30 sleepers: beyond RK4's limit at the
/// default step), FMU states continue bit-identically, set again and after serialization.
#[test]
fn exponential_states_continue_bit_identically() {
    for model in ["VehicleTrack", "Track"] {
        let (before, after) = (20, 30);
        let fmu = Fmu::new(model);
        fmu.small();
        fmu.set_integer("track.modeCount", 70);
        fmu.set_integer("solver.method", 2);
        fmu.initialize(1.0);
        fmu.run(0, before, true);
        fmu.set_inputs(before);
        let state = fmu.get_state();
        let bytes = fmu.serialize(state);
        let first = fmu.run(before, after, false);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        assert!(
            fmu.run(before, after, false) == first,
            "{model}: the run after SetFMUstate differs"
        );
        let fresh = Fmu::new(model);
        let (status, restored) = fresh.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok, "{model}");
        assert_eq!(
            unsafe { fmi2SetFMUstate(fresh.c, restored) },
            fmi2Status::Ok
        );
        assert!(
            fresh.run(before, after, false) == first,
            "{model}: the run after DeSerialize differs"
        );
        fresh.free_state(restored);
        fmu.free_state(state);
    }
}

/// With `solver.method = exponential` and the travelling window moving (VehicleTrack.fmu at
/// 70 km/h on a 30-sleeper window, 1 ms steps: a bay every 31 ms), a state taken after 0.3 s
/// continues bit-identically through the next 0.2 s (some 6 shifts) when set again and when
/// deserialized into another instance; the monitored sleeper 45 (27 m), outside the window
/// at 0.3 s, comes into it on the way.
#[test]
fn exponential_states_with_a_moving_window_continue_bit_identically() {
    let h = 1e-3;
    let setup = || {
        let fmu = Fmu::new("VehicleTrack");
        fmu.small();
        fmu.set_integer("track.modeCount", 70);
        fmu.set_integer("solver.method", 2);
        fmu.set_integer("monitor.sleeper", 45);
        fmu.initialize(1.0);
        fmu
    };
    let steps = |fmu: &Fmu, first: usize, count: usize| -> Vec<Vec<u64>> {
        (first..first + count)
            .map(|k| {
                let status = unsafe { fmi2DoStep(fmu.c, h * k as f64, h, 1) };
                assert_eq!(status, fmi2Status::Ok, "step {k}");
                fmu.snapshot_bits()
            })
            .collect()
    };
    let fmu = setup();
    steps(&fmu, 0, 300);
    assert_eq!(fmu.get_real("monitor.padForce"), 0.0);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let first = steps(&fmu, 300, 200);
    assert!(
        fmu.get_real("monitor.padForce").abs() > 1.0,
        "sleeper 45 came into the window"
    );
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
    assert!(
        steps(&fmu, 300, 200) == first,
        "the run after SetFMUstate differs"
    );
    let fresh = setup();
    let (status, restored) = fresh.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    assert_eq!(
        unsafe { fmi2SetFMUstate(fresh.c, restored) },
        fmi2Status::Ok
    );
    assert!(
        steps(&fresh, 300, 200) == first,
        "the run after DeSerialize differs"
    );
    fresh.free_state(restored);
    fmu.free_state(state);
}
