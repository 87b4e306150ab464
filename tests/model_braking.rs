//! MODEL.md "Longitudinal load transfer": the pitch moment `M_a = −a (M_c h_p + M_t h_t)` on
//! the bogie, its check values, its sign under traction, and the paper's model when both
//! heights are zero.

use railvti::model::integrator::InputSignal;
use railvti::model::vehicle::Vehicle;
use railvti::model::{Monolithic, Parameters};

/// MODEL.md's check case: Table 1, steady braking at 1 m/s², pivot 0.28 m and bogie centre
/// 0.03 m above the axles, perfect wheels.
fn braking(acceleration: f64) -> Parameters {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    params.speed = 0.0;
    params.acceleration = acceleration;
    params.vehicle.pivot_height = 0.28;
    params.vehicle.bogie_centre_height = 0.03;
    params
}

fn assert_rel(name: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = (actual - expected).abs() / expected.abs();
    assert!(
        error <= tolerance,
        "{name}: {actual} against {expected} (relative error {error:.2e} > {tolerance:.0e})"
    );
}

const TOL: f64 = 1e-4;

#[test]
fn pitch_moment_check_value() {
    let params = braking(-1.0);
    let vehicle = Vehicle::new(&params.vehicle);
    assert_rel("M_a", vehicle.pitch_moment(-1.0), 5447.0, 1e-12);
    let loads = vehicle.static_wheel_loads(-1.0);
    assert_rel("P_1", loads[0], 106872.1, TOL);
    assert_rel("P_2", loads[1], 98156.9, TOL);
    assert_rel("dP", loads[0] - 102514.5, 4357.6, TOL);
}

/// The coupled model's static equilibrium under the constant acceleration: the contact forces
/// are MODEL.md's check values and every acceleration of the right-hand side vanishes, so a
/// run under that constant acceleration stays there.
#[test]
fn static_equilibrium_with_the_moment() {
    let mut model = Monolithic::new(&braking(-1.0)).expect("valid");
    let o = model.outputs();
    assert_rel("P_1", o.wheels[0].contact_force, 106872.1, TOL);
    assert_rel("P_2", o.wheels[1].contact_force, 98156.9, TOL);
    // The bearing forces carry the transfer, the wheel weights do not.
    assert_rel(
        "F_1 - F_r",
        o.wheels[0].bearing_force - o.wheels[1].bearing_force,
        2.0 * 4357.6,
        TOL,
    );
    // Braking pitches the bogie nose down (ψ > 0 lowers the front).
    assert!(o.body.bogie_pitch > 1e-6, "pitch {}", o.body.bogie_pitch);
    let rate = model.derivative();
    for (i, a) in rate[5..10].iter().enumerate() {
        assert!(a.abs() < 1e-9 * 9.81, "vehicle acceleration {i}: {a}");
    }
    model
        .advance(0.05, InputSignal::held(0.0))
        .expect("advance");
    let o = model.outputs();
    assert_rel("P_1 after 0.05 s", o.wheels[0].contact_force, 106872.1, TOL);
    assert_rel("P_2 after 0.05 s", o.wheels[1].contact_force, 98156.9, TOL);
}

/// Traction (a > 0) transfers load to the rear wheel by the same amount.
#[test]
fn traction_reverses_the_transfer() {
    let model = Monolithic::new(&braking(1.0)).expect("valid");
    let o = model.outputs();
    assert_rel("P_1", o.wheels[0].contact_force, 98156.9, TOL);
    assert_rel("P_2", o.wheels[1].contact_force, 106872.1, TOL);
    assert!(o.body.bogie_pitch < -1e-6, "pitch {}", o.body.bogie_pitch);
}

/// Zero heights: any acceleration gives the paper's model bit for bit (S1 from its moving start
/// through 0.1 s, over the first flat impact).
#[test]
fn zero_heights_are_bit_identical() {
    let reference_params = Parameters::default();
    let mut braked_params = Parameters::default();
    braked_params.acceleration = -1.5;
    let mut reference = Monolithic::new(&reference_params).expect("valid");
    let mut braked = Monolithic::new(&braked_params).expect("valid");
    assert_eq!(bits(reference.state()), bits(braked.state()));
    let speed = InputSignal::held(reference_params.speed);
    for step in 1..=1282 {
        let end = step as f64 * 78e-6;
        reference.advance(end, speed).expect("advance");
        braked.advance(end, speed).expect("advance");
    }
    assert_eq!(bits(reference.state()), bits(braked.state()));
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}
