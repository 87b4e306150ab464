//! MODEL.md "Wagons and trains" on a fixed rail: every wheel's static load, and the check
//! values W1 (one wagon against the quarter car on the same rail) and W2 (three wagons), by
//! RK4 at 78 µs with K = N. Peaks and minima are held to 0.5 %, the tolerance of the S4 check
//! values (tests/model_dynamics.rs); the deviations found are printed.

use railvti::model::params::GRAVITY;
use railvti::model::{
    Car, Consist, ConsistOutputs, ConsistParameters, InputSignal, Monolithic, Parameters, Scenario,
    WagonScenario,
};

/// The tolerance of MODEL.md's S4 and S1 check values in the tests (relative).
const CHECK_TOLERANCE: f64 = 0.005;

fn assert_rel(name: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = (actual - expected).abs() / expected.abs();
    eprintln!(
        "{name}: {actual:.2} against {expected:.2} ({:+.4} %)",
        100.0 * (actual - expected) / expected
    );
    assert!(
        error <= tolerance,
        "{name}: {actual} against {expected} (relative error {:.3} % > {:.3} %)",
        error * 100.0,
        tolerance * 100.0
    );
}

/// Every wheel's contact force at every communication step of `step` for `duration`.
fn contact_history(model: &mut Monolithic, duration: f64, step: f64) -> Vec<Vec<f64>> {
    let speed = InputSignal::held(model.speed());
    let forces = |o: ConsistOutputs| o.wheels.iter().map(|w| w.contact_force).collect();
    let mut history = vec![forces(model.consist_outputs())];
    let steps = (duration / step).round() as usize;
    for n in 1..=steps {
        model.advance(n as f64 * step, speed).expect("runs");
        history.push(forces(model.consist_outputs()));
    }
    history
}

/// Peak, its sample, and minimum of wheel `j` (0-based) over a history.
fn extremes(history: &[Vec<f64>], j: usize) -> (f64, usize, f64) {
    let mut peak = (f64::MIN, 0);
    let mut minimum = f64::MAX;
    for (n, forces) in history.iter().enumerate() {
        if forces[j] > peak.0 {
            peak = (forces[j], n);
        }
        minimum = minimum.min(forces[j]);
    }
    (peak.0, peak.1, minimum)
}

/// MODEL.md: the default wagon carries 102 514.5 N on each of its four wheels (two of Table
/// 1's quarter-car body shares on two bogies); the model's static state holds exactly these
/// loads in the contacts, with the bearing forces and body deflections of the quarter car.
#[test]
fn every_wheel_of_the_default_wagon_carries_the_quarter_cars_load() {
    let mut params = ConsistParameters::default();
    params.consist.cars[0].wheel_flats.clear();
    params.speed = 0.0;
    let model = Monolithic::with_consist(&params).expect("valid");
    assert_eq!(model.wheel_count(), 4);
    let outputs = model.consist_outputs();
    let quarter = {
        let mut p = Parameters::default();
        p.wheel_flats = [vec![], vec![]];
        p.speed = 0.0;
        Monolithic::new(&p).expect("valid").outputs()
    };
    for (j, wheel) in outputs.wheels.iter().enumerate() {
        assert!(
            (wheel.contact_force - 102_514.5).abs() < 0.05,
            "wheel {}: {} N",
            j + 1,
            wheel.contact_force
        );
        assert!((wheel.bearing_force - 97_609.5).abs() < 0.05);
    }
    for load in model.consist_static_loads() {
        assert!((load - 102_514.5).abs() < 1e-6, "{load}");
    }
    // The body sits on two secondary springs each loaded as the quarter car's one: the same
    // deflection `w_c + s_i l_c β − w_t,i` above both bogies. The rail under the rear bogie
    // lies a little differently in the window, so the body pitches slightly (some 1e-8 rad)
    // and `w_c − w_t,i` alone differs from the quarter car's by `l_c β` (about 0.1 µm).
    let body = outputs.cars[0];
    let half_base = 0.5
        * params.consist.cars[0]
            .wagon
            .as_ref()
            .expect("a wagon")
            .bogie_centre_distance;
    let quarter_deflection = quarter.body.car_body_displacement - quarter.body.bogie_displacement;
    for (i, side) in [(0, 1.0), (1, -1.0)] {
        let bogie = outputs.bogies[i];
        let deflection = body.car_body_displacement + side * half_base * body.car_body_pitch
            - bogie.bogie_displacement;
        assert!(
            (deflection - quarter_deflection).abs() < 1e-12,
            "bogie {}: {deflection} against {quarter_deflection}",
            i + 1
        );
    }
    assert!(body.car_body_pitch.abs() < 1e-6, "{}", body.car_body_pitch);
}

/// A consist of wagons of different masses: every wheel's static load is
/// `((M_c/2 + M_t)/2 + M_w) g` of its own car (`l_f = l_r`, no acceleration), in the model's
/// statics and in the contact forces of its initial state.
#[test]
fn a_consist_of_different_wagons_carries_each_cars_own_loads() {
    let masses = [
        (30_000.0, 450.0, 520.0),
        (38_800.0, 500.0, 500.0),
        (52_500.0, 610.0, 480.0),
    ];
    let mut consist = Consist::repeated(&Car::wagon(), 3);
    for (car, &(body, bogie, wheel)) in consist.cars.iter_mut().zip(&masses) {
        car.vehicle.car_body_mass = body;
        car.vehicle.bogie_mass = bogie;
        car.vehicle.wheel_mass = wheel;
    }
    let mut params = WagonScenario::W2.parameters();
    params.consist = consist;
    params.speed = 0.0;
    let model = Monolithic::with_consist(&params).expect("valid");
    let outputs = model.consist_outputs();
    assert_eq!(outputs.wheels.len(), 12);
    for (j, wheel) in outputs.wheels.iter().enumerate() {
        let (body, bogie, mass) = masses[j / 4];
        let expected = ((0.5 * body + bogie) / 2.0 + mass) * GRAVITY;
        assert!(
            (model.consist_static_loads()[j] - expected).abs() < 1e-6,
            "wheel {}",
            j + 1
        );
        assert!(
            (wheel.contact_force - expected).abs() < 1e-6 * expected,
            "wheel {}: {} N against {expected} N",
            j + 1,
            wheel.contact_force
        );
    }
    // The wheels' positions: car k+1's front wheel L_car behind car k's.
    let x: Vec<f64> = outputs.wheels.iter().map(|w| w.position).collect();
    let expected = [
        80.0, 78.75, 67.8, 66.55, 62.6, 61.35, 50.4, 49.15, 45.2, 43.95, 33.0, 31.75,
    ];
    for (x, e) in x.iter().zip(expected) {
        assert!((x - e).abs() < 1e-12, "{x} against {e}");
    }
}

/// W1: one wagon, N = K = 150, front wheel at 30 m, 27 km/h, S4's flat on wheel 1 (RK4 at
/// 78 µs, fixed rail): static loads 102 514.5 N on all four wheels; peak P1 221.61 kN at
/// t ≈ 0.0726 s, minimum 18.27 kN, peak P2 127.16 kN; wheels 3–4 within 2.5 % of the static
/// load. The quarter car on the same rail gives 221.57 / 18.27 / 127.14 kN: the body pitch
/// changes the impact by 0.02 %.
#[test]
fn w1_one_wagon_against_the_quarter_car() {
    let params = WagonScenario::W1.parameters();
    let step = params.solver.max_step;
    let mut wagon = Monolithic::with_consist(&params).expect("valid");
    let history = contact_history(&mut wagon, WagonScenario::W1.duration(), step);
    for (j, force) in history[0].iter().enumerate() {
        assert!((force - 102_514.5).abs() < 0.05, "wheel {}: {force}", j + 1);
    }
    let (peak_1, at, min_1) = extremes(&history, 0);
    let (peak_2, _, _) = extremes(&history, 1);
    assert_rel("W1 peak P1", peak_1, 221.61e3, CHECK_TOLERANCE);
    assert!(
        (at as f64 * step - 0.0726).abs() < 1e-3,
        "peak at {}",
        at as f64 * step
    );
    assert_rel("W1 min P1", min_1, 18.27e3, CHECK_TOLERANCE);
    assert_rel("W1 peak P2", peak_2, 127.16e3, CHECK_TOLERANCE);
    for j in [2, 3] {
        let worst = history
            .iter()
            .map(|f| (f[j] - 102_514.5).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "W1 wheel {}: within {:.3} % of the static load",
            j + 1,
            100.0 * worst / 102_514.5
        );
        assert!(worst < 0.025 * 102_514.5, "wheel {}: {worst} N", j + 1);
    }

    // The quarter car of S4 on the same rail and at the same place.
    let mut quarter_params = Scenario::S4.parameters();
    quarter_params.track = params.track.clone();
    quarter_params.vehicle.initial_position = params.initial_position;
    let mut quarter =
        Monolithic::with_consist(&ConsistParameters::from(&quarter_params)).expect("valid");
    let quarter_history = contact_history(&mut quarter, WagonScenario::W1.duration(), step);
    let (q_peak_1, _, q_min_1) = extremes(&quarter_history, 0);
    let (q_peak_2, _, _) = extremes(&quarter_history, 1);
    assert_rel("quarter car peak P1", q_peak_1, 221.57e3, CHECK_TOLERANCE);
    assert_rel("quarter car min P1", q_min_1, 18.27e3, CHECK_TOLERANCE);
    assert_rel("quarter car peak P2", q_peak_2, 127.14e3, CHECK_TOLERANCE);
    // Fig. 2's question in numbers: the body pitch moves the impact by some 0.02 %.
    let change = (peak_1 - q_peak_1) / q_peak_1;
    eprintln!(
        "W1: the wagon's peak P1 is {:+.4} % off the quarter car's",
        100.0 * change
    );
    assert!(change.abs() < 1e-3, "{change}");
    assert!(
        change > 0.0,
        "the wagon's impact is the stronger one: {change}"
    );
}

/// W2: three wagons, N = K = 200, front wheel at 80 m, 70 km/h, a 0.4 mm × 52 mm flat on
/// wheel 7 at s₀ = 1.0 m, 0.3 s: peak P7 181.51 kN, minimum 16.41 kN, peak P8 130.06 kN, P9
/// 105.02 kN, P10 104.19 kN (car 3's leading bogie, 4 m behind), every other wheel ≤ 103.0 kN.
#[test]
fn w2_three_wagons() {
    let params = WagonScenario::W2.parameters();
    let mut model = Monolithic::with_consist(&params).expect("valid");
    let x: Vec<f64> = model
        .consist_outputs()
        .wheels
        .iter()
        .map(|w| w.position)
        .collect();
    let expected = [
        80.0, 78.75, 67.8, 66.55, 62.6, 61.35, 50.4, 49.15, 45.2, 43.95, 33.0, 31.75,
    ];
    assert_eq!(x.len(), expected.len());
    for (x, e) in x.iter().zip(expected) {
        assert!((x - e).abs() < 1e-12, "{x} against {e}");
    }
    let history = contact_history(
        &mut model,
        WagonScenario::W2.duration(),
        params.solver.max_step,
    );
    let (peak_7, _, min_7) = extremes(&history, 6);
    assert_rel("W2 peak P7", peak_7, 181.51e3, CHECK_TOLERANCE);
    assert_rel("W2 min P7", min_7, 16.41e3, CHECK_TOLERANCE);
    for (j, expected) in [(7, 130.06e3), (8, 105.02e3), (9, 104.19e3)] {
        let (peak, _, _) = extremes(&history, j);
        assert_rel(
            &format!("W2 peak P{}", j + 1),
            peak,
            expected,
            CHECK_TOLERANCE,
        );
    }
    for j in (0..12).filter(|j| !(6..=9).contains(j)) {
        let (peak, _, _) = extremes(&history, j);
        assert!(peak <= 103.0e3, "wheel {}: {peak} N", j + 1);
    }
}
