//! Saving and restoring the dynamic state: a model rebuilt from the same parameters and given
//! a saved state continues bit-identically (the basis of the FMUs' serialized states).

use railvti::model::integrator::InputSignal;
use railvti::model::split::{TrackSubsystem, VehicleSubsystem};
use railvti::model::vehicle::Vehicle;
use railvti::model::{Monolithic, Scenario};

#[test]
fn monolithic_restored_state_continues_bit_identically() {
    let params = Scenario::S4.parameters();
    let speed = InputSignal::held(params.speed);
    let mut original = Monolithic::new(&params).expect("valid");
    for n in 1..=700 {
        original.advance(n as f64 * 1e-4, speed).expect("runs");
    }
    let saved = original.dynamic_state();
    let mut restored = Monolithic::new(&params).expect("valid");
    restored.restore_dynamic_state(&saved).expect("same layout");
    for n in 701..=900 {
        original.advance(n as f64 * 1e-4, speed).expect("runs");
        restored.advance(n as f64 * 1e-4, speed).expect("runs");
        assert_eq!(original.outputs(), restored.outputs(), "at step {n}");
    }
    assert_eq!(original.dynamic_state(), restored.dynamic_state());
}

#[test]
fn restore_refuses_wrong_length_and_non_finite_values() {
    let params = Scenario::S1.parameters();
    let mut model = Monolithic::new(&params).expect("valid");
    let before = model.dynamic_state();
    let mut short = before.clone();
    short.pop();
    assert!(model.restore_dynamic_state(&short).is_err());
    let mut poisoned = before.clone();
    poisoned[5] = f64::NAN;
    assert!(model.restore_dynamic_state(&poisoned).is_err());
    assert_eq!(model.dynamic_state(), before, "nothing changed on error");
}

#[test]
fn subsystems_restore_bit_identically() {
    let params = Scenario::S4.parameters();
    let loads = Vehicle::new(&params.vehicle).static_wheel_loads();
    let positions = [10.0, 8.75];
    let new_track = || {
        TrackSubsystem::new(
            &params.track,
            &params.contact,
            params.solver.max_step,
            loads,
            positions,
            params.speed,
            Some([0.0; 2]),
        )
        .expect("valid")
    };
    let new_vehicle = || {
        VehicleSubsystem::new(
            &params.vehicle,
            &params.wheel_flats,
            params.speed,
            params.solver.max_step,
            [0.0; 2],
            [0.0; 2],
        )
        .expect("valid")
    };
    let (mut track, mut vehicle) = (new_track(), new_vehicle());
    let step = |track: &mut TrackSubsystem, vehicle: &mut VehicleSubsystem, end: f64| {
        let forces = track.contact_forces();
        let x = vehicle.wheel_positions();
        vehicle
            .advance(
                end,
                forces.map(InputSignal::held),
                InputSignal::held(params.speed),
            )
            .expect("runs");
        track
            .advance(
                end,
                vehicle.tread_displacements().map(InputSignal::held),
                x.map(|x| InputSignal::linear(x, params.speed)),
            )
            .expect("runs");
        track.set_inputs(vehicle.tread_displacements(), vehicle.wheel_positions());
    };
    for n in 1..=300 {
        step(&mut track, &mut vehicle, n as f64 * 1e-4);
    }
    let (mut track2, mut vehicle2) = (new_track(), new_vehicle());
    track2
        .restore_dynamic_state(&track.dynamic_state())
        .expect("same layout");
    vehicle2
        .restore_dynamic_state(&vehicle.dynamic_state())
        .expect("same layout");
    for n in 301..=500 {
        step(&mut track, &mut vehicle, n as f64 * 1e-4);
        step(&mut track2, &mut vehicle2, n as f64 * 1e-4);
    }
    assert_eq!(track.dynamic_state(), track2.dynamic_state());
    assert_eq!(vehicle.dynamic_state(), vehicle2.dynamic_state());
}
