//! Consists of wagons (MODEL.md "Wagons and trains") beyond the check values: the mirror
//! symmetry of a wagon, the exponential scheme against RK4 on W1, a consist's saved and
//! restored dynamic state continuing bit for bit, and two instances of different consists
//! side by side.

use railvti::model::params::SolverMethod;
use railvti::model::{
    ConsistMotion, ConsistParameters, Flat, InputSignal, Monolithic, WagonScenario,
};

/// Every wheel's contact force at every communication step of `step` for `duration`.
fn contact_history(params: &ConsistParameters, duration: f64, step: f64) -> Vec<Vec<f64>> {
    let mut model = Monolithic::with_consist(params).expect("valid");
    let speed = InputSignal::held(params.speed);
    let forces = |m: &Monolithic| -> Vec<f64> {
        m.consist_outputs()
            .wheels
            .iter()
            .map(|w| w.contact_force)
            .collect()
    };
    let mut history = vec![forces(&model)];
    let steps = (duration / step).round() as usize;
    for n in 1..=steps {
        model.advance(n as f64 * step, speed).expect("runs");
        history.push(forces(&model));
    }
    history
}

/// The largest relative difference of two contact-force histories, sample by sample, wheel
/// by wheel.
fn largest_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs() / q.abs()))
        .fold(0.0, f64::max)
}

/// The wagon is symmetric fore and aft (two equal bogies `l_c` either side of the body
/// centre, `l_f = l_r`, no load transfer) and so is the fixed rail about its middle. W1
/// (S4's flat on wheel 1, running forward) and its mirror image (the same flat, mirrored on
/// the wheel, on wheel 4, running backward from the mirrored place) give the same contact
/// and bearing forces on mirrored wheels, the same body and bogie bounce on mirrored bogies
/// and opposite pitches, to round-off (forces within 1e-9 of the static load, displacements
/// within 1e-12 m of some 30 mm, pitches within 1e-12 rad; an asymmetry of the model, e.g. a
/// sign of a pitch lever, shows at the per-cent level).
#[test]
fn a_flat_on_wheel_1_forward_mirrors_the_flat_on_wheel_4_backward() {
    let forward = WagonScenario::W1.parameters();
    let flat = forward.consist.cars[0].wheel_flats[0][0];
    let circumference = forward.consist.cars[0].vehicle.wheel_circumference();
    let span = forward.consist.span();
    let mut backward = forward.clone();
    // x ↦ l − x maps the fixed rail (supports at 0 and l) and its sleepers onto themselves;
    // forward wheel j at x_0 − o_j maps onto backward wheel 5 − j at x_0' − (span − o_j).
    backward.initial_position = forward.track.rail_length() - forward.initial_position + span;
    backward.speed = -forward.speed;
    // Rolling backward, s(t) = −v t: the flat r(s) mirrored is r(−s), which starts at
    // s₀' = −s₀ − L (the haversine is symmetric about its middle).
    let mirrored = Flat {
        position: (-flat.position - flat.length).rem_euclid(circumference),
        ..flat
    };
    backward.consist.cars[0].wheel_flats = vec![vec![], vec![], vec![], vec![mirrored]];

    let step = forward.solver.max_step;
    let steps = (WagonScenario::W1.duration() / step).round() as usize;
    let mut a = Monolithic::with_consist(&forward).expect("valid");
    let mut b = Monolithic::with_consist(&backward).expect("valid");
    let load = 102_514.5;
    let (mut worst_force, mut worst_body, mut worst_pitch) = (0.0f64, 0.0f64, 0.0f64);
    let mut peak = 0.0f64;
    for n in 0..=steps {
        if n > 0 {
            let end = n as f64 * step;
            a.advance(end, InputSignal::held(forward.speed))
                .expect("runs");
            b.advance(end, InputSignal::held(backward.speed))
                .expect("runs");
        }
        let (oa, ob) = (a.consist_outputs(), b.consist_outputs());
        for j in 0..4 {
            let (wa, wb) = (oa.wheels[j], ob.wheels[3 - j]);
            worst_force = worst_force
                .max((wa.contact_force - wb.contact_force).abs())
                .max((wa.bearing_force - wb.bearing_force).abs());
            worst_body = worst_body.max((wa.displacement - wb.displacement).abs());
            peak = peak.max(wa.contact_force);
        }
        let (ca, cb) = (oa.cars[0], ob.cars[0]);
        worst_body = worst_body.max((ca.car_body_displacement - cb.car_body_displacement).abs());
        worst_pitch = worst_pitch.max((ca.car_body_pitch + cb.car_body_pitch).abs());
        for i in 0..2 {
            let (ba, bb) = (oa.bogies[i], ob.bogies[1 - i]);
            worst_body = worst_body.max((ba.bogie_displacement - bb.bogie_displacement).abs());
            worst_pitch = worst_pitch.max((ba.bogie_pitch + bb.bogie_pitch).abs());
        }
    }
    eprintln!(
        "mirror: contact and bearing forces within {worst_force:.3e} N ({:.1e} of the static \
         load), displacements within {worst_body:.1e} m, pitches within {worst_pitch:.1e} rad",
        worst_force / load
    );
    assert!(peak > 2.0 * load, "the flat struck: peak {peak} N");
    assert!(worst_force < 1e-9 * load, "{worst_force} N");
    assert!(worst_body < 1e-12, "{worst_body} m");
    assert!(worst_pitch < 1e-12, "{worst_pitch} rad");
}

/// W1 (K = N = 150): the exponential scheme at the paper's step agrees with RK4 at 4 µs on
/// every wheel's contact force at every 78 µs sample within 0.05 %, and at 4 µs both agree
/// to 1e-6: the tolerances of the quarter car's comparison on S4 (tests/model_exponential.rs).
#[test]
fn exponential_scheme_against_rk4_on_w1() {
    let with = |method: SolverMethod, step: f64| {
        let mut params = WagonScenario::W1.parameters();
        params.solver.method = method;
        params.solver.max_step = step;
        params
    };
    let paper_step = WagonScenario::W1.parameters().solver.max_step;
    let duration = WagonScenario::W1.duration();
    let reference = contact_history(&with(SolverMethod::Rk4, 4e-6), duration, paper_step);
    let coarse = contact_history(
        &with(SolverMethod::Exponential, paper_step),
        duration,
        paper_step,
    );
    let fine = contact_history(&with(SolverMethod::Exponential, 4e-6), duration, paper_step);
    let coarse_difference = largest_difference(&coarse, &reference);
    let fine_difference = largest_difference(&fine, &reference);
    eprintln!(
        "W1, largest difference from RK4 at 4 µs over {} samples of 4 wheels: exponential at \
         78 µs {:.4} %, at 4 µs {:.2e} %",
        reference.len(),
        100.0 * coarse_difference,
        100.0 * fine_difference
    );
    let peak = reference.iter().map(|f| f[0]).fold(0.0, f64::max);
    assert!(peak > 2.1e5, "the flat struck: {peak} N");
    assert!(coarse_difference <= 5e-4, "{coarse_difference}");
    assert!(fine_difference <= 1e-6, "{fine_difference}");
}

/// W2's three wagons on the smallest travelling window (N = K = 179, so it shifts every
/// 0.6 m), braking gently with a slipping wheel: every input of the dynamic state's header in
/// use.
fn moving_consist() -> (ConsistParameters, impl Fn(f64) -> ConsistMotion) {
    let mut params = WagonScenario::W2.parameters();
    params.track.travelling = true;
    params.track.sleeper_count = 179;
    params.track.mode_count = 179;
    for car in &mut params.consist.cars {
        car.vehicle.pivot_height = 0.6;
        car.vehicle.bogie_centre_height = 0.05;
        car.wagon.as_mut().expect("a wagon").centre_of_mass_height = 1.8;
    }
    params.acceleration = -0.5;
    let v0 = params.speed;
    let wheels = params.consist.wheel_count();
    let motion = move |t: f64| {
        let mut motion = ConsistMotion::rolling(InputSignal::linear(v0 - 0.5 * t, -0.5), wheels);
        motion.acceleration = InputSignal::held(-0.5);
        motion.slip[4] = InputSignal::held(0.2);
        motion
    };
    (params, motion)
}

/// A consist saved by `dynamic_state` half way and restored into a new instance built from
/// the same parameters continues bit for bit, through window shifts, with load transfer and a
/// slipping wheel.
#[test]
fn a_consists_restored_state_continues_bit_for_bit() {
    let (params, motion) = moving_consist();
    let h = 1e-3;
    let mut original = Monolithic::with_consist(&params).expect("valid");
    for n in 0..150 {
        original
            .advance_consist((n + 1) as f64 * h, &motion(n as f64 * h))
            .expect("runs");
    }
    let saved = original.dynamic_state();
    assert_eq!(saved.len(), original.state().len() + 2 * 12 + 5);
    let offset = original.window().offset();
    assert!(offset > 2, "the window moved: offset {offset}");
    let mut restored = Monolithic::with_consist(&params).expect("valid");
    restored.restore_dynamic_state(&saved).expect("same layout");
    assert_eq!(restored.consist_outputs(), original.consist_outputs());
    for n in 150..300 {
        let end = (n + 1) as f64 * h;
        original
            .advance_consist(end, &motion(n as f64 * h))
            .expect("runs");
        restored
            .advance_consist(end, &motion(n as f64 * h))
            .expect("runs");
        assert_eq!(
            original.consist_outputs(),
            restored.consist_outputs(),
            "at {end} s"
        );
    }
    assert!(original.window().offset() > offset, "the window moved on");
    let bits = |v: Vec<f64>| v.into_iter().map(f64::to_bits).collect::<Vec<_>>();
    assert_eq!(
        bits(original.dynamic_state()),
        bits(restored.dynamic_state())
    );
    assert_eq!(
        original.consist_wheel_rolled(),
        restored.consist_wheel_rolled()
    );

    // A state of another layout (the quarter car's, a 2-wagon consist's) is refused and
    // changes nothing.
    let before = restored.dynamic_state();
    let mut short = before.clone();
    short.truncate(before.len() - 1);
    assert!(restored.restore_dynamic_state(&short).is_err());
    let mut poisoned = before.clone();
    poisoned[7] = f64::NAN;
    assert!(restored.restore_dynamic_state(&poisoned).is_err());
    assert_eq!(bits(restored.dynamic_state()), bits(before));
}

/// Two instances of different consists (W2's three wagons with load transfer on the travelling
/// window by RK4; one heavier wagon with W1's flat by the exponential scheme on a fixed rail)
/// stepped alternately give the same bits as each run alone: nothing is shared.
#[test]
fn two_instances_of_different_consists_side_by_side() {
    let (first, first_motion) = moving_consist();
    let mut second = WagonScenario::W1.parameters();
    second.consist.cars[0].vehicle.car_body_mass = 52_000.0;
    second.consist.cars[0]
        .wagon
        .as_mut()
        .expect("a wagon")
        .car_length = 20.0;
    second.solver.method = SolverMethod::Exponential;
    let second_speed = InputSignal::held(second.speed);
    let h = 1e-3;
    let steps = 250;
    let alone = |params: &ConsistParameters, motion: &dyn Fn(f64) -> ConsistMotion| {
        let mut model = Monolithic::with_consist(params).expect("valid");
        let mut history = Vec::with_capacity(steps);
        for n in 0..steps {
            model
                .advance_consist((n + 1) as f64 * h, &motion(n as f64 * h))
                .expect("runs");
            history.push(model.consist_outputs());
        }
        (history, model.dynamic_state())
    };
    let second_motion = |_t: f64| ConsistMotion::rolling(second_speed, 4);
    let first_alone = alone(&first, &first_motion);
    let second_alone = alone(&second, &second_motion);

    let mut a = Monolithic::with_consist(&first).expect("valid");
    let mut b = Monolithic::with_consist(&second).expect("valid");
    assert_eq!((a.wheel_count(), b.wheel_count()), (12, 4));
    for n in 0..steps {
        let (t, end) = (n as f64 * h, (n + 1) as f64 * h);
        a.advance_consist(end, &first_motion(t)).expect("runs");
        b.advance(end, second_speed).expect("runs");
        assert_eq!(
            a.consist_outputs(),
            first_alone.0[n],
            "consist 1 at {end} s"
        );
        assert_eq!(
            b.consist_outputs(),
            second_alone.0[n],
            "consist 2 at {end} s"
        );
    }
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.dynamic_state()), bits(&first_alone.1));
    assert_eq!(bits(&b.dynamic_state()), bits(&second_alone.1));
    let peak = second_alone
        .0
        .iter()
        .map(|o| o.wheels[0].contact_force)
        .fold(0.0, f64::max);
    assert!(peak > 2.0e5, "consist 2's flat struck: {peak} N");
}
