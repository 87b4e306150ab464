//! Saving and restoring the dynamic state: a model rebuilt from the same parameters and given
//! a saved state continues bit-identically (the basis of the FMUs' serialized states).

use railvti::model::split::{TrackSubsystem, VehicleSubsystem};
use railvti::model::vehicle::Vehicle;
use railvti::model::InputSignal;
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
    let loads = Vehicle::new(&params.vehicle).static_wheel_loads(0.0);
    let positions = [10.0, 8.75];
    let new_track = || {
        TrackSubsystem::new(
            &params.track,
            &params.contact,
            &params.solver,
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

/// The AVX2 build of the RK4 step (chosen at run time where the CPU has it) and the baseline
/// build give the same bits: no fused multiply–add, no reordering, only wider vectors.
#[test]
fn every_code_path_gives_the_same_bits() {
    use railvti::model::numerics::{integrate, OdeSystem, Rk4};
    use railvti::model::params::TrackParams;
    use railvti::model::track::{PointLoad, Track};

    struct LoadedTrack(Track);
    impl OdeSystem for LoadedTrack {
        // Inlined into the stepper, so the track's loops are built for each code path too.
        #[inline(always)]
        fn derivative(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            let shapes = [3.0 + 20.0 * t, 1.75 + 20.0 * t].map(|x| self.0.mode_shape_at(x));
            let loads = [
                PointLoad {
                    force: 1.0e5,
                    shape: &shapes[0],
                },
                PointLoad {
                    force: 0.9e5,
                    shape: &shapes[1],
                },
            ];
            self.0.derivative(y, &loads, dy);
        }
    }
    let params = TrackParams {
        sleeper_count: 37,
        mode_count: 41,
        ..TrackParams::default()
    };
    let run = |mut stepper: Rk4| {
        let mut system = LoadedTrack(Track::new(&params));
        let mut state = system.0.static_state(&[(3.0, 1.0e5), (1.75, 0.9e5)]);
        let mut time = 0.0;
        let ok = |_: f64, _: &[f64]| -> Result<(), railvti::model::ModelError> { Ok(()) };
        integrate(
            &mut stepper,
            &mut system,
            &mut time,
            &mut state,
            0.02,
            78e-6,
            ok,
        )
        .ok();
        state
    };
    let len = Track::new(&params).state_len();
    let fastest = run(Rk4::new(len));
    let baseline = run(Rk4::baseline(len));
    assert!(fastest
        .iter()
        .zip(&baseline)
        .all(|(a, b)| a.to_bits() == b.to_bits()));
}
