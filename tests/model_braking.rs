//! MODEL.md "Longitudinal load transfer": the pitch moment `M_a = −a (M_c h_p + M_t h_t)` on
//! the bogie, its check values, its sign under traction, and the paper's model when both
//! heights are zero.

use railvti::model::vehicle::Vehicle;
use railvti::model::InputSignal;
use railvti::model::{Monolithic, Motion, Parameters, Scenario};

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
    let braking = Motion::held([0.0, -1.0, 0.0, 0.0]);
    for n in 1..=641 {
        model
            .advance_with(n as f64 * 78e-6, braking)
            .expect("advance");
    }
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

/// MODEL.md "Wheel rotation": a locked rear wheel (slip velocity = speed) whose flat sits at the
/// contact slides over the rail with its flat there: no impact, the contact force stays within
/// 1 % of its static value; released (pure rolling), the flat rolls out and strikes.
#[test]
fn locked_wheel_slides_without_impact_and_strikes_when_released() {
    let mut params = Parameters::default();
    let speed = params.speed;
    let circumference = params.vehicle.wheel_circumference();
    let length = params.wheel_flats[1][0].length;
    // The flat's middle (its deepest point) at the contact at t = 0.
    params.wheel_flats[1][0].position = (-0.5 * length).rem_euclid(circumference);
    params.slip = [0.0, speed];
    let mut model = Monolithic::new(&params).expect("valid");
    let static_load = 102514.5;
    let first = model.outputs();
    assert!((first.wheels[1].flat_depth - 0.4e-3).abs() < 1e-12);
    assert_rel(
        "P_2 at the start",
        first.wheels[1].contact_force,
        static_load,
        1e-3,
    );
    let locked = Motion {
        speed: InputSignal::held(speed),
        acceleration: InputSignal::held(0.0),
        slip: [InputSignal::held(0.0), InputSignal::held(speed)],
    };
    let h = 78e-6;
    let mut n = 0;
    let mut worst: f64 = 0.0;
    while (n as f64) * h < 0.2 {
        n += 1;
        model.advance_with(n as f64 * h, locked).expect("advance");
        let o = model.outputs();
        worst = worst.max((o.wheels[1].contact_force - static_load).abs() / static_load);
        assert_eq!(
            o.wheels[1].flat_depth, 0.4e-3,
            "the flat stays at the contact"
        );
    }
    println!(
        "locked: largest deviation of P_2 from the static load {:.3} %",
        100.0 * worst
    );
    assert!(
        worst < 0.01,
        "locked wheel: P_2 deviates {worst:.4} from static"
    );
    let rolled = model.wheel_rolled();
    assert_eq!(rolled[1], 0.0, "a locked wheel does not turn");
    assert_rel("front wheel rolled", rolled[0], speed * n as f64 * h, 1e-12);
    // Released: pure rolling, the rest of the flat rolls out under the load.
    let mut peak: f64 = 0.0;
    let released_at = n;
    while (n - released_at) as f64 * h < 0.05 {
        n += 1;
        model
            .advance(n as f64 * h, InputSignal::held(speed))
            .expect("advance");
        peak = peak.max(model.outputs().wheels[1].contact_force);
    }
    println!("released: peak P_2 {:.2} kN", peak * 1e-3);
    assert!(peak > 1.3 * static_load, "no impact after release: {peak}");
}

/// S1–S4 with no slip and no load transfer: the peak contact forces, the last contact force and
/// the last front wheel displacement bit for bit as before wheel rotation and load transfer
/// were added (pinned from that code), through `advance` and through `advance_with` with every
/// new input given explicitly.
#[test]
fn rolling_reproduces_s1_to_s4_bit_for_bit() {
    let pinned: [(Scenario, [u64; 4]); 4] = [
        (
            Scenario::S1,
            [
                0x40ff7f777d48b51f,
                0x41062de48e3726d7,
                0x40f90aa13e6c167d,
                0x3f53e70c8390ab1b,
            ],
        ),
        (
            Scenario::S2,
            [
                0x40faf606139900a5,
                0x4103927fdc8657a1,
                0x40f408e6c0ca6096,
                0x3f5008f9b9704abd,
            ],
        ),
        (
            Scenario::S3,
            [
                0x40f749ca80008cca,
                0x4102d5887326c1c8,
                0x40eeca7d5332b6bb,
                0x3f48dd3cb9b42cef,
            ],
        ),
        (
            Scenario::S4,
            [
                0x410b0c1b26a88cc0,
                0x40ff0a785cb39e0b,
                0x40f9010a496e79b4,
                0x3f53f1e5e172455b,
            ],
        ),
    ];
    for (scenario, bits) in pinned {
        for explicit in [false, true] {
            let params = scenario.parameters();
            let mut model = Monolithic::new(&params).expect("valid");
            let h = params.solver.max_step;
            let steps = (scenario.duration() / h).round() as usize;
            let mut peak = [0.0f64; 2];
            for n in 1..=steps {
                let speed = InputSignal::held(params.speed);
                if explicit {
                    let motion = Motion {
                        speed,
                        acceleration: InputSignal::held(0.0),
                        slip: [InputSignal::linear(0.0, 0.0); 2],
                    };
                    model.advance_with(n as f64 * h, motion).expect("advance");
                } else {
                    model.advance(n as f64 * h, speed).expect("advance");
                }
                let o = model.outputs();
                for (peak, wheel) in peak.iter_mut().zip(&o.wheels) {
                    *peak = peak.max(wheel.contact_force);
                }
            }
            let o = model.outputs();
            let got = [
                peak[0].to_bits(),
                peak[1].to_bits(),
                o.wheels[1].contact_force.to_bits(),
                model.state()[3].to_bits(),
            ];
            assert_eq!(got, bits, "{}", scenario.name());
            // Rolling: each wheel has rolled the distance travelled.
            let travelled = o.wheels[0].position - params.vehicle.initial_position;
            for wheel in &o.wheels {
                assert!((wheel.rolled_distance - travelled).abs() < 1e-12);
            }
        }
    }
}
